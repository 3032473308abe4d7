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

from swimmer_env.params import SwimmerParams

from .batchrun import SteadyMeans, bang_bang_gait, run_gait_batch

RATIO_BOUNDS = (0.25, 2.5)
COEFFICIENT_BOUND = 3.0


def objective_values(means: SteadyMeans, weight: float) -> np.ndarray:
    value = means.mean_speed - weight * means.power_in_positive
    return np.where(means.valid, value, -np.inf)


def fourier_actions(z: np.ndarray, t: np.ndarray, omega_n: float) -> np.ndarray:
    """z (N, 2K+2) = [ratio, a0, a1..aK, b1..bK]; t (N,) -> psi / psi_max (N,)."""
    harmonics = (z.shape[1] - 2) // 2
    phase = z[:, 0] * omega_n * t
    value = z[:, 1].copy()
    for k in range(1, harmonics + 1):
        value += z[:, 1 + k] * np.cos(k * phase) + z[:, 1 + harmonics + k] * np.sin(k * phase)
    return np.clip(value, -1.0, 1.0)


def evaluate_fourier(z: np.ndarray, params: SwimmerParams, periods: int, seed: int) -> SteadyMeans:
    z = np.atleast_2d(z)
    return run_gait_batch(
        params, len(z), lambda batch, step: fourier_actions(z, batch.time, params.natural_frequency), periods, seed
    )


@dataclass
class FourierResult:
    best: np.ndarray
    objective: float
    means: dict[str, float]
    restarts: list[dict[str, Any]] = field(default_factory=list)
    polish: dict[str, Any] = field(default_factory=dict)
    evaluations: int = 0
    wall_clock_s: float = 0.0


def optimize_fourier(
    weight: float = 0.0,
    harmonics: int = 3,
    restarts: int = 3,
    maxiter: int = 60,
    popsize: int = 10,
    periods: int = 32,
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

    def batch_loss(population: np.ndarray) -> np.ndarray:  # (D, S) -> (S,)
        z = population.T
        count["n"] += len(z)
        values = objective_values(evaluate_fourier(z, params, periods, seed), weight)
        return -np.where(np.isfinite(values), values, -1e3)

    runs = []
    for r in range(restarts):
        # start the population from a cosine at omega_n (and random members): x0 is one member
        x0 = np.zeros(len(bounds))
        x0[0], x0[2] = 1.0, min(1.0, coefficient_bound)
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
    best_run = max(runs, key=lambda run: run["objective"])

    def scalar_loss(z: np.ndarray) -> float:
        z = np.clip(z, [b[0] for b in bounds], [b[1] for b in bounds])
        return float(batch_loss(z[:, None])[0])

    polished = minimize(
        scalar_loss,
        np.array(best_run["x"]),
        method="Nelder-Mead",
        options={"maxiter": polish_iterations, "xatol": 1e-4, "fatol": 1e-7},
    )
    best = np.clip(polished.x, [b[0] for b in bounds], [b[1] for b in bounds])
    means = evaluate_fourier(best, params, periods, seed)
    summary = _means_dict(means, 0)
    objectives = np.array([run["objective"] for run in runs])
    return FourierResult(
        best=best,
        objective=float(objective_values(means, weight)[0]),
        means=summary,
        restarts=runs,
        polish={
            "before": best_run["objective"],
            "after": float(-polished.fun),
            "iterations": int(polished.nit),
            "restart_spread": float(objectives.max() - objectives.min()),
            "restart_relative_spread": float((objectives.max() - objectives.min()) / max(abs(objectives.max()), 1e-12)),
        },
        evaluations=count["n"],
        wall_clock_s=time.perf_counter() - start,
    )


def _means_dict(means: SteadyMeans, i: int) -> dict[str, float]:
    return {
        "mean_speed": float(means.mean_speed[i]),
        "cost_of_transport": float(means.cost_of_transport[i]),
        "efficiency_eta": float(means.efficiency_eta[i]),
        "mean_positive_power_in": float(means.power_in_positive[i]),
        "deformation_amplitude": float(means.deformation_amplitude[i]),
    }


def sweep_bang_bang(
    weight: float = 0.0,
    phases: int = 72,
    centres: np.ndarray | None = None,
    amplitudes: np.ndarray | None = None,
    periods: int = 32,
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
    means = run_gait_batch(params, len(phase), bang_bang_gait(amplitude, phase, centre), periods, seed)
    values = objective_values(means, weight)
    best = int(np.nanargmax(np.where(np.isfinite(values), values, -np.inf)))
    return {
        "weight": weight,
        "phase": phase,
        "centre": centre,
        "amplitude": amplitude,
        "means": means,
        "objective": values,
        "best_index": best,
        "best": {
            "phase": float(phase[best]),
            "centre": float(centre[best]),
            "amplitude": float(amplitude[best]),
            "objective": float(values[best]),
            **_means_dict(means, best),
        },
        "phase_resolution": float(2 * math.pi / phases),
        "wall_clock_s": time.perf_counter() - start,
    }
