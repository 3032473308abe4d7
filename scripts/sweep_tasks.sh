#!/usr/bin/env bash
# The config searches behind configs/tasks/ (docs/tasks.md says which search each config's values come from):
# bash scripts/sweep_tasks.sh TASK ALGO [MODEL] (default model: consistent). One Optuna study per (task,
# algorithm), on the config's first training seed, scored on its evaluation episodes (seeds 10000 + the
# training seed, never the held-out episodes of evaluate.py tasks); its first trial is the config as given.
# The study and its trials go to runs/studies/<config>-<search>/; evaluate.py study writes its report.
# N_JOBS=2 runs two trials at a time (one per core); TRIALS sets a SAC study's trial count.
set -euo pipefail
cd "$(dirname "$0")/.."
task="$1"; algo="$2"; model="${3:-consistent}"
config="configs/tasks/${model}_${task}_${algo}.yaml"
steps="$(python3 -c "import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))['n_timesteps'])" "$config")"
if [ "$algo" = ppo ]; then
  trials=10; episodes=16; freq=$((steps / 3))
else
  trials=${TRIALS:-6}; episodes=8; freq=20000
fi
OMP_NUM_THREADS=1 exec "${PYTHON:-.venv/bin/python}" train.py sweep --config "$config" \
  --search "configs/search/${algo}_task.yaml" --trials "$trials" --n-jobs "${N_JOBS:-1}" \
  --set eval.episodes="$episodes" --set eval.freq="$freq" --runs "${RUNS:-runs/studies}"
