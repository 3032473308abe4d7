"""Sub-step schemes of the consistent model, accuracy against cost: for each scheme, the worst error of one
control step against solve_ivp over control steps sampled from v1 episodes (random actions, hull on and
off, from rest and from the inflated start: its first six steps and every tenth), and the mean number of
RK4 sub-steps a control step takes over those episodes (the kernel's cost is about proportional to it).

    python benchmarks/substeps.py [--steps 1024] [--seeds 3] [--json docs/substeps.json]

The schemes: fixed counts, and the default, 8 sub-steps with more where the wall is stiff
(``swimmer_env.models.STIFFNESS_LIMIT``; ``integrate.stiff_substeps``). The accuracy bar is the issue's:
1e-6 in b and bdot, 1e-5 relative in u (relative to max(|u|, 1e-3)).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import swimmer_env  # noqa: F401  (registers the environments)
from swimmer_env import integrate as kernel
from swimmer_env.models import BASE_SUBSTEPS, STIFFNESS_LIMIT, get_model
from swimmer_env.reference import reference_solve

MODEL = get_model("consistent")
SCHEMES = (  # (name, sub-steps, stiffness limit)
    ("fixed 8", 8, 0.0),
    ("fixed 12", 12, 0.0),
    ("fixed 16 (the default before 2acb6f4)", 16, 0.0),
    (
        f"{BASE_SUBSTEPS}, more where stiff (h lambda <= {STIFFNESS_LIMIT:g}; the default)",
        BASE_SUBSTEPS,
        STIFFNESS_LIMIT,
    ),
)
STARTS = ("rest", "inflated")


def episode(hull: bool, start: str, seed: int, steps: int) -> list[tuple]:
    """Every step's (params row, state, on_hull, time, psi) of one v1 episode under random actions."""
    env = gym.make(MODEL.env_id, hull=hull, max_episode_steps=steps)
    env.reset(seed=seed, options={"start": start})
    batch, rng, rows = env.unwrapped._core.batch, np.random.default_rng(seed), []
    for _ in range(steps):
        action = rng.uniform(-1.0, 1.0)
        rows.append((batch.params[0], batch.state[0].copy(), bool(batch.on_hull[0]), float(batch.time[0]), action))
        _, _, terminated, truncated, _ = env.step(np.array([action], np.float32))
        if terminated or truncated:
            break
    return rows


def one_step(params, y0, on_hull: bool, t0: float, psi: float, substeps: int, limit: float, dt: float) -> np.ndarray:
    state, hull, time = y0[None].copy(), np.array([on_hull]), np.array([t0])
    means, touched, status = np.zeros((1, kernel.N_MEANS)), np.zeros(1, bool), np.zeros(1, np.int64)
    row, excitation = kernel.params_row(params)[None], np.array([[psi, 0.0, 0.0, 0.0]])
    kernel.advance(state, hull, time, row, excitation, dt, substeps, means, touched, status, stiffness_limit=limit)
    return state[0]


def substeps_taken(params, y0, psi: float, substeps: int, limit: float, dt: float) -> int:
    if limit == 0.0:
        return substeps
    row, excitation = kernel.params_row(params), np.array([psi, 0.0, 0.0, 0.0])
    return int(kernel.stiff_substeps(y0, row, excitation, dt, substeps, limit))


def measure(steps: int, seeds: int) -> dict:
    dt = 2 * math.pi / 16
    episodes = {
        (hull, start, seed): episode(hull, start, seed, steps)
        for hull in (True, False)
        for start in STARTS
        for seed in range(seeds)
    }
    errors = {name: [0.0, 0.0] for name, _, _ in SCHEMES}  # worst (b and bdot, relative u)
    cost = {name: {start: [] for start in STARTS} for name, _, _ in SCHEMES}
    for (_, start, _), rows in episodes.items():
        for k, (params, y0, on_hull, t0, action) in enumerate(rows):
            psi = action * params.psi_max
            for name, substeps, limit in SCHEMES:
                cost[name][start].append(substeps_taken(params, y0, psi, substeps, limit, dt))
            if not (k < 6 or k % 10 == 0):
                continue
            ref, _ = reference_solve(params, y0, (t0, t0 + dt), psi=lambda t, psi=psi: psi, on_hull=on_hull)
            for name, substeps, limit in SCHEMES:
                y = one_step(params, y0, on_hull, t0, psi, substeps, limit, dt)
                worst = errors[name]
                worst[0] = max(worst[0], abs(y[2] - ref[2]), abs(y[3] - ref[3]))
                worst[1] = max(worst[1], abs(y[1] - ref[1]) / max(abs(ref[1]), 1e-3))
    samples = sum(1 for rows in episodes.values() for k in range(len(rows)) if k < 6 or k % 10 == 0)
    schemes = [
        {
            "scheme": name,
            "worst_b_bdot_error": errors[name][0],
            "worst_u_relative_error": errors[name][1],
            **{f"mean_substeps_from_{start}": float(np.mean(cost[name][start])) for start in STARTS},
        }
        for name, _, _ in SCHEMES
    ]
    return {
        "model": MODEL.name,
        "episode_steps": steps,
        "episodes": len(episodes),
        "checked_steps": samples,
        "schemes": schemes,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=MODEL.max_episode_steps, help="control steps per episode")
    parser.add_argument("--seeds", type=int, default=3, help="episodes per start state and hull setting")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    result = measure(args.steps, args.seeds)
    print(f"{result['checked_steps']} control steps of {result['episodes']} episodes checked against solve_ivp")
    print("| scheme | worst b, bdot error | worst u error (relative) | mean sub-steps from rest | from inflated |")
    print("|---|---|---|---|---|")
    for s in result["schemes"]:
        print(
            f"| {s['scheme']} | {s['worst_b_bdot_error']:.2e} | {s['worst_u_relative_error']:.2e} | "
            f"{s['mean_substeps_from_rest']:.3f} | {s['mean_substeps_from_inflated']:.3f} |"
        )
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
