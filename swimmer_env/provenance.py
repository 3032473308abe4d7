"""The code a result comes from: the package version and the checkout's commit."""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def head_commit(tree: Path = ROOT) -> str:
    """The checkout's commit (short hash), with "+changes" where its tracked files differ from it; "unknown"
    outside a git checkout (an installed package). Read it when a run starts: the tree may move on while it runs."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tree, capture_output=True, text=True)
        changed = subprocess.run(["git", "diff", "--quiet", "HEAD", "--"], cwd=tree, capture_output=True).returncode
    except OSError:
        return "unknown"
    if head.returncode != 0:
        return "unknown"
    return head.stdout.strip() + ("+changes" if changed != 0 else "")
