"""Where a record comes from: the commit of the code that measured it."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

from swimmer_env.benchmark.references import REFERENCES_VERSION
from swimmer_env.provenance import head_commit

__all__ = ["ROOT", "changed_since", "head_commit", "record_commit", "stale_records"]

ROOT = Path(__file__).resolve().parents[1]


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


# the step path a speed record measures: the kernel and what runs around it each step
ENGINE = ["swimmer_env/dynamics.py", "swimmer_env/integrate.py", "swimmer_env/batch.py", "swimmer_env/core.py",
          "swimmer_env/vector.py", "swimmer_env/env.py"]  # fmt: skip

# The committed records that name the commit they measured: each with the code it measures (a test warns
# where that code changed after the record's commit: regenerate it) and the command that regenerates it.
MEASURED_RECORDS: dict[str, dict[str, Any]] = {
    "docs/tasks.json": {
        "command": "python evaluate.py leaderboard --build docs/leaderboard --out docs && python evaluate.py tasks --out docs",
        "code": ["swimmer_env/tasks.py", "swimmer_env/integrate.py", "swimmer_env/benchmark", "agents/planning.py",
                 "agents/task_policies.py", "evaluation/leaderboard/compute.py"],
    },
    f"swimmer_env/benchmark/data/references-v{REFERENCES_VERSION}.json": {
        "command": "python evaluate.py references --write",
        "code": ["swimmer_env/tasks.py", "swimmer_env/integrate.py", "swimmer_env/benchmark/episodes.py",
                 "agents/planning.py", "agents/task_policies.py", "evaluation/references"],
    },
    "docs/time_to_solve/time_to_solve.json": {
        "command": "python benchmarks/time_to_solve.py configs/ppo_speed_fast.yaml configs/sac_speed_fast.yaml",
        "code": [*ENGINE, "agents/training.py", "agents/solve.py", "train.py", "configs/ppo_speed_fast.yaml",
                 "configs/sac_speed_fast.yaml"],
    },
    "docs/regression.json": {
        "command": "python benchmarks/regression.py --base 7c2847a --rounds 3 --json docs/regression.json",
        "code": ENGINE,
    },
    "docs/scaling.json": {
        "command": "python benchmarks/scaling.py --json docs/scaling.json",
        "code": ENGINE,
    },
    "docs/cold_start.json": {
        "command": "python benchmarks/cold_start.py --rounds 3 --json docs/cold_start.json",
        "code": [*ENGINE, "swimmer_env/__init__.py", "swimmer_env/compile_notice.py"],
    },
    "docs/performance_log/control_compute.json": {
        "command": "python benchmarks/control_compute.py --json docs/performance_log/control_compute.json",
        "code": [*ENGINE, "agents/inference.py", "agents/planning.py", "benchmarks/control_compute.py"],
    },
    "docs/performance_log/render_speed.json": {
        "command": "python benchmarks/render_speed.py --json docs/performance_log/render_speed.json",
        "code": ["swimmer_env/render.py"],
    },
    "docs/performance_log/main_job.json": {
        "command": "python benchmarks/main_job.py --json docs/performance_log/main_job.json",
        "code": [*ENGINE, "agents/training.py", "agents/solve.py", "train.py", "evaluate.py", "evaluation/compare",
                 "configs/ppo_speed_fast.yaml", "configs/consistent_ppo_speed_fast.yaml"],
    },
    "docs/performance_log/score_speed.json": {
        "command": "python benchmarks/score_speed.py --rounds 3 --json docs/performance_log/score_speed.json",
        "code": [*ENGINE, "swimmer_env/runner.py", "swimmer_env/benchmark", "agents/runs.py"],
    },
    "docs/performance_log/suite_duration.json": {
        "command": "python benchmarks/suite_duration.py --json docs/performance_log/suite_duration.json",
        "code": ["tests", "pyproject.toml"],
    },
}  # fmt: skip


def record_commit(record: dict[str, Any]) -> str:
    """The commit a record measured: its ``commit``, or for the benchmarks that compare two trees the current
    one (``current``, or ``trees["current"]``), for a references file ``made["commit"]``; "" where it names none."""
    trees = record.get("trees", {})
    made = record.get("made", {})  # a references file: the commit its newest entries were measured at
    return str(record.get("commit") or record.get("current") or (trees.get("current") if trees else "")
               or made.get("commit") or "")  # fmt: skip


def stale_records(root: Path = ROOT) -> dict[str, list[str]]:
    """Each record of MEASURED_RECORDS whose code changed after the commit it names: the commits since."""
    import json

    stale = {}
    for record, entry in MEASURED_RECORDS.items():
        moved = changed_since(record_commit(json.loads((root / record).read_text())), entry["code"], root)
        if moved:
            stale[record] = moved
    return stale
