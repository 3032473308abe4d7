"""``evaluate.py sweep``: a design-space sweep run as one batch of swimmers.

Each grid point is one swimmer with its own parameters (any SwimmerParams field) and gait parameters
(``frequency_ratio`` and ``amplitude`` for the cosine, ``amplitude`` for bang-bang). All are advanced
together at the control rate, dt = 2 pi / 16 reference time units, for ``periods`` reference natural
periods from the same seeded rest state (the env's ``reset(seed=seed)``), and measured over the whole
periods of the second half, as ``evaluate.py compare`` does.
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import time
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np

from swimmer_env import integrate as kernel
from swimmer_env.batch import SwimmerBatch
from swimmer_env.env import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.params import SwimmerParams

from .plotting import plt, save

GAIT_KEYS = ("frequency_ratio", "amplitude")
PARAM_KEYS = tuple(
    f.name for f in fields(SwimmerParams) if f.name not in ("hull", "body_length", "natural_frequency_rad_s")
)
UNITS = {
    "exit_area": "nozzle area A_e / L^2",
    "b0": "resting minor semi-axis B0 / L",
    "frequency_ratio": "omega / omega_n",
    "amplitude": "psi / psi_max",
    "drag_coefficient": "drag coefficient C_D",
    "friction_factor": "friction factor C_F",
    "stiffness": "stiffness k_s (rho L^3 omega_ref^2)",
    "psi_max": "excitation bound psi_max",
}


def parse_grid(text: str) -> tuple[str, np.ndarray]:
    """'exit_area=0.02:0.10:9' -> ('exit_area', 9 evenly spaced values); 'b0=0.15,0.2,0.25' -> a list."""
    if "=" not in text:
        raise ValueError(f"--grid {text!r}: expected NAME=START:STOP:COUNT or NAME=v1,v2,...")
    name, spec = text.split("=", 1)
    name = name.strip()
    if name not in PARAM_KEYS + GAIT_KEYS:
        raise ValueError(f"--grid {text!r}: unknown name {name!r}; allowed: {', '.join(PARAM_KEYS + GAIT_KEYS)}")
    try:
        if ":" in spec:
            start, stop, count = spec.split(":")
            if int(count) < 1:
                raise ValueError
            values = np.round(np.linspace(float(start), float(stop), int(count)), 12)
        else:
            values = np.array([float(v) for v in spec.split(",")])
    except ValueError:
        raise ValueError(f"--grid {text!r}: expected NAME=START:STOP:COUNT (COUNT >= 1) or NAME=v1,v2,...") from None
    if not np.all(np.isfinite(values)):
        raise ValueError(f"--grid {text!r}: values must be finite")
    return name, values


def run_sweep(
    grids: list[tuple[str, np.ndarray]],
    gait: str,
    periods: int = 32,
    seed: int = 0,
    out: Path | None = None,
    hull: bool = True,
) -> dict[str, Any]:
    names = [g[0] for g in grids]
    if len(set(names)) != len(names):
        raise ValueError("each --grid name may appear once")
    if gait not in ("cosine", "bangbang") and not Path(gait).is_dir():
        raise ValueError(f"--gait {gait!r}: expected cosine, bangbang or a run directory")
    if "frequency_ratio" in names and gait != "cosine":
        raise ValueError("frequency_ratio only applies to --gait cosine")
    points = list(itertools.product(*[g[1] for g in grids]))
    n = len(points)
    param_list, gait_ratio, gait_amplitude = [], np.ones(n), np.ones(n)
    for k, point in enumerate(points):
        values = dict(zip(names, point, strict=True))
        gait_ratio[k] = values.pop("frequency_ratio", 1.0)
        gait_amplitude[k] = values.pop("amplitude", 1.0)
        try:
            param_list.append(SwimmerParams(hull=hull, **values))
        except ValueError as error:
            raise ValueError(f"grid point {dict(zip(names, point, strict=True))}: {error}") from None
    if not np.all((gait_amplitude >= 0) & (gait_amplitude <= 1)):
        raise ValueError("amplitude must be in [0, 1]")
    dt = 2 * math.pi / DEFAULT_STEPS_PER_PERIOD
    batch = SwimmerBatch(param_list, n, dt, 8)
    # every grid point starts from the same seeded rest state (the env's reset with this seed)
    from gymnasium.utils import seeding

    batch.reset(slice(None), [seeding.np_random(seed)[0] for _ in range(n)])
    omega_n = np.array([p.natural_frequency for p in param_list])
    policy = None
    if gait not in ("cosine", "bangbang"):
        from agents.runs import load_run

        policy = load_run(gait)
    n_steps = periods * DEFAULT_STEPS_PER_PERIOD
    first_steady = n_steps - (n_steps // 2) // DEFAULT_STEPS_PER_PERIOD * DEFAULT_STEPS_PER_PERIOD
    sums = np.zeros((n, 4))  # speed, P_in, P_in^+, P_tow over the steady window
    valid = np.ones(n, dtype=bool)
    b_min, b_max = np.full(n, np.inf), np.full(n, -np.inf)
    start = time.perf_counter()
    state = None
    for step in range(n_steps):
        if gait == "cosine":
            actions = gait_amplitude * np.cos(gait_ratio * omega_n * batch.time)
        elif gait == "bangbang":
            actions = gait_amplitude * np.where(batch.state[:, kernel.BDOT] >= 0.0, 1.0, -1.0)
        else:
            raw, state = policy.predict(batch.observations(), state=state, deterministic=True)
            actions = np.clip(np.asarray(raw, dtype=np.float64).reshape(n), -1.0, 1.0)
        q = batch.step(actions)
        valid &= q.status == kernel.STATUS_VALID
        if step >= first_steady:
            sums[:, 0] += q.mean_speed
            sums[:, 1] += q.power_in
            sums[:, 2] += q.power_in_positive
            sums[:, 3] += q.power_tow
            b_min = np.minimum(b_min, batch.state[:, kernel.B])
            b_max = np.maximum(b_max, batch.state[:, kernel.B])
    elapsed = time.perf_counter() - start
    steady_steps = n_steps - first_steady
    mean = sums / steady_steps
    speed = np.where(valid, mean[:, 0], np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        cot = np.where(valid & (speed > 1e-3), mean[:, 2] / speed, np.nan)
        eta = np.where(valid & (mean[:, 1] > 0), mean[:, 3] / mean[:, 1], np.nan)
    scale = np.array([p.natural_frequency_rad_s for p in param_list])
    rows = []
    for k, point in enumerate(points):
        row = dict(zip(names, (float(v) for v in point), strict=True))
        row.update(
            mean_speed=_clean(speed[k]),
            mean_speed_body_lengths_per_s=_clean(speed[k] * scale[k]),
            cost_of_transport=_clean(cot[k]),
            efficiency_eta=_clean(eta[k]),
            deformation_amplitude=_clean(0.5 * (b_max[k] - b_min[k])) if valid[k] else None,
            valid=bool(valid[k]),
        )
        rows.append(row)
    result = {
        "gait": gait,
        "hull": hull,
        "grid": {name: [float(v) for v in values] for name, values in grids},
        "periods": periods,
        "points": n,
        "wall_clock_s": elapsed,
        "points_per_s": n / elapsed,
        "rows": rows,
    }
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "sweep.json").write_text(json.dumps(result, indent=2))
        with (out / "sweep.csv").open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        _plot(out, grids, rows, gait)
    return result


def _clean(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def _plot(out: Path, grids, rows, gait: str) -> None:
    metrics = [
        ("mean_speed_body_lengths_per_s", "mean speed [L/s]", "viridis"),
        ("cost_of_transport", "cost of transport [positive energy per L]", "magma_r"),
        ("efficiency_eta", "eta = P_tow / P_in", "cividis"),
    ]
    if len(grids) == 1:
        name, values = grids[0]
        fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
        for ax, (key, label, _) in zip(axes, metrics, strict=True):
            ax.plot(values, [np.nan if r[key] is None else r[key] for r in rows], "o-")
            ax.set(xlabel=UNITS.get(name, name), ylabel=label, title=label)
        fig.suptitle(f"Sweep, gait: {gait}")
        save(fig, out / "sweep.png")
        return
    (x_name, x_values), (y_name, y_values) = grids[0], grids[1]
    rest = int(np.prod([len(g[1]) for g in grids[2:]])) if len(grids) > 2 else 1
    for key, label, cmap in metrics:
        data = np.array([np.nan if r[key] is None else r[key] for r in rows], dtype=float)
        data = data.reshape(len(x_values), len(y_values), rest)
        # with more than two grid names, show the best over the others (max speed/eta, min COT)
        reduce = np.nanmin if key == "cost_of_transport" else np.nanmax
        with np.errstate(all="ignore"):
            import warnings

            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                grid = reduce(data, axis=2) if rest > 1 else data[:, :, 0]
        fig, ax = plt.subplots(figsize=(7, 5))
        mesh = ax.pcolormesh(_edges(y_values), _edges(x_values), grid, cmap=cmap, shading="flat")
        fig.colorbar(mesh, ax=ax, label=label)
        ax.set(xlabel=UNITS.get(y_name, y_name), ylabel=UNITS.get(x_name, x_name), title=f"{label}, gait: {gait}")
        ax.grid(False)
        if np.isnan(grid).any():
            ax.text(0.01, 0.01, "white: left the valid range / not swimming", transform=ax.transAxes, fontsize=8)
        save(fig, out / f"heatmap_{key}.png")


def _edges(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    if len(values) == 1:
        return np.array([values[0] - 0.5, values[0] + 0.5])
    mid = 0.5 * (values[1:] + values[:-1])
    return np.concatenate([[2 * values[0] - mid[0]], mid, [2 * values[-1] - mid[-1]]])
