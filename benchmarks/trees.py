"""The trees a benchmark compares: the current one and a base commit's worktree (made in a temporary folder
and removed after), or an existing tree; each labelled with its commit as the run starts."""

from __future__ import annotations

import contextlib
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def commit_label(tree: Path) -> str:
    """The tree's commit, with "+changes" when its tracked files differ from it (taken when the run starts)."""
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tree, capture_output=True, text=True).stdout
    dirty = subprocess.run(["git", "diff", "--quiet", "HEAD", "--"], cwd=tree).returncode != 0
    return head.strip() + ("+changes" if dirty else "")


@contextlib.contextmanager
def base_worktree(base: str | None, base_tree: Path | None) -> Iterator[Path]:
    """A worktree of commit ``base`` for the duration, or the existing ``base_tree``."""
    if base is None:
        assert base_tree is not None
        yield base_tree.resolve()
        return
    with tempfile.TemporaryDirectory() as scratch:
        tree = Path(scratch) / "base"
        subprocess.run(
            ["git", "worktree", "add", "--detach", str(tree), base], cwd=ROOT, check=True, capture_output=True
        )
        try:
            yield tree
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT, check=False)
