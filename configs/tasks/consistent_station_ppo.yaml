# PPO on the station-keeping task (swimmer_env.tasks), consistent model: python train.py --config configs/tasks/consistent_station_ppo.yaml
# Tuned: study consistent_station_ppo-ppo_task (docs/sweeps/consistent_station_ppo-ppo_task/), trial 2, on the consistent model: its worst of 5 seeds 0.978 normalised against trial 5's 0.909 (applied before) on references v10 (docs/variants/consistent_station_ppo_trial2_search.json); the best trial (8) lost a seed of 3 on each model (docs/variants/*_station_ppo_search.json)
# Trained on the reward plus 0.1 x -|position_error| (planning_reward_weight, agents/rewards.py): its 5 seeds 0.988-0.997 normalised, success 0.9375-1.0, against 0.978-0.988 and 0.75-1.0 on the task's reward alone, on references v10 (docs/variants/consistent_station_ppo_reward.json)
algo: ppo
env:
  id: SizeChangingSwimmerStation-v1  # brings task: station
  kwargs:
    reward: speed
n_envs: 64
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
  log_std_init: -0.7362807594365919
hyperparams:
  learning_rate: 0.0012617395333274833
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.98
  clip_range: 0.1
  ent_coef: 0.01  # at 0 (and 0.003), 2 of 5 seeds collapsed to a held psi on the hull and never swam
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
planning_reward_weight: 0.1  # the task reward is flat inside the band: this pays for holding its middle
