# SAC, speed reward, tuned for time to solve: python train.py --config configs/sac_speed_fast.yaml --stop-at 0.98
# From the two-stage Optuna study with time-to-solve as its objective (docs/sweeps/sac_speed_fast-sac_fast/,
# then docs/sweeps/sac_speed_fast-sac_fast_narrow/, its best trial 0, values rounded): 4 native envs, two
# gradient steps per vector step (half an update per env step), a high learning rate. Gradient steps, not
# the environment, set its pace (docs/time_to_solve.md). The stop checks (every eval.stop_every steps, one
# batched rollout) are its evaluation; EvalCallback runs only past 1M steps.
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 4
n_timesteps: 150000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: relu
hyperparams:
  learning_rate: 5.7e-3
  buffer_size: 150000
  learning_starts: 2000
  batch_size: 512
  tau: 0.01
  gamma: 0.98
  train_freq: 1
  gradient_steps: 2
  ent_coef: auto
  target_entropy: -4.2
eval:
  freq: 1000000
  episodes: 1
  stop_every: 2000
checkpoint_freq: 1000000
vec_env: native
