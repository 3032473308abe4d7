"""``evaluate.py robustness RUN_DIR ...``: learned gaits and the baselines under the sensing a real vehicle
has: sensor noise (a fraction of each observation's typical range), actuator delay (control steps) and a
size sensor only (``swimmer_env.sensing.SensedGait``), each policy on its own vehicle through the batched
runner and the one metrics function.
"""

from __future__ import annotations

from collections import OrderedDict
from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import GAITS
from evaluation.generalist.compute import group_runs
from swimmer_env.sensing import COMPONENTS, SensedGait
from swimmer_env.vehicle import Vehicle

NOISE_LEVELS = (0.0, 0.025, 0.05, 0.1)
DELAYS = (0, 1, 2, 3)


def conditions() -> list[dict[str, Any]]:
    every = list(COMPONENTS)
    rows = [{"kind": "noise", "noise": n, "delay": 0, "observed": every} for n in NOISE_LEVELS]
    rows += [{"kind": "delay", "noise": 0.0, "delay": d, "observed": every} for d in DELAYS[1:]]
    rows.append({"kind": "b only", "noise": 0.0, "delay": 0, "observed": ["b"]})
    return rows


def _sensed(gait, condition: dict[str, Any], unknown_speed: float, seed: int) -> SensedGait:
    return SensedGait(gait, condition["noise"], condition["delay"], tuple(condition["observed"]), unknown_speed, seed)


def _measure(gait, vehicle: Vehicle, seeds: list[int], condition: dict[str, Any], unknown_speed: float) -> dict:
    metrics, _ = vehicle.measure(_sensed(gait, condition, unknown_speed, seeds[0]), seeds, record="window")
    speed = np.where(metrics.steady, metrics.mean_speed, np.nan)
    return {
        "mean_speed": float(np.mean(metrics.mean_speed)),
        "steady_fraction": float(np.mean(metrics.steady)),
        "cost_of_transport": float(np.mean(metrics.cost_of_transport)) if np.all(np.isfinite(speed)) else float("nan"),
    }


def policies(run_dirs: list[Path]) -> OrderedDict[str, tuple[list, list[Vehicle], list[float]]]:
    """name -> (gaits, the vehicle of each, the unknown-speed value of each) for the baselines and every
    group of runs."""
    default = Vehicle.from_env_kwargs({})
    out: OrderedDict[str, tuple[list, list[Vehicle], list[float]]] = OrderedDict()
    for name in ("cosine", "bangbang"):
        out[GAITS[name].label] = ([GAITS[name].make()], [default], [0.0])
    for name, runs in group_runs(run_dirs).items():
        vehicles = [Vehicle.from_env_kwargs(r.env_kwargs) for r in runs]
        unknown = [float(r.obs_mean[0]) if r.obs_mean is not None else 0.0 for r in runs]
        out[f"{name} ({runs[0].config.algo.upper()})"] = (runs, vehicles, unknown)
    return out


def run_robustness(run_dirs: list[Path], seeds: list[int]) -> dict[str, Any]:
    results: dict[str, list[dict[str, Any]]] = {}
    for name, (gaits, vehicles, unknown) in policies(run_dirs).items():
        rows = []
        for condition in conditions():
            per_run = [_measure(g, v, seeds, condition, u) for g, v, u in zip(gaits, vehicles, unknown, strict=True)]
            rows.append(
                {
                    **condition,
                    "mean_speed": float(np.mean([r["mean_speed"] for r in per_run])),
                    "mean_speed_per_run": [r["mean_speed"] for r in per_run],
                    "cost_of_transport": float(np.mean([r["cost_of_transport"] for r in per_run])),
                    "steady_fraction": float(np.mean([r["steady_fraction"] for r in per_run])),
                }
            )
        nominal = rows[0]["mean_speed"]
        for row in rows:
            row["speed_over_nominal"] = row["mean_speed"] / nominal if nominal else float("nan")
        results[name] = rows
    return {"seeds": seeds, "policies": results}
