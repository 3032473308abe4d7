"""``evaluate.py direct_optima``: the committed direct optima (docs/direct_optima.json) from docs/**/optimize.json."""

from __future__ import annotations

import argparse
from pathlib import Path

from agents.optima import OPTIMA_FILE
from evaluation.direct_optima.compute import write_optima


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--out", type=Path, default=OPTIMA_FILE, help="the optima file to write (default docs/direct_optima.json)"
    )


def run(args: argparse.Namespace) -> int:
    document = write_optima(args.out)
    for entry in document["optima"]:
        o = entry["optimum"]
        print(f"- {entry['vehicle']['params']['model']}: {o['speed']:.4f} ({o['family']}, {o['source']})")
    print(f"wrote {args.out}")
    return 0
