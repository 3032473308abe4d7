"""``evaluate.py compare``: compare trained runs with the baselines, on each run's vehicle."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.arguments import periods_argument
from evaluation.compare.compute import run_compare


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="*", type=Path, help="run directories (model.zip, config.yaml, vecnormalize.pkl)")
    parser.add_argument("--episodes", type=int, default=5, help="episodes (seeds) per policy")
    parser.add_argument(
        "--out", type=Path, default=Path("runs/compare"), help="folder for the tables and plots (default runs/compare)"
    )
    parser.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    parser.add_argument("--model-file", default="model.zip", help="the SB3 model file inside each run directory")
    periods_argument(parser, per_run=True)


def run(args: argparse.Namespace) -> int:
    if args.episodes < 1:
        raise ValueError("--episodes must be >= 1")
    return run_compare(args.runs, args.episodes, args.out, args.seed, args.model_file, args.periods)
