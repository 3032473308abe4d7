"""``evaluate.py optimize``: direct optimization of the excitation under |psi| <= psi_max, independent of
RL, on the batched integrator, with the environment's control rate (zero-order hold at 16 steps per
natural period), start (seeded rest) and steady window (whole periods of the second half of 32).

Families:
* ``fourier``: open-loop periodic psi / psi_max = clip(a0 + sum_k a_k cos(k w t) + b_k sin(k w t), -1, 1)
  with K harmonics and the frequency w = ratio omega_n itself a decision variable (coefficients up to
  +-3 let the clip make square-ish waves). Solved with scipy's differential evolution, whose whole
  population is evaluated as one batch of swimmers, from several seeds (restarts), then polished with
  Nelder-Mead; the restarts' agreement is the convergence evidence.
* ``bangbang``: feedback psi = psi_max sign(sin(theta + phase)), theta the angle of (b - b0 - centre,
  bdot / omega_n), swept on a fine grid of phase x centre in one batch; the grid spacing is the evidence.

Objectives: ``speed`` (mean u) or ``weighted`` (mean u - w mean (psi bdot)^+), as the env's rewards.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import differential_evolution, minimize

from agents.baselines import BangBangPolicy, FourierGait, PiecewiseGait
from swimmer_env.core import DEFAULT_EPISODE_PERIODS, DEFAULT_STEPS_PER_PERIOD, efficiency_reward
from swimmer_env.metrics import SteadyMetrics, measure
from swimmer_env.params import SwimmerParams

RATIO_BOUNDS = (0.25, 2.5)
COEFFICIENT_BOUND = 3.0


def objective_values(metrics: SteadyMetrics, energy_cost_weight: float) -> np.ndarray:
    value = efficiency_reward(metrics.mean_speed, metrics.mean_power_in_positive, energy_cost_weight)
    return np.where(metrics.valid, value, -np.inf)


def measure_gaits(gait, params: SwimmerParams, n: int, periods: int, seed: int) -> SteadyMetrics:
    """n swimmers from the env's seeded rest state ``reset(seed=seed)``, the env's control rate, for
    ``periods`` natural periods, measured over the steady window."""
    return measure(gait, params, [seed] * n, periods * DEFAULT_STEPS_PER_PERIOD)


def population_loss(gait_class, energy_cost_weight: float, params: SwimmerParams, periods: int, seed: int, count=None):
    """The loss differential evolution minimizes: a (D, S) population of gait rows -> (S,) negated
    objectives, every member a swimmer of one batch (a gait that left the valid range scores -1e3)."""

    def batch_loss(population: np.ndarray) -> np.ndarray:
        z = population.T
        if count is not None:
            count["n"] += len(z)
        values = objective_values(measure_gaits(gait_class(z), params, len(z), periods, seed), energy_cost_weight)
        return -np.where(np.isfinite(values), values, -1e3)

    return batch_loss


def evaluate_fourier(z: np.ndarray, params: SwimmerParams, periods: int, seed: int) -> SteadyMetrics:
    z = np.atleast_2d(z)
    return measure_gaits(FourierGait(z), params, len(z), periods, seed)


@dataclass
class FourierResult:
    best: np.ndarray
    objective: float
    means: dict[str, float]
    restarts: list[dict[str, Any]] = field(default_factory=list)
    polish: dict[str, Any] = field(default_factory=dict)
    evaluations: int = 0
    wall_clock_s: float = 0.0


def _restarts(
    batch_loss,
    bounds,
    restarts: int,
    maxiter: int,
    popsize: int,
    seed: int,
    x0: np.ndarray,
    seeded: np.ndarray | None = None,
):
    """Differential evolution from several seeds, each population evaluated as one batch of swimmers and
    started from ``x0`` (a gait like the cosine at omega_n) among random members; ``seeded`` rows (known
    gaits, such as square waves) replace the first random members."""
    runs = []
    for r in range(restarts):
        init = "latinhypercube"
        if seeded is not None:
            rng = np.random.default_rng(seed + 1000 * (r + 1))
            low, high = np.array(bounds).T
            init = rng.uniform(low, high, size=(popsize * len(bounds), len(bounds)))
            init[: len(seeded)] = seeded[: len(init)]
        result = differential_evolution(
            batch_loss,
            bounds,
            vectorized=True,
            updating="deferred",
            maxiter=maxiter,
            popsize=popsize,
            seed=seed + 1000 * (r + 1),
            polish=False,
            x0=x0,
            init=init,
            tol=1e-4,
        )
        runs.append(
            {
                "restart": r,
                "objective": float(-result.fun),
                "x": result.x.tolist(),
                "generations": int(result.nit),
                "converged": bool(result.success),
            }
        )
    return runs


def _polish(batch_loss, bounds, x: list[float], iterations: int):
    low, high = [b[0] for b in bounds], [b[1] for b in bounds]

    def scalar_loss(z: np.ndarray) -> float:
        return float(batch_loss(np.clip(z, low, high)[:, None])[0])

    polished = minimize(
        scalar_loss, np.array(x), method="Nelder-Mead", options={"maxiter": iterations, "xatol": 1e-4, "fatol": 1e-7}
    )
    return np.clip(polished.x, low, high), polished


def optimize_fourier(
    energy_cost_weight: float = 0.0,
    harmonics: int = 3,
    restarts: int = 3,
    maxiter: int = 60,
    popsize: int = 10,
    periods: int = DEFAULT_EPISODE_PERIODS,
    seed: int = 0,
    params: SwimmerParams | None = None,
    polish_iterations: int = 300,
    coefficient_bound: float = COEFFICIENT_BOUND,
    ratio_bounds: tuple[float, float] = RATIO_BOUNDS,
) -> FourierResult:
    params = params or SwimmerParams()
    bounds = [ratio_bounds] + [(-coefficient_bound, coefficient_bound)] * (2 * harmonics + 1)
    count = {"n": 0}
    start = time.perf_counter()

    batch_loss = population_loss(FourierGait, energy_cost_weight, params, periods, seed, count)

    x0 = np.zeros(len(bounds))
    x0[0], x0[2] = 1.0, min(1.0, coefficient_bound)  # the cosine at omega_n
    runs = _restarts(batch_loss, bounds, restarts, maxiter, popsize, seed, x0)
    best_run = max(runs, key=lambda run: run["objective"])
    best, polished = _polish(batch_loss, bounds, best_run["x"], polish_iterations)
    metrics = evaluate_fourier(best, params, periods, seed)
    objectives = np.array([run["objective"] for run in runs])
    spread = float(objectives.max() - objectives.min())
    return FourierResult(
        best=best,
        objective=float(objective_values(metrics, energy_cost_weight)[0]),
        means=_means_dict(metrics, 0),
        restarts=runs,
        polish={
            "before": best_run["objective"],
            "after": float(-polished.fun),
            "iterations": int(polished.nit),
            "restart_spread": spread,
            "restart_relative_spread": float(spread / max(abs(objectives.max()), 1e-12)),
        },
        evaluations=count["n"],
        wall_clock_s=time.perf_counter() - start,
    )


def _means_dict(metrics: SteadyMetrics, i: int) -> dict[str, float]:
    row = metrics.row(i)
    keys = ("mean_speed", "cost_of_transport", "efficiency_eta", "mean_power_in_positive", "deformation_amplitude")
    return {key: float(row[key]) for key in keys}


def sweep_bang_bang(
    energy_cost_weight: float = 0.0,
    phases: int = 72,
    centres: np.ndarray | None = None,
    amplitudes: np.ndarray | None = None,
    periods: int = DEFAULT_EPISODE_PERIODS,
    seed: int = 0,
    params: SwimmerParams | None = None,
) -> dict[str, Any]:
    """Grid over phase x centre (x amplitude) in one batch; returns the grid and its best point."""
    params = params or SwimmerParams()
    phase_grid = np.linspace(-math.pi, math.pi, phases, endpoint=False)
    centre_grid = np.array([0.0]) if centres is None else np.asarray(centres, float)
    amplitude_grid = np.array([1.0]) if amplitudes is None else np.asarray(amplitudes, float)
    P, C, A = np.meshgrid(phase_grid, centre_grid, amplitude_grid, indexing="ij")
    phase, centre, amplitude = P.ravel(), C.ravel(), A.ravel()
    start = time.perf_counter()
    metrics = measure_gaits(BangBangPolicy(amplitude, phase, centre), params, len(phase), periods, seed)
    values = objective_values(metrics, energy_cost_weight)
    best = int(np.nanargmax(np.where(np.isfinite(values), values, -np.inf)))
    return {
        "energy_cost_weight": energy_cost_weight,
        "phase": phase,
        "centre": centre,
        "amplitude": amplitude,
        "means": metrics,
        "objective": values,
        "best_index": best,
        "best": {
            "phase": float(phase[best]),
            "centre": float(centre[best]),
            "amplitude": float(amplitude[best]),
            "objective": float(values[best]),
            **_means_dict(metrics, best),
        },
        "phase_resolution": float(2 * math.pi / phases),
        "wall_clock_s": time.perf_counter() - start,
    }


def optimize_piecewise(
    energy_cost_weight: float = 0.0,
    segments: int = 12,
    restarts: int = 2,
    maxiter: int = 40,
    popsize: int = 8,
    periods: int = DEFAULT_EPISODE_PERIODS,
    seed: int = 0,
    params: SwimmerParams | None = None,
) -> dict[str, Any]:
    """The open-loop piecewise-constant family (K levels over a period of free length), by batched
    differential evolution from a square wave at omega_n; no polish (the objective is flat within a
    control step's hold)."""
    params = params or SwimmerParams()
    bounds = [RATIO_BOUNDS] + [(-1.0, 1.0)] * segments
    start = time.perf_counter()

    batch_loss = population_loss(PiecewiseGait, energy_cost_weight, params, periods, seed)

    x0 = np.concatenate([[1.0], np.where(np.arange(segments) < segments // 2, 1.0, -1.0)])
    # square waves over a grid of frequencies and duty cycles seed the population (random 12-level
    # gaits are poor, and DE alone did not find the square waves from them in 40 generations)
    squares = [
        np.concatenate([[ratio], np.where(np.arange(segments) < duty, 1.0, -1.0)])
        for ratio in np.linspace(0.6, 2.0, 8)
        for duty in range(2, segments - 1, 2)
    ]
    runs = _restarts(batch_loss, bounds, restarts, maxiter, popsize, seed, x0, np.array(squares))
    best = max(runs, key=lambda run: run["objective"])
    metrics = measure_gaits(PiecewiseGait(best["x"]), params, 1, periods, seed)
    return {
        "segments": segments,
        "best_x": best["x"],
        "frequency_ratio": best["x"][0],
        "objective": best["objective"],
        **_means_dict(metrics, 0),
        "restarts": runs,
        "wall_clock_s": time.perf_counter() - start,
    }
