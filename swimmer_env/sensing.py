"""What a vehicle senses and how late it acts, for the batched runner: ``SensedGait`` feeds any gait of
``swimmer_env.runner`` noisy, delayed or partial measurements, as the Gymnasium wrappers of
``swimmer_env.wrappers`` do for one environment (the same noise scale, ``typical_range``, and the same
zero-order-hold delay).

* noise: Gaussian, ``noise`` x the typical range of each of u, b, bdot (relative), from a seeded generator;
* delay: the command computed at step k acts at step k + ``delay`` (psi = 0 before);
* ``observed=("b",)``: a size sensor only: bdot is the backward difference of the measured b over the last
  control step (0 at the first), and u is unknown, replaced by ``unknown_speed`` (a trained run's
  normalisation mean, so that its normalised input carries no information).
"""

from __future__ import annotations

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


@dataclass
class SensedGait:
    """``gait`` driven through imperfect sensing: relative sensor ``noise``, ``delay`` control steps of
    latency, and only the ``observed`` components measured."""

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
        self._rng = np.random.default_rng(self.seed)
        self._queue: list[np.ndarray] = []
        self._previous: tuple[np.ndarray, np.ndarray] | None = None

    def _measure(self, swimmers) -> Any:
        u = swimmers.observations[:, 0].astype(np.float64)
        b, bdot = swimmers.b.copy(), swimmers.bdot.copy()
        if self.noise > 0:
            scale = np.stack([typical_range(p) for p in swimmers.params]) * self.noise
            u, b, bdot = (v + scale[:, i] * self._rng.standard_normal(len(u)) for i, v in enumerate((u, b, bdot)))
        if self.observed == ("b",):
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
        if self.delay == 0:
            return command
        if not self._queue:
            self._queue = [np.zeros_like(command) for _ in range(self.delay)]
        self._queue.append(command)
        return self._queue.pop(0)
