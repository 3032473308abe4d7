"""``evaluate.py study``: report an Optuna study (train.py sweep / seeds)."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.study.page import report_study


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--storage", required=True, help="SQLAlchemy URL, e.g. sqlite:///runs/studies/NAME/study.db")
    parser.add_argument("--study", required=True, help="the Optuna study's name")
    parser.add_argument(
        "--out", type=Path, default=None, help="folder for its report (default runs/studies/<study>/report)"
    )
    parser.add_argument("--top", type=int, default=10, help="how many of the best trials to list")


def run(args: argparse.Namespace) -> int:
    out = args.out or Path("runs/studies") / args.study / "report"
    try:
        summary = report_study(args.storage, args.study, out, args.top)
    except KeyError:
        raise ValueError(f"no study {args.study!r} in {args.storage}") from None
    print((out / "trials.md").read_text())
    print(f"best trial {summary.get('best_trial')}: {summary.get('best_params')}")
    print(f"wrote {out}/trials.md, history.png, importances.png, best_config.yaml")
    return 0
