"""The benchmark's references measured: per (task id, start), per evaluation episode, the trivial reference (the
best fixed-amplitude cosine) and the best known, the best of every candidate on that episode.

The candidates: the task's baselines (their free parameters chosen on the tuning episodes), MPPI (tuned on
the tuning episodes, :func:`tune_mppi`), a search (MPPI with preview for a task whose
episodes hold something to know in advance; the cross-entropy optimizer of an open-loop sequence per episode
for the sprint), every committed learned run, and a refinement (the optimizer warm-started from the best
candidate's actions, where the episode is short enough for it: the sprint). Each candidate's score is its
recorded actions replayed through ``swimmer_env.benchmark.episode_records``, so the best known of an episode
is the score of an action sequence anyone can replay, and at least each candidate's by construction.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from agents.planning import best_sequence, run_mppi
from agents.runs import load_run
from agents.task_policies import BASELINES, Baseline, SequenceGait
from swimmer_env.benchmark import EVALUATION_SEEDS, TUNING_SEEDS, episode_records
from swimmer_env.benchmark.protocol import BenchmarkId
from swimmer_env.benchmark.references import REFERENCES_VERSION, actions_file
from swimmer_env.core import SwimmerCore
from swimmer_env.params import SwimmerParams

CEM = {"samples": 1024, "generations": 80}  # the sprint's search, per episode
# the actions of the bound estimates the pages used before the references (measured at 4a4b7d1; their scores in
# hindsight_bound_4a4b7d1.json), where the episodes and the score are still the same: a candidate each, so the
# best known is at least as good as the old bound on every such episode (to the float32 rounding of its actions:
# the old planner acted in float64)
PREVIOUS = Path(__file__).resolve().parents[2] / "docs" / "references_history" / "hindsight_bound_4a4b7d1_actions.npz"
REFINE = {"samples": 512, "generations": 40, "spread": 0.25}  # warm-started from the best candidate
QUICK = {"cem": {"samples": 32, "generations": 2}, "mppi": {"samples": 16, "horizon": 4}, "preview": (16, 1)}


@dataclass
class Candidate:
    """A controller's episodes: its score and its actions on each evaluation episode."""

    name: str
    kind: str  # baseline | planner | search | learned | refined
    scores: np.ndarray  # (episodes,)
    actions: np.ndarray  # (episodes, steps)
    parameters: dict[str, Any] = field(default_factory=dict)


def control_interval(model: str) -> float:
    return SwimmerCore(1, params=SwimmerParams(model=model)).dt


def measured(policy: Any, bench: BenchmarkId, start: str, name: str, kind: str, parameters=None) -> Candidate:
    """A policy's candidate: its episodes through the one scoring path."""
    records = episode_records(policy, bench.env_id, start)
    scores = bench.task_class.score(records)
    return Candidate(name, kind, np.asarray(scores, float), records["action"].T.copy(), dict(parameters or {}))


def replayed(actions: np.ndarray, bench: BenchmarkId, start: str, name: str, kind: str, parameters=None) -> Candidate:
    """An action sequence per episode, replayed open loop (a planner's or an optimizer's)."""
    gait = SequenceGait(np.asarray(actions, float), control_interval(bench.model))
    return measured(gait, bench, start, name, kind, parameters)


def tuned(baseline: Baseline, bench: BenchmarkId, start: str) -> dict[str, float]:
    """The grid point with the best mean score on the tuning episodes (from the same start)."""
    if not baseline.grid:
        return {}
    sign = 1.0 if bench.task_class.higher_is_better else -1.0
    dt, best, best_value = control_interval(bench.model), {}, -np.inf
    for values in itertools.product(*baseline.grid.values()):
        point = dict(zip(baseline.grid, values, strict=True))
        records = episode_records(baseline.make(dt, **point), bench.env_id, start, seeds=TUNING_SEEDS)
        value = sign * float(np.mean(bench.task_class.score(records)))
        if value > best_value:
            best, best_value = point, value
    return best


def baselines(bench: BenchmarkId, start: str) -> list[Candidate]:
    """The task's baselines but its open-loop search, each at its tuned point."""
    out, dt = [], control_interval(bench.model)
    for name in bench.task_class.baselines:
        baseline = BASELINES[name]
        if baseline.kind == "bound":
            continue
        point = tuned(baseline, bench, start)
        out.append(measured(baseline.make(dt, **point), bench, start, name, "baseline", point))
    return out


def mppi(bench: BenchmarkId, start: str, options: dict[str, Any]) -> Candidate:
    """MPPI without preview (what it cannot know it estimates), at its tuned options."""
    result = run_mppi(SwimmerParams(model=bench.model), bench.task, list(EVALUATION_SEEDS), bench.steps, start,
                      **options)  # fmt: skip
    return replayed(result.records["action"].T, bench, start, "mppi", "planner", options)


def search(bench: BenchmarkId, start: str, quick: bool = False) -> Candidate:
    """The search: MPPI with preview (the task's ``bound_search``), or for a task with nothing to preview the
    cross-entropy optimizer of each episode's open-loop sequence."""
    task, params = bench.task_class, SwimmerParams(model=bench.model)
    if task.previews:
        samples, factor = (
            QUICK["preview"] if quick else (task.bound_search["samples"], task.bound_search["horizon_factor"])
        )
        horizon = task.planning_horizon * factor
        result = run_mppi(params, bench.task, list(EVALUATION_SEEDS), bench.steps, start, samples=samples,
                          horizon=horizon, preview=True)  # fmt: skip
        return replayed(result.records["action"].T, bench, start, "mppi_preview", "search",
                        {"samples": samples, "horizon": horizon})  # fmt: skip
    cem = QUICK["cem"] if quick else CEM
    rows = [best_sequence(params, bench.task, bench.steps, start, seed=s, **cem)[0] for s in EVALUATION_SEEDS]
    return replayed(np.array(rows), bench, start, "open_loop_search", "search", cem)


def previous(bench: BenchmarkId, start: str) -> list[Candidate]:
    """The earlier estimates' actions on these episodes, replayed: the hindsight bound of docs/references_history
    where PREVIOUS holds it, and the best known of the references version before this one, so that a new
    version's best known is never below the last."""
    out = []
    key = f"{bench.env_id}|{start}"
    if PREVIOUS.is_file():
        with np.load(PREVIOUS) as data:
            if key in data.files:
                out.append(replayed(data[key], bench, start, "previous_bound", "previous", {"measured_at": "4a4b7d1"}))
    earlier = REFERENCES_VERSION - 1
    if earlier >= 1 and actions_file(earlier).is_file():
        with np.load(actions_file(earlier)) as data:
            if key in data.files:
                out.append(
                    replayed(data[key], bench, start, f"references_v{earlier}", "previous", {"version": earlier})
                )
    return out


def learned(bench: BenchmarkId, start: str, trained: Path) -> list[Candidate]:
    """Every committed run of the task and model: <trained>/<model>_<task>_<algo>/seed*/."""
    out = []
    for path in sorted(trained.glob(f"{bench.model}_{bench.task}_*/seed*/model.zip")):
        run_dir = path.parent
        name = f"{run_dir.parent.name.rsplit('_', 1)[1]}/{run_dir.name}"
        out.append(measured(load_run(run_dir), bench, start, name, "learned", {"run": str(run_dir)}))
    return out


def refined(bench: BenchmarkId, start: str, best: np.ndarray, quick: bool = False) -> Candidate | None:
    """The optimizer warm-started from each episode's best actions so far (the sprint: 32 steps)."""
    if bench.task_class.previews:
        return None  # hundreds of steps: the warm-started optimizer is not run (the search is MPPI's)
    options = {**REFINE, **(QUICK["cem"] if quick else {})}
    params = SwimmerParams(model=bench.model)
    rows = [best_sequence(params, bench.task, bench.steps, start, seed=s, initial=best[i], **options)[0]
            for i, s in enumerate(EVALUATION_SEEDS)]  # fmt: skip
    return replayed(np.array(rows), bench, start, "refined", "refined", options)


def best_of(candidates: list[Candidate], higher_is_better: bool) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Per episode the best candidate's score and actions, and its name."""
    sign = 1.0 if higher_is_better else -1.0
    table = np.array([sign * c.scores for c in candidates])
    winner = table.argmax(axis=0)
    scores = np.array([candidates[w].scores[i] for i, w in enumerate(winner)])
    actions = np.array([candidates[w].actions[i] for i, w in enumerate(winner)])
    return scores, actions, [candidates[w].name for w in winner]


# MPPI's free parameters, searched on the first MPPI_TUNE_EPISODES tuning episodes one at a time in this order
# (each at the best of the ones before, the others at their defaults: a coordinate search), its samples held at
# the default: the horizon as a multiple of the task's look-ahead, the temperature (relative to the returns'
# spread), the exploration noise (in actions)
MPPI_SEARCH = {"horizon": (0.5, 1.0, 2.0), "temperature": (0.02, 0.05, 0.2), "noise": (0.25, 0.5, 1.0)}
MPPI_TUNE_EPISODES = 4


def _mppi_score(bench: BenchmarkId, start: str, seeds: list[int], options: dict[str, Any]) -> float:
    result = run_mppi(SwimmerParams(model=bench.model), bench.task, seeds, bench.steps, start, **options)
    return float(np.mean(bench.task_class.score(result.records)))


def tune_mppi(bench: BenchmarkId, start: str, search: dict[str, tuple] = MPPI_SEARCH) -> dict[str, Any]:
    """MPPI's horizon, temperature and noise by a coordinate search over ``search`` on the tuning episodes:
    {"options": the best, "trials": every point tried with its mean score, "seeds"}."""
    task, seeds = bench.task_class, list(TUNING_SEEDS[:MPPI_TUNE_EPISODES])
    sign = 1.0 if task.higher_is_better else -1.0
    best: dict[str, Any] = {"horizon": task.planning_horizon}
    trials: list[dict[str, Any]] = []
    for key, values in search.items():
        scored = []
        for value in values:
            if key == "horizon":
                value = int(min(max(round(value * task.planning_horizon), 2), bench.steps))
            point = {**best, key: value}
            known = next((t for t in trials if t["options"] == point), None)
            if known is None:
                known = {"options": point, "score": _mppi_score(bench, start, seeds, point)}
                trials.append(known)
            scored.append(known)
        best = max(scored, key=lambda t: sign * t["score"])["options"]
    return {"options": best, "trials": trials, "seeds": seeds}
