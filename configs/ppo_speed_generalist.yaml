# PPO, speed reward, one policy for many vehicles: nozzle area in [0.02, 0.10] x resting size in [0.15, 0.30],
# drawn at every reset, observed by the policy. The hyperparameters of configs/ppo_speed_fast.yaml with a
# larger budget. Evaluated per design by python evaluate.py generalist (docs/design.md).
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
    # each episode's vehicle drawn uniformly over the valid part of these ranges (swimmer_env/design.py);
    # the stiffness follows m_b (omega_n = 1) and psi_max = 0.025 k_s
    design_ranges:
      exit_area: [0.02, 0.10]
      b0: [0.15, 0.30]
    observe_design: true  # the scaled design is part of the observation
n_envs: 128
n_timesteps: 3000000
seeds: [0, 1, 2]
normalize:
  norm_obs: true
  norm_reward: true
  gamma: 0.99
policy: MlpPolicy
policy_kwargs:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -0.04
hyperparams:
  learning_rate: 2.6e-3
  n_steps: 16
  batch_size: 2048  # the study's 4096 exceeds the rollout: the same single minibatch
  n_epochs: 1
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 500000
  episodes: 4
checkpoint_freq: 1000000
vec_env: native
