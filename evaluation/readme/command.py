"""``evaluate.py readme``: rewrite the README's generated tables and configs/zoo/ppo.yml from the registries and configs."""

from __future__ import annotations

import argparse

from agents.zoo import write_zoo_file
from evaluation.readme.page import write_readme


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """No arguments: it reads the registries and configs."""


def run(args: argparse.Namespace) -> int:
    changed = write_readme()
    print("README.md, docs/env.md: generated sections " + ("rewritten" if changed else "already current"))
    print("configs/zoo/ppo.yml: " + ("rewritten" if write_zoo_file() else "already current"))
    return 0
