"""The consistent model's accuracy near rest: one control step of the kernel against solve_ivp (DOP853,
rtol 1e-10) from sampled states of a swimmer starting up (|u| from 0 to 1, b a little above b0, |bdot| up to
0.05, held psi of either sign or between), for the default sub-steps (the stiffness rule) and for fixed
counts. The tolerance is the fast-path issue's: 1e-5 relative in u (|u| floored at 1e-3) and 1e-6 in b and
bdot. Prints the share of states over it and the worst errors of each scheme.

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

from swimmer_env import integrate as kernel  # noqa: E402
from swimmer_env.models import BASE_SUBSTEPS, DEFAULT_STEPS_PER_PERIOD, STIFFNESS_LIMIT  # noqa: E402
from swimmer_env.params import SwimmerParams  # noqa: E402
from swimmer_env.reference import reference_solve  # noqa: E402

SCHEMES = {"default (the stiffness rule)": None, "fixed 12": 12, "fixed 16": 16, "fixed 24": 24}


def one_step(params: SwimmerParams, y0: np.ndarray, psi: float, dt: float, substeps: int | None) -> np.ndarray:
    state = np.array([y0], dtype=float)
    means, contact, status = np.zeros((1, kernel.N_MEANS)), np.zeros(1, bool), np.zeros(1, np.int64)
    kernel.advance(
        state, np.zeros(1, bool), np.zeros(1), kernel.params_row(params)[None], np.array([[psi, 0.0, 0.0, 0.0]]),
        dt, BASE_SUBSTEPS if substeps is None else substeps, means, contact, status,
        stiffness_limit=STIFFNESS_LIMIT if substeps is None else 0.0,
    )  # fmt: skip
    return state[0]


def sampled_states(count: int, seed: int) -> list[tuple[bool, np.ndarray, float]]:
    rng, states = np.random.default_rng(seed), []
    for i in range(count):
        hull = i % 2 == 0
        b0 = SwimmerParams(model="consistent", hull=hull).b0
        speed = 0.0 if rng.uniform() < 0.2 else 10 ** rng.uniform(-4, 0) * rng.choice([-1.0, 1.0])
        y0 = np.array([0.0, speed, b0 * (1 + rng.uniform(0, 0.35)), rng.uniform(-0.05, 0.05)])
        states.append((hull, y0, float(rng.choice([-1.0, 1.0, rng.uniform(-1, 1)]))))
    return states


def measure(count: int, seed: int) -> dict:
    dt = 2 * np.pi / DEFAULT_STEPS_PER_PERIOD
    errors: dict[str, list[tuple[float, float]]] = {name: [] for name in SCHEMES}
    for hull, y0, action in sampled_states(count, seed):
        params = SwimmerParams(model="consistent", hull=hull)
        psi = action * params.psi_max
        ref, _ = reference_solve(params, y0, (0.0, dt), psi=lambda t, psi=psi: psi)
        for name, substeps in SCHEMES.items():
            y = one_step(params, y0, psi, dt, substeps)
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    results = measure(args.states, args.seed)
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
    if args.json:
        args.json.write_text(
            json.dumps({"states": args.states, "seed": args.seed, "results": results}, indent=2) + "\n"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
