# PPO, speed reward, tuned for time to solve: python train.py --config configs/ppo_speed_fast.yaml --stop-at 0.98
# From the two-stage Optuna study with time-to-solve as its objective (docs/sweeps/ppo_speed_fast-ppo_fast/,
# then docs/sweeps/ppo_speed_fast-ppo_fast_narrow/, its best trial 15, values rounded). 128 native envs x
# 16 steps = 2,048 steps per rollout, learned from in one minibatch and one epoch: one large gradient step
# per rollout. The stop checks (every eval.stop_every steps, one batched rollout of 4 swimmers) are its
# evaluation; EvalCallback runs only past 1M steps. Time to solve: docs/time_to_solve.md.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 128
n_timesteps: 2000000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.04
hyperparams:
  learning_rate: 2.6e-3
  n_steps: 16
  batch_size: 2048  # the study's 4096 exceeds the rollout: the same single minibatch
  n_epochs: 1
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 1000000
  episodes: 1
  stop_every: 20480
checkpoint_freq: 1000000
vec_env: native
