# PPO, speed reward, tuned for time to solve (python train.py --config configs/ppo_speed_fast.yaml
# --stop-at 0.98): many native envs, short rollouts, large batches. The stop checks (every
# eval.stop_every steps, one batched rollout) are its evaluation; EvalCallback runs only past 1M steps.
algo: ppo
env:
  id: SizeChangingSwimmer-v0
  kwargs:
    reward: speed
n_envs: 256
n_timesteps: 2000000
seeds: [0, 1, 2]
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
  n_steps: 32
  batch_size: 2048
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
eval:
  freq: 1000000
  episodes: 1
  stop_every: 40960
checkpoint_freq: 1000000
vec_env: native
