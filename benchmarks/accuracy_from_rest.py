"""The consistent model's accuracy near rest: one control step of the kernel against solve_ivp (DOP853,
rtol 1e-10) from two sets of states, for the default sub-steps (the stiffness rule and the floor of a jet
from a standstill, ``models.START_SPEED``) and for fixed counts. The tolerance is the fast-path issue's:
1e-5 relative in u (|u| floored at 1e-3) and 1e-6 in b and bdot.

* trajectories from rest: every control step of the first three natural periods of swimmers started at
  rest, with and without the hull, under bang-bang, the cosine at full and half amplitude, random
  actions (full and 0.3 scale), held +1 or -1, a square wave and pulses: the cold starts, the first jets,
  jet switches, hull contacts and lift-offs a run meets.
* sampled near-rest states (a stress test): |u| from 0 to 1, b up to 35 % above b0, |bdot| up to 0.05,
  held psi of either sign or between; many of them (a stretched wall at a standstill moving backwards)
  no trajectory reaches.

Prints each scheme's share of states over the tolerance and its worst errors.

    python benchmarks/accuracy_from_rest.py [--states 300] [--seed 1] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from agents.baselines import BangBangPolicy, CosinePolicy  # noqa: E402
from swimmer_env import integrate as kernel  # noqa: E402
from swimmer_env.models import BASE_SUBSTEPS, DEFAULT_STEPS_PER_PERIOD, STIFFNESS_LIMIT  # noqa: E402
from swimmer_env.params import SwimmerParams  # noqa: E402
from swimmer_env.reference import reference_solve  # noqa: E402
from swimmer_env.runner import run_gait  # noqa: E402

SCHEMES = {"default (the stiffness rule, the start floor)": None, "fixed 12": 12, "fixed 16": 16, "fixed 24": 24}
DT = 2 * np.pi / DEFAULT_STEPS_PER_PERIOD
TRAJECTORY_STEPS = 3 * DEFAULT_STEPS_PER_PERIOD


class RandomActions:
    continuous = False

    def __init__(self, seed: int, scale: float = 1.0) -> None:
        self.rng, self.scale = np.random.default_rng(seed), scale

    def actions(self, swimmers) -> np.ndarray:
        return self.scale * self.rng.uniform(-1, 1, len(swimmers.b))


class HeldSequence:
    """The actions of ``sequence`` in turn, its last one held."""

    continuous = False

    def __init__(self, sequence: list[float]) -> None:
        self.sequence, self.k = sequence, 0

    def actions(self, swimmers) -> np.ndarray:
        action = self.sequence[min(self.k, len(self.sequence) - 1)]
        self.k += 1
        return np.full(len(swimmers.b), float(action))


def _gaits() -> dict[str, object]:
    return {
        "bang-bang": BangBangPolicy(),
        "cosine": CosinePolicy(),
        "cosine, half amplitude": CosinePolicy(amplitude=0.5),
        **{f"random {s}": RandomActions(s) for s in range(3)},
        **{f"random x0.3, {s}": RandomActions(10 + s, 0.3) for s in range(2)},
        "held +1": HeldSequence([1.0]),
        "held -1": HeldSequence([-1.0]),
        "square wave": HeldSequence(([1.0] * 8 + [-1.0] * 8) * 3),
        "pulses": HeldSequence([1, 1, 1, 1, -1, -1, 0, 0, 0, 0, 0, 0, 1, 1, -1, -1] * 3),
    }


def one_step(params: SwimmerParams, y0: np.ndarray, psi: float, substeps: int | None, on_hull: bool = False):
    state, hull = np.array([y0], dtype=float), np.array([on_hull])
    means, contact, status = np.zeros((1, kernel.N_MEANS)), np.zeros(1, bool), np.zeros(1, np.int64)
    kernel.advance(
        state, hull, np.zeros(1), kernel.params_row(params)[None], np.array([[psi, 0.0, 0.0, 0.0]]),
        DT, BASE_SUBSTEPS if substeps is None else substeps, means, contact, status,
        stiffness_limit=STIFFNESS_LIMIT if substeps is None else 0.0,
    )  # fmt: skip
    return state[0]


def trajectory_states() -> list[tuple[SwimmerParams, np.ndarray, bool, float]]:
    """(params, state, on the hull, held psi) before every control step of the runs from rest."""
    states = []
    for hull in (True, False):
        params = SwimmerParams(model="consistent", hull=hull)
        for gait in _gaits().values():
            run = run_gait(gait, params, [0], TRAJECTORY_STEPS, record="all")
            start = run.start
            y = np.array([0.0, start.field("u")[0], start.field("b")[0], start.field("bdot")[0]])
            on_hull = False
            for k in range(TRAJECTORY_STEPS):
                states.append((params, y, on_hull, float(run["psi"][k, 0])))
                y = np.array([0.0, run["u"][k, 0], run["b"][k, 0], run["bdot"][k, 0]])
                on_hull = bool(run["on_hull"][k, 0])
    return states


def sampled_states(count: int, seed: int) -> list[tuple[SwimmerParams, np.ndarray, bool, float]]:
    rng, states = np.random.default_rng(seed), []
    for i in range(count):
        params = SwimmerParams(model="consistent", hull=i % 2 == 0)
        speed = 0.0 if rng.uniform() < 0.2 else 10 ** rng.uniform(-4, 0) * rng.choice([-1.0, 1.0])
        y0 = np.array([0.0, speed, params.b0 * (1 + rng.uniform(0, 0.35)), rng.uniform(-0.05, 0.05)])
        states.append((params, y0, False, float(rng.choice([-1.0, 1.0, rng.uniform(-1, 1)])) * params.psi_max))
    return states


def measure(states: list[tuple[SwimmerParams, np.ndarray, bool, float]]) -> dict:
    errors: dict[str, list[tuple[float, float]]] = {name: [] for name in SCHEMES}
    for params, y0, on_hull, psi in states:
        ref, _ = reference_solve(params, y0, (0.0, DT), psi=lambda t, psi=psi: psi, on_hull=on_hull)
        for name, substeps in SCHEMES.items():
            y = one_step(params, y0, psi, substeps, on_hull)
            u_error = abs(y[1] - ref[1]) / max(abs(ref[1]), 1e-3)
            errors[name].append((u_error, max(abs(y[2] - ref[2]), abs(y[3] - ref[3]))))
    return {
        name: {
            "states": len(rows),
            "over_tolerance": int(sum(u > 1e-5 or wall > 1e-6 for u, wall in rows)),
            "worst_u_relative": float(max(u for u, _ in rows)),
            "worst_b_bdot": float(max(wall for _, wall in rows)),
        }
        for name, rows in errors.items()
    }


def _print(title: str, results: dict) -> None:
    print(f"\n{title}\n")
    print(
        "| scheme | states over the tolerance | worst u error (relative, floor 1e-3) | worst b, bdot error | verdict |"
    )
    print("|---|---|---|---|---|")
    for name, r in results.items():
        verdict = "met" if r["over_tolerance"] == 0 else "missed"
        print(
            f"| {name} | {r['over_tolerance']} of {r['states']} | {r['worst_u_relative']:.2g} | {r['worst_b_bdot']:.2g} "
            f"| {verdict} |"
        )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=300, help="sampled near-rest states")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    trajectories = measure(trajectory_states())
    sampled = measure(sampled_states(args.states, args.seed))
    _print("Every control step of the first three periods from rest", trajectories)
    _print(f"{args.states} sampled near-rest states (seed {args.seed}; a stress test)", sampled)
    if args.json:
        record = {
            "trajectories_from_rest": trajectories,
            "sampled": {"states": args.states, "seed": args.seed, "results": sampled},
        }
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
