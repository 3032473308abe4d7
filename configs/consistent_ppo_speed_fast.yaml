# PPO, speed reward, the energy-consistent model (SizeChangingSwimmer-v1) with the hyperparameters of
# configs/ppo_speed_fast.yaml: python train.py --config configs/consistent_ppo_speed_fast.yaml --stop-at 0.98
# Not re-tuned by a study for this model: the printed model's time-to-solve study
# (docs/sweeps/ppo_speed_fast-ppo_fast_narrow/) chose them; under v1 they reach 0.98 of the consistent
# model's direct optimum too (the README's main job trains it beside the printed one).
algo: ppo
env:
  id: SizeChangingSwimmer-v1
  kwargs:
    reward: speed
n_envs: 128
n_timesteps: 2000000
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
  batch_size: 2048  # one minibatch per rollout, as configs/ppo_speed_fast.yaml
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
