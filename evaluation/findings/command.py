"""``evaluate.py findings``: docs/findings.md and findings.json: the answer, from the committed results."""

from __future__ import annotations

import argparse

from evaluation.findings.page import summary_lines, write_findings


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """No arguments: it reads the committed results."""


def run(args: argparse.Namespace) -> int:
    records = write_findings()
    print("\n".join(summary_lines(records)))
    print(f"wrote docs/findings.md and docs/findings.json ({len(records)} records)")
    return 0
