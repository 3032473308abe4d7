algo: sac
env:
  id: SizeChangingSwimmerStation-v1
  kwargs:
    reward: speed
n_timesteps: 400000
n_envs: 4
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
  learning_rate: 0.001
  buffer_size: 400000
  learning_starts: 2000
  batch_size: 256
  tau: 0.01
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
eval:
  freq: 10000000
  episodes: 1
  stop_every: null
checkpoint_freq: 500000
checkpoint_keep: 2
vec_env: native
wrappers: []
planning_reward_weight: 0.03
