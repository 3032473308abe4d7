"""``evaluate.py designs``: trained runs on a grid of vehicles against each vehicle's direct optimum.

The grid spans the first design-randomised run's ranges of exit_area x b0 (``points`` x ``points``; a
point outside the model's range of validity is reported as invalid and left out), plus ``off_grid``
vehicles drawn inside the ranges and, for robustness, the paper's vehicle with its stiffness and its drag
coefficient 20 % off nominal (fields no policy here observes). For every vehicle, in one batch each:
the direct optimum (``evaluation.designs.direct_optimum``: the better of the phased bang-bang grid and the
batched Fourier search), the cosine at omega_n, bang-bang, and every run's deterministic policy over its
evaluation seeds.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import BangBangPolicy, CosinePolicy
from agents.runs import load_run
from evaluation.compare.compute import _group_name
from evaluation.designs.direct_optimum import bang_bang_grid, fourier_optimum, speeds
from swimmer_env.design import DesignSpace
from swimmer_env.params import PARAM_NAMES, SwimmerParams

ROBUSTNESS = (("stiffness", 0.8), ("stiffness", 1.2), ("drag_coefficient", 0.8), ("drag_coefficient", 1.2))


@dataclass
class Design:
    kind: str  # "grid", "off-grid" or "robustness"
    values: dict[str, float]  # the fields that differ from the base vehicle
    params: SwimmerParams | None  # None: outside the model's range of validity
    results: dict[str, Any] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return ", ".join(f"{k}={v:.4g}" for k, v in self.values.items())


def _space(runs: list) -> DesignSpace:
    """The design space of the first run that randomises its design (its base vehicle and ranges)."""
    for run in runs:
        kwargs = run.env_kwargs
        if kwargs.get("design_ranges"):
            base = SwimmerParams(**{k: v for k, v in kwargs.items() if k in PARAM_NAMES})
            return DesignSpace(base, kwargs["design_ranges"])
    raise ValueError("evaluate.py designs: no run randomises its design (env.kwargs.design_ranges)")


def grid_designs(space: DesignSpace, points: int) -> list[Design]:
    """points x points over the first two randomised fields (the others at the base's values)."""
    if len(space.ranges) < 2:
        raise ValueError(f"evaluate.py designs: needs two randomised fields, the run has {list(space.fields)}")
    first, second = space.ranges[:2]
    designs = []
    for u in np.linspace(0.0, 1.0, points):
        for v in np.linspace(0.0, 1.0, points):
            values = {first.name: first.from_unit(u), second.name: second.from_unit(v)}
            try:
                params = space.params(values)
            except ValueError:
                params = None
            designs.append(Design("grid", values, params))
    return designs


def other_designs(space: DesignSpace, off_grid: int, seed: int = 2026) -> list[Design]:
    rng = np.random.default_rng(seed)
    designs = [Design("nominal", {}, space.base)]  # the paper's vehicle: the optimizer's check
    for _ in range(off_grid):
        params = space.draw(rng)
        designs.append(Design("off-grid", space.values(params), params))
    base = space.base
    for name, factor in ROBUSTNESS:  # the actuator's bound stays the nominal one
        values = {name: factor * getattr(base, name), "psi_max": base.psi_max}
        designs.append(Design("robustness", values, space.params(values)))
    return designs


def _run_speeds(run, designs: list[Design], seeds: list[int], periods: int) -> np.ndarray:
    """(designs, seeds) steady speeds of one run's deterministic policy, one batch."""
    vehicles = [d.params for d in designs for _ in seeds]
    return speeds(run, vehicles, periods, [s for _ in designs for s in seeds]).reshape(len(designs), len(seeds))


def measure_designs(
    designs: list[Design], groups: OrderedDict[str, list], seeds: list[int], periods: int, optimizer: dict[str, int]
) -> dict[str, Any]:
    """Fill every valid design's results: the direct optimum, the baselines and each group's runs."""
    valid = [d for d in designs if d.params is not None]
    vehicles = [d.params for d in valid]
    bang_bang, phase, centre = bang_bang_grid(vehicles, periods)
    fourier = fourier_optimum(vehicles, periods, **optimizer)
    cosine = speeds(CosinePolicy(), vehicles, periods)
    plain_bang_bang = speeds(BangBangPolicy(), vehicles, periods)
    by_group = {name: [_run_speeds(run, valid, seeds, periods) for run in runs] for name, runs in groups.items()}
    for i, design in enumerate(valid):
        optimum = float(np.nanmax([bang_bang[i], fourier.speed[i]]))
        design.results = {
            "optimum": optimum,
            "optimum_family": "fourier" if fourier.speed[i] >= bang_bang[i] else "phased_bangbang",
            "bang_bang_phased": {"speed": float(bang_bang[i]), "phase": float(phase[i]), "centre": float(centre[i])},
            "fourier": {"speed": float(fourier.speed[i]), "x": fourier.best[i].tolist()},
            "cosine": float(cosine[i]),
            "bang_bang": float(plain_bang_bang[i]),
            "runs": {
                name: {
                    "per_run": [float(np.mean(r[i])) for r in values],
                    "mean": float(np.mean([np.mean(r[i]) for r in values])),
                    "over_optimum": float(np.mean([np.mean(r[i]) for r in values]) / optimum),
                }
                for name, values in by_group.items()
            },
        }
    return {
        "fourier_generations": fourier.generations,
        "fourier_evaluations": fourier.evaluations,
        "optimizer_wall_clock_s": fourier.wall_clock_s,
    }


def group_runs(run_dirs: list[Path], model_file: str = "model.zip") -> OrderedDict[str, list]:
    groups: OrderedDict[str, list] = OrderedDict()
    for path in run_dirs:
        groups.setdefault(_group_name(Path(path)), []).append(load_run(path, model_file))
    return groups


def summary(designs: list[Design], kind: str, group: str) -> dict[str, float]:
    """Mean and worst run / optimum of one group over the valid designs of one kind (a design where the
    policy is not steady or leaves the valid range counts as 0)."""
    ratios = [d.results["runs"][group]["over_optimum"] for d in designs if d.kind == kind and d.params is not None]
    ratios = [r if math.isfinite(r) else 0.0 for r in ratios]
    if not ratios:
        return {"designs": 0, "mean": float("nan"), "worst": float("nan")}
    return {"designs": len(ratios), "mean": float(np.mean(ratios)), "worst": float(np.min(ratios))}
