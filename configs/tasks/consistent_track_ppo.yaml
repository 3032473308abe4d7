# PPO on the track task (swimmer_env.tasks), consistent model: python train.py --config configs/tasks/consistent_track_ppo.yaml
# Tuned: study consistent_track_ppo-ppo_task (docs/sweeps/consistent_track_ppo-ppo_task/), best trial 9, on the consistent model; its values serve both models
algo: ppo
env:
  id: SizeChangingSwimmerTrack-v1  # brings task: track
  kwargs:
    reward: speed
n_envs: 64
n_timesteps: 10000000  # with the learning rate decayed, the curves still rose from 8 M to 10 M (docs/variants/*_track_ppo_longer.json)
seeds: [0, 1, 2, 3, 4]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.998
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.007242
hyperparams:
  learning_rate: lin_0.002783  # the trial's rate, decayed linearly to 0: held constant, the consistent model's curve swung widely
  n_steps: 128
  batch_size: 512
  n_epochs: 3
  gamma: 0.998
  gae_lambda: 0.95
  clip_range: 0.3
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
