# MPPI distilled by DAgger into PPO's network on the sprint task, consistent model (agents/distill.py):
# python train.py distill --config configs/tasks/consistent_sprint_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 32 fresh training episodes per start; each later
# one lets the network act on 32 more (MPPI at half the share of the steps of the iteration before) and MPPI
# labels every state; the network is fitted on everything gathered. Both of the sprint's starts (mid-stroke and
# from rest), so the one network is scored from both. Then PPO fine-tunes it for 2 M env steps from the PPO
# config's start (mid-stroke), its new critic trained alone over the first 250 k. Not tuned: the settings of
# printed_sprint_dagger.yaml.
network: configs/tasks/consistent_sprint_ppo.yaml
iterations: 12
episodes: 32
epochs: 30
starts: [stroke, rest]
seeds: [0, 1, 2]  # three: each took 530-658 s of planning on 2 cores shared by 3-4 jobs, and the family loses here (docs/tasks.md)
finetune_timesteps: 2000000
critic_warmup: 250000
