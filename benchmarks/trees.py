"""The trees a benchmark compares: the current one and a base commit's worktree (made in a temporary folder
and removed after), or an existing tree; each labelled with its commit as the run starts."""

from __future__ import annotations

import contextlib
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from evaluation.provenance import head_commit  # noqa: E402


def commit_label(tree: Path) -> str:
    """The tree's commit, with "+changes" when its tracked files differ from it (taken when the run starts)."""
    return head_commit(tree)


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
