# MPPI distilled by DAgger into PPO's network on the station keeping task, consistent model (agents/distill.py):
# python train.py distill --config configs/tasks/consistent_station_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the settings of printed_track_dagger.yaml.
# Then PPO fine-tunes it for 2 M env steps, the first 250 k training its new critic alone (critic_warmup: the actor
# frozen): without the warm-up the same fine-tuning raised seed 0 (0.856 -> 0.938) and collapsed seed 1 (-2.72);
# with it, 0.992 and 0.985 (docs/tasks.md, The planner distilled).
network: configs/tasks/consistent_station_ppo.yaml
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1]  # two seeds: each DAgger stage about 1550 s of planning on 2 shared cores
finetune_timesteps: 2000000
critic_warmup: 250000
