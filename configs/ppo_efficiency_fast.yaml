# PPO, efficiency reward (the env's default energy weight), with the hyperparameters of
# configs/ppo_speed_fast.yaml (tuned for time to solve the speed task). --stop-at judges speed, so this
# config trains for its n_timesteps budget. Measured (docs/time_to_solve.md, "The efficiency counterparts"):
# with these speed-tuned hyperparameters all three seeds collapse to the zero gait (mean u ~ 0): the energy
# term wins before a stroke is found. It needs its own study; configs/ppo_efficiency.yaml is the one to use.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: efficiency
n_envs: 128
n_timesteps: 500000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.04
hyperparams:
  learning_rate: 2.6e-3
  n_steps: 16
  batch_size: 2048  # the study's 4096 exceeds the rollout: the same single minibatch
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
