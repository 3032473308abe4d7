"""Where a record comes from: the commit of the code that measured it."""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def head_commit(tree: Path = ROOT) -> str:
    """The checkout's commit (short hash), with "+changes" where its tracked files differ from it; "unknown"
    outside a git checkout. Read it when a run starts: the tree may move on while it runs."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tree, capture_output=True, text=True)
        changed = subprocess.run(["git", "diff", "--quiet", "HEAD", "--"], cwd=tree).returncode != 0
    except OSError:
        return "unknown"
    if head.returncode != 0:
        return "unknown"
    return head.stdout.strip() + ("+changes" if changed else "")
