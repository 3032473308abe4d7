# SAC, speed reward: learn the fastest excitation under |psi| <= psi_max.
algo: sac
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 4
n_timesteps: 150000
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
  learning_rate: 1.0e-3
  buffer_size: 100000
  learning_starts: 2000
  batch_size: 256
  tau: 0.01
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
  # a lower entropy target than SAC's default (-1) lets the squashed policy saturate at +-psi_max;
  # with -1 the agents settled at |psi| ~ 0.9-0.96 psi_max and 2.4 % slower than bang-bang (docs/benchmark.md)
  target_entropy: -4.0
eval:
  freq: 25000
  episodes: 3
  stop_every: 4000  # train.py --stop-at checks, every few seconds of this config's training
checkpoint_freq: 50000
vec_env: native  # SwimmerVecEnv (equals DummyVecEnv step for step); 'dummy' for DummyVecEnv over single envs
