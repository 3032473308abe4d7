"""The feedback tasks measured: every policy of every task under every physics model, on the same held-out
episodes (the env's seeded resets), through the one batched runner (MPPI runs its own plant and planner).

Per task one score, from the recorded steps, as its registry entry defines it (``Task.score``: the tracking
error, the sprint's distance at the horizon, station keeping's position error after arrival), with the
task's further measures (``Task.score_details``). The task names its baselines (``agents.task_policies.
BASELINES``); their free parameters are chosen on tuning episodes (seeds ``TUNE_SEEDS``) by a grid search and
measured on the evaluation episodes (``EVAL_SEEDS``); learned runs are measured on the same episodes and
reported per seed (the worst seed is the one the verdicts use).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import trim_mean

from agents.planning import best_sequence, run_mppi
from agents.runs import load_run, training_compute
from agents.task_policies import BASELINES, Baseline, SequenceGait
from swimmer_env.core import SwimmerCore
from swimmer_env.models import get_model
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait
from swimmer_env.tasks import get_task
from swimmer_env.tasks import task_steps as episode_steps

TUNE_SEEDS = list(range(8))
EVAL_SEEDS = list(range(1000, 1016))
MPPI_SEEDS = EVAL_SEEDS[:8]  # MPPI is the costly one: half the episodes
CEM = {"samples": 1024, "generations": 80}


def task_steps(task: str, model: str) -> int:
    """Control steps of one episode: the task's horizon, or the model's registered episode."""
    return episode_steps(task, get_model(model).max_episode_steps)


def score(task: str, records: dict[str, np.ndarray]) -> np.ndarray:
    """(episodes,) the task's score from a run's records (rows: steps)."""
    return get_task(task).score(records)


def run_policy(gait: Any, model: str, task: str, seeds: list[int], start: str = "rest") -> dict[str, np.ndarray]:
    params = SwimmerParams(model=model)
    run = run_gait(gait, params, seeds, task_steps(task, model), record="all", info_level="minimal", task=task,
                   start=start)  # fmt: skip
    return run.records


def evaluate(gait: Any, model: str, task: str, seeds: list[int], start: str = "rest") -> tuple[float, dict]:
    """The mean score over the episodes and how the policy acts: the mean of |psi| / psi_max and the share
    of steps at the bounds (|psi| >= 0.99 psi_max: bang-bang)."""
    records = run_policy(gait, model, task, seeds, start)
    return _summary(task, model, records)


def _summary(task: str, model: str, records: dict[str, np.ndarray]) -> tuple[float, dict]:
    """The mean score, and the details: how the policy acts, the task's measures, each episode's score."""
    scores = score(task, records)
    details = {**action_stats(records["psi"], model), **get_task(task).score_details(records)}
    return float(np.mean(scores)), {**details, "episode_scores": [float(v) for v in scores]}


def action_stats(psi: np.ndarray, model: str) -> dict[str, float]:
    action = np.abs(psi) / SwimmerParams(model=model).psi_max
    return {"mean_abs_action": float(action.mean()), "share_at_bounds": float((action >= 0.99).mean())}


def control_interval(model: str) -> float:
    return SwimmerCore(1, params=SwimmerParams(model=model)).dt


def _grid(make, grid: dict[str, tuple], model: str, task: str) -> tuple[dict[str, float], float]:
    """The grid point with the best mean score on the tuning episodes."""
    best, best_value = None, None
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    for values in itertools.product(*grid.values()):
        point = dict(zip(grid, values, strict=True))
        value = float(np.mean(score(task, run_policy(make(**point), model, task, TUNE_SEEDS))))
        if best_value is None or sign * value > sign * best_value:
            best, best_value = point, value
    return best, best_value


@dataclass
class PolicyScore:
    name: str
    kind: str  # baseline | planner | bound | learned
    scores: list[float]  # per learned seed (one entry for the others): the mean over the episodes
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def worst(self) -> float:
        return min(self.scores) if get_task(self.details["task"]).higher_is_better else max(self.scores)


def _baseline(baseline: Baseline, model: str, task: str, start: str, cem: dict[str, int]) -> PolicyScore:
    dt = control_interval(model)
    begin = start if baseline.uses_start else "rest"
    if baseline.kind == "bound":  # the open-loop sequence the batched optimizer finds
        steps = task_steps(task, model)
        sequence, _ = best_sequence(SwimmerParams(model=model), task, steps, begin, seed=0, **cem)
        value, acts = evaluate(SequenceGait(sequence, dt), model, task, EVAL_SEEDS, begin)
        return PolicyScore(
            baseline.name, "bound", [value], {"task": task, "sequence": sequence.tolist(), **cem, **acts}
        )
    point, tuned = (
        ({}, None) if not baseline.grid else _grid(lambda **p: baseline.make(dt, **p), baseline.grid, model, task)
    )
    value, acts = evaluate(baseline.make(dt, **point), model, task, EVAL_SEEDS, begin)
    tuning = {} if tuned is None else {"tuning_score": tuned}
    return PolicyScore(baseline.name, "baseline", [value], {"task": task, **point, **tuning, **acts})


def baselines(model: str, task: str, start: str, cem: dict[str, int] = CEM) -> list[PolicyScore]:
    """The task's baselines (its registry entry names them), each tuned on the tuning episodes where it has
    free parameters, measured on the evaluation episodes."""
    return [_baseline(BASELINES[name], model, task, start, cem) for name in get_task(task).baselines]


# MPPI's free parameters, searched on the tuning episodes one at a time in this order (each at the best of
# the ones before, the others at their defaults: a coordinate search), its samples held at the default: the
# horizon as a multiple of the task's look-ahead, the temperature (relative to the returns' spread), the
# exploration noise (in actions)
MPPI_SEARCH = {"horizon": (0.5, 1.0, 2.0), "temperature": (0.02, 0.05, 0.2), "noise": (0.25, 0.5, 1.0)}
MPPI_TUNE_SEEDS = TUNE_SEEDS[:4]


def _mppi_score(model: str, task: str, start: str, seeds: list[int], options: dict[str, Any]) -> float:
    result = run_mppi(SwimmerParams(model=model), task, seeds, task_steps(task, model), start, **options)
    return float(np.mean(score(task, result.records)))


def tune_mppi(model: str, task: str, start: str, search: dict[str, tuple] = MPPI_SEARCH) -> dict[str, Any]:
    """MPPI's horizon, temperature and noise by a coordinate search over ``search`` on the tuning episodes:
    {"options": the best, "trials": every point tried with its mean score}."""
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    look_ahead, steps = get_task(task).planning_horizon, task_steps(task, model)
    best: dict[str, Any] = {"horizon": look_ahead}
    trials: list[dict[str, Any]] = []
    for key, values in search.items():
        scored = []
        for value in values:
            if key == "horizon":
                value = int(min(max(round(value * look_ahead), 2), steps))
            point = {**best, key: value}
            known = next((t for t in trials if t["options"] == point), None)
            if known is None:
                known = {"options": point, "score": _mppi_score(model, task, start, MPPI_TUNE_SEEDS, point)}
                trials.append(known)
            scored.append(known)
        best = max(scored, key=lambda t: sign * t["score"])["options"]
    return {"options": best, "trials": trials, "seeds": MPPI_TUNE_SEEDS}


PLANNER_OPTIONS = ("horizon", "samples", "temperature", "noise")


def mppi_seconds_per_step(model: str, task: str, start: str, options: dict[str, Any]) -> float:
    """MPPI's compute per control step for one vehicle: one episode alone, 32 steps, after 2 steps of warm-up
    (a kernel that compiles or loads from numba's cache on its first call is not a control step's cost)."""
    chosen = {k: v for k, v in options.items() if k in PLANNER_OPTIONS}
    run_mppi(SwimmerParams(model=model), task, MPPI_SEEDS[:1], 2, start, **chosen)
    return run_mppi(SwimmerParams(model=model), task, MPPI_SEEDS[:1], 32, start, **chosen).seconds_per_step


def mppi(model: str, task: str, start: str, tune: bool = True, **options: Any) -> PolicyScore:
    """MPPI on the MPPI episodes, its horizon, temperature and noise tuned on the tuning episodes
    (:func:`tune_mppi`) unless ``options`` or ``tune=False`` set them; its compute per control step timed on
    one episode alone (32 steps), as a vehicle would run it."""
    tuning = tune_mppi(model, task, start) if tune and not options else None
    options = {"horizon": get_task(task).planning_horizon, **(tuning["options"] if tuning else {}), **options}
    params = SwimmerParams(model=model)
    result = run_mppi(params, task, MPPI_SEEDS, task_steps(task, model), start, **options)
    alone_seconds = mppi_seconds_per_step(model, task, start, options)
    value, measured = _summary(task, model, result.records)
    details = {
        "task": task,
        "seconds_per_step": alone_seconds,
        "swimmer_steps_per_step": result.swimmer_steps_per_step,
        "episodes": len(MPPI_SEEDS),
        **options,
        **({"tuning": tuning} if tuning else {}),
        **measured,
    }
    return PolicyScore("mppi", "planner", [value], details)


# the bound's search: MPPI that knows everything to come, sized by the task's bound_search; the check runs the
# first BOUND_CHECK_EPISODES episodes again with the larger search of its bound_check
BOUND_CHECK_EPISODES = 2


def _preview_mppi(model: str, task: str, start: str, seeds: list[int], search: dict, quick: bool) -> dict:
    horizon = (8 if quick else get_task(task).planning_horizon) * search["horizon_factor"]
    samples = 32 if quick else search["samples"]
    steps = task_steps(task, model)
    result = run_mppi(SwimmerParams(model=model), task, seeds, steps, start, samples=samples, horizon=horizon,
                      preview=True)  # fmt: skip
    return {"records": result.records, "samples": samples, "horizon": horizon}


def hindsight_bound(model: str, task: str, start: str, quick: bool = False) -> PolicyScore:
    """An estimate of the best any controller can do on each evaluation episode: MPPI with the whole
    episode known in advance (the command profile, the current) and a long horizon; ``check`` records how
    much more search (twice the samples, a longer horizon, on the first episodes) changed it."""
    found = _preview_mppi(model, task, start, EVAL_SEEDS, get_task(task).bound_search, quick)
    value, measured = _summary(task, model, found["records"])
    seeds = EVAL_SEEDS[:BOUND_CHECK_EPISODES]
    more = _preview_mppi(model, task, start, seeds, get_task(task).bound_check, quick)
    check = {
        "episodes": len(seeds),
        "samples": more["samples"],
        "horizon": more["horizon"],
        "score": float(np.mean(score(task, more["records"]))),
        "score_with_the_search": float(np.mean(measured["episode_scores"][: len(seeds)])),
    }
    details = {"task": task, "samples": found["samples"], "horizon": found["horizon"], "check": check, **measured}
    return PolicyScore("hindsight_bound", "bound", [value], details)


def predict_seconds(run, observation: np.ndarray, calls: int = 200, blocks: int = 5) -> float:
    """One vehicle's control step of a learned policy (the normalization and the forward pass), in seconds:
    the median over ``blocks`` blocks of ``calls`` calls, after a warm-up (torch's first calls are slow)."""
    for _ in range(calls // 4):
        run.predict(observation)
    times = []
    for _ in range(blocks):
        started = time.perf_counter()
        for _ in range(calls):
            run.predict(observation)
        times.append((time.perf_counter() - started) / calls)
    return float(np.median(times))


def learned(run_dirs: list[Path], model: str, task: str, start: str) -> PolicyScore | None:
    """Each run's mean score over the evaluation episodes, and the policy's compute per control step."""
    if not run_dirs:
        return None
    runs = [load_run(path) for path in run_dirs]
    measured = [evaluate(run, model, task, EVAL_SEEDS, start) for run in runs]
    scores = [value for value, _ in measured]
    per_step = predict_seconds(runs[0], np.zeros((1, 3 + len(get_task(task).observation_names)), np.float32))
    algo = runs[0].config.algo
    worst = int(np.argmin(scores) if get_task(task).higher_is_better else np.argmax(scores))
    every = [m[1]["episode_scores"] for m in measured]
    details = {
        "task": task,
        "runs": [str(p) for p in run_dirs],
        "seconds_per_step": per_step,
        **measured[worst][1],
        "seed_episode_scores": every,
        "training": [training_compute(path) for path in run_dirs],  # each seed's wall clock and steps
        "seed_actions": [{k: m[1][k] for k in ("mean_abs_action", "share_at_bounds")} for m in measured],
        "iqm": float(trim_mean(np.ravel(every), 0.25)),  # rliable's interquartile mean over seeds x episodes
    }
    return PolicyScore(f"learned_{algo}", "learned", scores, details)


def normalized(task: str, results: list[PolicyScore]) -> dict[str, float]:
    """Each policy's normalised score (a learned one's worst seed): 0 the task's trivial reference (its first
    baseline, the best fixed-amplitude cosine at omega_n), 1 the best bound estimate."""
    by_name = {r.name: r for r in results}
    trivial = by_name[get_task(task).baselines[0]].worst
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    bound = max((r.worst for r in results if r.kind == "bound"), key=lambda v: sign * v)
    span = bound - trivial
    return {r.name: (r.worst - trivial) / span if span else float("nan") for r in results}


def bound_violations(task: str, results: list[PolicyScore]) -> int:
    """How many (policy, seed, episode) scores beat the best bound estimate on that episode (0: it bounds them
    all). MPPI ran on the MPPI episodes only."""
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    bounds = [sign * np.array(r.details["episode_scores"]) for r in results if r.kind == "bound"]
    best, count = np.max(bounds, axis=0), 0
    for r in results:
        if r.kind == "bound":
            continue
        for scores in r.details.get("seed_episode_scores", [r.details["episode_scores"]]):
            ahead = best if len(scores) == len(best) else best[[EVAL_SEEDS.index(s) for s in MPPI_SEEDS]]
            count += int(np.sum(sign * np.array(scores) > ahead + 1e-12))
    return count
