"""One round of the engine's speed measurements, printed as one JSON line: what ``benchmarks/regression.py``
runs alternately in two trees (the current one and a given commit's worktree), so that the same machine
state hits both. Uses only interfaces every commit of the project has had (``gymnasium.make``,
``make_vec``, ``SwimmerVecEnv``, ``integrate.advance``), so it runs unchanged in an older tree.

    PYTHONPATH=TREE python benchmarks/measure.py [--seconds 1.0] [--quick]

Rates are swimmer-steps per second; ``kernel_*`` are nanoseconds per swimmer-step of the kernel alone;
every rate is also divided by Pendulum-v1's single-environment rate measured in the same process.
Random actions, the printed model (unless named), hull on, default sub-steps and info.
"""

from __future__ import annotations

import argparse
import inspect
import json
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import swimmer_env  # noqa: F401  (from the tree on PYTHONPATH)
from swimmer_env.env import SizeChangingSwimmerEnv


def _timed(step, n: int, seconds: float) -> float:
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        step(count)
        count += 1
    return n * count / (time.perf_counter() - start)


def single_env(env_id: str, seconds: float, **kwargs) -> float:
    env = gym.make(env_id, **kwargs)
    env.reset(seed=0)
    scale = 2.0 if env_id.startswith("Pendulum") else 1.0
    actions = np.random.default_rng(0).uniform(-scale, scale, size=(4096, 1)).astype(np.float32)
    for k in range(300):  # warm-up: numba loads its machine code on the first step
        env.step(actions[k])

    def step(k: int) -> None:
        _, _, terminated, truncated, _ = env.step(actions[k % 4096])
        if terminated or truncated:
            env.reset()

    return _timed(step, 1, seconds)


def gymnasium_vector(n: int, seconds: float, **kwargs) -> float:
    venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    venv.reset(seed=0)
    actions = [np.random.default_rng(k).uniform(-1, 1, size=(n, 1)).astype(np.float32) for k in range(8)]
    for k in range(5):
        venv.step(actions[k])
    return _timed(lambda k: venv.step(actions[k % 8]), n, seconds)


def sb3_vector(n: int, seconds: float, info_mode: str) -> float:
    from swimmer_env.vector import SwimmerVecEnv

    venv = SwimmerVecEnv(n, info_mode=info_mode)
    venv.seed(0)
    venv.reset()
    actions = [np.random.default_rng(k).uniform(-1, 1, size=(n, 1)).astype(np.float32) for k in range(8)]
    for k in range(5):
        venv.step(actions[k])
    return _timed(lambda k: venv.step(actions[k % 8]), n, seconds)


def kernel_ns(n: int, seconds: float, level: int | None = None) -> float:
    """The kernel alone: ns per swimmer-step (one 2 pi / 16 control step, the default 8 sub-steps), with
    the full audit (what every commit's kernel computes) unless ``level`` asks for less."""
    from swimmer_env import integrate
    from swimmer_env.params import SwimmerParams

    params = SwimmerParams()
    state = np.tile([0.0, 0.0, params.b0 + 0.01, 0.0], (n, 1))
    hull, clock = np.zeros(n, bool), np.zeros(n)
    table = np.tile(integrate.params_row(params), (n, 1))
    means, touched, status = np.zeros((n, integrate.N_MEANS)), np.zeros(n, bool), np.zeros(n, np.int64)
    rng = np.random.default_rng(0)
    excitations = [np.column_stack([rng.uniform(-1, 1, n) * params.psi_max, np.zeros((n, 3))]) for _ in range(16)]
    options = {} if level is None else {"level": level}

    def step(k: int) -> None:
        integrate.advance(
            state, hull, clock, table, excitations[k % 16], 2 * np.pi / 16, 8, means, touched, status, **options
        )

    step(0)
    return 1e9 / _timed(step, n, seconds)


def measure(seconds: float, quick: bool) -> dict[str, float]:
    pendulum = single_env("Pendulum-v1", seconds)
    n = 1024 if quick else 4096
    rates = {
        "single_env": single_env("SizeChangingSwimmer-v0", seconds),
        "gymnasium_vector_n1": gymnasium_vector(1, seconds),
        f"gymnasium_vector_n{n}": gymnasium_vector(n, seconds),
        f"gymnasium_vector_n{n}_consistent": gymnasium_vector(n, seconds, model="consistent"),
        f"sb3_minimal_n{n}": sb3_vector(n, seconds, "minimal"),
        f"sb3_full_n{n}": sb3_vector(n, seconds, "full"),
    }
    out = {"pendulum_steps_per_s": pendulum}
    for name, rate in rates.items():
        out[f"{name}_steps_per_s"] = rate
        out[f"{name}_x_pendulum"] = rate / pendulum
    if "info_level" in inspect.signature(SizeChangingSwimmerEnv.__init__).parameters:  # trees with info levels
        audit = gymnasium_vector(n, seconds, info_level="audit")
        out[f"gymnasium_vector_n{n}_audit_steps_per_s"] = audit
        out[f"gymnasium_vector_n{n}_audit_x_pendulum"] = audit / pendulum
    out["kernel_serial_n200_ns"] = kernel_ns(200, seconds)
    out[f"kernel_parallel_n{n}_ns"] = kernel_ns(n, seconds)
    from swimmer_env import integrate

    if "level" in inspect.signature(integrate.advance).parameters:  # trees with info levels
        out["kernel_serial_n200_minimal_ns"] = kernel_ns(200, seconds, integrate.LEVEL_MINIMAL)
        out[f"kernel_parallel_n{n}_minimal_ns"] = kernel_ns(n, seconds, integrate.LEVEL_MINIMAL)
    out["cpu_mhz"] = _cpu_mhz()
    return out


def _cpu_mhz() -> float:
    """The clock /proc/cpuinfo reports (nan where there is none)."""
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        return float("nan")
    return next((float(line.split(":")[1]) for line in lines if line.startswith("cpu MHz")), float("nan"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=1.0, help="seconds per measurement")
    parser.add_argument("--quick", action="store_true", help="N = 1024 instead of 4096")
    args = parser.parse_args()
    print(json.dumps(measure(args.seconds, args.quick)))


if __name__ == "__main__":
    main()
