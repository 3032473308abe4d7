algo: ppo
env:
  id: SizeChangingSwimmer-v1
  kwargs:
    reward: speed
n_timesteps: 2000000
n_envs: 128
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
  activation_fn: tanh
  log_std_init: -0.28340951475889975
hyperparams:
  learning_rate: 0.0013014301877279691
  n_steps: 16
  batch_size: 1024
  n_epochs: 2
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.3
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 1000000
  episodes: 1
  stop_every: 20480
checkpoint_freq: 1000000
vec_env: native
wrappers: []
