# Optuna search space for a fast PPO (train.py sweep --objective time-to-solve); see configs/search/ppo.yaml
# for the format. Wide native vector envs and short rollouts: the env steps millions of swimmers per
# second, so the policy and the updates set the pace.
n_envs: {type: categorical, choices: [64, 128, 256, 512]}
hyperparams.n_steps: {type: categorical, choices: [16, 32, 64]}
hyperparams.batch_size: {type: categorical, choices: [512, 1024, 2048, 4096]}
hyperparams.n_epochs: {type: categorical, choices: [2, 3, 5, 10]}
hyperparams.learning_rate: {type: float, low: 3.0e-4, high: 5.0e-3, log: true}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99, 0.995]}
hyperparams.gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
hyperparams.clip_range: {type: categorical, choices: [0.1, 0.2, 0.3]}
policy_kwargs.log_std_init: {type: float, low: -2.0, high: 0.0}
