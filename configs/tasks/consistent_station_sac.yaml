# SAC on the station-keeping task (swimmer_env.tasks), consistent model: python train.py --config configs/tasks/consistent_station_sac.yaml
# Searched: study consistent_station_sac-sac_task (docs/sweeps/), 6 trials on the current task at 400 k steps; its best trial (3) trained on the 3 seeds was not applied: worst run 0.981 normalised against the config as given's 0.983 on references v10, though its worst success rate is 0.94 against 0.88 (docs/variants/consistent_station_sac_search.json)
# Trained on the reward plus 0.03 x -|position_error| (planning_reward_weight, agents/rewards.py), as the printed model's: its 3 seeds 0.986-0.996 normalised, success 1.0 each, against 0.982-0.989 and 0.875-1.0 on the task's reward alone, on references v12 (docs/variants/consistent_station_sac_reward.json)
algo: sac
env:
  id: SizeChangingSwimmerStation-v1  # brings task: station
  kwargs:
    reward: speed
n_envs: 4
n_timesteps: 400000  # at 60 k the learning curves had only begun to rise; 200-400 k: docs/variants/consistent_station_sac_longer.json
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
  learning_rate: 0.001
  buffer_size: 400000  # every transition kept
  learning_starts: 2000
  batch_size: 256
  tau: 0.01
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
planning_reward_weight: 0.03  # the task reward is flat inside the band: this pays for holding its middle
