# SAC on the sprint task (swimmer_env.tasks), consistent model: python train.py --config configs/tasks/consistent_sprint_sac.yaml
# Not tuned: its study (consistent_sprint_sac-sac_task, docs/sweeps/; 4 trials on the current sprint, at c664047) put every
# trial within 0.5 % of the config as given (mean eval return 12.29-12.36 on seed 0), so the config as given stays
# (on 3 seeds the best trial, 1, scored 0.925 / 0.845 worst from mid-stroke / from rest against 0.922 / 0.929
# on the consistent model, references v9: docs/variants/consistent_sprint_sac_search.json)
# ActionGain 1.25 added (issue 39): with the plain squashed Gaussian it never acted at +-psi_max; the
# variants side by side in docs/tasks.md (a fixed low entropy coefficient left one seed at 0.34)
algo: sac
env:
  id: SizeChangingSwimmerSprint-v1  # brings task: sprint and its start, stroke (drawn at each reset)
  kwargs:
    reward: speed
n_envs: 4
n_timesteps: 60000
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
  buffer_size: 60000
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
wrappers:
  - ActionGain: {gain: 1.25}
