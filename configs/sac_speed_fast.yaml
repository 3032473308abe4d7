# SAC, speed reward, tuned for time to solve (python train.py --config configs/sac_speed_fast.yaml
# --stop-at 0.98). The stop checks (every eval.stop_every steps, one batched rollout) are its evaluation.
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 16
n_timesteps: 300000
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
  learning_rate: 1.0e-3
  buffer_size: 300000
  learning_starts: 1000
  batch_size: 256
  tau: 0.01
  gamma: 0.98
  train_freq: 1
  gradient_steps: 4
  ent_coef: auto
  target_entropy: -4.0
eval:
  freq: 1000000
  episodes: 1
  stop_every: 8000
checkpoint_freq: 1000000
vec_env: native
