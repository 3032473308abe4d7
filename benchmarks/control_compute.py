"""Compute per control step of every family of the feedback tasks, for one vehicle, on every task id: MPPI at the
benchmark references' options (``run_mppi`` over one episode: its samples x horizon planning steps), and each
committed learned family's first seed three ways, its observation normalised each time: SB3's
``predict(obs, deterministic=True)``, ``TrainedRun.deterministic_actions`` (the policy's own ``_predict`` under
no_grad, what the analyses call) and the NumPy actor (``agents.inference``, the forward pass alone). Each is a
median over repeated blocks after a warm-up (MPPI's first episode compiles the planner's kernel), measured in one
process; the ratios to MPPI are what docs/tasks.md judges (at most 1/20 of MPPI's compute).

    python benchmarks/control_compute.py [--calls 500] [--blocks 7] [--mppi-steps 8] [--mppi-repeats 5]
        [--json docs/performance_log/control_compute.json]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.inference import numpy_actor
from agents.planning import run_mppi
from agents.runs import load_run
from evaluation.provenance import head_commit
from evaluation.references.command import benchmark_ids
from evaluation.tasks.page import LEARNED  # the learned families: trained/tasks/<model>_<task>_<family>/seed0
from swimmer_env.benchmark import EVALUATION_SEEDS, reference
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.params import SwimmerParams

ROOT = Path(__file__).resolve().parents[1]


def median_seconds(call: Callable[[], object], calls: int, blocks: int) -> float:
    """Seconds per call: the median over ``blocks`` blocks of ``calls`` calls, after a quarter block of warm-up."""
    for _ in range(max(calls // 4, 1)):
        call()
    times = []
    for _ in range(blocks):
        started = time.perf_counter()
        for _ in range(calls):
            call()
        times.append((time.perf_counter() - started) / calls)
    return float(np.median(times))


def mppi_seconds(env_id: str, steps: int, repeats: int) -> tuple[float, dict]:
    """MPPI's seconds per control step for one vehicle at the references' options (median over repeats)."""
    bench = benchmark_id(env_id)
    options = reference(env_id, bench.start).record["candidates"]["mppi"]["parameters"]
    params = SwimmerParams(model=bench.model)
    seed = [EVALUATION_SEEDS[0]]
    run_mppi(params, bench.task, seed, 2, bench.start, **options)  # compiles the planner's kernel
    per_step = [run_mppi(params, bench.task, seed, steps, bench.start, **options).seconds_per_step
                for _ in range(repeats)]  # fmt: skip
    return float(np.median(per_step)), options


def learned_seconds(run_dir: Path, calls: int, blocks: int) -> dict[str, float]:
    """One control step of a committed run for one vehicle, three ways (each normalises its observation)."""
    run = load_run(run_dir)
    actor = numpy_actor(run.model)
    observation = np.zeros((1, run.model.observation_space.shape[0]), np.float32)
    ways = {
        "sb3_predict_s": lambda: run.predict(observation, deterministic=True),
        "policy_predict_s": lambda: run.deterministic_actions(run.normalize_obs(observation)),
        "numpy_actor_s": lambda: actor(run.normalize_obs(observation)),
    }
    return {name: median_seconds(call, calls, blocks) for name, call in ways.items()}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--calls", type=int, default=500, help="calls per timed block of a learned policy")
    parser.add_argument("--blocks", type=int, default=7, help="timed blocks per learned policy (the median)")
    parser.add_argument("--mppi-steps", type=int, default=8, help="control steps per timed MPPI episode")
    parser.add_argument("--mppi-repeats", type=int, default=5, help="timed MPPI episodes per task id (the median)")
    parser.add_argument("--json", type=Path, help="write the record here")
    args = parser.parse_args()
    rows = []
    for env_id in benchmark_ids():
        bench = benchmark_id(env_id)
        mppi_s, options = mppi_seconds(env_id, args.mppi_steps, args.mppi_repeats)
        row = {"env_id": env_id, "mppi_s": mppi_s, "mppi_options": options, "families": {}}
        for family in LEARNED:
            run_dir = ROOT / "trained" / "tasks" / f"{bench.model}_{bench.task}_{family}" / "seed0"
            if (run_dir / "model.zip").exists():
                seconds = learned_seconds(run_dir, args.calls, args.blocks)
                row["families"][family] = {"run": str(run_dir.relative_to(ROOT)), **seconds}
        rows.append(row)
        print(f"{env_id}: MPPI {1e3 * mppi_s:.2f} ms per step; " + "; ".join(
            f"{f} numpy {1e6 * s['numpy_actor_s']:.1f} us ({s['numpy_actor_s'] / mppi_s:.5f} x MPPI), "
            f"predict {1e6 * s['sb3_predict_s']:.1f} us" for f, s in row["families"].items()))  # fmt: skip
    if args.json:
        record = {"command": "python benchmarks/control_compute.py " + " ".join(sys.argv[1:]), "commit": head_commit(),
                  "cpus": os.cpu_count(), "date": time.strftime("%Y-%m-%d"), "calls": args.calls,
                  "blocks": args.blocks, "mppi_steps": args.mppi_steps, "mppi_repeats": args.mppi_repeats,
                  "rows": rows}  # fmt: skip
        args.json.write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
