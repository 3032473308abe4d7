"""``evaluate.py sweep``: design-space sweep of a gait, run as one batch."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.arguments import model_argument
from evaluation.sweep.compute import parse_grid, run_sweep
from swimmer_env.core import DEFAULT_EPISODE_PERIODS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--grid", action="append", required=True, metavar="NAME=START:STOP:COUNT", help="a swept parameter"
    )
    parser.add_argument("--gait", default="cosine", help="cosine | bangbang | RUN_DIR (a trained policy)")
    parser.add_argument(
        "--periods",
        type=int,
        default=DEFAULT_EPISODE_PERIODS,
        help="natural periods per run (measured over the second half)",
    )
    parser.add_argument("--hull-off", action="store_true", help="the paper's free reading (no hull)")
    model_argument(parser)
    parser.add_argument(
        "--out",
        type=Path,
        default=Path("runs/sweep"),
        help="folder for the sweep's records and plots (default runs/sweep)",
    )


def run(args: argparse.Namespace) -> int:
    grids = [parse_grid(g) for g in args.grid]
    if args.periods < 2:
        raise ValueError("--periods must be >= 2")
    result = run_sweep(grids, args.gait, args.periods, out=args.out, hull=not args.hull_off, model=args.model)
    rows = [r for r in result["rows"] if r["mean_speed"] is not None]
    best = max(rows, key=lambda r: r["mean_speed"], default=None)
    print(f"{result['points']} points in {result['wall_clock_s']:.1f} s ({result['points_per_s']:.0f} points/s)")
    if best:
        print("fastest point:", {k: v for k, v in best.items() if k != "valid"})
    print(f"wrote {args.out}/sweep.csv, sweep.json and plots")
    return 0
