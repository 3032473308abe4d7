"""What a vehicle senses and how late it acts: one implementation, batched over N swimmers, used by the
Gymnasium wrappers (``swimmer_env.wrappers``, N = 1), the SB3 VecEnv (``SwimmerVecEnv(sensing=...)``, a
config's ``wrappers:`` list) and the batched runner (``SensedGait``).

* ``ObservationNoise``: Gaussian noise on u, b, bdot, ``std`` absolute or relative (the default) to each
  component's ``typical_range``; drawn from each swimmer's own generator (the env's ``np_random``), or,
  with one generator for the batch, component by component over the swimmers.
* ``ActionDelay``: ``steps`` control steps of latency (zero-order hold); psi = 0 before the first command.
* ``PartialObservation``: keep only ``observed`` of u, b, bdot (the observed design columns are kept).
* ``SizeSensor`` (the batched runner only): b alone; bdot is its backward difference over the last control
  step (0 at the first) and u is unknown, replaced by ``unknown_speed`` (a trained run's normalisation
  mean, so that its normalised input carries no information).

``SENSORS`` is the registry: a config's ``wrappers:`` names index it and the Gymnasium wrappers of the same
names are built on its stages.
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


class ObservationNoise:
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

    def observe(self, observations: np.ndarray, params, rngs, low: np.ndarray, high: np.ndarray) -> np.ndarray:
        """(N, k) observations with noise on u, b, bdot, clipped to [low, high] (float32)."""
        noisy = observations.astype(np.float64)
        noisy[:, :3] = self.apply(noisy[:, :3], params, rngs)
        return np.clip(noisy, low, high).astype(np.float32)


class ActionDelay:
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

    def push(self, commands: np.ndarray) -> np.ndarray:
        if self.steps == 0:
            return commands
        if not self._pending:
            self.start(commands)
        self._pending.append(np.array(commands, copy=True))
        return self._pending.pop(0)


class PartialObservation:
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

    def apply(self, observations: np.ndarray) -> np.ndarray:
        return observations[:, self.columns(observations.shape[1])]


SENSORS: dict[str, type] = {cls.__name__: cls for cls in (ObservationNoise, ActionDelay, PartialObservation)}


def build_sensors(items: Sequence[str | dict[str, dict]]) -> list[Any]:
    """The stages of a config's ``wrappers:`` list (names or {name: keywords}), in order."""
    stages = []
    for item in items:
        name, kwargs = (item, {}) if isinstance(item, str) else next(iter(item.items()))
        stages.append(SENSORS[name](**kwargs))
    return stages


class Sensing:
    """A chain of stages over N swimmers, applied as nested wrappers would be: observation stages in list
    order (innermost first), action delays on the way in."""

    def __init__(self, items: Sequence[str | dict[str, dict]] = ()) -> None:
        self.stages = build_sensors(items)

    def __bool__(self) -> bool:
        return bool(self.stages)

    def observation_columns(self, size: int) -> np.ndarray:
        """Which raw observation columns the chain's output holds, in order."""
        columns = np.arange(size)
        for stage in self.stages:
            if isinstance(stage, PartialObservation):
                columns = columns[stage.columns(len(columns))]
        return columns

    def observe(self, observations: np.ndarray, params: Sequence[SwimmerParams], rngs, low, high) -> np.ndarray:
        """The sensed observations of N swimmers (noise clipped to the raw box [low, high])."""
        out = np.asarray(observations)
        for stage in self.stages:
            if isinstance(stage, ObservationNoise):
                out = stage.observe(out, params, rngs, low, high)
            elif isinstance(stage, PartialObservation):
                columns = stage.columns(out.shape[1])
                out, low, high = out[:, columns], low[columns], high[columns]
        return out

    def select(self, observations: np.ndarray) -> np.ndarray:
        """Only the chain's observation layout (the partial observations), without noise."""
        return observations[:, self.observation_columns(observations.shape[1])]

    def act(self, actions: np.ndarray) -> np.ndarray:
        for stage in self.stages:
            if isinstance(stage, ActionDelay):
                actions = stage.push(actions)
        return actions

    def start(self, like: np.ndarray) -> None:
        for stage in self.stages:
            if isinstance(stage, ActionDelay):
                stage.start(like)

    def reset(self, indices: np.ndarray) -> None:
        for stage in self.stages:
            if isinstance(stage, ActionDelay):
                stage.reset(indices)


@dataclass
class SensedGait:
    """``gait`` of the batched runner driven through imperfect sensing: relative sensor ``noise`` (one
    generator for the batch, ``seed``), ``delay`` control steps of latency, and only the ``observed``
    components measured (all, or ``("b",)``: the size sensor)."""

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
        self._noise = ObservationNoise(self.noise)
        self._delay = ActionDelay(self.delay)
        self._rng = np.random.default_rng(self.seed)
        self._previous: tuple[np.ndarray, np.ndarray] | None = None

    def _measure(self, swimmers) -> Any:
        values = np.stack([swimmers.observations[:, 0].astype(np.float64), swimmers.b, swimmers.bdot], axis=1)
        if self.noise > 0:
            values = self._noise.apply(values, swimmers.params, self._rng)
        u, b, bdot = values[:, 0], values[:, 1].copy(), values[:, 2].copy()
        if self.observed == ("b",):  # the size sensor: bdot by differences, u unknown
            u = np.full(len(b), self.unknown_speed)
            previous_time, previous_b = self._previous or (swimmers.time, b)
            step = swimmers.time - previous_time
            bdot = np.where(step > 0, (b - previous_b) / np.where(step > 0, step, 1.0), 0.0)
            self._previous = (swimmers.time.copy(), b.copy())
        observations = swimmers.observations.copy()
        observations[:, :3] = np.stack([u, b, bdot], axis=1)
        return replace(swimmers, observations=observations.astype(np.float32), b=b, bdot=bdot)

    def actions(self, swimmers) -> np.ndarray:
        command = np.asarray(self.gait.actions(self._measure(swimmers)), dtype=np.float64).reshape(-1)
        return self._delay.push(command)
