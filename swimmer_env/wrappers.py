"""Gymnasium wrappers for the sensing and actuation a real vehicle has: one wrapper per stage of
``swimmer_env.sensing`` (noisy sensors, actuator latency, missing sensors, a size sensor alone), generated
from its registry, so a new stage is a wrapper without another line here. Each works with ``Wrapper(env)``
alone, takes the stage's own keywords, draws its randomness from the environment's ``np_random`` (so
``reset(seed=...)`` reproduces a noisy episode) and passes Gymnasium's ``check_env``.

* :class:`ObservationNoise`: Gaussian noise on each observed component of (u, b, bdot); ``std`` absolute,
  or relative (the default) to each component's typical range ``typical_range(params)``.
* :class:`ActionDelay`: ``steps`` control steps of latency; the actuator holds each command for one step
  (zero-order hold), and the first ``steps`` steps of an episode apply psi = 0.
* :class:`PartialObservation`: keep only some of u, b, bdot (default b and bdot: no speed sensor); the
  observed design components of ``observe_design`` are kept.
* :class:`SizeSensor`: b alone; bdot from its backward difference, u read as ``unknown_speed``.

The stage's settings read as the wrapper's attributes (``env.observed``, ``env.steps``, ``env.std``).
"""

from __future__ import annotations

import inspect
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import sensing
from .sensing import SensingContext, SensingStage, typical_range

__all__ = [
    "WRAPPERS",
    "ActionDelay",
    "ActionGain",
    "ObservationHistory",
    "ObservationNoise",
    "PartialObservation",
    "SensingWrapper",
    "SizeSensor",
    "observed_indices",
    "typical_range",
]


class SensingWrapper(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """One sensing stage around a single env (N = 1): commands through the stage on the way in,
    observations through it on the way out, its randomness from the env's ``np_random``."""

    stage_class: type[SensingStage] = SensingStage

    def __init__(self, env: gym.Env, *args: Any, **kwargs: Any) -> None:
        sensor = self.stage_class(*args, **kwargs)  # an unknown keyword reads as Python's own TypeError
        bound = inspect.signature(self.stage_class).bind(*args, **kwargs)
        bound.apply_defaults()
        gym.utils.RecordConstructorArgs.__init__(self, **bound.arguments)
        gym.Wrapper.__init__(self, env)
        self.sensor = sensor
        raw = env.observation_space
        self._low, self._high = raw.low, raw.high
        self._columns = self.sensor.columns(raw.shape[0])
        self.observation_space = spaces.Box(raw.low[self._columns], raw.high[self._columns], dtype=np.float32)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_") or "sensor" not in self.__dict__:
            raise AttributeError(name)
        try:
            return getattr(self.__dict__["sensor"], name)
        except AttributeError:
            raise AttributeError(f"{type(self).__name__} has no attribute {name!r}") from None

    def _sensed(self, observation: np.ndarray) -> np.ndarray:
        core = self.env.unwrapped
        context = SensingContext(
            np.zeros(1, np.intp), [core.params], [self.np_random], np.array([core.time]), self._low, self._high
        )
        return self.sensor.observe(np.asarray(observation, np.float64)[None], context)[0].astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        observation, info = self.env.reset(seed=seed, options=options)
        self.sensor.start(np.zeros((1, *self.action_space.shape), np.float32))
        return self._sensed(observation), info

    def step(self, action: np.ndarray):
        applied = self.sensor.act(np.asarray(action, dtype=np.float32)[None])[0]
        observation, reward, terminated, truncated, info = self.env.step(applied)
        return self._sensed(observation), reward, terminated, truncated, info


def _wrapper_of(stage_class: type[SensingStage]) -> type[SensingWrapper]:
    """The Gymnasium wrapper of one stage: its name, its docstring, its keywords after ``env``."""
    signature = inspect.signature(stage_class)
    env = inspect.Parameter("env", inspect.Parameter.POSITIONAL_OR_KEYWORD, annotation=gym.Env)
    wrapper = type(
        stage_class.__name__,
        (SensingWrapper,),
        {
            "stage_class": stage_class,
            "__doc__": f"{stage_class.__doc__}\n\n    (The Gymnasium wrapper of ``swimmer_env.sensing.{stage_class.__name__}``.)",
            "__module__": __name__,
        },
    )
    wrapper.__signature__ = signature.replace(parameters=[env, *signature.parameters.values()])
    return wrapper


# the Gymnasium wrappers, by the names of the sensing registry (a config's ``wrappers:`` list)
WRAPPERS: dict[str, type[SensingWrapper]] = {name: _wrapper_of(stage) for name, stage in sensing.SENSORS.items()}
ObservationNoise = WRAPPERS["ObservationNoise"]
ActionDelay = WRAPPERS["ActionDelay"]
ActionGain = WRAPPERS["ActionGain"]
ObservationHistory = WRAPPERS["ObservationHistory"]
PartialObservation = WRAPPERS["PartialObservation"]
SizeSensor = WRAPPERS["SizeSensor"]


def observed_indices(observed: Any, size: int) -> np.ndarray:
    """The observation columns ``PartialObservation`` keeps: the observed of u, b, bdot in that order, then
    every design column (3 .. size - 1)."""
    return sensing.PartialObservation(observed).columns(size)
