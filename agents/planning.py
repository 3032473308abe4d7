"""Model-based baselines for the tasks, with the batched engine as the model.

* :func:`best_sequence`: the direct optimizer of an open-loop sequence of held actions over a whole
  episode (the cross-entropy method: candidates drawn around a mean, the best tenth kept, repeated), each
  generation one batched run of ``swimmer_env.runner.run_gait``. For the sprint it bounds what any policy
  can do from a given start.
* :func:`run_mppi`: model-predictive path integral control. At every control step each episode's state
  (and its task's state, as a planner knows it: the command now, the target) is copied into ``samples``
  planning swimmers, which run ``samples`` perturbed action sequences over ``horizon`` steps; the
  sequences are averaged with weights exp(return / temperature) into the plan, whose first action is
  applied and the rest shifted to warm-start the next step; where the task has one, a terminal reward scores
  what lies past the horizon. Its compute per control step is reported.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from gymnasium.utils import seeding

from agents.task_policies import SequenceGait
from swimmer_env.benchmark.episodes import env_actions
from swimmer_env.benchmark.references import reference
from swimmer_env.core import SwimmerCore
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait


def best_sequence(
    params: SwimmerParams,
    task: str,
    steps: int,
    start: str = "rest",
    seed: int = 0,
    samples: int = 512,
    generations: int = 40,
    score: str = "x",
    initial: np.ndarray | None = None,
    spread: float = 1.0,
) -> tuple[np.ndarray, float]:
    """The open-loop sequence (``steps`` held actions) maximising ``score`` at the end of the run ("x": the
    distance) by the cross-entropy method, from the episode ``seed`` starts in; returns (sequence, its score).
    ``initial`` warm-starts it (the first mean, and a candidate) with the first spread ``spread``. Candidates
    are the actions the env takes (float32), so the sequence replays exactly through ``gymnasium.make``."""
    rng = np.random.default_rng(seed)
    mean = np.zeros(steps) if initial is None else env_actions(initial)
    std = np.full(steps, float(spread))
    best, best_score = mean.copy(), -np.inf
    dt = SwimmerCore(1, params=params).dt
    for _ in range(generations):
        candidates = env_actions(mean + std * rng.standard_normal((samples, steps)))
        candidates[0] = best
        run = run_gait(SequenceGait(candidates, dt), params, seed, steps, num_swimmers=samples, start=start,
                       record="all", info_level="minimal", task=task)  # fmt: skip
        scores = run[score][-1]
        order = np.argsort(scores)[::-1]
        if scores[order[0]] > best_score:
            best, best_score = candidates[order[0]].copy(), float(scores[order[0]])
        elite = candidates[order[: samples // 10]]
        mean, std = elite.mean(axis=0), np.maximum(elite.std(axis=0), 0.05)
    return best, best_score


@dataclass
class MPPIResult:
    records: dict[str, np.ndarray]  # (steps, episodes): x, u, reward, reward_task and the task's keys
    seconds_per_step: float  # wall time per control step, all episodes together
    swimmer_steps_per_step: int  # planning swimmer-steps per control step and episode (samples x horizon)


@dataclass(frozen=True)
class MPPISettings:
    """What an MPPI planner draws and weighs: ``run_mppi``'s keywords of the same names."""

    samples: int = 256
    horizon: int = 16
    noise: float = 0.5
    temperature: float = 0.05
    preview: bool = False
    terminal: bool = True


def reference_options(env_id: str, start: str, samples: int | None = None) -> dict:
    """MPPI's options in the benchmark references for the task id and start (``run_mppi``'s keywords), with
    ``samples`` per step instead of theirs where given (a DAgger config's planner_samples)."""
    options = dict(reference(env_id, start).record["candidates"]["mppi"]["parameters"])
    return {**options, "samples": samples} if samples else options


def _planner_core(params: SwimmerParams, task: str, n: int, reward: str) -> SwimmerCore:
    return SwimmerCore(n, reward=reward, params=params, info_level="minimal", task=task)


def _load_plans(plant: SwimmerCore, planner: SwimmerCore, episodes: int, samples: int, preview: bool) -> None:
    src = np.repeat(np.arange(episodes), samples)
    dst = np.arange(episodes * samples)
    planner.batch.copy_swimmers(plant.batch, src, dst)
    planner.task.copy_from(plant.task, src, dst, preview)


def mppi_cores(params: SwimmerParams, task: str, seeds: list[int], start: str, reward: str,
               samples: int) -> tuple[SwimmerCore, SwimmerCore]:  # fmt: skip
    """The plant (one swimmer per episode, each reset as the env with that seed) and the planner's swimmers."""
    plant = SwimmerCore(len(seeds), reward=reward, params=params, info_level="minimal", task=task)
    plant.reset(slice(None), [seeding.np_random(s)[0] for s in seeds], {"start": start})
    return plant, _planner_core(params, task, len(seeds) * samples, reward)


def plan_step(plant: SwimmerCore, planner: SwimmerCore, plan: np.ndarray, rng: np.random.Generator,
              settings: MPPISettings) -> np.ndarray:  # fmt: skip
    """One MPPI update of ``plan`` (episodes, horizon) from the plant's states now: ``samples`` perturbed
    copies of it run on the planner's swimmers and are averaged with weights exp(return / temperature)."""
    episodes, samples, horizon = len(plan), settings.samples, settings.horizon
    _load_plans(plant, planner, episodes, samples, settings.preview)
    perturbed = np.clip(plan[:, None, :] + settings.noise * rng.standard_normal((episodes, samples, horizon)), -1, 1)
    perturbed[:, 0] = plan  # the current plan is one of the candidates
    returns = np.zeros(episodes * samples)
    flat = perturbed.reshape(episodes * samples, horizon)
    for j in range(horizon):
        within = ~planner.task_truncated()  # past the task's own horizon nothing counts
        out = planner.step_clipped(flat[:, j])
        valid = planner.batch.valid
        gain = planner.task.planning_reward(out.reward, out.task_info)  # the task's dense objective
        returns += within * np.where(valid, gain, -1e3)
    if settings.terminal:
        returns += ~planner.task_truncated() * planner.task.terminal_reward(out.task_info)
    returns = returns.reshape(episodes, samples)
    spread = np.maximum(returns.std(axis=1, keepdims=True), 1e-12)
    weights = np.exp((returns - returns.max(axis=1, keepdims=True)) / (settings.temperature * spread))
    weights /= weights.sum(axis=1, keepdims=True)
    return np.einsum("es,esh->eh", weights, perturbed)


def run_mppi(
    params: SwimmerParams,
    task: str,
    seeds: list[int],
    steps: int,
    start: str = "rest",
    reward: str = "speed",
    samples: int = 256,
    horizon: int = 16,
    noise: float = 0.5,
    temperature: float = 0.05,
    seed: int = 0,
    preview: bool = False,
    terminal: bool = True,
    env_precision: bool = True,
) -> MPPIResult:
    """MPPI over len(seeds) episodes at once (each started as the env with that seed); the temperature is
    relative to the spread of the returns at each step. With ``preview`` the planner knows what the vehicle
    cannot (the command profile to come, the current): with a long horizon, an estimate of the bound. With
    ``terminal`` the task's terminal reward (``Task.terminal_reward``) scores what lies past the horizon. With
    ``env_precision`` it acts as the env takes actions (float32), so its episodes replay exactly; without, in
    float64, as the planner did before (the hindsight bounds of docs/references_history were measured so)."""
    settings = MPPISettings(samples, horizon, noise, temperature, preview, terminal)
    plant, planner = mppi_cores(params, task, seeds, start, reward, samples)
    rng = np.random.default_rng(seed)
    plan = np.zeros((len(seeds), horizon))
    names = ("x", "u", "psi", "action", "reward", "reward_task", *plant.task.info(plant.batch.x))
    records = {name: np.zeros((steps, len(seeds))) for name in names}
    started = time.perf_counter()
    for k in range(steps):
        plan = plan_step(plant, planner, plan, rng, settings)
        action = env_actions(plan[:, 0]) if env_precision else np.clip(plan[:, 0], -1, 1)
        out = plant.step_clipped(action)
        values = {"x": plant.batch.x, "u": plant.batch.u, "reward": out.reward, "psi": out.psi, "action": action}
        values.update(out.task_info)
        for name in names:
            records[name][k] = values[name]
        plan = np.concatenate([plan[:, 1:], plan[:, -1:]], axis=1)
    elapsed = time.perf_counter() - started
    return MPPIResult(records, elapsed / steps, samples * horizon)
