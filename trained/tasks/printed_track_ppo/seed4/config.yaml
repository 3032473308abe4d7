algo: ppo
env:
  id: SizeChangingSwimmerTrack-v0
  kwargs:
    reward: speed
n_timesteps: 10000000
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
  gamma: 0.998
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -0.007242
hyperparams:
  learning_rate: lin_0.002783
  n_steps: 128
  batch_size: 512
  n_epochs: 3
  gamma: 0.998
  gae_lambda: 0.95
  clip_range: 0.3
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
  stop_every: null
checkpoint_freq: 2000000
checkpoint_keep: 10
vec_env: native
wrappers: []
