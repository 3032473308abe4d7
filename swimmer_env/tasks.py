"""The task registry: what a swimmer is asked to do, each task one entry here.

A task adds observation components after [u, b, bdot] (and the observed design), turns the step's
quantities into its reward, draws what it needs at reset from the swimmer's own generator, and may end an
episode at its own horizon (truncation). Everything is batched over N swimmers and knows nothing of
Gymnasium, so the single env, both vector envs, the batched runner and the model-predictive baseline run
every task with the same code.

* ``cruise`` (default): swim fast (``reward="speed"``) or fast at a low energy cost (``"efficiency"``).
  Solved by open-loop periodic gaits.
* ``track``: follow a commanded speed u_cmd(t), piecewise constant, observed as an extra component.
* ``sprint``: the largest distance in a short horizon (2 natural periods), from rest or from the paper's
  inflated start (``options={"start": "inflated"}``).
* ``stop``: reach a target distance drawn at reset (observed as the distance left) and stay there.

Speeds and distances are scaled by the physics model's ``cosine_speed`` (the steady speed of the resonant
cosine at full amplitude, ``swimmer_env.models``), so every drawn command is one the vehicle can reach.
A new task is one ``Task`` subclass and its ``TASKS`` entry.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from .batch import uniform_draws
from .models import DEFAULT_STEPS_PER_PERIOD, get_model

DEFAULT_TASK = "cruise"


class Task:
    """One task over N swimmers: its per-swimmer state, extra observations, reward and horizon."""

    name: ClassVar[str]
    label: ClassVar[str]  # for tables and plots, never a key
    description: ClassVar[str]
    observation_doc: ClassVar[str]  # the extra observation components, in Gymnasium's words
    reward_doc: ClassVar[str]
    episode_end_doc: ClassVar[str]
    observation_names: ClassVar[tuple[str, ...]] = ()
    rewards: ClassVar[tuple[str, ...]] = ("speed",)  # the ``reward=`` values it accepts
    horizon_periods: ClassVar[float | None] = None  # its own truncation, in natural periods

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        self.num_swimmers = num_swimmers
        self.cosine_speed = get_model(model).cosine_speed
        if self.cosine_speed is None and self.name != DEFAULT_TASK:
            raise ValueError(f"task {self.name!r} needs the physics model's cosine_speed; model {model!r} has none")
        self.steps_per_period = steps_per_period
        self.dt = dt
        self.steps = np.zeros(num_swimmers, dtype=np.int64)  # control steps since the reset
        self.horizon = None if self.horizon_periods is None else round(self.horizon_periods * steps_per_period)

    # --- reset and step ---------------------------------------------------------------------------
    def reset(self, idx: np.ndarray, rng: Any) -> None:
        self.steps[idx] = 0

    def observe(self, x: np.ndarray) -> np.ndarray:
        """(N, k) float32 extra observations at positions ``x``."""
        return np.zeros((self.num_swimmers, 0), dtype=np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        k = len(self.observation_names)
        return np.zeros(k, np.float32), np.zeros(k, np.float32)

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The task's term of the reward for the step just taken (before ``advance``)."""
        return mean_speed

    def advance(self, skip: np.ndarray | None) -> None:
        """The clock of every swimmer not skipped this step moves on."""
        if skip is None:
            self.steps += 1
        else:
            self.steps[~skip] += 1

    def truncated(self) -> np.ndarray:
        """(N,) bool: the swimmers at the task's horizon."""
        if self.horizon is None:
            return np.zeros(self.num_swimmers, dtype=bool)
        return self.steps >= self.horizon

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """The task's info keys, (N,) arrays (after the step)."""
        return {}

    # --- planning -----------------------------------------------------------------------------------
    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray) -> None:
        """Give swimmers ``dst`` the task state of ``other``'s swimmers ``src`` as a planner knows it."""
        self.steps[dst] = other.steps[src]


class CruiseTask(Task):
    name = "cruise"
    label = "cruise"
    description = "swim fast, or fast at a low energy cost (open-loop gaits solve it)"
    observation_doc = "none beyond [u, b, bdot]"
    reward_doc = "the mean forward speed over the step; `efficiency`: minus the energy term"
    episode_end_doc = "the registration's time limit (32 periods for v0, 64 for v1)"
    rewards = ("speed", "efficiency")


class TrackTask(Task):
    """u_cmd(t) piecewise constant: levels uniform in LEVELS x cosine_speed, each held for a number of
    natural periods uniform in SEGMENT_PERIODS, drawn at reset (levels first, then durations)."""

    name = "track"
    label = "speed tracking"
    description = "follow a commanded speed, piecewise constant, drawn at reset"
    observation_names = ("u_cmd",)
    observation_doc = "u_cmd, the commanded speed now (L omega_n)"
    reward_doc = "minus the absolute error of the step's mean speed, -abs(u_step - u_cmd); `efficiency`: minus the energy term too"
    episode_end_doc = "the registration's time limit; the command changes every 4 to 12 natural periods"
    rewards = ("speed", "efficiency")
    LEVELS = (0.2, 0.8)  # of the model's cosine speed
    SEGMENT_PERIODS = (4.0, 12.0)
    MAX_SEGMENTS = 32  # enough for 128 periods at the shortest segments

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        super().__init__(num_swimmers, model, steps_per_period, dt)
        self.levels = np.zeros((num_swimmers, self.MAX_SEGMENTS))
        self.switch_steps = np.zeros((num_swimmers, self.MAX_SEGMENTS), dtype=np.int64)  # segment ends
        self.command = np.zeros(num_swimmers)  # u_cmd over the next step
        self._rows = np.arange(num_swimmers)

    def reset(self, idx: np.ndarray, rng: Any) -> None:
        super().reset(idx, rng)
        draws = uniform_draws(rng, idx, 2 * self.MAX_SEGMENTS)
        low, high = (f * self.cosine_speed for f in self.LEVELS)
        self.levels[idx] = low + (high - low) * draws[:, : self.MAX_SEGMENTS]
        a, b = self.SEGMENT_PERIODS
        lengths = np.round((a + (b - a) * draws[:, self.MAX_SEGMENTS :]) * self.steps_per_period).astype(np.int64)
        self.switch_steps[idx] = np.cumsum(lengths, axis=1)
        self._update(idx)

    def _update(self, idx: np.ndarray) -> None:
        segment = (self.switch_steps[idx] <= self.steps[idx, None]).sum(axis=1)
        self.command[idx] = self.levels[idx, np.minimum(segment, self.MAX_SEGMENTS - 1)]

    def observe(self, x: np.ndarray) -> np.ndarray:
        return self.command[:, None].astype(np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        low, high = (f * self.cosine_speed for f in self.LEVELS)
        return np.array([low], np.float32), np.array([high], np.float32)

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        return -np.abs(mean_speed - self.command)

    def advance(self, skip: np.ndarray | None) -> None:
        super().advance(skip)
        self._update(self._rows)

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        return {"u_cmd": self.command}

    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray) -> None:
        """The planner knows the command now, not when it will change: it plans for it held."""
        super().copy_from(other, src, dst)
        self.levels[dst] = other.command[src, None]
        self.command[dst] = other.command[src]


class SprintTask(Task):
    name = "sprint"
    label = "sprint"
    description = "the largest distance in 2 natural periods, from rest or from the inflated start"
    observation_names = ("time_left",)
    observation_doc = "time_left, the fraction of the horizon still to go (1 at the reset, 0 at its end)"
    reward_doc = "the mean forward speed over the step (the return is the distance over dt)"
    episode_end_doc = "truncated after 2 natural periods (32 steps at 16 per period)"
    horizon_periods = 2.0

    def observe(self, x: np.ndarray) -> np.ndarray:
        return (1.0 - self.steps / self.horizon)[:, None].astype(np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(1, np.float32), np.ones(1, np.float32)


class StopTask(Task):
    """A target distance uniform in TARGET x cosine_speed (in L: the cosine covers it in 1 to 4 time
    units at full speed), drawn at reset; 16 natural periods to get there and stay."""

    name = "stop"
    label = "stop at a mark"
    description = "reach a target distance drawn at reset and come to rest there"
    observation_names = ("distance_left", "time_left")
    observation_doc = "distance_left = target - x (L), then time_left, the fraction of the horizon still to go"
    reward_doc = (
        "minus the distance to the mark after the step over the target, -abs(target - x) / target: its sum "
        "weighs the time taken and the final error"
    )
    episode_end_doc = "truncated after 16 natural periods (256 steps at 16 per period)"
    horizon_periods = 16.0
    TARGET = (1.0, 4.0)

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        super().__init__(num_swimmers, model, steps_per_period, dt)
        self.target = np.ones(num_swimmers)

    def reset(self, idx: np.ndarray, rng: Any) -> None:
        super().reset(idx, rng)
        low, high = (f * self.cosine_speed for f in self.TARGET)
        self.target[idx] = low + (high - low) * uniform_draws(rng, idx, 1)[:, 0]

    def observe(self, x: np.ndarray) -> np.ndarray:
        left = self.target - x
        return np.column_stack([left, 1.0 - self.steps / self.horizon]).astype(np.float32)

    # |x| stays below u_max (467 at the defaults) times the horizon (about 100 time units): a finite box
    DISTANCE_BOUND = 1.0e5

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        bound = self.DISTANCE_BOUND
        return np.array([-bound, 0.0], np.float32), np.array([bound, 1.0], np.float32)

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        return -np.abs(self.target - x) / self.target

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        return {"distance_left": self.target - x}

    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray) -> None:
        super().copy_from(other, src, dst)
        self.target[dst] = other.target[src]


TASKS: dict[str, type[Task]] = {t.name: t for t in (CruiseTask, TrackTask, SprintTask, StopTask)}


def task_names() -> tuple[str, ...]:
    return tuple(TASKS)


def get_task(name: str) -> type[Task]:
    if name not in TASKS:
        raise ValueError(f"task must be one of {task_names()}, got {name!r}")
    return TASKS[name]


def make_task(
    name: str, num_swimmers: int, model: str, reward: str, steps_per_period: int = DEFAULT_STEPS_PER_PERIOD, dt=1.0
) -> Task:
    """The task ``name`` over N swimmers, with a one-line error for a reward it does not define."""
    cls = get_task(name)
    if reward not in cls.rewards:
        raise ValueError(f"task {name!r} takes reward in {cls.rewards}, got {reward!r}")
    return cls(num_swimmers, model, steps_per_period, dt)
