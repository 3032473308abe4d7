"""The README's Python examples run as written, each alone (from the repository root, a fresh process each)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_every_readme_example_runs_alone():
    """Each Python block of the README in a fresh process of its own, as a reader pastes it."""
    pytest.importorskip("stable_baselines3")
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    assert len(blocks) >= 3
    printed = []
    for block in blocks:
        done = subprocess.run([sys.executable, "-c", block], cwd=ROOT, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, f"a README block fails alone: {done.stderr.strip().splitlines()[-1:]}"
        printed.append(done.stdout)
    assert "speed" in printed[0] and "PPO: u = " in printed[1] and "normalised IQM" in printed[2]
    speed = float(re.search(r"PPO: u = ([0-9.]+)", printed[1]).group(1))
    assert speed > 2.0  # the committed speed agent swims (its committed speed is about 3.18)
