# SAC, efficiency reward (the env's default energy weight), with the hyperparameters of
# configs/sac_speed_fast.yaml (tuned for time to solve the speed task). --stop-at judges speed, so this
# config trains for its n_timesteps budget. Not trained or measured here (its PPO counterpart collapses to
# the zero gait, docs/time_to_solve.md).
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: efficiency
n_envs: 4
n_timesteps: 50000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: relu
hyperparams:
  learning_rate: 5.7e-3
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
