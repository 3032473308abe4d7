# PPO, speed reward: learn the fastest excitation under |psi| <= psi_max.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 8
n_timesteps: 300000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.5
hyperparams:
  learning_rate: 3.0e-4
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
  stop_every: 10000  # train.py --stop-at checks, every few seconds of this config's training
checkpoint_freq: 100000
vec_env: native  # SwimmerVecEnv (equals DummyVecEnv step for step); 'dummy' for DummyVecEnv over single envs
