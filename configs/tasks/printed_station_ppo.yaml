# PPO on the station-keeping task (swimmer_env.tasks), printed model: python train.py --config configs/tasks/printed_station_ppo.yaml
# Tuned: study consistent_station_ppo-ppo_task (docs/sweeps/consistent_station_ppo-ppo_task/), trial 2 (as the consistent model), its rate decayed linearly to 0 and ent_coef 0.02: worst of 5 seeds 0.972 normalised against trial 5's 0.921 (applied before) on references v10 (docs/variants/printed_station_ppo_entropy.json); trial 2 as it was lost a seed (0.695, docs/variants/printed_station_ppo_trial2_search.json), decayed at ent_coef 0.01 another (0.657, its std collapsing: docs/variants/printed_station_ppo_decay.json)
# Trained on the reward plus 0.2 x -|position_error| (planning_reward_weight, agents/rewards.py): success 0.9375 on each of its 5 seeds against 0.625-0.875 on the task's reward alone, normalised 0.966-0.989 against 0.972-0.988 (its worst run 0.006 lower) on references v10; 0.1 held the success at 0.963-0.978, 0.3 scored 0.980-0.991 but two seeds at success 0.875 (docs/variants/printed_station_ppo_reward.json)
algo: ppo
env:
  id: SizeChangingSwimmerStation-v0  # brings task: station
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
  learning_rate: lin_0.0012617395333274833
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.98
  clip_range: 0.1
  ent_coef: 0.02  # at 0.01 with trial 2's rate one seed's std fell 0.47 -> 0.24 and its return with it; at 0 (and 0.003), 2 of 5 seeds collapsed to a held psi on the hull and never swam
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
planning_reward_weight: 0.2  # the task reward is flat inside the band: this pays for holding its middle
