# Second stage of the fast-PPO search (train.py sweep --objective time-to-solve --trial-seeds 0-2): the
# region where the first stage (configs/search/ppo_fast.yaml, docs/sweeps/ppo_speed_fast-ppo_fast/)
# solved within 6 s on its seed: few envs, one large minibatch, two epochs, a high learning rate.
# Every trial trains three seeds, so a configuration that solves by luck on one seed does not win.
n_envs: {type: categorical, choices: [32, 64, 128]}
hyperparams.n_steps: {type: categorical, choices: [16, 32, 64]}
hyperparams.batch_size: {type: categorical, choices: [1024, 2048, 4096]}
hyperparams.n_epochs: {type: categorical, choices: [1, 2, 3]}
hyperparams.learning_rate: {type: float, low: 1.0e-3, high: 5.0e-3, log: true}
hyperparams.gamma: {type: categorical, choices: [0.98, 0.99]}
hyperparams.gae_lambda: {type: categorical, choices: [0.9, 0.95]}
hyperparams.clip_range: {type: categorical, choices: [0.2, 0.3]}
policy_kwargs.log_std_init: {type: float, low: -1.5, high: 0.0}
