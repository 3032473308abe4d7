n_envs: 8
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
  log_std_init: -0.2267650436094453
hyperparams:
  learning_rate: 0.00021800700886457828
  n_steps: 256
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.98
  clip_range: 0.3
  ent_coef: 8.495759201381968e-07
  max_grad_norm: 0.5
eval:
  freq: 20000
  episodes: 3
checkpoint_freq: 100000
vec_env: native
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_timesteps: 100000
