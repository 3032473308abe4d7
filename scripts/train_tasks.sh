#!/usr/bin/env bash
# Train every committed task agent (configs/tasks/*_ppo.yaml, three seeds each) into trained/tasks/, two at a
# time: bash scripts/train_tasks.sh [ALGO] (default ppo). Each run: python train.py --config ... --seed N
# --out trained/tasks/<config>/seed<N>; a finished run is skipped, an interrupted one resumed.
set -euo pipefail
cd "$(dirname "$0")/.."
algo="${1:-ppo}"
jobs=()
for config in configs/tasks/*_"${algo}".yaml; do
  name="$(basename "$config" .yaml)"
  for seed in 0 1 2; do
    jobs+=("$config $seed trained/tasks/$name/seed$seed")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c '
  config=$0; seed=$1; out=$2
  if [ -f "$out/model.zip" ]; then echo "done already: $out"; exit 0; fi
  if [ -f "$out/run.json" ]; then
    OMP_NUM_THREADS=1 .venv/bin/python train.py --resume "$out" --no-progress
  else
    OMP_NUM_THREADS=1 .venv/bin/python train.py --config "$config" --seed "$seed" --out "$out" --no-progress
  fi'
