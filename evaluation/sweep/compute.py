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
import time
from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import GAITS
from agents.gaits import SWEEPABLE as SWEEPABLE_GAITS
from agents.runs import load_run
from evaluation.plots import plt, save
from swimmer_env.core import DEFAULT_EPISODE_PERIODS, DEFAULT_STEPS_PER_PERIOD
from swimmer_env.metrics import SteadyMetrics, measure
from swimmer_env.parameter_table import BY_NAME, SWEEPABLE
from swimmer_env.params import SwimmerParams

GAIT_KEYS = ("frequency_ratio", "amplitude")
PARAM_KEYS = SWEEPABLE  # the parameter table's sweepable fields
UNITS = {
    **{name: BY_NAME[name].axis_label for name in SWEEPABLE},
    "frequency_ratio": "omega / omega_n",
    "amplitude": "psi / psi_max",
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


def _grid_points(grids: list[tuple[str, np.ndarray]], gait: str, hull: bool, model: str = "printed"):
    """Every grid point's parameters and gait parameters (frequency_ratio, amplitude)."""
    names = [g[0] for g in grids]
    if len(set(names)) != len(names):
        raise ValueError("each --grid name may appear once")
    if gait not in SWEEPABLE_GAITS and not Path(gait).is_dir():
        raise ValueError(f"--gait {gait!r}: expected one of {list(SWEEPABLE_GAITS)} or a run directory")
    for axis in sorted(set(names) & {"frequency_ratio", "amplitude"}):
        takes = [g for g in SWEEPABLE_GAITS if axis in GAITS[g].sweep_axes]
        if gait not in takes:
            raise ValueError(f"{axis} only applies to --gait {' or '.join(takes)}")
    points = [dict(zip(names, point, strict=True)) for point in itertools.product(*[g[1] for g in grids])]
    param_list, ratio, amplitude = [], np.ones(len(points)), np.ones(len(points))
    for k, point in enumerate(points):
        values = dict(point)
        ratio[k] = values.pop("frequency_ratio", 1.0)
        amplitude[k] = values.pop("amplitude", 1.0)
        try:
            param_list.append(SwimmerParams(hull=hull, model=model, **values))
        except ValueError as error:
            raise ValueError(f"grid point {point}: {error}") from None
    if not np.all((amplitude >= 0) & (amplitude <= 1)):
        raise ValueError("amplitude must be in [0, 1]")
    return points, param_list, ratio, amplitude


def _gait(gait: str, ratio: np.ndarray, amplitude: np.ndarray):
    if gait in SWEEPABLE_GAITS:
        axes = {"frequency_ratio": ratio, "amplitude": amplitude}
        return GAITS[gait].make(**{axis: axes[axis] for axis in GAITS[gait].sweep_axes})
    return load_run(gait)


def _rows(points: list[dict], params: list[SwimmerParams], metrics: SteadyMetrics) -> list[dict[str, Any]]:
    rows = []
    for k, point in enumerate(points):
        row = {name: float(v) for name, v in point.items()}
        m = metrics.row(k)
        row.update(
            {
                key: _clean(m[key])
                for key in (
                    "mean_speed",
                    "mean_speed_body_lengths_per_s",
                    "cost_of_transport",
                    "efficiency_eta",
                    "deformation_amplitude",
                )
            }
        )
        row["valid"] = bool(m["valid"])
        rows.append(row)
    return rows


def run_sweep(
    grids: list[tuple[str, np.ndarray]],
    gait: str,
    periods: int = DEFAULT_EPISODE_PERIODS,
    seed: int = 0,
    out: Path | None = None,
    hull: bool = True,
    model: str = "printed",
) -> dict[str, Any]:
    points, param_list, ratio, amplitude = _grid_points(grids, gait, hull, model)
    n = len(points)
    start = time.perf_counter()
    # the reference time unit's control rate for every point (their omega_n may differ)
    dt = 2 * np.pi / DEFAULT_STEPS_PER_PERIOD
    metrics = measure(
        _gait(gait, ratio, amplitude), param_list, [seed] * n, periods * DEFAULT_STEPS_PER_PERIOD, control_interval=dt
    )
    elapsed = time.perf_counter() - start
    rows = _rows(points, param_list, metrics)
    result = {
        "gait": gait,
        "hull": hull,
        "model": model,
        "grid": {name: [float(v) for v in values] for name, values in grids},
        "periods": periods,
        "points": n,
        "wall_clock_s": elapsed,
        "points_per_s": n / elapsed,
        "rows": rows,
    }
    if out is not None:
        _write(out, grids, rows, gait, result)
    return result


def _write(out: Path, grids, rows, gait: str, result: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "sweep.json").write_text(json.dumps(result, indent=2))
    with (out / "sweep.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    _plot(out, grids, rows, gait)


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
