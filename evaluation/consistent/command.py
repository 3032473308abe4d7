"""``evaluate.py consistent``: docs/consistent.md from the consistent model's compare, optimize, pareto."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.consistent.page import write_consistent_page


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--out", type=Path, default=Path("docs/consistent"), help="their folder; the page goes to <out>.md"
    )
    parser.add_argument(
        "--printed-benchmark",
        type=Path,
        default=Path("docs/benchmark"),
        help="the printed model's benchmark folder to compare with",
    )
    parser.add_argument(
        "--printed-pareto",
        type=Path,
        default=Path("docs/optimality/pareto"),
        help="the printed model's Pareto folder to compare with",
    )


def run(args: argparse.Namespace) -> int:
    try:
        claims = write_consistent_page(args.out, args.printed_benchmark, args.printed_pareto)
    except FileNotFoundError as error:
        raise ValueError(f"{error.filename}: missing; run the commands listed in docs/consistent.md first") from None
    for claim in claims:
        print(f"- {claim.statement}: {claim.value} ({claim.comparison}): {claim.verdict}")
    print(f"wrote {args.out.with_suffix('.md')} and {args.out}/targets.json")
    return 0
