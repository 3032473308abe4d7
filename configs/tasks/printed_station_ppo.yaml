# PPO on the station-keeping task (swimmer_env.tasks), printed model: python train.py --config configs/tasks/printed_station_ppo.yaml
# Not tuned: the cruise configs' shape (native envs, normalized observations and rewards) with longer
# rollouts and a few epochs per rollout, as feedback tasks need. evaluate.py tasks measures the runs.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    task: station
    reward: speed
n_envs: 64
n_timesteps: 4000000
seeds: [0, 1, 2, 3, 4]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.995
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.5
hyperparams:
  learning_rate: 1.0e-3
  n_steps: 64
  batch_size: 1024
  n_epochs: 5
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
