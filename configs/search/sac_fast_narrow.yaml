# Second stage of the fast-SAC search (train.py sweep --objective time-to-solve --trial-seeds 0-2): the
# region where the first stage (configs/search/sac_fast.yaml, docs/sweeps/sac_speed_fast-sac_fast/) solved
# on its seed: few envs, several gradient steps per env step, a high learning rate, large batches.
n_envs: {type: categorical, choices: [4, 8]}
hyperparams.gradient_steps: {type: categorical, choices: [2, 4, 8]}
hyperparams.learning_rate: {type: float, low: 2.0e-3, high: 6.0e-3, log: true}
hyperparams.batch_size: {type: categorical, choices: [512, 1024]}
hyperparams.tau: {type: categorical, choices: [0.01, 0.02]}
hyperparams.target_entropy: {type: float, low: -4.5, high: -3.0}
hyperparams.learning_starts: {type: categorical, choices: [1000, 2000]}
