n_envs: 8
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
  log_std_init: -0.5
hyperparams:
  learning_rate: 0.0003
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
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
    reward: efficiency
    model: consistent
    energy_cost_weight: 250.0
n_timesteps: 300000
