"""Command-line arguments that several analyses share: the physics model and the episode length."""

from __future__ import annotations

import argparse
from pathlib import Path

from swimmer_env.core import DEFAULT_EPISODE_PERIODS
from swimmer_env.models import model_names, models


def model_argument(parser: argparse.ArgumentParser) -> None:
    choices = ", ".join(f"{m.name}: {m.description}" for m in models())
    parser.add_argument("--model", choices=model_names(), default="printed", help=f"the physics model ({choices})")


def periods(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer; allowed: an integer >= 2") from None
    if value < 2:
        raise argparse.ArgumentTypeError(f"{value} is too few; allowed: an integer >= 2")
    return value


def periods_argument(parser: argparse.ArgumentParser, per_run: bool = False) -> None:
    """--periods; with ``per_run`` its default is each run's env id's episode (32 periods for v0, 64 for v1)."""
    default = "each run's env id's episode: 32 for v0, 64 for v1" if per_run else DEFAULT_EPISODE_PERIODS
    parser.add_argument(
        "--periods",
        type=periods,
        default=None if per_run else DEFAULT_EPISODE_PERIODS,
        help=f"natural periods per run, measured over the second half (default {default})",
    )


def docs_argument(parser: argparse.ArgumentParser) -> None:
    """--docs: where a page that regenerates from committed data reads and writes (default: the project's)."""
    parser.add_argument("--docs", type=Path, default=None, help="the docs folder (default: the project's)")
