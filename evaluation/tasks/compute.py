"""The feedback tasks measured: every policy of every task under every physics model, on the same held-out
episodes (the env's seeded resets), through the one batched runner (MPPI runs its own plant and planner).

Per task one score, from the recorded steps (``score``): the tracking error (the mean of |u_step - u_cmd|
over the episode), the sprint's distance at the horizon, the stop's final error |target - x_T| / target.
The baselines' free parameters are chosen on tuning episodes (seeds ``TUNE_SEEDS``) by a grid search and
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

from agents.baselines import CosinePolicy, ZeroPolicy
from agents.planning import best_sequence, run_mppi
from agents.runs import load_run
from agents.task_policies import PIBangBang, PICosine, SequenceGait, StopRule
from swimmer_env.core import SwimmerCore
from swimmer_env.models import DEFAULT_STEPS_PER_PERIOD, get_model
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait
from swimmer_env.tasks import get_task

TUNE_SEEDS = list(range(8))
EVAL_SEEDS = list(range(1000, 1016))
MPPI_SEEDS = EVAL_SEEDS[:8]  # MPPI is the costly one: half the episodes
# MPPI's look-ahead per task, in control steps: a period for tracking, the whole sprint, four periods to
# see a coast to the mark (with 256 sampled sequences each)
MPPI_HORIZON = {"track": 16, "sprint": 32, "stop": 64}
CEM = {"samples": 1024, "generations": 80}
HIGHER_IS_BETTER = {"track": False, "sprint": True, "stop": False}
SCORE_NAMES = {"track": "tracking error (L omega_n)", "sprint": "distance (L)", "stop": "final error / target"}
PI_GAINS = {"kp": (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0), "ki": (0.0, 0.05, 0.1, 0.2, 0.4)}
STOP_RULE = {"lead": (5.0, 10.0, 20.0, 40.0, 80.0, 160.0, 320.0), "amplitude": (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)}


def task_steps(task: str, model: str) -> int:
    """Control steps of one episode: the task's horizon, or the model's registered episode."""
    horizon = get_task(task).horizon_periods
    return round(horizon * DEFAULT_STEPS_PER_PERIOD) if horizon is not None else get_model(model).max_episode_steps


def score(task: str, records: dict[str, np.ndarray]) -> np.ndarray:
    """(episodes,) the task's score from a run's records (rows: steps)."""
    if task == "track":
        return -records["reward_task"].mean(axis=0)
    if task == "sprint":
        return records["x"][-1]
    target = records["distance_left"][0] + records["x"][0]
    return np.abs(records["distance_left"][-1]) / target


def run_policy(gait: Any, model: str, task: str, seeds: list[int], start: str = "rest") -> dict[str, np.ndarray]:
    params = SwimmerParams(model=model)
    run = run_gait(gait, params, seeds, task_steps(task, model), record="all", info_level="minimal", task=task,
                   start=start)  # fmt: skip
    return run.records


def evaluate(gait: Any, model: str, task: str, seeds: list[int], start: str = "rest") -> tuple[float, dict]:
    """The mean score over the episodes and how the policy acts: the mean of |psi| / psi_max and the share
    of steps at the bounds (|psi| >= 0.99 psi_max: bang-bang)."""
    records = run_policy(gait, model, task, seeds, start)
    return float(np.mean(score(task, records))), action_stats(records["psi"], model)


def action_stats(psi: np.ndarray, model: str) -> dict[str, float]:
    action = np.abs(psi) / SwimmerParams(model=model).psi_max
    return {"mean_abs_action": float(action.mean()), "share_at_bounds": float((action >= 0.99).mean())}


def control_interval(model: str) -> float:
    return SwimmerCore(1, params=SwimmerParams(model=model)).dt


def _grid(make, grid: dict[str, tuple], model: str, task: str) -> tuple[dict[str, float], float]:
    """The grid point with the best mean score on the tuning episodes."""
    best, best_value = None, None
    sign = 1.0 if HIGHER_IS_BETTER[task] else -1.0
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
        return min(self.scores) if HIGHER_IS_BETTER[self.details["task"]] else max(self.scores)


def baselines(model: str, task: str, start: str, cem: dict[str, int] = CEM) -> list[PolicyScore]:
    dt, out = control_interval(model), []
    if task == "track":
        for name, cls in (("pi_cosine", PICosine), ("pi_bang_bang", PIBangBang)):
            gains, tuned = _grid(lambda kp, ki, cls=cls: cls(kp, ki, dt), PI_GAINS, model, task)
            value, acts = evaluate(cls(gains["kp"], gains["ki"], dt), model, task, EVAL_SEEDS)
            out.append(PolicyScore(name, "baseline", [value], {"task": task, **gains, "tuning_score": tuned, **acts}))
    elif task == "stop":
        rule, tuned = _grid(lambda lead, amplitude: StopRule(lead, amplitude), STOP_RULE, model, task)
        value, acts = evaluate(StopRule(**rule), model, task, EVAL_SEEDS)
        out.append(PolicyScore("stop_rule", "baseline", [value], {"task": task, **rule, "tuning_score": tuned, **acts}))
    else:
        for name, gait in (("escape", ZeroPolicy()), ("cosine", CosinePolicy(dt=dt))):
            value, acts = evaluate(gait, model, task, EVAL_SEEDS, start)
            out.append(PolicyScore(name, "baseline", [value], {"task": task, **acts}))
        sequence, _ = best_sequence(SwimmerParams(model=model), task, task_steps(task, model), start, seed=0, **cem)
        value, acts = evaluate(SequenceGait(sequence, dt), model, task, EVAL_SEEDS, start)
        details = {"task": task, "sequence": sequence.tolist(), **cem, **acts}
        out.append(PolicyScore("open_loop_bound", "bound", [value], details))
    return out


def mppi(model: str, task: str, start: str, **options: Any) -> PolicyScore:
    """MPPI on the MPPI episodes; its compute per control step timed on one episode alone (32 steps), as a
    vehicle would run it."""
    options = {"horizon": MPPI_HORIZON[task], **options}
    params = SwimmerParams(model=model)
    result = run_mppi(params, task, MPPI_SEEDS, task_steps(task, model), start, **options)
    alone = run_mppi(params, task, MPPI_SEEDS[:1], 32, start, **options)
    details = {
        "task": task,
        "seconds_per_step": alone.seconds_per_step,
        "swimmer_steps_per_step": result.swimmer_steps_per_step,
        "episodes": len(MPPI_SEEDS),
        **options,
        **action_stats(result.records["psi"], model),
    }
    return PolicyScore("mppi", "planner", [float(np.mean(score(task, result.records)))], details)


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
    worst = int(np.argmin(scores) if HIGHER_IS_BETTER[task] else np.argmax(scores))
    details = {"task": task, "runs": [str(p) for p in run_dirs], "seconds_per_step": per_step, **measured[worst][1]}
    return PolicyScore(f"learned_{algo}", "learned", scores, details)
