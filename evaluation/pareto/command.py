"""``evaluate.py pareto``: the families, their fronts (pareto.json), the page and the summary."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from evaluation.arguments import model_argument, periods_argument
from evaluation.pareto.compute import bang_bang_family, cosine_family, learned_family, optimizer_family
from evaluation.pareto.page import write_page
from evaluation.pareto.records import fronts_report, pareto_summary
from swimmer_env.params import SwimmerParams


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="*", type=Path, help="trained run directories (learned agents)")
    parser.add_argument(
        "--energy-cost-weights",
        default="0,100,200,300,450,700",
        help="energy_cost_weight values for the direct optimizer",
    )
    parser.add_argument("--coarse", action="store_true", help="a coarse grid of every family (a quick check)")
    parser.add_argument("--out", type=Path, default=Path("runs/pareto"), help="folder for the fronts and their plot")
    model_argument(parser)
    periods_argument(parser)


def run(args) -> int:
    try:
        weights = [float(w) for w in args.energy_cost_weights.split(",")]
    except ValueError:
        raise ValueError(
            f"--energy-cost-weights {args.energy_cost_weights!r}: expected comma-separated numbers"
        ) from None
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
        "phased_bangbang": bang_bang_family(phases, centres, bb_amplitudes, args.periods, params=params),
        "weighted_fourier": optimizer_family(weights, **opt, periods=args.periods, params=params),
    }
    if args.runs:
        families.update(learned_family(args.runs, periods=args.periods))
    args.out.mkdir(parents=True, exist_ok=True)
    report = fronts_report(families)
    (args.out / "pareto.json").write_text(json.dumps(report, indent=2, default=lambda v: None))
    write_page(args.out, report)
    summary = pareto_summary(report)
    (args.out / "pareto_summary.json").write_text(json.dumps(summary, indent=2))
    print(json.dumps(summary, indent=2))
    print(f"wrote {args.out}/pareto.png, pareto.json, pareto.md")
    return 0
