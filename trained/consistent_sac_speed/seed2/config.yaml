n_envs: 4
seeds:
- 2
- 0
- 1
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  activation_fn: relu
hyperparams:
  learning_rate: 0.001
  buffer_size: 100000
  learning_starts: 2000
  batch_size: 256
  tau: 0.01
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
  target_entropy: -4.0
eval:
  freq: 25000
  episodes: 3
checkpoint_freq: 50000
vec_env: native
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
    model: consistent
n_timesteps: 150000
