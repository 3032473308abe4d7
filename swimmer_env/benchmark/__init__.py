"""The benchmark's public score function: any policy, any task id, the same numbers as the project's pages.

    import numpy as np
    from swimmer_env.benchmark import score

    report = score(lambda obs: np.ones((len(obs), 1)), "SizeChangingSwimmerSprint-v0")
    print(report.table()); report.write("my_policy.json")

A policy is a callable from a batch of observations (n, k) to a batch of actions (n, 1) or (n,), an object
with SB3's ``predict`` (an SB3 model: its deterministic action), a batched gait of ``swimmer_env.runner``, or
several of them (a list: e.g. one per training seed). A run directory or model.zip is loaded first by
``agents.runs.load_run`` (or ``python evaluate.py score PATH --env ID``). The protocol is
``swimmer_env.benchmark.protocol``; the references ``swimmer_env.benchmark.references``.
"""

from __future__ import annotations

import datetime
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

import swimmer_env

from ..provenance import head_commit
from ..tasks import get_task
from .episodes import PolicyError, run_batched, run_gymnasium
from .protocol import CHECKPOINT, DETERMINISTIC, EVALUATION_SEEDS, TUNING_SEEDS, BenchmarkId, benchmark_id
from .references import REFERENCES_VERSION, Reference, load_references, reference
from .report import BOOTSTRAP, Report, aggregates

__all__ = [
    "EVALUATION_SEEDS",
    "REFERENCES_VERSION",
    "TUNING_SEEDS",
    "PolicyError",
    "Report",
    "episode_records",
    "reference",
    "score",
]

ENGINES = ("batched", "gymnasium")


def episode_records(policy: Any, env_id: str, start: str | None = None, engine: str = "batched",
                    seeds: Sequence[int] = EVALUATION_SEEDS) -> dict[str, np.ndarray]:  # fmt: skip
    """The records (steps, episodes) of one policy on the evaluation episodes of ``env_id``: x, psi, the
    action taken, the task's reward term and its info keys."""
    bench = benchmark_id(env_id)
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {ENGINES}, got {engine!r}")
    if engine == "gymnasium" and hasattr(policy, "actions") and not hasattr(policy, "predict"):
        raise ValueError("a batched gait (actions(swimmers)) runs through engine='batched' only")
    run = run_batched if engine == "batched" else run_gymnasium
    return run(policy, bench, list(seeds), start or bench.start)


def run_measures(task: str, records: dict[str, np.ndarray]) -> dict[str, float]:
    """The task's further measures (``Task.score_details``) and how the policy acts: the mean of |action|
    and the share of steps at the bounds (|action| >= 0.99)."""
    action = np.abs(records["action"])
    return {**get_task(task).score_details(records), "mean_abs_action": float(action.mean()),
            "share_at_bounds": float((action >= 0.99).mean())}  # fmt: skip


def _protocol(bench: BenchmarkId, start: str, engine: str, data: dict[str, Any]) -> dict[str, Any]:
    return {
        "references_version": data["references_version"],
        "task": bench.task,
        "model": bench.model,
        "task_revision": get_task(bench.task).revision,
        "evaluation_seeds": list(EVALUATION_SEEDS),
        "tuning_seeds": list(TUNING_SEEDS),
        "episodes": len(EVALUATION_SEEDS),
        "steps": bench.steps,
        "start": start,
        "deterministic": DETERMINISTIC,
        "checkpoint": CHECKPOINT,
        "engine": engine,
        "bootstrap": BOOTSTRAP,
        "package_version": swimmer_env.__version__,
        "commit": head_commit(),
        "date": datetime.date.today().isoformat(),
    }


def _runs(policy: Any, labels: Sequence[str] | None) -> tuple[list[Any], list[str]]:
    if isinstance(policy, (str, Path)):
        raise TypeError(f"policy {str(policy)!r} is a path: load it with agents.runs.load_run(path), or run "
                        f"python evaluate.py score {policy} --env ID")  # fmt: skip
    policies = list(policy) if isinstance(policy, (list, tuple)) else [policy]
    labels = list(labels) if labels is not None else [f"run{i}" for i in range(len(policies))]
    if len(labels) != len(policies):
        raise ValueError(f"{len(labels)} labels for {len(policies)} policies")
    return policies, labels


def score(
    policy: Any, env_id: str, *, name: str = "policy", start: str | None = None, engine: str = "batched",
    labels: Sequence[str] | None = None, references: dict[str, Any] | None = None,
) -> Report:  # fmt: skip
    """Score ``policy`` (or a list of policies, one run each) on the evaluation episodes of the task id
    ``env_id`` from its start (``start``: another start the references hold, e.g. the sprint's "rest"),
    through the batched engine or ``gymnasium.make`` (``engine``; the same numbers), against the package's
    references (or ``references``, a references file's contents)."""
    bench = benchmark_id(env_id)
    start = start or bench.start
    data = references or load_references(REFERENCES_VERSION)
    ends: Reference = reference(bench.env_id, start, data)
    policies, labels = _runs(policy, labels)
    raw, measures = [], []
    for one in policies:
        records = episode_records(one, bench.env_id, start, engine)
        raw.append([float(v) for v in get_task(bench.task).score(records)])
        measures.append(run_measures(bench.task, records))
    normalized = ends.normalize(np.array(raw))
    return Report(
        policy=name, env_id=bench.env_id, start=start, runs=labels, raw_scores=raw,
        normalized_scores=normalized.tolist(), aggregates=aggregates(normalized.tolist()), measures=measures,
        beats_best_known=int(ends.beats_best_known(np.array(raw)).sum()),
        score_name=get_task(bench.task).score_name, higher_is_better=get_task(bench.task).higher_is_better,
        protocol=_protocol(bench, start, engine, data),
    )  # fmt: skip
