# PPO on the sprint task (swimmer_env.tasks), consistent model: python train.py --config configs/tasks/consistent_sprint_ppo.yaml
# Searched: study consistent_sprint_ppo-ppo_task (docs/sweeps/consistent_sprint_ppo-ppo_task/) found no
# better values: its best trial (5) scored 19.07 against these values' 19.05 (trial 0), within one seed's
# noise and at twice the updates, so these stay; they serve both models. On 5 seeds of the current sprint (consistent)
# trial 5's worst run scored 0.689 / 0.771 from mid-stroke / from rest against these values' 0.756 / 0.821
# (references v9, docs/variants/consistent_sprint_ppo_search.json).
algo: ppo
env:
  id: SizeChangingSwimmerSprint-v1  # brings task: sprint and its start, stroke (drawn at each reset)
  kwargs:
    reward: speed
n_envs: 64
n_timesteps: 500000
seeds: [0, 1, 2, 3, 4]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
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
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 10000000
  episodes: 1
checkpoint_freq: 500000
vec_env: native
