"""Single-environment steps per second of SizeChangingSwimmer-v0 and of Gymnasium's Pendulum-v1,
both through ``gymnasium.make`` (same wrappers), measured in the same run, interleaved in rounds so
machine noise hits both; prints the median of each and their ratio.

    python benchmarks/env_speed.py [--steps 20000] [--rounds 5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import swimmer_env  # noqa: F401


def steps_per_second(env_id: str, steps: int, seed: int = 0, **kwargs) -> float:
    env = gym.make(env_id, **kwargs)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, size=(steps, 1)).astype(np.float32)
    if env_id.startswith("Pendulum"):
        actions *= 2.0
    for a in actions[:200]:  # warm-up (numba's compiled code is loaded on the first step)
        env.step(a)
    env.reset(seed=seed)
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    elapsed = time.perf_counter() - start
    env.close()
    return steps / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    swimmer, pendulum = [], []
    for _ in range(args.rounds):
        swimmer.append(steps_per_second("SizeChangingSwimmer-v0", args.steps))
        pendulum.append(steps_per_second("Pendulum-v1", args.steps))
    result = {
        "swimmer_steps_per_s": statistics.median(swimmer),
        "pendulum_steps_per_s": statistics.median(pendulum),
    }
    result["ratio_swimmer_over_pendulum"] = result["swimmer_steps_per_s"] / result["pendulum_steps_per_s"]
    print(f"SizeChangingSwimmer-v0 (gymnasium.make): {result['swimmer_steps_per_s']:10.0f} steps/s")
    print(f"Pendulum-v1            (gymnasium.make): {result['pendulum_steps_per_s']:10.0f} steps/s")
    print(
        f"ratio swimmer / pendulum: {result['ratio_swimmer_over_pendulum']:.2f}   (issue target >= 0.5; batched issue >= 1.0)"
    )
    print(json.dumps(result))


if __name__ == "__main__":
    main()
