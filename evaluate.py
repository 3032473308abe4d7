#!/usr/bin/env python
"""Evaluation entry point (works from any working directory): one command per analysis of
``evaluation.registry``, each run by its package's ``command`` module.

python evaluate.py reproduce --out docs/reproduction [--coarse]
python evaluate.py energy --out docs/energy
python evaluate.py compare RUN_DIR... [--episodes N] [--out DIR]
python evaluate.py sweep --grid NAME=START:STOP:COUNT ... [--gait cosine|bangbang|RUN_DIR]
python evaluate.py optimize | pareto | direct_optima | pages | sections | study ...
python evaluate.py generalist RUN_DIR... [--points 5] [--out DIR]
python evaluate.py codesign [--objective speed|cot] [--model printed|consistent] [--storage URL]
python evaluate.py robustness RUN_DIR... [--episodes 3] [--out DIR]
python evaluate.py video RUN_DIR... [--baselines cosine,bangbang] --out FILE.gif|.mp4
python evaluate.py tasks [--trained trained/tasks] [--out docs] [--model printed|consistent]
python evaluate.py COMMAND --help      # its arguments
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the evaluation package beside this file

from evaluation.registry import ANALYSES

# Only the chosen command's module is imported: most need the train extra (SB3, torch, Optuna) and take
# seconds to import, while --help and the environment-only commands need neither.


def _parser(chosen: str | None) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for analysis in ANALYSES:
        command = sub.add_parser(analysis.name, help=analysis.help, description=analysis.help)
        if analysis.name == chosen:
            module = importlib.import_module(f"evaluation.{analysis.name}.command")
            module.add_arguments(command)
            command.set_defaults(run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    chosen = next((a for a in argv if not a.startswith("-")), None)
    args = _parser(chosen).parse_args(argv)
    args.command_line = " ".join(["python evaluate.py", *argv])  # recorded in the reports that say how they were made
    try:
        return args.run(args)
    except (ValueError, FileNotFoundError, ImportError) as error:  # bad input or a missing file: one line
        print(f"error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
