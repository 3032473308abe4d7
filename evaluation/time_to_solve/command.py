"""``evaluate.py time_to_solve``: docs/time_to_solve.md regenerated from its committed records (also ``evaluate.py pages``)."""

from __future__ import annotations

import argparse

from evaluation.arguments import docs_argument as add_arguments  # noqa: F401  (its one argument: --docs)
from evaluation.time_to_solve.page import regenerate


def run(args: argparse.Namespace) -> int:
    regenerate(args.docs)
    print("wrote docs/time_to_solve.md")
    return 0
