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

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import sensing
from .params import SwimmerParams
from .sensing import typical_range

__all__ = ["WRAPPERS", "ActionDelay", "ObservationNoise", "PartialObservation", "observed_indices", "typical_range"]


def _swimmer_params(env: gym.Env) -> SwimmerParams:
    return env.unwrapped.params


class ObservationNoise(gym.ObservationWrapper, gym.utils.RecordConstructorArgs):
    """Additive Gaussian noise on u, b, bdot: ``std`` (one number or one per component) is a fraction of
    each component's typical range (``relative=True``, the default: 0.02 is 2 %), or absolute. Noisy
    observations are clipped to the observation space (``swimmer_env.sensing.ObservationNoise``)."""

    def __init__(self, env: gym.Env, std: float | Sequence[float] = 0.02, relative: bool = True) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, std=std, relative=relative)
        gym.ObservationWrapper.__init__(self, env)
        self.sensor = sensing.ObservationNoise(std, relative)
        self.std, self.relative = self.sensor.std, self.sensor.relative

    def noise_scale(self) -> np.ndarray:
        """The absolute standard deviation of each of u, b, bdot for the current vehicle."""
        return self.sensor.scale([_swimmer_params(self.env)])[0]

    def observation(self, observation: np.ndarray) -> np.ndarray:
        space = self.observation_space
        params = [_swimmer_params(self.env)]
        return self.sensor.observe(observation[None], params, [self.np_random], space.low, space.high)[0]


class ActionDelay(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """``steps`` control steps of actuator latency (zero-order hold): the command given at step k acts
    at step k + steps; the first ``steps`` steps of each episode apply psi = 0
    (``swimmer_env.sensing.ActionDelay``)."""

    def __init__(self, env: gym.Env, steps: int = 1) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, steps=steps)
        gym.Wrapper.__init__(self, env)
        self.sensor = sensing.ActionDelay(steps)
        self.steps = self.sensor.steps

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self.sensor.start(np.zeros((1, *self.action_space.shape), np.float32))
        return self.env.reset(seed=seed, options=options)

    def step(self, action: np.ndarray):
        return self.env.step(self.sensor.push(np.asarray(action, dtype=np.float32)[None])[0])


class PartialObservation(gym.ObservationWrapper, gym.utils.RecordConstructorArgs):
    """Observe only ``observed`` of (u, b, bdot) (default: b and bdot, no speed sensor); the design
    components that ``observe_design`` appends are kept (``swimmer_env.sensing.PartialObservation``)."""

    def __init__(self, env: gym.Env, observed: Sequence[str] = ("b", "bdot")) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, observed=observed)
        gym.ObservationWrapper.__init__(self, env)
        self.sensor = sensing.PartialObservation(observed)
        self.observed = self.sensor.observed
        self._keep = self.sensor.columns(env.observation_space.shape[0])
        low, high = env.observation_space.low[self._keep], env.observation_space.high[self._keep]
        self.observation_space = spaces.Box(low, high, dtype=np.float32)

    def observation(self, observation: np.ndarray) -> np.ndarray:
        return observation[self._keep]


def observed_indices(observed: Sequence[str] | str, size: int) -> np.ndarray:
    """The observation columns ``PartialObservation`` keeps: the observed of u, b, bdot in that order, then
    every design column (3 .. size - 1)."""
    return sensing.PartialObservation(observed).columns(size)


# the Gymnasium wrappers, by the names of the sensing registry (a config's ``wrappers:`` list)
WRAPPERS = {cls.__name__: cls for cls in (ObservationNoise, ActionDelay, PartialObservation)}
assert set(WRAPPERS) == set(sensing.SENSORS)
