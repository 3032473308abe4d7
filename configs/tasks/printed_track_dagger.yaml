# MPPI distilled by DAgger into PPO's network on the speed-tracking task, printed model (agents/distill.py):
# python train.py distill --config configs/tasks/printed_track_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the first settings tried.
# DAgger alone: PPO's fine-tuning for 2 M steps (finetune_timesteps) lowered every seed's score here
# (docs/tasks.md, The planner distilled).
network: configs/tasks/printed_track_ppo.yaml
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1, 2]
