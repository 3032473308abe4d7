"""``evaluate.py codesign``: argument handling, the two studies (vehicle and gait together; the paper's
vehicle with its own best gait) and the report."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from agents.baselines import CosinePolicy
from agents.optima import best_direct_speed
from evaluation.arguments import model_argument, periods_argument
from evaluation.codesign.compute import DESIGN_BOUNDS, Problem, best_result, open_study, run_rounds
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.metrics import measure
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle


def _floor(model: str, periods: int) -> float:
    """The default speed floor of the cot objective: the cosine at omega_n on the paper's vehicle."""
    metrics = measure(CosinePolicy(), SwimmerParams(model=model), [0], periods * DEFAULT_STEPS_PER_PERIOD)
    return float(metrics.mean_speed[0])


def _margin(objective: str, codesign: dict[str, Any], paper: dict[str, Any]) -> float:
    if objective == "speed":
        return codesign["mean_speed"] / paper["mean_speed"]
    return paper["cost_of_transport"] / codesign["cost_of_transport"]


def _markdown(report: dict[str, Any]) -> str:
    rows = [
        "| search | exit_area | b0 | k_s | psi_max | mean u | COT | eta | steady |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for label, key in (
        ("vehicle and gait together", "codesign"),
        ("the paper's vehicle, its own best gait", "paper_vehicle"),
    ):
        r = report[key]
        d = r["design"]
        rows.append(
            f"| {label} | {d['exit_area']:.4g} | {d['b0']:.4g} | {d['stiffness']:.4g} | {d['psi_max']:.4g} | "
            f"{r['mean_speed']:.4g} | {r['cost_of_transport']:.4g} | {r['efficiency_eta']:.4g} | {r['steady']} |"
        )
    what = "speed ratio" if report["objective"] == "speed" else "cost-of-transport ratio (paper / co-design)"
    verdict = "beats" if report["margin"] > 1 else "does not beat"
    lines = [
        f"### {report['model']} model, objective {report['objective']}"
        + (f" (speed floor {report['speed_floor']:.4g})" if report["objective"] == "cot" else ""),
        "",
        f"`{report['command']}`: {report['trials']} trials per search, CMA-ES populations of {report['popsize']}, "
        f"Fourier gaits with {report['harmonics']} harmonics, {report['periods']}-period runs.",
        "",
        *rows,
        "",
        f"Co-design {verdict} the paper's vehicle with its own best gait: {what} {report['margin']:.4g}.",
    ]
    lines += _warnings(report)
    if "committed_optimum_paper_vehicle" in report:
        lines.append(
            f"The paper's vehicle's committed direct optimum (all families, {report['committed_source']}): "
            f"{report['committed_optimum_paper_vehicle']:.4g}."
        )
    return "\n".join(lines) + "\n"


def _warnings(report: dict[str, Any]) -> list[str]:
    """What makes a chosen vehicle an artefact of the model rather than a design, computed."""
    best, paper = report["codesign"], report["paper_vehicle"]
    lines = []
    if best["efficiency_eta"] > 1:
        lines.append(
            f"Its eta = {best['efficiency_eta']:.4g} > 1: the gait is fed by the energy the {report['model']} model "
            "creates (docs/energy.md), not by its actuator."
        )
    inertia = best["design"].get("deformation_inertia")
    paper_inertia = paper["design"].get("deformation_inertia")
    if inertia is not None and paper_inertia and inertia < 0.05 * paper_inertia:
        lines.append(
            f"Its deformation inertia m_b = {inertia:.4g} is {inertia / paper_inertia:.2g} of the paper vehicle's: "
            "the edge where eq. 12 stops being valid (m_b -> 0), with k_s and psi_max vanishing with it."
        )
    return lines


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--objective", choices=["speed", "cot"], default="speed", help="maximise speed, or minimise COT"
    )
    parser.add_argument("--speed-floor", type=float, help="cot: the least mean u (default: the paper vehicle's cosine)")
    parser.add_argument("--trials", type=int, default=480, help="trials per search (co-design; the paper's vehicle)")
    parser.add_argument("--popsize", type=int, default=16, help="CMA-ES population, run as one batch")
    parser.add_argument("--harmonics", type=int, default=2, help="Fourier harmonics of the gait")
    parser.add_argument("--seed", type=int, default=0, help="the CMA-ES sampler's seed")
    parser.add_argument(
        "--storage", help="SQLAlchemy URL (default: sqlite:///<out>/codesign.db); PostgreSQL for many machines"
    )
    parser.add_argument("--study", help="study name (default: codesign-<model>-<objective>)")
    parser.add_argument("--out", type=Path, default=Path("runs/codesign"), help="folder for the study and its records")
    model_argument(parser)
    periods_argument(parser)


def run(args) -> int:
    if args.trials < 1 or args.popsize < 2 or args.harmonics < 1:
        raise ValueError("--trials >= 1, --popsize >= 2 and --harmonics >= 1 are required")
    from agents.study import make_storage  # Optuna and its storage drivers (the train extra)

    floor = args.speed_floor if args.speed_floor is not None else _floor(args.model, args.periods)
    name = args.study or f"codesign-{args.model}-{args.objective}"
    args.out.mkdir(parents=True, exist_ok=True)
    default_db = Path("runs/studies") / name / "study.db"
    default_db.parent.mkdir(parents=True, exist_ok=True)
    url = args.storage or f"sqlite:///{default_db.resolve()}"
    storage = make_storage(url)
    report: dict[str, Any] = {
        "command": args.command_line,
        "objective": args.objective,
        "model": args.model,
        "trials": args.trials,
        "popsize": args.popsize,
        "harmonics": args.harmonics,
        "periods": args.periods,
        "speed_floor": floor,
        "bounds": DESIGN_BOUNDS,
        "storage": url.split("@")[-1].replace(str(Path.cwd().resolve()) + "/", ""),
    }
    for key, bounds, study_name in (("codesign", DESIGN_BOUNDS, name), ("paper_vehicle", {}, f"{name}-paper-vehicle")):
        problem = Problem(args.objective, args.model, args.harmonics, args.periods, floor, bounds)
        study = open_study(storage, study_name, problem, args.popsize, args.seed)
        report[f"{key}_run"] = run_rounds(study, problem, args.trials, args.popsize)
        report[key] = best_result(study, problem)  # no bounds: SwimmerParams(model=...), the paper's vehicle
    report["margin"] = _margin(args.objective, report["codesign"], report["paper_vehicle"])
    if args.objective == "speed":
        committed = best_direct_speed(Vehicle(SwimmerParams(model=args.model)))
        report["committed_optimum_paper_vehicle"], report["committed_source"] = committed.speed, committed.source
    (args.out / "codesign.json").write_text(json.dumps(report, indent=2, default=float) + "\n")
    (args.out / "codesign.md").write_text(_markdown(report))
    print(_markdown(report))
    return 0
