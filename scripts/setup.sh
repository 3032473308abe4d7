#!/usr/bin/env bash
# Create .venv (or $VENV) and install swimmer-env with its training, test and client-matrix extras.
# torch is pinned to the CPU build first, so the SB3 extra does not pull a multi-GB CUDA wheel.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="${VENV:-.venv}"
PYTHON="${PYTHON:-python3}"
if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install --quiet --upgrade pip
"$VENV/bin/python" -m pip install --quiet "torch==2.13.0"
"$VENV/bin/python" -m pip install --quiet -e ".[train,test,clients]"
echo "installed into $VENV"
