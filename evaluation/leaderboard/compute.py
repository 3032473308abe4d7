"""The leaderboard's entries: one score report (``swimmer_env.benchmark.score``) per (policy, task id, start),
each a JSON file ``<entries>/<env id>/<policy>[@<start>].json``, and what the pages read of them.

The committed policies are its first entries: the task's baselines at their tuned parameters (from the
references file), MPPI (run again at its tuned options and its actions scored: the same episodes as the
references' MPPI candidate) and each learned family (every committed seed a run of one report)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from agents.planning import reference_options, run_mppi
from agents.runs import load_run
from agents.task_policies import BASELINES, SequenceGait
from evaluation.references.compute import control_interval
from swimmer_env.benchmark import EVALUATION_SEEDS, Report, reference, score
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.benchmark.references import load_references
from swimmer_env.params import SwimmerParams


def entry_file(entries: Path, report: Report) -> Path:
    default = benchmark_id(report.env_id).start
    suffix = "" if report.start == default else f"@{report.start}"
    return entries / report.env_id / f"{report.policy}{suffix}.json"


def read_entries(entries: Path) -> list[Report]:
    """Every committed report under ``entries``, by (env id, start, policy)."""
    reports = [Report.read(path) for path in sorted(entries.glob("*/*.json"))]
    return sorted(reports, key=lambda r: (r.env_id, r.start, r.policy))


def _wanted(name: str, policies: set[str] | None) -> bool:
    return policies is None or name in policies


def baseline_reports(env_id: str, start: str, policies: set[str] | None = None) -> list[Report]:
    ends = reference(env_id, start)
    dt = control_interval(benchmark_id(env_id).model)
    out = []
    for name, candidate in ends.record["candidates"].items():
        if candidate["kind"] == "baseline" and _wanted(name, policies):
            policy = BASELINES[name].make(dt, **candidate["parameters"])
            out.append(score(policy, env_id, name=name, start=start, labels=[name]))
    return out


def mppi_report(env_id: str, start: str, samples: int | None = None) -> Report:
    """MPPI at the references' options (with ``samples`` per step where given, as a DAgger config's
    planner_samples labels); its actions, replayed through the score function, are its episodes."""
    bench, options = benchmark_id(env_id), reference_options(env_id, start, samples)
    result = run_mppi(SwimmerParams(model=bench.model), bench.task, list(EVALUATION_SEEDS), bench.steps, start,
                      **options)  # fmt: skip
    gait = SequenceGait(result.records["action"].T, control_interval(bench.model))
    return score(gait, env_id, name="mppi", start=start, labels=["mppi (its actions replayed)"])


def learned_reports(env_id: str, start: str, trained: Path, policies: set[str] | None = None) -> list[Report]:
    bench, out = benchmark_id(env_id), []
    for family in sorted(trained.glob(f"{bench.model}_{bench.task}_*")):
        paths = sorted(p.parent for p in family.glob("seed*/model.zip"))
        algo = family.name.rsplit("_", 1)[1]
        if paths and _wanted(algo, policies):
            runs = [load_run(p) for p in paths]
            out.append(score(runs, env_id, name=algo, start=start, labels=[str(p) for p in paths]))
    return out


def committed_reports(env_id: str, start: str, trained: Path, policies: set[str] | None = None) -> list[Report]:
    """Every committed policy's report on (task id, start), or only those named in ``policies``."""
    mppi = [mppi_report(env_id, start)] if _wanted("mppi", policies) else []
    return [*baseline_reports(env_id, start, policies), *mppi, *learned_reports(env_id, start, trained, policies)]


def starts(env_id: str) -> list[str]:
    """The starts the references hold for ``env_id``."""
    return [e["start"] for e in load_references()["entries"] if e["env_id"] == env_id]


def profile_matrix(reports: list[Report], env_ids: list[str]) -> np.ndarray:
    """(runs x episodes, task ids) normalised scores of one policy over the given ids (default starts)."""
    by_id = {r.env_id: r for r in reports if r.start == benchmark_id(r.env_id).start}
    return np.column_stack([np.ravel(by_id[i].normalized_scores) for i in env_ids])
