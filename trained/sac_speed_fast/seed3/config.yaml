n_envs: 4
seeds:
- 3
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
  learning_rate: 0.0057
  buffer_size: 150000
  learning_starts: 2000
  batch_size: 512
  tau: 0.01
  gamma: 0.98
  train_freq: 1
  gradient_steps: 2
  ent_coef: auto
  target_entropy: -4.2
eval:
  freq: 1000000
  episodes: 1
  stop_every: 2000
checkpoint_freq: 1000000
vec_env: native
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_timesteps: 150000
