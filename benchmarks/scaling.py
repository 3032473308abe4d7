"""How the batched environment scales with the number of swimmers: time per swimmer-step and memory per
swimmer of ``gymnasium.make_vec("SizeChangingSwimmer-v0", num_envs=N, vectorization_mode="vector_entry_point")``
for N = 1, 16, 256, 4096, 65536, against Pendulum-v1's single environment measured in the same run.

    python benchmarks/scaling.py [--seconds 1.0] [--sizes 1,16,256,4096,65536] [--json FILE]

Memory is what ``tracemalloc`` sees allocated by building the env and taking one step (NumPy reports its
arrays to it), divided by N: the env's own state, tables and per-step buffers.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import tracemalloc
from pathlib import Path

import gymnasium as gym
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from measure import single_env

import swimmer_env  # noqa: F401
from evaluation.provenance import head_commit


def memory_per_swimmer(n: int) -> float:
    tracemalloc.start()
    venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point")
    venv.reset(seed=0)
    venv.step(np.zeros((n, 1), np.float32))
    current, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del venv
    return current / n


def ns_per_swimmer_step(n: int, seconds: float) -> float:
    venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point")
    venv.reset(seed=0)
    actions = [np.random.default_rng(k).uniform(-1, 1, size=(n, 1)).astype(np.float32) for k in range(4)]
    for k in range(3):
        venv.step(actions[k])
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds or count < 3:
        venv.step(actions[count % 4])
        count += 1
    return (time.perf_counter() - start) / (count * n) * 1e9


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--sizes", default="1,16,256,4096,65536")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    commit = head_commit()  # the code measured, read before anything runs
    sizes = [int(s) for s in args.sizes.split(",")]
    pendulum = single_env("Pendulum-v1", args.seconds)
    rows = []
    print(f"Pendulum-v1 single env: {pendulum:,.0f} steps/s (the reference)")
    print("| N | ns per swimmer-step | swimmer-steps/s | x Pendulum-v1 | bytes per swimmer |")
    print("|---|---|---|---|---|")
    for n in sizes:
        ns = ns_per_swimmer_step(n, args.seconds)
        memory = memory_per_swimmer(n)
        rows.append({"n": n, "ns_per_swimmer_step": ns, "x_pendulum": 1e9 / ns / pendulum, "bytes_per_swimmer": memory})
        print(f"| {n} | {ns:,.0f} | {1e9 / ns:,.0f} | {1e9 / ns / pendulum:.2f} | {memory:,.0f} |")
    if args.json:
        record = {"commit": commit, "pendulum_steps_per_s": pendulum, "rows": rows}
        args.json.write_text(json.dumps(record, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
