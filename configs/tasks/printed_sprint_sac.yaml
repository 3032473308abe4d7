# SAC on the sprint task (swimmer_env.tasks), printed model: python train.py --config configs/tasks/printed_sprint_sac.yaml
# Not tuned: its study (consistent_sprint_sac-sac_task, docs/sweeps/; 4 trials on the current sprint, at c664047) put every
# trial within 0.5 % of the config as given (mean eval return 12.29-12.36 on seed 0), so the config as given stays
# (on 3 seeds the best trial, 1, scored 0.925 / 0.845 worst from mid-stroke / from rest against 0.922 / 0.929
# on the consistent model, references v9: docs/variants/consistent_sprint_sac_search.json)
# ent_coef 0.001 replaced auto (issue 39): with auto the squashed Gaussian never acted at +-psi_max; the variants side by side in docs/tasks.md
# gamma 0.998 (SAC's and the normalisation's) and both starts drawn at reset replaced 0.99 from mid-stroke (issue 39): the
# worst seed from rest rose from 0.860 to 0.934 normalised, from mid-stroke it fell from 0.908 to 0.891 (references v12;
# the discount alone, the update ratio and both starts with each: docs/variants/printed_sprint_sac_discount.json;
# both starts alone: docs/variants/printed_sprint_sac_start.json)
algo: sac
env:
  id: SizeChangingSwimmerSprint-v0  # brings task: sprint and its start, stroke (drawn at each reset)
  kwargs:
    reward: speed
    start: stroke_or_rest  # the two starts the sprint is scored from, one drawn at each reset
n_envs: 4
n_timesteps: 60000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.998
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: relu
hyperparams:
  learning_rate: 0.001
  buffer_size: 60000
  learning_starts: 2000
  batch_size: 256
  tau: 0.01
  gamma: 0.998
  train_freq: 1
  gradient_steps: 1
  ent_coef: 0.001
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
