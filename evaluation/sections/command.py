"""``evaluate.py sections``: rewrite the generated sections of the README, docs/env.md and CONTRIBUTING.md, and
configs/zoo/ppo.yml, from the registries, configs and committed records."""

from __future__ import annotations

import argparse

from agents.zoo import write_zoo_file
from evaluation.sections.page import GENERATED_FILES, README, write_readme


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """No arguments: it reads the registries and configs."""


def run(args: argparse.Namespace) -> int:
    changed = write_readme()
    names = ", ".join(str(path.relative_to(README.parent)) for path in GENERATED_FILES)
    print(f"{names}: generated sections " + ("rewritten" if changed else "already current"))
    print("configs/zoo/ppo.yml: " + ("rewritten" if write_zoo_file() else "already current"))
    return 0
