"""``evaluate.py time_to_solve``: its arguments and its run."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.time_to_solve.page import regenerate


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--docs", type=Path, default=None, help="the docs folder (default: the project's)")


def run(args: argparse.Namespace) -> int:
    regenerate(args.docs)
    print("wrote docs/time_to_solve.md")
    return 0
