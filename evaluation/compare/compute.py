"""``evaluate.py compare``: learned policies against the baselines, on the same vehicle, seeds and episode
length, all through the batched runner and the one metrics function.

Every learned run is measured on the vehicle it was trained on (its env kwargs), and the baselines are
run on that vehicle too; runs trained on different vehicles get one table each.
"""

from __future__ import annotations

import json
import re
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import CosinePolicy
from agents.gaits import GAITS
from agents.runs import load_run
from evaluation.compare.page import plot_compare
from swimmer_env.metrics import SteadyMetrics
from swimmer_env.models import get_model
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import Run
from swimmer_env.vehicle import EPISODE_PERIODS, Vehicle

SWEEP_RATIOS = tuple(np.round(np.arange(0.5, 2.0001, 0.1), 2))
METRIC_LABELS = OrderedDict(
    [
        ("mean_speed", "mean u"),
        ("mean_speed_body_lengths_per_s", "mean speed [L/s]"),
        ("efficiency_eta", "eta"),
        ("cost_of_transport", "COT"),
        ("mean_power_in", "mean P_in"),
        ("distance", "distance [L]"),
        ("deformation_amplitude", "amplitude of b"),
        ("dominant_frequency_ratio", "f / f_n"),
    ]
)


@dataclass
class PolicyResult:
    name: str
    kind: str  # "baseline" or "learned"
    per_model: list[SteadyMetrics]  # one per model, arrays over the episodes
    example: Run  # the first model's run (swimmer 0 is the first seed)
    details: dict[str, Any] = field(default_factory=dict)

    def model_means(self, key: str) -> np.ndarray:
        values = [np.asarray(getattr(m, key), dtype=float) for m in self.per_model]
        return np.array([np.mean(v) if np.all(np.isfinite(v)) else float("nan") for v in values])

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "kind": self.kind, "n_models": len(self.per_model), **self.details}
        for key in METRIC_LABELS:
            values = self.model_means(key)
            out[key] = float(np.mean(values))
            out[f"{key}_std_across_seeds"] = float(np.std(values)) if len(values) > 1 else 0.0
            out[f"{key}_per_seed"] = [float(v) for v in values]
        return out


def _group_name(path: Path) -> str:
    return path.parent.name if re.fullmatch(r"seed\d+", path.name) else path.name


def cosine_sweep(vehicle: Vehicle, seed: int) -> tuple[float, list[dict[str, float]]]:
    """The full-amplitude cosine at every ratio of SWEEP_RATIOS (one seed, one batch); the fastest ratio."""
    ratios = np.array(SWEEP_RATIOS)
    metrics, _ = vehicle.measure(CosinePolicy(ratios), [seed] * len(ratios), record="window")
    rows = [
        {"frequency_ratio": float(r), "mean_speed": float(s), "cost_of_transport": float(c)}
        for r, s, c in zip(ratios, metrics.mean_speed, metrics.cost_of_transport, strict=True)
    ]
    best = max(rows, key=lambda r: r["mean_speed"])
    return best["frequency_ratio"], rows


def baselines(vehicle: Vehicle, seeds: list[int]) -> tuple[list[PolicyResult], list[dict[str, float]]]:
    ratio, sweep = cosine_sweep(vehicle, seeds[0])
    cosine, bangbang, held, zero = (GAITS[name] for name in ("cosine", "bangbang", "held", "zero"))
    gaits = [
        (cosine.label, cosine.make(frequency_ratio=1.0), {"frequency_ratio": 1.0}),
        (f"best cosine (ratio {ratio:.1f})", cosine.make(frequency_ratio=ratio), {"frequency_ratio": ratio}),
        (bangbang.label, bangbang.make(), {}),
        (held.label, held.make(level=1.0), {"level": 1.0}),
        (zero.label, zero.make(), {}),
    ]
    results = []
    for name, gait, details in gaits:
        metrics, run = vehicle.measure(gait, seeds)
        results.append(PolicyResult(name, "baseline", [metrics], run, details))
    return results, sweep


def learned(name: str, runs: list, seeds: list[int], vehicle: Vehicle) -> PolicyResult:
    per_model, example = [], None
    for run in runs:
        metrics, recorded = vehicle.measure(run, seeds)
        per_model.append(metrics)
        example = example or recorded
    algos = sorted({r.config.algo.upper() for r in runs})
    details = {
        "algo": "/".join(algos),
        "reward": runs[0].config.env.reward,
        "runs": [str(r.path) for r in runs],
    }
    return PolicyResult(f"{name} ({details['algo']})", "learned", per_model, example, details)


def _groups_by_vehicle(
    run_dirs: list[Path], model_file: str, periods: int | None = None
) -> OrderedDict[Vehicle, OrderedDict[str, list]]:
    """Runs grouped by the vehicle they were trained on, each measured over ``periods`` natural periods
    (None: its env id's registered episode, 32 for v0 and 64 for v1)."""
    by_vehicle: OrderedDict[Vehicle, OrderedDict[str, list]] = OrderedDict()
    for path in run_dirs:
        run = load_run(path, model_file)
        vehicle = Vehicle.from_env_kwargs(run.env_kwargs, periods or run.episode_periods)
        groups = by_vehicle.setdefault(vehicle, OrderedDict())
        name = _group_name(Path(path))
        if name in groups and Vehicle.from_env_kwargs(groups[name][0].env_kwargs) != vehicle:
            raise ValueError(f"{path}: trained on another vehicle than the other runs of {name!r}")
        groups.setdefault(name, []).append(run)
    return by_vehicle


@dataclass
class Section:
    """One vehicle's table: its baselines and the runs trained on it."""

    vehicle: Vehicle
    results: list[PolicyResult]
    cosine_sweep: list[dict[str, float]]
    summaries: list[dict[str, Any]]

    def report(self) -> dict[str, Any]:
        return {"vehicle": self.vehicle.label(), "cosine_sweep": self.cosine_sweep, "policies": self.summaries}


def _section(vehicle: Vehicle, groups: OrderedDict[str, list], seeds: list[int]) -> Section:
    results, sweep = baselines(vehicle, seeds)
    results += [learned(name, runs, seeds, vehicle) for name, runs in groups.items()]
    summaries = [r.summary() for r in results]
    cosine_speed, cosine_cot = summaries[0]["mean_speed"], summaries[0]["cost_of_transport"]
    for s in summaries:
        s["vehicle"] = vehicle.label()
        s["speed_over_cosine"] = s["mean_speed"] / cosine_speed
        s["cot_over_cosine"] = s["cost_of_transport"] / cosine_cot if np.isfinite(s["cost_of_transport"]) else None
    return Section(vehicle, results, sweep, summaries)


def run_compare(
    run_dirs: list[Path],
    episodes: int,
    out: Path,
    first_seed: int = 1000,
    model_file: str = "model.zip",
    periods: int | None = None,
) -> int:
    """``periods``: natural periods per episode (None: each run's env id's registered episode)."""
    out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(first_seed, first_seed + episodes))
    default = OrderedDict([(Vehicle(SwimmerParams(), periods=periods or EPISODE_PERIODS), OrderedDict())])
    by_vehicle = _groups_by_vehicle(run_dirs, model_file, periods) or default
    sections = [_section(vehicle, groups, seeds) for vehicle, groups in by_vehicle.items()]
    report = {
        "seeds": seeds,
        "episode_periods": [s.vehicle.periods for s in sections],
        "steady_window": "whole natural periods of the second half of each episode (swimmer_env.metrics)",
        "vehicles": [s.report() for s in sections],
        "policies": [p for s in sections for p in s.summaries],
    }
    (out / "compare.json").write_text(json.dumps(report, indent=2, default=_json_default))
    table = "\n\n".join(
        (f"### {_heading(s.vehicle)}\n\n" if len(sections) > 1 else "") + markdown_table(s.summaries) for s in sections
    )
    (out / "compare.md").write_text(table + "\n")
    print(table)
    for i, s in enumerate(sections):
        plot_compare(out if len(sections) == 1 else out / f"vehicle{i}", s.vehicle.params, s.results, s.summaries)
    print(f"wrote {out}/compare.md, compare.json and plots")
    return 0


def _heading(vehicle: Vehicle) -> str:
    """A section's vehicle, its physics model and what its eta means there."""
    model = get_model(vehicle.params.model)
    eta = "eta <= 1" if model.energy_consistent else "eta can exceed 1: the printed equations create energy"
    return f"{vehicle.label()}: {model.label} model, {vehicle.periods}-period episodes ({eta})"


def _json_default(value):
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return str(value)


def _cell(value: float, spread: float, n_models: int) -> str:
    if not np.isfinite(value):
        return "-"
    return f"{value:.4g} ± {spread:.2g}" if n_models > 1 else f"{value:.4g}"


def markdown_table(summaries: list[dict[str, Any]]) -> str:
    header = ["policy", "seeds", *METRIC_LABELS.values(), "speed / cosine", "COT / cosine"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for s in summaries:
        cells = [s["name"], str(s["n_models"])]
        cells += [_cell(s[key], s[f"{key}_std_across_seeds"], s["n_models"]) for key in METRIC_LABELS]
        cells.append(f"{s['speed_over_cosine']:.3f}")
        ratio = s["cot_over_cosine"]
        cells.append("-" if ratio is None or not np.isfinite(ratio) else f"{ratio:.3f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
