"""Throughput of the batched simulation, all figures measured in the same run with ratios against
Gymnasium's Pendulum-v1 (single env through gymnasium.make) measured alongside:

* single SizeChangingSwimmer-v0 through gymnasium.make;
* the native SB3 SwimmerVecEnv at N = 1, 64, 1024, 4096 (env-steps per second, random actions,
  info_mode "minimal" and "full"), and the Gymnasium SwimmerVectorEnv at the same N;
* PPO training throughput (steps per second, configs/ppo_speed.yaml, 16 envs) with the native VecEnv
  against DummyVecEnv over single envs;
* the design-space sweep's grid points per second (10,000 points, 32 natural periods, cosine gait).

    python benchmarks/batched_speed.py [--quick] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from env_speed import steps_per_second  # noqa: E402

import swimmer_env  # noqa: E402,F401
from swimmer_env.core import DEFAULT_EPISODE_PERIODS  # noqa: E402


def vec_steps_per_second(kind: str, n: int, seconds: float, info_mode: str = "minimal", **env_kwargs) -> float:
    rng = np.random.default_rng(0)
    if kind == "sb3":
        from swimmer_env.vector import SwimmerVecEnv

        venv = SwimmerVecEnv(n, info_mode=info_mode, **env_kwargs)
        venv.seed(0)
        venv.reset()
        step = venv.step
    else:
        venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point")
        venv.reset(seed=0)
        step = venv.step
    actions = [rng.uniform(-1, 1, size=(n, 1)).astype(np.float32) for _ in range(8)]
    for k in range(5):
        step(actions[k % 8])
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        step(actions[count % 8])
        count += 1
    return n * count / (time.perf_counter() - start)


def ppo_steps_per_second(vec_env: str, timesteps: int) -> float:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.config import load_config
    from agents.runs import make_vec_env_from_config

    torch.set_num_threads(1)
    config = load_config(ROOT / "configs" / "ppo_speed.yaml", [f"vec_env={vec_env}", "n_envs=16"])
    venv = VecNormalize(make_vec_env_from_config(config, 16, 0), **config.normalize)
    hyper = dict(config.hyperparams)
    model = PPO("MlpPolicy", venv, seed=0, device="cpu", policy_kwargs={"net_arch": [64, 64]}, **hyper)
    start = time.perf_counter()
    model.learn(timesteps)
    return model.num_timesteps / (time.perf_counter() - start)


def sweep_points_per_second(points: int, periods: int = DEFAULT_EPISODE_PERIODS) -> tuple[float, float]:
    from evaluation.sweep.compute import run_sweep

    side = round(points**0.5)
    grids = [("exit_area", np.linspace(0.02, 0.10, side)), ("frequency_ratio", np.linspace(0.5, 2.0, points // side))]
    result = run_sweep(grids, "cosine", periods)
    return result["points_per_s"], result["wall_clock_s"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="shorter measurements")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    seconds = 1.0 if args.quick else 3.0
    steps = 5000 if args.quick else 20000
    pendulum = np.median([steps_per_second("Pendulum-v1", steps) for _ in range(3)])
    single = np.median([steps_per_second("SizeChangingSwimmer-v0", steps) for _ in range(3)])
    rows = [("Pendulum-v1, gymnasium.make (reference)", pendulum), ("SizeChangingSwimmer-v0, gymnasium.make", single)]
    for n in (1, 64, 1024, 4096):
        rows.append((f"SwimmerVecEnv (SB3), N={n}, info_mode=minimal", vec_steps_per_second("sb3", n, seconds)))
        rows.append((f"SwimmerVecEnv (SB3), N={n}, info_mode=full", vec_steps_per_second("sb3", n, seconds, "full")))
        rows.append((f"SwimmerVectorEnv (Gymnasium), N={n}", vec_steps_per_second("gym", n, seconds)))
    # the energy-consistent model: three more terms and 16 sub-steps a control step (its default)
    rows.append(
        (
            "SwimmerVecEnv (SB3), N=4096, minimal infos, model=consistent",
            vec_steps_per_second("sb3", 4096, seconds, model="consistent"),
        )
    )
    pendulum_again = np.median([steps_per_second("Pendulum-v1", steps) for _ in range(3)])
    reference = 0.5 * (pendulum + pendulum_again)
    print(f"{'measurement':55s} {'steps/s':>12s} {'x Pendulum':>11s}")
    results = {}
    for name, rate in rows:
        print(f"{name:55s} {rate:12.0f} {rate / reference:11.2f}")
        results[name] = {"steps_per_s": rate, "ratio_to_pendulum": rate / reference}
    print(f"(Pendulum-v1 measured before and after: {pendulum:.0f} and {pendulum_again:.0f} steps/s)")

    timesteps = 16384 if args.quick else 65536
    native = ppo_steps_per_second("native", timesteps)
    dummy = ppo_steps_per_second("dummy", timesteps)
    print(
        f"PPO (configs/ppo_speed.yaml, 16 envs): native {native:.0f} steps/s, DummyVecEnv {dummy:.0f} steps/s, ratio {native / dummy:.2f}"
    )
    results["ppo_native_steps_per_s"], results["ppo_dummy_steps_per_s"] = native, dummy

    points = 2500 if args.quick else 10000
    rate, wall = sweep_points_per_second(points)
    print(
        f"sweep: {points} points x 32 periods (cosine) in {wall:.1f} s = {rate:.0f} points/s (target: 10,000 in < 60 s)"
    )
    results["sweep_points"], results["sweep_wall_clock_s"], results["sweep_points_per_s"] = points, wall, rate
    results["pendulum_reference_steps_per_s"] = reference
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
