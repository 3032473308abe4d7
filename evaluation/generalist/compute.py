"""``evaluate.py generalist``: trained runs on a grid of vehicles against each vehicle's direct optimum.

The grid spans the first design-randomised run's ranges of exit_area x b0 (``points`` x ``points``; a
point outside the model's range of validity is reported as invalid and left out), plus ``off_grid``
vehicles drawn inside the ranges and, for robustness, the paper's vehicle with its stiffness and its drag
coefficient 20 % off nominal (fields no policy here observes). For every vehicle, in one batch each:
the direct optimum (below: the better of the phased bang-bang grid and the
batched Fourier search), the cosine at omega_n, bang-bang, and every run's deterministic policy over its
evaluation seeds.

The direct optimum of many vehicles at once: for each design, the best speed of the phased bang-bang grid
and of an open-loop Fourier gait found by differential evolution, with every design's whole population
in one batch of swimmers (one ``runner.run_gait`` call per generation, each swimmer with its own vehicle).

The differential evolution is scipy's classic rand/1/bin (F = 0.7, CR = 0.9, greedy selection) written
for a stack of independent populations, one per design, started from the cosine at omega_n, square waves
and Latin-hypercube members; ``evaluate.py generalist`` reports how close it comes, on the paper's vehicle,
to the committed single-vehicle optimum (``docs/optimality/optimize_speed``).
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import qmc

from agents.baselines import BangBangPolicy, CosinePolicy, FourierGait
from agents.runs import load_run
from evaluation.compare.compute import _group_name
from evaluation.optimize.compute import COEFFICIENT_BOUND, RATIO_BOUNDS
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.design import DesignSpace
from swimmer_env.metrics import measure
from swimmer_env.params import PARAM_NAMES, SwimmerParams

MUTATION, CROSSOVER = 0.7, 0.9


# every design is driven at the nominal vehicle's control rate (a randomised stiffness moves omega_n, not
# the controller's clock): 16 steps per nominal natural period of 2 pi
CONTROL_INTERVAL = 2.0 * math.pi / DEFAULT_STEPS_PER_PERIOD


def speeds(gait, designs: list[SwimmerParams], periods: int, seeds=0) -> np.ndarray:
    """Steady mean speed of gait row i on designs[i] (NaN when it left the valid range or is not steady),
    every swimmer from the env's seeded rest start (``seeds``: one for all, or one per swimmer)."""
    seeds = [seeds] * len(designs) if isinstance(seeds, int) else list(seeds)
    metrics = measure(
        gait,
        designs,
        seeds,
        periods * DEFAULT_STEPS_PER_PERIOD,
        control_interval=CONTROL_INTERVAL,
        period_steps=DEFAULT_STEPS_PER_PERIOD,
    )
    return np.where(metrics.steady, metrics.mean_speed, np.nan)


def bang_bang_grid(designs: list[SwimmerParams], periods: int, phases: int = 36, centres=(0.0, 0.02, 0.04)):
    """(best speed, phase, centre) per design over phase x centre of the phased bang-bang, one batch."""
    phase = np.linspace(-math.pi, math.pi, phases, endpoint=False)
    grid_phase, grid_centre = (a.ravel() for a in np.meshgrid(phase, np.asarray(centres, float), indexing="ij"))
    g = len(grid_phase)
    gait = BangBangPolicy(1.0, np.tile(grid_phase, len(designs)), np.tile(grid_centre, len(designs)))
    values = speeds(gait, [d for d in designs for _ in range(g)], periods).reshape(len(designs), g)
    best = np.nanargmax(np.where(np.isfinite(values), values, -np.inf), axis=1)
    rows = np.arange(len(designs))
    return values[rows, best], grid_phase[best], grid_centre[best]


def _initial(designs: int, size: int, harmonics: int, rng: np.random.Generator) -> np.ndarray:
    low, high = _bounds(harmonics)
    population = qmc.scale(qmc.LatinHypercube(d=len(low), seed=rng).random(designs * size), low, high)
    population = population.reshape(designs, size, len(low))
    cosine = np.zeros(len(low))
    cosine[0], cosine[2] = 1.0, 1.0
    population[:, 0] = cosine
    for j, ratio in enumerate((1.2, 1.45), start=1):  # square-ish waves near the fast frequencies
        square = np.zeros(len(low))
        square[0], square[2] = ratio, COEFFICIENT_BOUND
        population[:, j] = square
    return population


def _bounds(harmonics: int) -> tuple[np.ndarray, np.ndarray]:
    low = np.array([RATIO_BOUNDS[0]] + [-COEFFICIENT_BOUND] * (2 * harmonics + 1))
    high = np.array([RATIO_BOUNDS[1]] + [COEFFICIENT_BOUND] * (2 * harmonics + 1))
    return low, high


def _trials(population: np.ndarray, rng: np.random.Generator, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    designs, size, dims = population.shape
    picks = np.stack([np.stack([rng.choice(size, 3, replace=False) for _ in range(size)]) for _ in range(designs)])
    d = np.arange(designs)[:, None]
    a, b, c = (population[d, picks[..., k]] for k in range(3))
    mutant = np.clip(a + MUTATION * (b - c), low, high)
    cross = rng.uniform(size=(designs, size, dims)) < CROSSOVER
    cross[d, np.arange(size)[None, :], rng.integers(dims, size=(designs, size))] = True  # at least one gene
    return np.where(cross, mutant, population)


@dataclass
class FourierOptimum:
    speed: np.ndarray  # (designs,)
    best: np.ndarray  # (designs, 2K + 2) the best Fourier row of each design
    generations: int
    evaluations: int
    wall_clock_s: float


def fourier_optimum(
    designs: list[SwimmerParams],
    periods: int,
    harmonics: int = 3,
    size: int = 24,
    generations: int = 40,
    seed: int = 0,
) -> FourierOptimum:
    """Differential evolution of an open-loop Fourier gait for every design at once."""
    start, rng = time.perf_counter(), np.random.default_rng(seed)
    low, high = _bounds(harmonics)
    population = _initial(len(designs), size, harmonics, rng)
    stacked = [d for d in designs for _ in range(size)]

    def score(rows: np.ndarray) -> np.ndarray:
        values = speeds(FourierGait(rows.reshape(-1, rows.shape[-1])), stacked, periods).reshape(len(designs), size)
        return np.where(np.isfinite(values), values, -1e3)

    fitness = score(population)
    for _ in range(generations):
        trials = _trials(population, rng, low, high)
        trial_fitness = score(trials)
        better = trial_fitness > fitness
        population[better], fitness[better] = trials[better], trial_fitness[better]
    best = np.argmax(fitness, axis=1)
    rows = np.arange(len(designs))
    speed = np.where(fitness[rows, best] > -1e3, fitness[rows, best], np.nan)
    evaluations = (generations + 1) * len(stacked)
    return FourierOptimum(speed, population[rows, best], generations, evaluations, time.perf_counter() - start)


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
    raise ValueError("evaluate.py generalist: no run randomises its design (env.kwargs.design_ranges)")


def grid_designs(space: DesignSpace, points: int) -> list[Design]:
    """points x points over the first two randomised fields (the others at the base's values)."""
    if len(space.ranges) < 2:
        raise ValueError(f"evaluate.py generalist: needs two randomised fields, the run has {list(space.fields)}")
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
