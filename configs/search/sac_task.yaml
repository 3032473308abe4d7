# Optuna search space for SAC on the feedback tasks (train.py sweep --config configs/tasks/<model>_<task>_sac.yaml
# --search configs/search/sac_task.yaml); see configs/search/ppo.yaml for the format. Gradient steps are SAC's
# cost here, so the space trades updates per sample (gradient_steps / n_envs) against learning rate and batch
# size, at the config's step budget; the config's own values are the first trial.
n_envs: {type: categorical, choices: [2, 4, 8]}
hyperparams.gradient_steps: {type: categorical, choices: [1, 2]}
hyperparams.learning_rate: {type: float, low: 3.0e-4, high: 3.0e-3, log: true}
hyperparams.batch_size: {type: categorical, choices: [128, 256, 512]}
hyperparams.tau: {type: categorical, choices: [0.005, 0.01, 0.02]}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99, 0.995]}
hyperparams.learning_starts: {type: categorical, choices: [1000, 2000, 5000]}
