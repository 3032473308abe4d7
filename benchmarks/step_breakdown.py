"""Where the time of one step of the Gymnasium vector env goes at a given N: the whole ``step``, the kernel
alone, and the Python parts around it (checking the actions, the step's outputs, the info arrays, the
observations), each the best of 3 repeats of ``--number`` calls (timeit), in microseconds per step.

    python benchmarks/step_breakdown.py [--n 256] [--number 2000]

The parts overlap (``step_envs`` includes the kernel and ``StepOutput``); what the kernel does not take is
the step's fixed cost in Python, which is what keeps the time per swimmer-step from being flat below a few
thousand swimmers (docs/performance.md, the scaling table).
"""

from __future__ import annotations

import argparse
import sys
import timeit
from pathlib import Path

import gymnasium as gym
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import swimmer_env  # noqa: F401  (registers the environments)
from swimmer_env.core import StepOutput, check_actions


def breakdown(n: int, number: int) -> dict[str, float]:
    venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point")
    venv.reset(seed=0)
    actions = np.random.default_rng(0).uniform(-1, 1, (n, 1)).astype(np.float32)
    for _ in range(100):  # warm-up: numba loads its machine code on the first step
        venv.step(actions)
    core = venv.unwrapped.core
    batch, stepped = core.batch, np.ones(n, dtype=bool)
    clipped = check_actions(actions, (n, 1))[:, 0]
    out = core.step(actions)
    parts = {
        "whole step (SwimmerVectorEnv.step)": lambda: venv.step(actions),
        "kernel (SwimmerBatch.advance)": lambda: batch.advance(),
        "check_actions": lambda: check_actions(actions, (n, 1)),
        "StepOutput()": lambda: StepOutput(
            batch, out.quantities, clipped * batch.psi_max, core.reward, core.energy_cost_weight, core.info_layout
        ),
        "info_arrays": lambda: out.info_arrays(stepped),
        "observations": lambda: core.observations(),
        "step_envs (kernel included)": lambda: core.step_envs(actions),
    }
    return {name: min(timeit.repeat(call, number=number, repeat=3)) / number * 1e6 for name, call in parts.items()}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=256)
    parser.add_argument("--number", type=int, default=2000)
    args = parser.parse_args()
    times = breakdown(args.n, args.number)
    print(f"N = {args.n}: microseconds per step (best of 3 x {args.number} calls)")
    print("| part | us per step |")
    print("|---|---|")
    for name, us in times.items():
        print(f"| {name} | {us:.1f} |")
    whole, kernel = times["whole step (SwimmerVectorEnv.step)"], times["kernel (SwimmerBatch.advance)"]
    print(f"| the step without the kernel | {whole - kernel:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
