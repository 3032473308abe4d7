# The network, environment and PPO fine-tune settings of the DAgger family on the station-keeping task, printed model
# (configs/tasks/printed_station_dagger.yaml's network): printed_station_ppo.yaml as it stood when that family was trained
# (best trial 1 of the first station PPO search, before the station's all-step score), kept so that its runs repeat.
# PPO's own config has since taken the current search's best (docs/sweeps/consistent_station_ppo-ppo_task/).
algo: ppo
env:
  id: SizeChangingSwimmerStation-v0  # brings task: station
  kwargs:
    reward: speed
n_envs: 32
n_timesteps: 6000000  # the learning curves still rose at 4 M
seeds: [0, 1, 2, 3, 4]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -1.064
hyperparams:
  learning_rate: 0.0007689
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.9
  clip_range: 0.3
  ent_coef: 0.01  # at 0 (and 0.003), 2 of 5 seeds collapsed to a held psi on the hull and never swam
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
