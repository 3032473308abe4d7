algo: ppo
env:
  id: SizeChangingSwimmerStation-v1
  kwargs:
    reward: speed
n_timesteps: 6000000
n_envs: 128
seeds:
- 0
- 1
- 2
- 3
- 4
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
  log_std_init: -1.135121499151568
hyperparams:
  learning_rate: 0.0007172826842715072
  n_steps: 64
  batch_size: 512
  n_epochs: 3
  gamma: 0.99
  gae_lambda: 0.9
  clip_range: 0.1
  ent_coef: 0.01
  max_grad_norm: 0.5
eval:
  freq: 2000000
  episodes: 16
  stop_every: null
checkpoint_freq: 500000
checkpoint_keep: 2
vec_env: native
wrappers: []
