# MPPI distilled by DAgger into PPO's network on the station keeping task, consistent model (agents/distill.py):
# python train.py distill --config configs/tasks/consistent_station_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the settings of printed_track_dagger.yaml.
# Then PPO fine-tunes it for 5 M env steps at a learning rate of 2.5e-4, the first 250 k training its new critic
# alone (critic_warmup: the actor frozen). At 2 M steps and the PPO config's rate, without the warm-up the
# fine-tuning raised seed 0 (0.856 -> 0.938) and collapsed seed 1 (-2.72); with it, 0.992 and 0.985 (docs/tasks.md,
# The planner distilled), but success 0.875 and 0.688. On the same
# DAgger stages (references v4, docs/variants/consistent_station_finetune_dagger.json), normalised / success:
# log std -2 at the start 0.985 / 0.938 and 0.966 / 0.812; learning rate 2.5e-4 (the PPO config's 7.7e-4)
# 0.999 / 1.000 and 0.983 / 0.688; that rate for 5 M steps 0.992 / 0.938 and 0.999 / 0.938, the one with both
# seeds above MPPI (0.975) and at success 0.9 or more, so it fine-tunes so; seed 2 (DAgger and this fine-tune)
# 0.989 / 0.938 on v4, seeds 3 and 4 0.990 / 0.938 and 0.992 / 0.938 on v5 (scripts/score_variants.py). (5 M at
# the PPO config's rate had lost an episode: docs/variants/consistent_station_longer_dagger.json.)
network: configs/tasks/consistent_station_dagger_network.yaml  # consistent_station_ppo.yaml before its current search
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1, 2, 3, 4]  # each DAgger stage 1199-1727 s of planning on 2 shared cores
finetune_timesteps: 5000000
critic_warmup: 250000
finetune_learning_rate: 0.00025
