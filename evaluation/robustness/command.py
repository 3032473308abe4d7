"""``evaluate.py robustness``: policies under sensor noise, actuator delay and a size sensor only."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.robustness.compute import run_robustness
from evaluation.robustness.page import write_report


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="*", type=Path, help="run directories (the baselines are always included)")
    parser.add_argument("--episodes", type=int, default=3, help="evaluation seeds per policy and condition")
    parser.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    parser.add_argument("--out", type=Path, default=Path("runs/robustness"), help="folder for the records and plots")


def run(args: argparse.Namespace) -> int:
    if args.episodes < 1:
        raise ValueError("--episodes must be >= 1")
    report = run_robustness(args.runs, list(range(args.seed, args.seed + args.episodes)))
    write_report(args.out, report, args.command_line)
    print((args.out / "robustness.md").read_text())
    return 0
