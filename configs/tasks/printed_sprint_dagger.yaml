# MPPI distilled by DAgger into PPO's network on the sprint task, printed model (agents/distill.py):
# python train.py distill --config configs/tasks/printed_sprint_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 32 fresh training episodes per start; each later
# one lets the network act on 32 more (MPPI at half the share of the steps of the iteration before) and MPPI
# labels every state; the network is fitted on everything gathered. Both of the sprint's starts (mid-stroke and
# from rest), so the one network is scored from both. Then PPO fine-tunes it for 2 M env steps from both starts
# too (finetune_start: stroke_or_rest, each episode's drawn at its reset), its new critic trained alone over the
# first 250 k. Fine-tuned from mid-stroke alone (the PPO config's start), the five seeds scored 0.949-0.966 from
# mid-stroke and 0.896-0.996 from rest; from both, 0.911-0.953 and 0.968-1.000 (references v4,
# docs/variants/printed_sprint_start_dagger.json): the worst seed from rest rose above MPPI's 0.954.
# Before, fine-tuning from mid-stroke: seed 0, normalised mean from mid-stroke / from rest (references v3): 6 iterations of 16 episodes alone
# 0.636 / 0.901; 12 of 32 alone 0.758 / 0.940; 20 of 32 alone 0.768 / 0.919; 12 of 32 then PPO 2 M 0.967 / 0.967;
# then PPO 5 M 0.971 / 0.946 (docs/variants/printed_sprint_dagger.json); seeds 0-4 on v3:
# 0.967-0.984 from mid-stroke, 0.914-1.017 from rest.
network: configs/tasks/printed_sprint_ppo.yaml
iterations: 12
episodes: 32
epochs: 30
starts: [stroke, rest]
seeds: [0, 1, 2, 3, 4]
finetune_timesteps: 2000000
critic_warmup: 250000
finetune_start: stroke_or_rest
