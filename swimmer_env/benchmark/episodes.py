"""Running a policy on the benchmark's episodes: through the batched engine (``swimmer_env.runner``, every
episode at once) or through ``gymnasium.make`` (one episode at a time), with the same records either way.

A policy is a batched gait of the runner (``actions(swimmers)``, e.g. ``agents.runs.TrainedRun``), an object
with SB3's ``predict(observations, deterministic=True)``, or a plain callable from a batch of observations
(n, k) to a batch of actions (n, 1) or (n,). What it returns is checked at every step: a wrong shape, a
non-finite value or an exception raises :class:`PolicyError`, one line naming the step and the episode.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from ..params import SwimmerParams
from ..runner import run_gait
from ..tasks import make_task
from .protocol import BenchmarkId

RECORDED = ("x", "psi", "reward_task")  # besides the task's own info keys


class PolicyError(ValueError):
    """A policy returned something the env cannot take, or raised (one line: the step, the episode)."""


def _episodes_text(seeds: Sequence[int]) -> str:
    return f"episode seed {seeds[0]}" if len(seeds) == 1 else f"episode seeds {seeds[0]}-{seeds[-1]}"


def checked_actions(actions: Any, seeds: Sequence[int], step: int) -> np.ndarray:
    """(n,) float64 actions from a policy's output for the episodes ``seeds`` at ``step``, or PolicyError."""
    n = len(seeds)
    try:
        values = np.asarray(actions, dtype=np.float64)
    except (TypeError, ValueError):
        raise PolicyError(f"the policy returned {type(actions).__name__} at step {step} ({_episodes_text(seeds)}); "
                          f"expected a numeric array of shape ({n}, 1) or ({n},)") from None  # fmt: skip
    if values.shape not in ((n, 1), (n,)):
        raise PolicyError(f"the policy returned shape {values.shape} at step {step} ({_episodes_text(seeds)}); "
                          f"expected ({n}, 1) or ({n},)")  # fmt: skip
    values = values.reshape(n)
    bad = ~np.isfinite(values)
    if bad.any():
        raise PolicyError(f"the policy returned {values[bad][0]} at step {step} (episode seed "
                          f"{seeds[int(np.argmax(bad))]}); actions must be finite, in [-1, 1]")  # fmt: skip
    return values


class _Predictor:
    """SB3's deterministic ``predict`` as observations -> actions, by SB3's protocol for a policy with memory:
    the state it returned handed back, ``episode_start`` true at each episode's first observation."""

    def __init__(self, policy: Any) -> None:
        self.policy, self.state, self.first = policy, None, True

    def new_episode(self) -> None:
        self.state, self.first = None, True

    def __call__(self, observations: np.ndarray) -> Any:
        starts = np.full(len(observations), self.first)
        actions, self.state = self.policy.predict(observations, self.state, starts, deterministic=True)
        self.first = False
        return actions


def as_callable(policy: Any) -> Callable[[np.ndarray], Any]:
    """observations -> actions: SB3's deterministic ``predict`` for an object that has one (its memory carried
    within an episode: ``_Predictor``), else the callable."""
    if hasattr(policy, "predict"):
        return _Predictor(policy)
    if callable(policy):
        return policy
    raise TypeError(
        f"a policy is a callable (observations -> actions), an object with predict() (an SB3 model) or a "
        f"batched gait with actions(swimmers); got {type(policy).__name__}"
    )


class _CheckedGait:
    """A gait of the runner from a policy, its every output checked (and counted by step)."""

    def __init__(self, policy: Any, seeds: Sequence[int]) -> None:
        self.gait = policy if hasattr(policy, "actions") else None
        self.call = None if self.gait is not None else as_callable(policy)
        self.seeds, self.step = list(seeds), 0

    def actions(self, swimmers) -> np.ndarray:
        try:
            raw = self.gait.actions(swimmers) if self.gait is not None else self.call(swimmers.observations)
        except PolicyError:
            raise
        except Exception as error:  # a client's policy may raise anything: one line that names where
            raise PolicyError(f"the policy raised {type(error).__name__}: {error} at step {self.step} "
                              f"({_episodes_text(self.seeds)})") from None  # fmt: skip
        actions = checked_actions(raw, self.seeds, self.step)
        self.step += 1
        return actions


def run_batched(policy: Any, bench: BenchmarkId, seeds: Sequence[int], start: str) -> dict[str, np.ndarray]:
    """Every episode at once through the batched runner: records (steps, episodes), the actions and the observed
    speed u included."""
    gait = _CheckedGait(policy, seeds)
    recorder = _ActionRecorder(gait)
    run = run_gait(recorder, SwimmerParams(model=bench.model), list(seeds), bench.steps, record="all",
                   info_level="minimal", task=bench.task, start=start)  # fmt: skip
    records = {k: run.records[k] for k in (*RECORDED, *task_info_keys(bench))}
    observed = run.records["u"].astype(np.float32).astype(np.float64)  # u as the observation gives it
    return {**records, "u": observed, "action": recorder.array()}


def task_info_keys(bench: BenchmarkId) -> tuple[str, ...]:
    """The task's own info keys (``Task.info``: the command, the position error, the current), from the task."""
    task = make_task(bench.task, 1, bench.model, "speed")
    return tuple(task.info(np.zeros(1)))


def env_actions(actions: np.ndarray) -> np.ndarray:
    """What the env acts on: the action space's float32, clipped to [-1, 1], as float64."""
    return np.clip(np.asarray(actions, dtype=np.float32), -1.0, 1.0).astype(np.float64)


class _ActionRecorder:
    """The actions a gait gave at each step as the env takes them (``env_actions``; what replays the episode)."""

    def __init__(self, gait: Any) -> None:
        self.gait, self.rows = gait, []

    def actions(self, swimmers) -> np.ndarray:
        actions = env_actions(self.gait.actions(swimmers))
        self.rows.append(actions)
        return actions

    def array(self) -> np.ndarray:
        return np.array(self.rows)


def run_gymnasium(policy: Any, bench: BenchmarkId, seeds: Sequence[int], start: str) -> dict[str, np.ndarray]:
    """One episode at a time through ``gymnasium.make(env_id)``, the policy given a batch of one observation."""
    call = as_callable(policy)
    env = gym.make(bench.env_id)
    columns: dict[str, list[np.ndarray]] = {}
    for seed in seeds:
        rows = _gym_episode(env, call, bench, seed, start)
        for key, values in rows.items():
            columns.setdefault(key, []).append(values)
    env.close()
    return {key: np.stack(values, axis=1) for key, values in columns.items()}


def _gym_episode(env: gym.Env, call: Callable, bench: BenchmarkId, seed: int, start: str) -> dict[str, np.ndarray]:
    observation, _ = env.reset(seed=seed, options={"start": start})
    if isinstance(call, _Predictor):
        call.new_episode()
    rows: dict[str, list[float]] = {}
    for step in range(bench.steps):
        try:
            raw = call(observation[None])
        except Exception as error:
            raise PolicyError(f"the policy raised {type(error).__name__}: {error} at step {step} "
                              f"(episode seed {seed})") from None  # fmt: skip
        action = env_actions(checked_actions(raw, [seed], step))
        observation, _, terminated, truncated, info = env.step(action.astype(np.float32))
        info = {**info, "action": float(action[0]), "u": float(observation[0])}
        for key in (*RECORDED, "u", "action", *task_info_keys(bench)):
            if key in info:
                rows.setdefault(key, []).append(float(info[key]))
        if terminated or truncated:
            break
    return {key: np.array(values) for key, values in rows.items()}
