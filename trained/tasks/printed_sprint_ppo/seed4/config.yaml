algo: ppo
env:
  id: SizeChangingSwimmerSprint-v0
  kwargs:
    reward: speed
    start: stroke_or_rest
n_timesteps: 5000000
n_envs: 64
seeds:
- 4
- 0
- 1
- 2
- 3
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -0.5
hyperparams:
  learning_rate: 0.001
  n_steps: 64
  batch_size: 1024
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
  stop_every: null
checkpoint_freq: 500000
checkpoint_keep: 2
vec_env: native
wrappers: []
