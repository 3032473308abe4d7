# PPO, speed reward, the energy-consistent model (SizeChangingSwimmer-v1), tuned for time to solve:
# python train.py --config configs/consistent_ppo_speed_fast.yaml --stop-at 0.98
# From a time-to-solve study started from configs/ppo_speed_fast.yaml's hyperparameters on v1, over the
# printed study's second-stage space (configs/search/ppo_fast_narrow.yaml, 16 trials, seeds 0-2 each):
# docs/sweeps/consistent_ppo_speed_fast-ppo_fast_narrow/, its best trial 8 (4.9 s mean training time to
# 0.98 of the consistent optimum), values rounded. The README's main job trains it beside the printed one.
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
  log_std_init: -0.28
hyperparams:
  learning_rate: 1.3e-3
  n_steps: 16
  batch_size: 1024  # two minibatches per rollout of 2,048 steps
  n_epochs: 2
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.3
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 1000000
  episodes: 1
  stop_every: 20480
checkpoint_freq: 1000000
vec_env: native
