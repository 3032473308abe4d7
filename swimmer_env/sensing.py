"""What a vehicle senses and how late it acts: stages with one interface (:class:`SensingStage`), batched over
N swimmers and composed by :class:`Sensing`, which the Gymnasium wrappers (``swimmer_env.wrappers``, N = 1,
one wrapper generated per stage), the SB3 VecEnv (``SwimmerVecEnv(sensing=...)``, a config's ``wrappers:``
list) and the batched runner (:class:`SensedGait`) all use.

* ``ObservationNoise``: Gaussian noise on u, b, bdot, ``std`` absolute or relative (the default) to each
  component's ``typical_range``; drawn from each swimmer's own generator (the env's ``np_random``), or,
  with one generator for the batch, component by component over the swimmers.
* ``ActionDelay``: ``steps`` control steps of latency (zero-order hold); psi = 0 before the first command.
* ``ActionGain``: the command times ``gain``, saturated at +-psi_max, so that a squashed policy can act at the
  bounds; part of the policy (``policy_side``: the analyses apply it too).
* ``ObservationHistory``: the last ``frames`` observations side by side (a frame stack), memory for a
  memoryless policy; part of the policy (the analyses apply it too).
* ``PartialObservation``: keep only ``observed`` of u, b, bdot (the observed design columns are kept).
* ``SizeSensor``: b alone; bdot is its backward difference over the last control step (0 at an episode's
  first) and u is unknown, replaced by ``unknown_speed`` (for a trained run, its normalisation mean, so that
  its normalised input carries no information).

``SENSORS`` is the registry, filled by defining a stage: a config's ``wrappers:`` names index it and the
Gymnasium wrappers of the same names are generated from it, so a new stage is one class.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .params import SwimmerParams

COMPONENTS = ("u", "b", "bdot")
TYPICAL_SPEED = 3.0  # L omega_n: about the fastest mean speed of the default vehicle (3.24, docs/optimality.md)


def typical_range(params: SwimmerParams) -> np.ndarray:
    """A typical span of (u, b, bdot) while swimming: the fastest gaits' mean speed, the stroke the
    excitation bound allows (2 psi_max / k_s, 0.05 for the paper's vehicle) and that stroke per natural
    time unit."""
    stroke = 2.0 * params.psi_max / params.stiffness
    return np.array([TYPICAL_SPEED, stroke, stroke * params.natural_frequency])


def standard_normal(rngs: np.random.Generator | Sequence[np.random.Generator], n: int) -> np.ndarray:
    """(n, 3) standard normals: three per swimmer from its own generator, or from one generator for all,
    component by component (u for every swimmer, then b, then bdot)."""
    if isinstance(rngs, np.random.Generator):
        return rngs.standard_normal((3, n)).T
    return np.stack([rng.standard_normal(3) for rng in rngs]) if n else np.zeros((0, 3))


def new_episodes(time: np.ndarray, last: np.ndarray) -> np.ndarray:
    """Where a swimmer's episode starts anew between two observations: it had no clock before (nan), or its
    clock ``time`` has not advanced past ``last`` (a reset; memory keyed to the clock starts over there)."""
    return ~(np.asarray(time, dtype=np.float64) > last)


@dataclass(frozen=True)
class SensingContext:
    """What a stage may read besides the observations: the rows' swimmers (``indices`` of the batch), their
    vehicles, their random generators (one per swimmer, or one for all), their clocks, and the bounds of the
    observations as they reach the stage (noise is clipped to them)."""

    indices: np.ndarray
    params: Sequence[SwimmerParams]
    rngs: Any
    time: np.ndarray
    low: np.ndarray
    high: np.ndarray


SENSORS: dict[str, type[SensingStage]] = {}


class SensingStage:
    """One stage of sensing or actuation over N swimmers. Each method passes its input through unchanged
    unless the stage overrides it; defining a subclass registers it in SENSORS under its class name."""

    policy_side = False  # a stage that is part of the policy itself: the analyses apply it too (ActionGain)

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        SENSORS[cls.__name__] = cls

    def columns(self, size: int) -> np.ndarray:
        """Which of the ``size`` observation columns that reach the stage it passes on, in order."""
        return np.arange(size)

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        """(rows, size) float64 observations -> (rows, len(columns(size))) float64."""
        return observations

    def act(self, actions: np.ndarray) -> np.ndarray:
        """(N, ...) the commands given -> the commands applied."""
        return actions

    def start(self, like: np.ndarray) -> None:
        """A new run of N = len(like) swimmers; ``like``: zero commands of their shape and dtype."""

    def reset(self, indices: np.ndarray) -> None:
        """Those swimmers start a new episode."""


class ObservationNoise(SensingStage):
    """Additive Gaussian noise on u, b, bdot: ``std`` (one number or one per component) is a fraction of
    each component's typical range (``relative=True``, the default: 0.02 is 2 %), or absolute."""

    def __init__(self, std: float | Sequence[float] = 0.02, relative: bool = True) -> None:
        values = (
            np.broadcast_to(np.asarray(std, dtype=float), (3,)).copy() if np.ndim(std) == 0 else np.asarray(std, float)
        )
        if values.shape != (3,) or not np.all(np.isfinite(values)) or np.any(values < 0):
            raise ValueError(f"ObservationNoise std must be a number >= 0 or three of them (u, b, bdot), got {std!r}")
        if not isinstance(relative, bool):
            raise ValueError(f"ObservationNoise relative must be True or False, got {relative!r}")
        self.std, self.relative = values, relative

    def scale(self, params: Sequence[SwimmerParams]) -> np.ndarray:
        """(N, 3) absolute standard deviations of u, b, bdot for each swimmer's vehicle."""
        if not self.relative:
            return np.broadcast_to(self.std, (len(params), 3))
        return self.std * np.stack([typical_range(p) for p in params])

    def apply(self, values: np.ndarray, params: Sequence[SwimmerParams], rngs) -> np.ndarray:
        """``values`` (N, 3) of u, b, bdot plus noise (float64)."""
        return np.asarray(values, np.float64) + self.scale(params) * standard_normal(rngs, len(values))

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        """Noise on u, b, bdot, clipped to the context's bounds."""
        noisy = observations.copy()
        noisy[:, :3] = self.apply(noisy[:, :3], context.params, context.rngs)
        return np.clip(noisy, context.low, context.high)


class ActionDelay(SensingStage):
    """``steps`` control steps of latency: the command pushed at step k comes out at step k + steps."""

    def __init__(self, steps: int = 1) -> None:
        if not (isinstance(steps, (int, np.integer)) and not isinstance(steps, bool) and steps >= 0):
            raise ValueError(f"ActionDelay steps must be an integer >= 0, got {steps!r}")
        self.steps = int(steps)
        self._pending: list[np.ndarray] = []

    def start(self, like: np.ndarray) -> None:
        """Every swimmer's pending commands at zero (psi = 0 for the first ``steps`` steps)."""
        self._pending = [np.zeros_like(like) for _ in range(self.steps)]

    def reset(self, indices: np.ndarray) -> None:
        """Those swimmers start a new episode: their pending commands at zero."""
        for pending in self._pending:
            pending[indices] = 0

    def act(self, commands: np.ndarray) -> np.ndarray:
        if self.steps == 0:
            return commands
        if not self._pending:
            self.start(commands)
        self._pending.append(np.array(commands, copy=True))
        return self._pending.pop(0)


class ActionGain(SensingStage):
    """The command times ``gain``, saturated at +-1 (psi_max): a squashed policy (SAC's tanh, which reaches +-1
    only in the limit) then acts at the bounds wherever its output is at least 1 / gain. Part of the policy, not
    of the vehicle: the analyses apply it to the run's actions too (``policy_side``)."""

    policy_side = True

    def __init__(self, gain: float = 1.25) -> None:
        if isinstance(gain, bool) or not isinstance(gain, (int, float)) or not np.isfinite(gain) or gain <= 0:
            raise ValueError(f"ActionGain gain must be a finite number > 0, got {gain!r}")
        self.gain = float(gain)

    def act(self, commands: np.ndarray) -> np.ndarray:
        commands = np.asarray(commands)
        return np.clip(commands * self.gain, -1.0, 1.0).astype(commands.dtype)


class ObservationHistory(SensingStage):
    """The last ``frames`` observations side by side, oldest first (what reaches the stage at this step and the
    ``frames - 1`` before it; at an episode's first steps its first observation stands in for those it has not
    had): a frame stack, as SB3's ``VecFrameStack`` or Gymnasium's ``FrameStackObservation(padding_type="reset")``
    give, so that a memoryless policy sees rates and what the unobserved current did. Part of the policy, not of
    the vehicle: the analyses apply it to the run's observations too (``policy_side``). A swimmer's episode starts
    anew where ``reset`` names it or where its clock has not advanced since its last observation."""

    policy_side = True

    def __init__(self, frames: int = 4) -> None:
        if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 1:
            raise ValueError(f"ObservationHistory frames must be an integer >= 1, got {frames!r}")
        self.frames = int(frames)
        self._time, self._stack = np.zeros(0), np.zeros((0, self.frames, 0))

    def columns(self, size: int) -> np.ndarray:
        return np.tile(np.arange(size), self.frames)

    def start(self, like: np.ndarray) -> None:
        self._time, self._stack = np.full(len(like), np.nan), np.zeros((len(like), self.frames, 0))

    def reset(self, indices: np.ndarray) -> None:
        self._time[indices] = np.nan

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        rows, size = context.indices, observations.shape[1]
        needed = int(np.max(rows)) + 1 if len(rows) else 0
        if self._stack.shape[2] != size or len(self._time) < needed:  # a first call, or a run of another shape
            self.start(np.zeros(max(needed, len(self._time))))
            self._stack = np.zeros((len(self._time), self.frames, size))
        stack = np.concatenate([self._stack[rows, 1:], observations[:, None, :]], axis=1)
        fresh = new_episodes(context.time, self._time[rows])
        stack[fresh] = observations[fresh, None, :]
        self._stack[rows], self._time[rows] = stack, context.time
        return stack.reshape(len(rows), self.frames * size)


class PartialObservation(SensingStage):
    """Observe only ``observed`` of (u, b, bdot) (default: b and bdot, no speed sensor); the design columns
    that ``observe_design`` appends are kept."""

    def __init__(self, observed: Sequence[str] | str = ("b", "bdot")) -> None:
        names = [observed] if isinstance(observed, str) else list(observed)
        if not names or len(set(names)) != len(names) or not set(names) <= set(COMPONENTS):
            raise ValueError(f"PartialObservation observed must be distinct names among {COMPONENTS}, got {observed!r}")
        self.observed = tuple(n for n in COMPONENTS if n in names)

    def columns(self, size: int) -> np.ndarray:
        """The observation columns kept: the observed of u, b, bdot in that order, then every design column."""
        return np.array([i for i, n in enumerate(COMPONENTS) if n in self.observed] + list(range(3, size)))

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        return observations[:, self.columns(observations.shape[1])]


class SizeSensor(SensingStage):
    """b alone: bdot is b's backward difference over the last control step (0 at an episode's first step)
    and u, unknown, reads ``unknown_speed``."""

    def __init__(self, unknown_speed: float = 0.0) -> None:
        if not (isinstance(unknown_speed, (int, float)) and np.isfinite(unknown_speed)):
            raise ValueError(f"SizeSensor unknown_speed must be a finite number, got {unknown_speed!r}")
        self.unknown_speed = float(unknown_speed)
        self._time, self._b = np.zeros(0), np.zeros(0)

    def start(self, like: np.ndarray) -> None:
        self._time, self._b = np.full(len(like), np.nan), np.zeros(len(like))

    def reset(self, indices: np.ndarray) -> None:
        self._time[indices] = np.nan  # no step to difference over: bdot reads 0

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        rows, b = context.indices, observations[:, 1].copy()
        step = context.time - self._time[rows]
        bdot = np.where(step > 0, (b - self._b[rows]) / np.where(step > 0, step, 1.0), 0.0)
        self._time[rows], self._b[rows] = context.time, b
        sensed = observations.copy()
        sensed[:, 0], sensed[:, 2] = self.unknown_speed, bdot
        return sensed


def build_sensors(items: Sequence[str | dict[str, dict] | SensingStage]) -> list[SensingStage]:
    """The stages of a config's ``wrappers:`` list (names or {name: keywords}, or stages), in order."""
    stages = []
    for item in items:
        if isinstance(item, SensingStage):
            stages.append(item)
            continue
        name, kwargs = (item, {}) if isinstance(item, str) else next(iter(item.items()))
        stages.append(SENSORS[name](**kwargs))
    return stages


class Sensing:
    """A chain of stages over N swimmers, applied as nested wrappers would be: observations through the
    stages in list order (innermost first), commands through them in the same order."""

    def __init__(self, items: Sequence[str | dict[str, dict] | SensingStage] = (), dtype: type = np.float32) -> None:
        """``dtype``: what each stage's output is rounded to before the next stage reads it (float32, the
        observation's dtype, as a chain of wrappers hands it on; float64 for the batched runner)."""
        self.stages = build_sensors(items)
        self.dtype = dtype

    def __bool__(self) -> bool:
        return bool(self.stages)

    def observation_columns(self, size: int) -> np.ndarray:
        """Which raw observation columns the chain's output holds, in order."""
        columns = np.arange(size)
        for stage in self.stages:
            columns = columns[stage.columns(len(columns))]
        return columns

    def observe(self, observations: np.ndarray, context: SensingContext) -> np.ndarray:
        """The sensed observations (float64) of the context's swimmers, each stage given the bounds of
        what reaches it."""
        out = np.asarray(observations, dtype=np.float64)
        for stage in self.stages:
            columns = stage.columns(out.shape[1])
            out = stage.observe(out, context).astype(self.dtype).astype(np.float64)
            context = replace(context, low=context.low[columns], high=context.high[columns])
        return out

    def select(self, observations: np.ndarray) -> np.ndarray:
        """Only the chain's observation layout (the partial observations), without noise."""
        return observations[:, self.observation_columns(observations.shape[1])]

    def policy_observe(self, observations: np.ndarray, time: np.ndarray) -> np.ndarray:
        """The observations as the analyses give a run's policy: the chain's layout (which sensors exist), with
        perfect sensors, and the stages that are part of the policy (an ``ObservationHistory``) applied in
        order; ``time``: each swimmer's clock (a history starts anew where it has not advanced)."""
        if not any(stage.policy_side for stage in self.stages):
            return self.select(observations)
        out = np.asarray(observations, dtype=np.float64)
        unbounded = np.full(out.shape[1], np.inf)
        context = SensingContext(np.arange(len(out)), [], None, np.asarray(time), -unbounded, unbounded)
        for stage in self.stages:
            out = stage.observe(out, context) if stage.policy_side else out[:, stage.columns(out.shape[1])]
        return out.astype(observations.dtype)

    def act(self, actions: np.ndarray) -> np.ndarray:
        for stage in self.stages:
            actions = stage.act(actions)
        return actions

    def policy_act(self, actions: np.ndarray) -> np.ndarray:
        """The actions through the stages that are part of the policy alone (``policy_side``), as the analyses
        apply a run's chain: its perfect sensing, no delay, its own action gain."""
        for stage in self.stages:
            if stage.policy_side:
                actions = stage.act(actions)
        return actions

    def start(self, like: np.ndarray) -> None:
        for stage in self.stages:
            stage.start(like)

    def reset(self, indices: np.ndarray) -> None:
        for stage in self.stages:
            stage.reset(indices)


@dataclass
class SensedGait:
    """``gait`` of the batched runner driven through imperfect sensing, as a chain of the same stages:
    relative sensor ``noise`` (one generator for the batch, ``seed``), only the ``observed`` components
    measured (all, or ``("b",)``: the :class:`SizeSensor`), and ``delay`` control steps of latency."""

    gait: Any
    noise: float = 0.0
    delay: int = 0
    observed: tuple[str, ...] = COMPONENTS
    unknown_speed: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.noise) and self.noise >= 0):
            raise ValueError(f"noise must be a fraction >= 0 of the typical range, got {self.noise!r}")
        if not (isinstance(self.delay, int) and self.delay >= 0):
            raise ValueError(f"delay must be an integer >= 0, got {self.delay!r}")
        if self.observed not in (COMPONENTS, ("b",)):
            raise ValueError(f"observed must be {COMPONENTS} or ('b',), got {self.observed!r}")
        self.continuous = False
        stages: list[SensingStage] = [ObservationNoise(self.noise)] if self.noise > 0 else []
        if self.observed == ("b",):
            stages.append(SizeSensor(self.unknown_speed))
        self.sensing = Sensing([*stages, ActionDelay(self.delay)], dtype=np.float64)
        self._rng = np.random.default_rng(self.seed)
        self._started = False

    def _measure(self, swimmers) -> Any:
        n = len(swimmers.b)
        if not self._started:
            self.sensing.start(np.zeros(n))
            self._started = True
        observations = swimmers.observations.astype(np.float64)
        observations[:, 1], observations[:, 2] = swimmers.b, swimmers.bdot
        unbounded = np.full(observations.shape[1], np.inf)
        context = SensingContext(np.arange(n), swimmers.params, self._rng, swimmers.time, -unbounded, unbounded)
        sensed = self.sensing.observe(observations, context)
        b, bdot = sensed[:, 1].copy(), sensed[:, 2].copy()
        return replace(swimmers, observations=sensed.astype(np.float32), b=b, bdot=bdot)

    def actions(self, swimmers) -> np.ndarray:
        command = np.asarray(self.gait.actions(self._measure(swimmers)), dtype=np.float64).reshape(-1)
        return self.sensing.act(command)
