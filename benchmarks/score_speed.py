"""Seconds to score one policy on one task id (all 16 evaluation episodes, the report with its bootstrap
intervals) with ``swimmer_env.benchmark.score``: through the batched engine, against the same policy scored
one episode at a time through ``gymnasium.make`` in the same run (the reference), and the ratio. The policies:
a plain NumPy function and the committed PPO runs (5 seeds: 5 runs of one report). Target: the batched path
at most 5 s per policy and task id on this 2-core machine (issue 38).

    python benchmarks/score_speed.py [--rounds 3] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.runs import load_run
from evaluation.provenance import head_commit
from evaluation.references.command import benchmark_ids
from swimmer_env.benchmark import score
from swimmer_env.benchmark.protocol import benchmark_id

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 5.0


def plain(obs: np.ndarray) -> np.ndarray:
    return np.clip(0.8 - 3.0 * obs[:, 2:3], -1.0, 1.0)


def _seconds(policy, env_id: str, engine: str, rounds: int) -> float:
    times = []
    for _ in range(rounds):
        started = time.perf_counter()
        score(policy, env_id, engine=engine)
        times.append(time.perf_counter() - started)
    return float(np.median(times))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    commit = head_commit()
    rows = []
    for env_id in benchmark_ids():
        bench = benchmark_id(env_id)
        ppo = [
            load_run(p.parent)
            for p in sorted((ROOT / "trained" / "tasks").glob(f"{bench.model}_{bench.task}_ppo/seed*/model.zip"))
        ]
        score(plain, env_id)  # warm-up: the kernel's compile or cache load is not a scoring cost
        for name, policy, engines in (
            ("plain function", plain, ("batched", "gymnasium")),
            ("PPO (5 seeds)", ppo, ("batched",)),
        ):
            measured = {engine: _seconds(policy, env_id, engine, args.rounds) for engine in engines}
            rows.append({"env_id": env_id, "policy": name, **{f"{e}_s": v for e, v in measured.items()}})
            ratio = measured.get("gymnasium", float("nan")) / measured["batched"]
            verdict = "met" if measured["batched"] <= TARGET_S else "missed"
            print(f"{env_id:32s} {name:15s} batched {measured['batched']:.2f} s ({verdict}, <= {TARGET_S:g} s)"
                  + (f", gymnasium.make {measured['gymnasium']:.2f} s, {ratio:.1f} x" if "gymnasium" in measured else ""))  # fmt: skip
    if args.json:
        args.json.write_text(
            json.dumps({"commit": commit, "rounds": args.rounds, "target_s": TARGET_S, "rows": rows}, indent=1) + "\n"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
