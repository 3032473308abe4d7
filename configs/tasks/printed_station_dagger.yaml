# MPPI distilled by DAgger into PPO's network on the station keeping task, printed model (agents/distill.py):
# python train.py distill --config configs/tasks/printed_station_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the settings of printed_track_dagger.yaml.
# Then PPO fine-tunes it for 2 M env steps (its actor from DAgger's network, its critic from scratch, the PPO
# config's hyperparameters): DAgger alone did not hold the mark (docs/tasks.md, The planner distilled); on the
# consistent station the same fine-tuning collapsed one seed of two.
network: configs/tasks/printed_station_ppo.yaml
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1]  # two seeds: their DAgger stages took 1506 s and 865 s of planning on 2 shared cores
finetune_timesteps: 2000000
