#!/usr/bin/env python
"""Evaluation entry point.

python evaluate.py reproduce --out docs/reproduction [--coarse]
python evaluate.py compare RUN_DIR... [--episodes N] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    rep = sub.add_parser("reproduce", help="reproduce the paper's escape manoeuvre and pulsed-swimming sweep")
    rep.add_argument("--out", required=True, type=Path)
    rep.add_argument("--coarse", action="store_true", help="4 frequency ratios, 20 periods (a quick check)")
    rep.add_argument("--no-plots", action="store_true")

    cmp_ = sub.add_parser("compare", help="compare trained runs with the baselines")
    cmp_.add_argument("runs", nargs="*", type=Path, help="run directories (model.zip, config.yaml, vecnormalize.pkl)")
    cmp_.add_argument("--episodes", type=int, default=5, help="episodes (seeds) per policy")
    cmp_.add_argument("--out", type=Path, default=Path("runs/compare"))
    cmp_.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    cmp_.add_argument("--model", default="model.zip", help="model file inside each run directory")

    swp = sub.add_parser("sweep", help="design-space sweep of a gait, run as one batch")
    swp.add_argument(
        "--grid", action="append", required=True, metavar="NAME=START:STOP:COUNT", help="a swept parameter"
    )
    swp.add_argument("--gait", default="cosine", help="cosine | bangbang | RUN_DIR (a trained policy)")
    swp.add_argument("--periods", type=int, default=32, help="natural periods per run (measured over the second half)")
    swp.add_argument("--hull-off", action="store_true", help="the paper's free reading (no hull)")
    swp.add_argument("--out", type=Path, default=Path("runs/sweep"))

    opt = sub.add_parser("optimize", help="direct optimization of the excitation (no RL)")
    opt.add_argument("--family", choices=["fourier", "bangbang", "all"], default="all")
    opt.add_argument("--objective", choices=["speed", "weighted"], default="speed")
    opt.add_argument("--weight", type=float, default=None, help="energy weight of 'weighted' (default: the env's)")
    opt.add_argument("--harmonics", type=int, default=3)
    opt.add_argument("--restarts", type=int, default=3)
    opt.add_argument("--maxiter", type=int, default=60, help="differential-evolution generations per restart")
    opt.add_argument("--popsize", type=int, default=10)
    opt.add_argument("--phases", type=int, default=144, help="bang-bang phase grid points")
    opt.add_argument("--coarse", action="store_true", help="a quick preview (1 restart, few generations, coarse grid)")
    opt.add_argument("--out", type=Path, default=Path("runs/optimize"))

    par = sub.add_parser("pareto", help="speed against cost of transport of every gait family")
    par.add_argument("runs", nargs="*", type=Path, help="trained run directories (learned agents)")
    par.add_argument("--weights", default="0,100,200,300,450,700", help="energy weights for the direct optimizer")
    par.add_argument("--coarse", action="store_true")
    par.add_argument("--out", type=Path, default=Path("runs/pareto"))

    stu = sub.add_parser("study", help="report an Optuna study (train.py sweep / seeds)")
    stu.add_argument("--storage", required=True, help="SQLAlchemy URL, e.g. sqlite:///runs/studies/NAME/study.db")
    stu.add_argument("--study", required=True)
    stu.add_argument("--out", type=Path, default=None)
    stu.add_argument("--top", type=int, default=10)

    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if args.command == "reproduce":
        from evaluation.reproduce import COARSE_RATIOS, DEFAULT_RATIOS, run_reproduction

        ratios, periods = (COARSE_RATIOS, 20) if args.coarse else (DEFAULT_RATIOS, 40)
        result = run_reproduction(args.out, ratios, periods, plots=not args.no_plots)
        for row in result["claims"]:
            print(f"- {row['claim']}: paper {row['paper']} | project {row['project']} | {row['verdict']}")
        print(f"wrote {args.out}/reproduction.md, reproduction.json and plots")
        return 0
    if args.command == "sweep":
        from evaluation.sweep import parse_grid, run_sweep

        try:
            grids = [parse_grid(g) for g in args.grid]
            if args.periods < 2:
                raise ValueError("--periods must be >= 2")
            result = run_sweep(grids, args.gait, args.periods, out=args.out, hull=not args.hull_off)
        except (ValueError, FileNotFoundError) as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        best = max(
            (r for r in result["rows"] if r["mean_speed"] is not None), key=lambda r: r["mean_speed"], default=None
        )
        print(f"{result['points']} points in {result['wall_clock_s']:.1f} s ({result['points_per_s']:.0f} points/s)")
        if best:
            print("fastest point:", {k: v for k, v in best.items() if k != "valid"})
        print(f"wrote {args.out}/sweep.csv, sweep.json and plots")
        return 0
    if args.command == "optimize":
        from evaluation.optimize_cli import run_optimize_command

        return run_optimize_command(args)
    if args.command == "pareto":
        from evaluation.optimize_cli import run_pareto_command

        return run_pareto_command(args)
    if args.command == "study":
        from evaluation.study_report import report_study

        out = args.out or Path("runs/studies") / args.study / "report"
        try:
            summary = report_study(args.storage, args.study, out, args.top)
        except KeyError:
            print(f"error: no study {args.study!r} in {args.storage}", file=sys.stderr)
            return 2
        print((out / "trials.md").read_text())
        print(f"best trial {summary.get('best_trial')}: {summary.get('best_params')}")
        print(f"wrote {out}/trials.md, history.png, importances.png, best_config.yaml")
        return 0
    if args.command == "compare":
        from evaluation.compare import run_compare

        if args.episodes < 1:
            print("error: --episodes must be >= 1", file=sys.stderr)
            return 2
        try:
            return run_compare(args.runs, args.episodes, args.out, args.seed, args.model)
        except FileNotFoundError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
    return 2


if __name__ == "__main__":
    sys.exit(main())
