# Optuna search space for PPO on the feedback tasks (train.py sweep --config configs/tasks/<model>_<task>_ppo.yaml
# --search configs/search/ppo_task.yaml); see configs/search/ppo.yaml for the format. The task configs' shape
# (wide native vector envs, short rollouts, large minibatches) around their untuned values, which the sweep
# runs as its first trial. Trials train on the config's first seed and are scored on its evaluation episodes
# (seeds 10000 + the training seed: never the held-out episodes of evaluate.py tasks).
n_envs: {type: categorical, choices: [32, 64, 128]}
hyperparams.n_steps: {type: categorical, choices: [32, 64, 128]}
hyperparams.batch_size: {type: categorical, choices: [512, 1024, 2048]}
hyperparams.n_epochs: {type: categorical, choices: [3, 5, 10]}
hyperparams.learning_rate: {type: float, low: 2.0e-4, high: 3.0e-3, log: true}
hyperparams.gamma: {type: categorical, choices: [0.99, 0.995, 0.998]}
hyperparams.gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
hyperparams.clip_range: {type: categorical, choices: [0.1, 0.2, 0.3]}
policy_kwargs.log_std_init: {type: float, low: -2.0, high: 0.0}
