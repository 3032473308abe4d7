"""One control step of a committed learned policy for one vehicle (normalisation and forward pass), timed three
ways in the same run: SB3's ``predict`` (the reference), ``TrainedRun.deterministic_actions`` (the policy's own
``_predict`` under no_grad) and the NumPy actor (``agents.inference``); the median over blocks of calls, after a
warm-up, and each as a fraction of ``predict``'s time.

    python benchmarks/inference_speed.py [--calls 500] [--blocks 7] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.inference import numpy_actor
from agents.runs import load_run
from evaluation.provenance import head_commit

RUNS = ("trained/tasks/printed_station_ppo/seed0", "trained/tasks/printed_station_sac/seed0")


def _median_seconds(call, observation: np.ndarray, calls: int, blocks: int) -> float:
    for _ in range(calls // 4):
        call(observation)
    times = []
    for _ in range(blocks):
        started = time.perf_counter()
        for _ in range(calls):
            call(observation)
        times.append((time.perf_counter() - started) / calls)
    return float(np.median(times))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--calls", type=int, default=500)
    parser.add_argument("--blocks", type=int, default=7)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    root = Path(__file__).resolve().parents[1]
    rows = []
    for path in RUNS:
        run = load_run(root / path)
        actor = numpy_actor(run.model)
        observation = np.zeros((1, run.model.observation_space.shape[0]), np.float32)
        ways = {
            "sb3_predict": lambda o, r=run: r.predict(o, deterministic=True),
            "policy_predict": lambda o, r=run: r.deterministic_actions(r.normalize_obs(o)),
            "numpy_actor": lambda o, r=run, a=actor: a(r.normalize_obs(o)),
        }
        seconds = {name: _median_seconds(call, observation, args.calls, args.blocks) for name, call in ways.items()}
        reference = seconds["sb3_predict"]
        rows.append({"run": path, **{f"{k}_s": v for k, v in seconds.items()}})
        print(
            f"{path}: " + ", ".join(f"{k} {1e6 * v:.1f} us ({v / reference:.3f} x predict)" for k, v in seconds.items())
        )
    if args.json:
        args.json.write_text(
            json.dumps({"commit": head_commit(), "calls": args.calls, "blocks": args.blocks, "rows": rows}, indent=1)
            + "\n"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
