algo: ppo
env:
  id: SizeChangingSwimmerStation-v1
  kwargs:
    reward: speed
n_timesteps: 6000000
n_envs: 64
seeds:
- 2
- 0
- 1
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
  log_std_init: -0.7362807594365919
hyperparams:
  learning_rate: 0.0012617395333274833
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.98
  clip_range: 0.1
  ent_coef: 0.01
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
  stop_every: null
checkpoint_freq: 500000
checkpoint_keep: 2
vec_env: native
wrappers: []
planning_reward_weight: 0.1
