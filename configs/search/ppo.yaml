# Optuna search space for PPO (train.py sweep --search configs/search/ppo.yaml), in the spirit of
# rl-baselines3-zoo's samplers. Keys are config paths; each value is a distribution:
#   {type: float, low, high, log: true|false} | {type: int, low, high, log} | {type: categorical, choices: [...]}
hyperparams.learning_rate: {type: float, low: 3.0e-5, high: 3.0e-3, log: true}
hyperparams.n_steps: {type: categorical, choices: [128, 256, 512, 1024]}
hyperparams.batch_size: {type: categorical, choices: [64, 128, 256]}
hyperparams.n_epochs: {type: categorical, choices: [5, 10, 20]}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99, 0.995]}
hyperparams.gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
hyperparams.clip_range: {type: categorical, choices: [0.1, 0.2, 0.3]}
hyperparams.ent_coef: {type: float, low: 1.0e-8, high: 1.0e-2, log: true}
policy_kwargs.log_std_init: {type: float, low: -2.0, high: 0.0}
