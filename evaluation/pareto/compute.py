"""``evaluate.py pareto``, compute: the gait families of the front of speed against cost of transport
(faster and cheaper per distance is better), with eta beside each point: the cosine family, the phased
bang-bang family, the direct optimizer's weighted objective over a range of weights, and trained agents.
Each family is one entry of ``FAMILIES`` (its key names it in pareto.json; its label is for display)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import CosinePolicy
from agents.runs import load_run
from evaluation.optimize.compute import measure_gaits, optimize_fourier, sweep_bang_bang
from swimmer_env.core import DEFAULT_EPISODE_PERIODS
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle


@dataclass(frozen=True)
class Family:
    key: str  # pareto.json's key
    label: str  # tables and plots
    marker: str
    color: str
    direct: bool  # an open-loop gait family the direct optimum is taken over


FAMILIES: dict[str, Family] = {
    f.key: f
    for f in (
        Family("cosine", "cosine", "o", "C0", False),
        Family("phased_bangbang", "bang-bang (phased)", "s", "C2", True),
        Family("weighted_fourier", "direct optimizer", "D", "C3", True),
        Family("learned_ppo", "learned (PPO)", "^", "C1", False),
        Family("learned_sac", "learned (SAC)", "v", "C4", False),
    )
}
LEARNED = ("learned_ppo", "learned_sac")


def family_label(key: str) -> str:
    return FAMILIES[key].label if key in FAMILIES else key


def pareto_front(speed: np.ndarray, cost: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated points (maximize speed, minimize cost), sorted by speed.

    A point is dominated if another is at least as fast and at most as costly, and strictly better in
    one of the two. Points with a non-finite value are never on the front."""
    speed = np.asarray(speed, float)
    cost = np.asarray(cost, float)
    ok = np.flatnonzero(np.isfinite(speed) & np.isfinite(cost))
    front = []
    seen = set()
    for i in ok:
        dominated = np.any(
            (speed[ok] >= speed[i]) & (cost[ok] <= cost[i]) & ((speed[ok] > speed[i]) | (cost[ok] < cost[i]))
        )
        if not dominated and (speed[i], cost[i]) not in seen:  # identical gaits appear once
            seen.add((speed[i], cost[i]))
            front.append(i)
    front = np.array(front, dtype=int)
    return front[np.argsort(speed[front])] if front.size else front


def dominates_front(
    candidate: tuple[np.ndarray, np.ndarray], reference: tuple[np.ndarray, np.ndarray]
) -> tuple[bool, list[dict[str, float]]]:
    """For every reference point, is there a candidate point at least as fast with at most its cost?
    Returns (all covered, the uncovered reference points)."""
    cs, cc = (np.asarray(a, float) for a in candidate)
    missing = []
    for s, c in zip(*reference, strict=True):
        if not np.any((cs >= s) & (cc <= c)):
            missing.append({"mean_speed": float(s), "cost_of_transport": float(c)})
    return not missing, missing


def cosine_family(
    amplitudes: np.ndarray,
    ratios: np.ndarray,
    periods: int = DEFAULT_EPISODE_PERIODS,
    params: SwimmerParams | None = None,
) -> list[dict[str, float]]:
    params = params or SwimmerParams()
    A, R = np.meshgrid(amplitudes, ratios, indexing="ij")
    a, r = A.ravel(), R.ravel()
    means = measure_gaits(CosinePolicy(r, a), params, len(a), periods, 0)
    return [
        {
            "amplitude": float(a[i]),
            "frequency_ratio": float(r[i]),
            "mean_speed": float(means.mean_speed[i]),
            "cost_of_transport": float(means.cost_of_transport[i]),
            "efficiency_eta": float(means.efficiency_eta[i]),
        }
        for i in range(len(a))
    ]


def bang_bang_family(
    phases: int,
    centres: np.ndarray,
    amplitudes: np.ndarray,
    periods: int = DEFAULT_EPISODE_PERIODS,
    params: SwimmerParams | None = None,
) -> list[dict[str, float]]:
    grid = sweep_bang_bang(0.0, phases, centres, amplitudes, periods, params=params)
    m = grid["means"]
    return [
        {
            "phase": float(grid["phase"][i]),
            "centre": float(grid["centre"][i]),
            "amplitude": float(grid["amplitude"][i]),
            "mean_speed": float(m.mean_speed[i]),
            "cost_of_transport": float(m.cost_of_transport[i]),
            "efficiency_eta": float(m.efficiency_eta[i]),
        }
        for i in range(len(grid["phase"]))
        if m.valid[i]
    ]


def optimizer_family(
    weights: list[float],
    harmonics: int,
    restarts: int,
    maxiter: int,
    popsize: int,
    periods: int = DEFAULT_EPISODE_PERIODS,
    params: SwimmerParams | None = None,
) -> list[dict[str, Any]]:
    rows = []
    for w in weights:
        result = optimize_fourier(
            energy_cost_weight=w,
            harmonics=harmonics,
            restarts=restarts,
            maxiter=maxiter,
            popsize=popsize,
            periods=periods,
            params=params,
        )
        rows.append(
            {
                "energy_cost_weight": w,
                **result.means,
                "objective": result.objective,
                "x": result.best.tolist(),
                "restart_relative_spread": result.polish["restart_relative_spread"],
            }
        )
    return rows


def learned_family(
    run_dirs: list[Path], episodes: int = 3, periods: int = DEFAULT_EPISODE_PERIODS
) -> dict[str, list[dict[str, Any]]]:
    """Each run's steady metrics on its own vehicle (the mean over ``episodes`` seeds), grouped in one
    family per algorithm: ``learned_ppo``, ``learned_sac``."""
    families: dict[str, list[dict[str, Any]]] = {}
    for path in run_dirs:
        run = load_run(path)
        vehicle = Vehicle.from_env_kwargs(run.env_kwargs, periods)
        metrics, _ = vehicle.measure(run, list(range(1000, 1000 + episodes)), "window")
        families.setdefault(f"learned_{run.config.algo}", []).append(
            {
                "run": str(path),
                "reward": run.config.env.reward,
                "energy_cost_weight": run.config.env.kwargs.get("energy_cost_weight"),
                "mean_speed": float(np.mean(metrics.mean_speed)),
                "cost_of_transport": float(np.mean(metrics.cost_of_transport)),
                "efficiency_eta": float(np.mean(metrics.efficiency_eta)),
            }
        )
    return families
