"""``evaluate.py design``: docs/design.md regenerated from its committed records (also ``evaluate.py pages``)."""

from __future__ import annotations

import argparse

from evaluation.arguments import docs_argument as add_arguments  # noqa: F401  (its one argument: --docs)
from evaluation.design.page import regenerate


def run(args: argparse.Namespace) -> int:
    regenerate(args.docs)
    print("wrote docs/design.md")
    return 0
