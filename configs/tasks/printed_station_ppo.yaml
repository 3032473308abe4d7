# PPO on the station-keeping task (swimmer_env.tasks), printed model: python train.py --config configs/tasks/printed_station_ppo.yaml
# Tuned: study consistent_station_ppo-ppo_task (docs/sweeps/consistent_station_ppo-ppo_task/), trial 5, on the consistent model. Trial 2, applied to the consistent model, lost a seed here (0.695 normalised against trial 5's worst 0.921, references v10, docs/variants/printed_station_ppo_trial2_search.json), and with its rate decayed to 0 another (0.657, docs/variants/printed_station_ppo_decay.json); the best trial (8) lost a seed of 3 on each model (docs/variants/*_station_ppo_search.json)
algo: ppo
env:
  id: SizeChangingSwimmerStation-v0  # brings task: station
  kwargs:
    reward: speed
n_envs: 128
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
  log_std_init: -0.7724
hyperparams:
  learning_rate: 0.0004171
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 0.01  # at 0 (and 0.003), 2 of 5 seeds collapsed to a held psi on the hull and never swam
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
