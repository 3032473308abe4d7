# MPPI distilled by DAgger into PPO's network on the speed-tracking task, printed model (agents/distill.py):
# python train.py distill --config configs/tasks/printed_track_dagger.yaml
# Iteration 0 runs MPPI alone (at the references' options) on 16 fresh training episodes; each later one lets the
# network act on 16 more (MPPI at half the share of the steps of the iteration before) and MPPI labels every
# state; the network is fitted on everything gathered. 10 iterations (0.9485 / 0.9448 / 0.9453 normalised, seeds
# 0-2, labelled by MPPI at references v2's options) rather than the first settings' 6 (0.947 / 0.942 / 0.946,
# labelled at v1's). MPPI labels at 1024 samples per step rather than the references' 256 (planner_samples: a
# stronger teacher; MPPI itself at 1024 scores 0.957 against 0.950 at 256 on references v4: python
# scripts/score_mppi.py --env SizeChangingSwimmerTrack-v0 --samples 1024): 0.953 / 0.951 / 0.951 against 0.948 /
# 0.945 / 0.945 on v3, at four times the planning (docs/variants/printed_track_teacher_dagger.json).
# DAgger alone: every PPO fine-tune tried lowered the score here (2 M steps, with and without a critic warm-up, a
# smaller log std and learning rate: docs/tasks.md, The planner distilled).
network: configs/tasks/printed_track_ppo.yaml
iterations: 10
episodes: 16
epochs: 20
seeds: [0, 1, 2, 3, 4]  # seeds 3-4 (1329 s and 1294 s of planning beside another job): 0.951 / 0.954 on references v5
planner_samples: 1024
