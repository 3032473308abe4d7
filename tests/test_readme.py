"""The README's Python examples run as written, each alone (from the repository root, a fresh process each), and
print what the README shows under them."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def examples(text: str) -> list[tuple[str, str | None]]:
    """Each Python block with the ``text`` block that follows it (its expected output), or None where none does
    before the next Python block."""
    parts = re.findall(r"```(python|text)\n(.*?)```", text, flags=re.S)
    pairs = []
    for kind, body in parts:
        if kind == "python":
            pairs.append((body, None))
        elif pairs and pairs[-1][1] is None:
            pairs[-1] = (pairs[-1][0], body)
    return pairs


def test_every_readme_example_runs_alone_and_prints_what_it_shows():
    """Each Python block of the README in a fresh process of its own, as a reader pastes it: it runs, and its
    standard output is the text block shown under it."""
    pytest.importorskip("stable_baselines3")
    pairs = examples((ROOT / "README.md").read_text())
    assert len(pairs) >= 3
    for block, expected in pairs:
        assert expected is not None, f"a README block shows no output under it: {block.splitlines()[0]}"
        done = subprocess.run([sys.executable, "-c", block], cwd=ROOT, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, f"a README block fails alone: {done.stderr.strip().splitlines()[-1:]}"
        assert done.stdout.strip() == expected.strip(), f"a README block prints other than it shows:\n{done.stdout}"


def test_examples_pairs_each_block_with_its_output():
    text = "```python\nprint(1)\n```\nout:\n```text\n1\n```\n```python\nx = 2\n```\n"
    assert examples(text) == [("print(1)\n", "1\n"), ("x = 2\n", None)]
