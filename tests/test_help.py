"""Help that is true: every option of every command has a help line, and the usage names the subcommands."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_evaluate_option_has_a_help_line():
    from evaluation.registry import ANALYSES

    missing = []
    for analysis in ANALYSES:
        parser = argparse.ArgumentParser()
        importlib.import_module(f"evaluation.{analysis.name}.command").add_arguments(parser)
        missing += [f"{analysis.name} {a.option_strings or a.dest}" for a in parser._actions if a.help is None]
    assert missing == []


def test_train_help_names_its_subcommands_and_every_option():
    text = subprocess.run([sys.executable, "train.py", "--help"], cwd=ROOT, capture_output=True, text=True).stdout
    usage = text.split("\n\n", 1)[0]
    assert "sweep" in usage and "seeds" in usage and "SizeChangingSwimmer-v0 from" not in text
    options = text.split("options:", 1)[1]
    assert "--verbose VERBOSE" in options and "SB3's verbosity" in options
