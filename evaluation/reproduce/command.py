"""``evaluate.py reproduce``: reproduce the paper's escape manoeuvre and pulsed-swimming sweep."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.reproduce.compute import COARSE_RATIOS, DEFAULT_RATIOS, run_reproduction


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, type=Path, help="folder for the reproduction's records, page and plots")
    parser.add_argument("--coarse", action="store_true", help="4 frequency ratios, 20 periods (a quick check)")
    parser.add_argument("--no-plots", action="store_true", help="the records and page without plots")


def run(args: argparse.Namespace) -> int:
    ratios, periods = (COARSE_RATIOS, 20) if args.coarse else (DEFAULT_RATIOS, 40)
    result = run_reproduction(args.out, ratios, periods, plots=not args.no_plots)
    for model, record in result["models"].items():
        for claim in record["claims"]:
            print(
                f"- [{model}] {claim['statement']}: paper {claim['reference']} | {claim['value']} | {claim['verdict']}"
            )
    print(f"wrote {args.out}/reproduction.md, reproduction.json and plots")
    return 0
