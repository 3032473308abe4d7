#!/usr/bin/env bash
# Train every committed task agent (configs/tasks/*_ALGO.yaml, each config's own seeds) into trained/tasks/,
# two at a time: bash scripts/train_tasks.sh [ALGO] [PATTERN] (default ppo, every task and model; PATTERN
# picks configs, e.g. "*_track"). Each run: python train.py --config ... --seed N
# --out trained/tasks/<config>/seed<N>; a finished run is skipped, an interrupted one resumed.
set -euo pipefail
cd "$(dirname "$0")/.."
algo="${1:-ppo}"
pattern="${2:-*}"
python="${PYTHON:-.venv/bin/python}"
jobs=()
for config in configs/tasks/${pattern}_"${algo}".yaml; do
  name="$(basename "$config" .yaml)"
  for seed in $("$python" -c "import sys, yaml; print(*yaml.safe_load(open(sys.argv[1]))['seeds'])" "$config"); do
    jobs+=("$config $seed trained/tasks/$name/seed$seed")
  done
done
printf '%s\n' "${jobs[@]}" | PYTHON="$python" xargs -P "${JOBS:-2}" -L 1 bash -c '
  config=$0; seed=$1; out=$2
  if [ -f "$out/model.zip" ]; then echo "done already: $out"; exit 0; fi
  if [ -f "$out/run.json" ]; then
    OMP_NUM_THREADS=1 "$PYTHON" train.py --resume "$out" --no-progress
  else
    OMP_NUM_THREADS=1 "$PYTHON" train.py --config "$config" --seed "$seed" --out "$out" --no-progress
  fi'
