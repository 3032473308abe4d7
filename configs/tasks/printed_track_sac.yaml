# SAC on the track task (swimmer_env.tasks), printed model: python train.py --config configs/tasks/printed_track_sac.yaml
# Tuned: study consistent_track_sac-sac_task (docs/sweeps/consistent_track_sac-sac_task/), best trial 7, on the consistent model; its values serve both models
# Kept as tuned (issue 39): the discount, the update ratio, a wider network, ent_coef 0.001, an unnormalised reward and a
# decayed rate, seed for seed, lifted no variant's worst seed to MPPI's less 0.05 (docs/variants/printed_track_sac_discount.json)
algo: sac
env:
  id: SizeChangingSwimmerTrack-v0  # brings task: track
  kwargs:
    reward: speed
n_envs: 2
n_timesteps: 60000  # 200 k on seed 0 was not kept: no better than 60 k, flat after 120 k (docs/variants/printed_track_sac_longer.json)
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
  learning_rate: 0.002386
  buffer_size: 60000
  learning_starts: 2000
  batch_size: 512
  tau: 0.005
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
