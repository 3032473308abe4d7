"""Gymnasium wrappers for the sensing and actuation a real vehicle has: noisy sensors, actuator latency and
missing sensors. Each works with ``Wrapper(env)`` alone, draws its randomness from the environment's
``np_random`` (so ``reset(seed=...)`` reproduces a noisy episode) and passes Gymnasium's ``check_env``.

* :class:`ObservationNoise`: Gaussian noise on each observed component of (u, b, bdot); ``std`` absolute,
  or relative (the default) to each component's typical range ``typical_range(params)``.
* :class:`ActionDelay`: ``steps`` control steps of latency; the actuator holds each command for one step
  (zero-order hold), and the first ``steps`` steps of an episode apply psi = 0.
* :class:`PartialObservation`: keep only some of u, b, bdot (default b and bdot: no speed sensor); the
  observed design components of ``observe_design`` are kept.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .params import SwimmerParams
from .sensing import COMPONENTS, typical_range


def _swimmer_params(env: gym.Env) -> SwimmerParams:
    return env.unwrapped.params


class ObservationNoise(gym.ObservationWrapper, gym.utils.RecordConstructorArgs):
    """Additive Gaussian noise on u, b, bdot: ``std`` (one number or one per component) is a fraction of
    each component's typical range (``relative=True``, the default: 0.02 is 2 %), or absolute. Noisy
    observations are clipped to the observation space."""

    def __init__(self, env: gym.Env, std: float | Sequence[float] = 0.02, relative: bool = True) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, std=std, relative=relative)
        gym.ObservationWrapper.__init__(self, env)
        values = (
            np.broadcast_to(np.asarray(std, dtype=float), (3,)).copy() if np.ndim(std) == 0 else np.asarray(std, float)
        )
        if values.shape != (3,) or not np.all(np.isfinite(values)) or np.any(values < 0):
            raise ValueError(f"ObservationNoise std must be a number >= 0 or three of them (u, b, bdot), got {std!r}")
        if not isinstance(relative, bool):
            raise ValueError(f"ObservationNoise relative must be True or False, got {relative!r}")
        self.std, self.relative = values, relative

    def noise_scale(self) -> np.ndarray:
        """The absolute standard deviation of each of u, b, bdot for the current vehicle."""
        return self.std * typical_range(_swimmer_params(self.env)) if self.relative else self.std

    def observation(self, observation: np.ndarray) -> np.ndarray:
        noisy = observation.astype(np.float64).copy()
        noisy[:3] += self.noise_scale() * self.np_random.standard_normal(3)
        space = self.observation_space
        return np.clip(noisy, space.low, space.high).astype(np.float32)


class ActionDelay(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """``steps`` control steps of actuator latency (zero-order hold): the command given at step k acts
    at step k + steps; the first ``steps`` steps of each episode apply psi = 0."""

    def __init__(self, env: gym.Env, steps: int = 1) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, steps=steps)
        gym.Wrapper.__init__(self, env)
        if not (isinstance(steps, (int, np.integer)) and not isinstance(steps, bool) and steps >= 0):
            raise ValueError(f"ActionDelay steps must be an integer >= 0, got {steps!r}")
        self.steps = int(steps)
        self._pending: deque[np.ndarray] = deque()

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._pending = deque(np.zeros(self.action_space.shape, np.float32) for _ in range(self.steps))
        return self.env.reset(seed=seed, options=options)

    def step(self, action: np.ndarray):
        self._pending.append(np.asarray(action, dtype=np.float32).copy())
        return self.env.step(self._pending.popleft())


class PartialObservation(gym.ObservationWrapper, gym.utils.RecordConstructorArgs):
    """Observe only ``observed`` of (u, b, bdot) (default: b and bdot, no speed sensor); the design
    components that ``observe_design`` appends are kept."""

    def __init__(self, env: gym.Env, observed: Sequence[str] = ("b", "bdot")) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, observed=observed)
        gym.ObservationWrapper.__init__(self, env)
        self._keep = observed_indices(observed, env.observation_space.shape[0])
        self.observed = tuple(COMPONENTS[i] for i in self._keep if i < 3)
        low, high = env.observation_space.low[self._keep], env.observation_space.high[self._keep]
        self.observation_space = spaces.Box(low, high, dtype=np.float32)

    def observation(self, observation: np.ndarray) -> np.ndarray:
        return observation[self._keep]


def observed_indices(observed: Sequence[str] | str, size: int) -> np.ndarray:
    """The observation columns ``PartialObservation`` keeps: the observed of u, b, bdot in that order, then
    every design column (3 .. size - 1)."""
    names = [observed] if isinstance(observed, str) else list(observed)
    if not names or len(set(names)) != len(names) or not set(names) <= set(COMPONENTS):
        raise ValueError(f"PartialObservation observed must be distinct names among {COMPONENTS}, got {observed!r}")
    return np.array([i for i, n in enumerate(COMPONENTS) if n in names] + list(range(3, size)))


WRAPPERS = {cls.__name__: cls for cls in (ObservationNoise, ActionDelay, PartialObservation)}
