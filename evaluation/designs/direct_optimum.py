"""The direct optimum of many vehicles at once: for each design, the best speed of the phased bang-bang grid
and of an open-loop Fourier gait found by differential evolution, with every design's whole population
in one batch of swimmers (one ``runner.run_gait`` call per generation, each swimmer with its own vehicle).

The differential evolution is scipy's classic rand/1/bin (F = 0.7, CR = 0.9, greedy selection) written
for a stack of independent populations, one per design, started from the cosine at omega_n, square waves
and Latin-hypercube members; ``evaluate.py designs`` reports how close it comes, on the paper's vehicle,
to the committed single-vehicle optimum (``docs/optimality/optimize_speed``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from agents.baselines import BangBangPolicy, FourierGait
from evaluation.optimize.compute import COEFFICIENT_BOUND, RATIO_BOUNDS
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.metrics import measure
from swimmer_env.params import SwimmerParams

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
