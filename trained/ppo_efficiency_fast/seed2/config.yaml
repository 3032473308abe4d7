n_envs: 128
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
  activation_fn: tanh
  log_std_init: -0.04
hyperparams:
  learning_rate: 0.0026
  n_steps: 16
  batch_size: 2048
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
wrappers: []
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: efficiency
n_timesteps: 500000
