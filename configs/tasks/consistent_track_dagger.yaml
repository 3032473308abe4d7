# MPPI distilled by DAgger into PPO's network on the speed tracking task, consistent model (agents/distill.py):
# python train.py distill --config configs/tasks/consistent_track_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the settings of printed_track_dagger.yaml.
# Then PPO fine-tunes it for 10 M env steps at a learning rate of 2.5e-4 (its actor from DAgger's network, its
# critic from scratch, the PPO config's other hyperparameters). On the same DAgger stages, normalised per seed
# (references v4, docs/variants/consistent_track_finetune_dagger.json): 2 M at the PPO config's rate (2.8e-3)
# 0.904 / 0.865 / 0.899; at 2.5e-4, 2 M 0.897 / 0.914 / 0.910, 5 M 0.910 / 0.912 / 0.939, 10 M 0.940 / 0.926 /
# 0.941, the only one whose worst seed is above MPPI's 0.916. (A critic warm-up lowered both seeds it was tried
# on: docs/variants/consistent_track_warmup_dagger.json.)
network: configs/tasks/consistent_track_ppo.yaml
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1, 2, 3, 4]  # seeds 3-4 (959 s and 970 s of planning beside 2 other jobs): 0.931 / 0.927 on references v5
finetune_timesteps: 10000000
finetune_learning_rate: 0.00025
