# MPPI distilled by DAgger into PPO's network on the sprint task, consistent model (agents/distill.py):
# python train.py distill --config configs/tasks/consistent_sprint_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 32 fresh training episodes per start; each later
# one lets the network act on 32 more (MPPI at half the share of the steps of the iteration before) and MPPI
# labels every state; the network is fitted on everything gathered. Both of the sprint's starts (mid-stroke and
# from rest), so the one network is scored from both. Then PPO fine-tunes it for 2 M env steps from both starts
# too (finetune_start: stroke_or_rest), its new critic trained alone over the first 250 k. Not tuned: the settings
# of printed_sprint_dagger.yaml. Fine-tuned from the PPO config's start (mid-stroke) alone, seeds 0-2 scored
# 0.763-0.939 normalised from mid-stroke and 0.878-0.970 from rest; from both (the same DAgger stages), seeds 0-4
# 0.945-0.955 and 0.985 (references v4, docs/variants/consistent_sprint_start_dagger.json).
network: configs/tasks/consistent_sprint_ppo.yaml
iterations: 12
episodes: 32
epochs: 30
starts: [stroke, rest]
seeds: [0, 1, 2, 3, 4]  # each 221-274 s of planning beside 2-3 other jobs (NUMBA_NUM_THREADS=1)
finetune_timesteps: 2000000
critic_warmup: 250000
finetune_start: stroke_or_rest
