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


def changed_since(commit: str, paths: list[str], tree: Path = ROOT) -> list[str] | None:
    """The commits after ``commit`` (its hash, "+changes" dropped) that touched ``paths``: the code a record
    measured has moved on where this is not empty. None where git cannot tell (no checkout, an unknown or
    shallow-cut commit)."""
    base = commit.split("+")[0].split()[0] if commit else ""
    try:
        known = subprocess.run(["git", "cat-file", "-e", f"{base}^{{commit}}"], cwd=tree, capture_output=True)
        if not base or known.returncode != 0:
            return None
        log = subprocess.run(["git", "log", "--format=%h", f"{base}..HEAD", "--", *paths], cwd=tree,
                             capture_output=True, text=True)  # fmt: skip
    except OSError:
        return None
    return log.stdout.split() if log.returncode == 0 else None
