# Optuna search space for SAC (see configs/search/ppo.yaml for the format).
hyperparams.learning_rate: {type: float, low: 1.0e-4, high: 3.0e-3, log: true}
hyperparams.batch_size: {type: categorical, choices: [128, 256, 512]}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99, 0.995]}
hyperparams.tau: {type: categorical, choices: [0.005, 0.01, 0.02]}
hyperparams.target_entropy: {type: float, low: -6.0, high: -1.0}
hyperparams.learning_starts: {type: categorical, choices: [1000, 2000, 5000]}
