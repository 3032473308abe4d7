# Optuna search space for a fast SAC (train.py sweep --objective time-to-solve); see configs/search/ppo.yaml
# for the format. Gradient steps cost far more than env steps here, so the space trades updates per
# sample (gradient_steps / n_envs) against learning rate and batch size.
n_envs: {type: categorical, choices: [8, 16, 32, 64]}
hyperparams.gradient_steps: {type: categorical, choices: [1, 2, 4, 8]}
hyperparams.learning_rate: {type: float, low: 5.0e-4, high: 5.0e-3, log: true}
hyperparams.batch_size: {type: categorical, choices: [128, 256, 512]}
hyperparams.tau: {type: categorical, choices: [0.01, 0.02, 0.05]}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99]}
hyperparams.target_entropy: {type: float, low: -6.0, high: -2.0}
hyperparams.learning_starts: {type: categorical, choices: [500, 1000, 2000]}
