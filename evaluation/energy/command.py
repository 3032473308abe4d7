"""``evaluate.py energy``: the energy audit of both models and where the printed surplus comes from."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.energy.compute import run_energy


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("docs/energy"), help="folder; the page goes to <out>.md")


def run(args: argparse.Namespace) -> int:
    result = run_energy(args.out)
    for row in result["audit_closure"]:
        print(
            f"- audit, {row['model']}, {row['substeps']} sub-steps: residual / int |psi bdot| = {row['relative_to_input']:.3g}"
        )
    print(f"wrote {args.out}/energy.json, power_channels.png and {args.out.with_suffix('.md')}")
    return 0
