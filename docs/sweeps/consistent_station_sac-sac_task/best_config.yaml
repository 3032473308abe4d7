algo: sac
env:
  id: SizeChangingSwimmerStation-v1
  kwargs:
    reward: speed
n_timesteps: 400000
n_envs: 2
seeds:
- 0
- 1
- 2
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
  learning_rate: 0.0008371176814331238
  buffer_size: 400000
  learning_starts: 1000
  batch_size: 512
  tau: 0.005
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
eval:
  freq: 20000
  episodes: 8
  stop_every: null
checkpoint_freq: 500000
checkpoint_keep: 2
vec_env: native
wrappers: []
