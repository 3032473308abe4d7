"""The ``optimize`` and ``pareto`` subcommands of evaluate.py: argument handling, reports and figures."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import BangBangPolicy, FourierGait, PiecewiseGait
from swimmer_env.core import DEFAULT_EPISODE_PERIODS, DEFAULT_STEPS_PER_PERIOD
from swimmer_env.models import get_model
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait
from swimmer_env.vehicle import Vehicle

from .optimize import optimize_fourier, optimize_piecewise, sweep_bang_bang
from .pareto import (
    bang_bang_family,
    cosine_family,
    dominates_front,
    learned_family,
    optimizer_family,
    run_pareto,
)
from .plotting import plt, save


def _gait_trace(
    kind: str, spec: dict[str, Any], params: SwimmerParams, periods: int = DEFAULT_EPISODE_PERIODS
) -> dict[str, np.ndarray]:
    """psi and b over a run of the best gait (the shared batch runner with one swimmer, recorded)."""
    if kind == "bangbang":
        gait = BangBangPolicy(spec["amplitude"], spec["phase"], spec["centre"])
    elif kind == "piecewise":
        gait = PiecewiseGait(spec["x"])
    else:
        gait = FourierGait(spec["x"])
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
    return report, _gait_trace("bangbang", grid["best"], params, args.periods)


def _piecewise_section(
    args, energy_cost_weight: float, params: SwimmerParams
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    restarts, maxiter = max(1, args.restarts // 2), max(1, args.maxiter // 2)
    report = optimize_piecewise(
        energy_cost_weight, restarts=restarts, maxiter=maxiter, periods=args.periods, params=params
    )
    print(f"open-loop piecewise-constant (K={report['segments']}): mean u {report['mean_speed']:.5f}")
    return report, _gait_trace("piecewise", {"x": report["best_x"]}, params, args.periods)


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
    return report, _gait_trace("fourier", {"x": result.best.tolist()}, params, args.periods)


def _plot_best_gaits(
    path: Path, traces: dict[str, dict[str, np.ndarray]], objective: str, params: SwimmerParams
) -> None:
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for name, trace in traces.items():
        last = slice(len(trace["t"]) - 32, None)
        periods = (trace["t"][last] - trace["t"][last][0]) / (2 * np.pi)
        axes[0].step(periods, trace["psi"][last], where="post", label=name)
        axes[1].plot(periods, trace["b"][last], label=name)
    axes[0].set(ylabel="psi / psi_max", title=f"Best gaits, objective '{objective}' (last two natural periods)")
    axes[1].set(xlabel="time [natural periods]", ylabel="b = B / L")
    axes[1].axhline(params.b0, color="k", ls=":", lw=0.8)
    axes[0].legend(fontsize=8)
    save(fig, path)


def run_optimize_command(args) -> int:
    default = get_model(args.model).energy_cost_weight
    given = args.energy_cost_weight
    energy_cost_weight = 0.0 if args.objective == "speed" else (default if given is None else given)
    if args.coarse:
        args.restarts, args.maxiter, args.popsize, args.phases, args.harmonics = 1, 10, 6, 36, min(args.harmonics, 2)
    for name in ("harmonics", "restarts", "maxiter", "popsize", "phases"):
        if getattr(args, name) < 1:
            print(f"error: --{name} must be >= 1", file=sys.stderr)
            return 2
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
    if args.family in ("bangbang", "all"):
        report["bangbang"], traces["bang-bang (phased)"] = _bang_bang_section(args, energy_cost_weight, params)
    if args.family in ("piecewise", "all"):
        report["piecewise"], traces["open-loop piecewise-constant"] = _piecewise_section(
            args, energy_cost_weight, params
        )
    if args.family in ("fourier", "all"):
        report["fourier"], traces["open-loop Fourier"] = _fourier_section(args, energy_cost_weight, params)
    (out / "optimize.json").write_text(json.dumps(report, indent=2, default=lambda v: None))
    _plot_best_gaits(out / "best_gaits.png", traces, args.objective, params)
    print(f"wrote {out}/optimize.json and best_gaits.png")
    return 0


def run_pareto_command(args) -> int:
    try:
        weights = [float(w) for w in args.energy_cost_weights.split(",")]
    except ValueError:
        print(
            f"error: --energy-cost-weights {args.energy_cost_weights!r}: expected comma-separated numbers",
            file=sys.stderr,
        )
        return 2
    if args.coarse:
        amplitudes, ratios = np.linspace(0.2, 1.0, 5), np.linspace(0.5, 2.0, 7)
        phases, centres, bb_amplitudes = 24, np.array([0.0, 0.01]), np.array([0.5, 1.0])
        opt = {"harmonics": 2, "restarts": 1, "maxiter": 8, "popsize": 6}
        weights = weights[:3]
    else:
        amplitudes, ratios = np.linspace(0.1, 1.0, 10), np.linspace(0.5, 2.0, 31)
        phases, centres, bb_amplitudes = 72, np.linspace(0.0, 0.02, 3), np.linspace(0.2, 1.0, 5)
        opt = {"harmonics": 3, "restarts": 2, "maxiter": 40, "popsize": 10}
    params = SwimmerParams(model=args.model)
    families = {
        "cosine": cosine_family(amplitudes, ratios, args.periods, params=params),
        "bang-bang (phased)": bang_bang_family(phases, centres, bb_amplitudes, args.periods, params=params),
        "direct optimizer": optimizer_family(weights, **opt, periods=args.periods, params=params),
    }
    if args.runs:
        families.update(learned_family(args.runs, periods=args.periods))
    report = run_pareto(args.out, families)
    summary = pareto_summary(report)
    (args.out / "pareto_summary.json").write_text(json.dumps(summary, indent=2))
    print(json.dumps(summary, indent=2))
    print(f"wrote {args.out}/pareto.png, pareto.json, pareto.md")
    return 0


def _points(rows: list[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray]:
    return np.array([r["mean_speed"] for r in rows]), np.array([r["cost_of_transport"] for r in rows])


def pareto_summary(report: dict[str, Any]) -> dict[str, Any]:
    """Does the learned front (every learned family together) dominate the cosine front, and how close
    does the best learned speed come to the best direct one."""
    learned = [r for name, rows in report["families"].items() if name.startswith("learned") for r in rows]
    summary: dict[str, Any] = {}
    if learned:
        ok, missing = dominates_front(_points(learned), _points(report["fronts"]["cosine"]))
        summary["learned_front_dominates_cosine_front"] = ok
        summary["cosine_front_points_not_covered"] = missing
    direct = ("bang-bang (phased)", "direct optimizer")
    summary["best_direct_speed"] = max(max(r["mean_speed"] for r in report["families"][k]) for k in direct)
    if learned:
        summary["best_learned_speed"] = max(r["mean_speed"] for r in learned)
        summary["learned_over_direct"] = summary["best_learned_speed"] / summary["best_direct_speed"]
    return summary
