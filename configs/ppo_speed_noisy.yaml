# PPO, speed reward, trained with the sensing of a real vehicle: 5 % sensor noise on u, b and bdot and one
# control step of actuator latency (swimmer_env/wrappers.py), with the hyperparameters of
# configs/ppo_speed_fast.yaml. Its robustness beside the nominal agents: docs/robustness.md.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 128
n_timesteps: 600000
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
  freq: 200000
  episodes: 4
checkpoint_freq: 1000000
vec_env: dummy  # how the committed agents were trained; native applies the same sensing, step for step
wrappers:
  - ObservationNoise: {std: 0.05}  # 5 % of each observation's typical range
  - ActionDelay: {steps: 1}
