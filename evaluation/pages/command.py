"""``evaluate.py pages``: every analysis whose page regenerates from its committed data (its ``page`` module's
``regenerate()``), found in the registry and run in its order (the findings before the sections that quote
them), or one of them."""

from __future__ import annotations

import argparse
import importlib
import importlib.util
from pathlib import Path

from evaluation.registry import ANALYSIS_NAMES


def regenerable() -> tuple[str, ...]:
    """The analyses whose page module defines ``regenerate`` (read from the source; nothing is imported)."""
    names = []
    for name in ANALYSIS_NAMES:
        spec = importlib.util.find_spec(f"evaluation.{name}.page") if name != "pages" else None
        if spec and spec.origin and "\ndef regenerate(" in Path(spec.origin).read_text():
            names.append(name)
    return tuple(names)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "page", choices=[*regenerable(), "all"], nargs="?", default="all", help="the page to regenerate (default all)"
    )


def run(args: argparse.Namespace) -> int:
    for name in regenerable() if args.page == "all" else [args.page]:
        importlib.import_module(f"evaluation.{name}.page").regenerate()
        print(f"regenerated {name} (evaluation.{name}.page)")
    return 0
