"""``evaluate.py optimize``: the direct (open-loop) optimum of the excitation per gait family, its report and
figures."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import DIRECT_FAMILIES, GAITS
from evaluation.arguments import model_argument, periods_argument
from evaluation.optimize.compute import optimize_fourier, optimize_piecewise, sweep_bang_bang
from evaluation.plots import plt, save
from swimmer_env.core import DEFAULT_EPISODE_PERIODS, DEFAULT_STEPS_PER_PERIOD
from swimmer_env.models import get_model
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait
from swimmer_env.vehicle import Vehicle


def _gait_trace(
    family: str, parameters: dict[str, Any], params: SwimmerParams, periods: int = DEFAULT_EPISODE_PERIODS
) -> dict[str, np.ndarray]:
    """psi / psi_max and b over the run of one family's best gait (a key of the gait registry)."""
    gait = GAITS[family].make(**parameters)
    run = run_gait(gait, params, 0, periods * DEFAULT_STEPS_PER_PERIOD, record="all")
    return {key: run[key][:, 0] / (params.psi_max if key == "psi" else 1.0) for key in ("t", "psi", "b")}


def _bang_bang_section(
    args, energy_cost_weight: float, params: SwimmerParams
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    grid = sweep_bang_bang(
        energy_cost_weight, args.phases, centres=np.linspace(0.0, 0.1, 11), periods=args.periods, params=params
    )
    print(f"bang-bang with phase: best {grid['best']} (phase grid {grid['phase_resolution']:.3f} rad)")
    report = {
        "best": grid["best"],
        "phase_resolution": grid["phase_resolution"],
        "grid_points": len(grid["phase"]),
        "wall_clock_s": grid["wall_clock_s"],
    }
    best = {k: grid["best"][k] for k in GAITS["phased_bangbang"].parameters}
    return report, _gait_trace("phased_bangbang", best, params, args.periods)


def _piecewise_section(
    args, energy_cost_weight: float, params: SwimmerParams
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    restarts, maxiter = max(1, args.restarts // 2), max(1, args.maxiter // 2)
    report = optimize_piecewise(
        energy_cost_weight, restarts=restarts, maxiter=maxiter, periods=args.periods, params=params
    )
    print(f"open-loop piecewise-constant (K={report['segments']}): mean u {report['mean_speed']:.5f}")
    return report, _gait_trace("piecewise", {"z": report["best_x"]}, params, args.periods)


def _fourier_section(
    args, energy_cost_weight: float, params: SwimmerParams
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    result = optimize_fourier(
        energy_cost_weight,
        args.harmonics,
        args.restarts,
        args.maxiter,
        args.popsize,
        periods=args.periods,
        params=params,
    )
    restarts = [round(r["objective"], 5) for r in result.restarts]
    print(
        f"open-loop Fourier (K={args.harmonics}): objective {result.objective:.5f}, {result.means}, restarts {restarts}"
    )
    report = {
        "harmonics": args.harmonics,
        "best_x": result.best.tolist(),
        "frequency_ratio": float(result.best[0]),
        "objective": result.objective,
        **result.means,
        "restarts": result.restarts,
        "polish": result.polish,
        "evaluations": result.evaluations,
        "wall_clock_s": result.wall_clock_s,
    }
    return report, _gait_trace("fourier", {"z": result.best.tolist()}, params, args.periods)


def _plot_best_gaits(
    path: Path, traces: dict[str, dict[str, np.ndarray]], objective: str, params: SwimmerParams
) -> None:
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for name, trace in traces.items():
        last = slice(len(trace["t"]) - 32, None)
        periods = (trace["t"][last] - trace["t"][last][0]) / (2 * np.pi)
        axes[0].step(periods, trace["psi"][last], where="post", label=GAITS[name].label)
        axes[1].plot(periods, trace["b"][last], label=GAITS[name].label)
    axes[0].set(ylabel="psi / psi_max", title=f"Best gaits, objective '{objective}' (last two natural periods)")
    axes[1].set(xlabel="time [natural periods]", ylabel="b = B / L")
    axes[1].axhline(params.b0, color="k", ls=":", lw=0.8)
    axes[0].legend(fontsize=8)
    save(fig, path)


SECTIONS = {"phased_bangbang": _bang_bang_section, "piecewise": _piecewise_section, "fourier": _fourier_section}
assert set(SECTIONS) == set(DIRECT_FAMILIES)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--family", choices=[*DIRECT_FAMILIES, "all"], default="all", help="a direct gait family")
    parser.add_argument(
        "--objective",
        choices=["speed", "weighted"],
        default="speed",
        help="steady speed, or speed minus the weighted energy term",
    )
    parser.add_argument(
        "--energy-cost-weight", type=float, default=None, help="energy_cost_weight of 'weighted' (default: the model's)"
    )
    parser.add_argument("--harmonics", type=int, default=3, help="Fourier harmonics of the open-loop family")
    parser.add_argument("--restarts", type=int, default=3, help="differential-evolution restarts")
    parser.add_argument("--maxiter", type=int, default=60, help="differential-evolution generations per restart")
    parser.add_argument(
        "--popsize", type=int, default=10, help="differential-evolution population size (per parameter)"
    )
    parser.add_argument("--phases", type=int, default=144, help="bang-bang phase grid points")
    parser.add_argument(
        "--coarse", action="store_true", help="a quick preview (1 restart, few generations, coarse grid)"
    )
    parser.add_argument(
        "--out", type=Path, default=Path("runs/optimize"), help="folder for optimize.json and its plots"
    )
    model_argument(parser)
    periods_argument(parser)


def run(args) -> int:
    default = get_model(args.model).energy_cost_weight
    given = args.energy_cost_weight
    energy_cost_weight = 0.0 if args.objective == "speed" else (default if given is None else given)
    if args.coarse:
        args.restarts, args.maxiter, args.popsize, args.phases, args.harmonics = 1, 10, 6, 36, min(args.harmonics, 2)
    for name in ("harmonics", "restarts", "maxiter", "popsize", "phases"):
        if getattr(args, name) < 1:
            raise ValueError(f"--{name} must be >= 1")
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    params = SwimmerParams(model=args.model)
    report: dict[str, Any] = {
        "objective": args.objective,
        "energy_cost_weight": energy_cost_weight,
        "model": args.model,
        "periods": args.periods,
        "vehicle": Vehicle(params).record(),
    }
    traces = {}
    for family, section in SECTIONS.items():  # the gait registry's direct families, in its order
        if args.family in (family, "all"):
            report[DIRECT_FAMILIES[family].optimize_key], traces[family] = section(args, energy_cost_weight, params)
    (out / "optimize.json").write_text(json.dumps(report, indent=2, default=lambda v: None))
    _plot_best_gaits(out / "best_gaits.png", traces, args.objective, params)
    print(f"wrote {out}/optimize.json and best_gaits.png")
    return 0
