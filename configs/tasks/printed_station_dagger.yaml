# MPPI distilled by DAgger into PPO's network on the station keeping task, printed model (agents/distill.py):
# python train.py distill --config configs/tasks/printed_station_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. Not tuned: the settings of printed_track_dagger.yaml.
# Then PPO fine-tunes it for 2 M env steps (its actor from DAgger's network, its critic from scratch, the PPO
# config's hyperparameters), the first 250 k training the critic alone (critic_warmup): DAgger alone did not hold
# the mark (docs/tasks.md, The planner distilled), and without the warm-up the fine-tune left seed 1 at 0.962.
# The DAgger stage does not repeat bit for bit (its first fit differs in the 9th digit, and the learner's episodes
# then part): rerun, seed 0's DAgger alone scored 0.579 where the first run had 0.866. A second fine-tune of 3 M
# more steps (second_finetune_timesteps) at 2.5e-4 lifted seeds 3 and 4 to success 0.938, but took seed 3 from
# 0.992 to 0.979 (below MPPI's 0.982) and seed 2's success from 0.938 to 0.75; at 1e-4 (seeds 2-4) seed 3 0.979
# again and seed 4 0.875: not kept (docs/variants/printed_station_second_finetune_dagger.json, references v6).
network: configs/tasks/printed_station_dagger_network.yaml  # printed_station_ppo.yaml before its current search
iterations: 6
episodes: 16
epochs: 20
seeds: [0, 1, 2, 3, 4]  # DAgger stages 758-1503 s of planning on 2 shared cores; seeds 2-4 on references v5 and v6
# 0.989 / 0.993 / 0.982, success 0.938 / 0.875 / 0.688 (seeds 3 and 4 below 0.9)
finetune_timesteps: 2000000
critic_warmup: 250000
