"""The README's Python examples run as written (from the repository root, in one namespace, in order)."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_the_quickstart_runs(capsys):
    pytest.importorskip("stable_baselines3")
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    assert len(blocks) >= 2
    namespace: dict = {}
    cwd = os.getcwd()
    os.chdir(ROOT)  # the examples name files relative to the repository
    try:
        for block in blocks:
            exec(compile(block, "README.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    printed = capsys.readouterr().out
    assert "speed" in printed and "PPO: u = " in printed
    speed = float(re.search(r"PPO: u = ([0-9.]+)", printed).group(1))
    assert speed > 2.0  # the committed speed agent swims (its committed speed is about 3.18)
