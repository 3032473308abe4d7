"""Hand-made excitation policies with Stable-Baselines3's ``predict`` signature.

Each takes raw (unnormalized) observations [u, b, bdot] of shape (3,) or (n_envs, 3) and returns
(actions, state) with actions psi / psi_max of shape (1,) or (n_envs, 1), so they can be used wherever an
SB3 model is (``evaluate_policy``, the evaluation scripts). They are stateless except the cosine, which
keeps each environment's step count in the recurrent ``state`` that SB3 passes back in.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

DEFAULT_CONTROL_INTERVAL = 2.0 * math.pi / 16  # the env's default dt (16 steps per natural period)


def _batched(observation: np.ndarray) -> tuple[np.ndarray, bool]:
    obs = np.asarray(observation, dtype=np.float64)
    if obs.ndim == 1:
        if obs.shape != (3,):
            raise ValueError(f"observation must have shape (3,) or (n_envs, 3), got {obs.shape}")
        return obs[None, :], False
    if obs.ndim != 2 or obs.shape[1] != 3:
        raise ValueError(f"observation must have shape (3,) or (n_envs, 3), got {obs.shape}")
    return obs, True


def _out(actions: np.ndarray, batched: bool) -> np.ndarray:
    actions = actions.astype(np.float32).reshape(-1, 1)
    return actions if batched else actions[0]


class _FeedbackPolicy:
    """A stateless policy: actions from the current observations only."""

    def _actions(self, obs: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        obs, batched = _batched(observation)
        return _out(self._actions(obs), batched), state


class ZeroPolicy(_FeedbackPolicy):
    """psi = 0: no excitation (the swimmer only relaxes from its start state)."""

    def _actions(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros(len(obs))


class BangBangPolicy(_FeedbackPolicy):
    """psi = psi_max sign(bdot) (sign(0) = +1): saturated velocity feedback, a self-excited resonant
    gait that puts in the most energy per cycle the bound allows. From rest it starts by inflating."""

    def __init__(self, amplitude: float = 1.0) -> None:
        if not (math.isfinite(amplitude) and 0 < amplitude <= 1):
            raise ValueError(f"amplitude must be in (0, 1], got {amplitude!r}")
        self.amplitude = float(amplitude)

    def _actions(self, obs: np.ndarray) -> np.ndarray:
        return self.amplitude * np.where(obs[:, 2] >= 0.0, 1.0, -1.0)


class CosinePolicy:
    """Open-loop psi = amplitude psi_max cos(frequency_ratio omega_n t), the paper's gait (eq. 16),
    sampled at the start of each control step and held over it; ``frequency_ratio=1`` is the cosine at
    the natural frequency.

    Time is t = k dt with k the number of steps since the environment's last reset, counted per
    environment in the recurrent ``state`` (an int array of shape (n_envs,)) that SB3 hands back at
    each call; ``episode_start`` (True after a reset, as ``evaluate_policy`` and the vector envs give it)
    sets a counter back to 0. Call with ``state=None`` at the first step of a rollout.
    """

    def __init__(
        self,
        frequency_ratio: float = 1.0,
        amplitude: float = 1.0,
        dt: float = DEFAULT_CONTROL_INTERVAL,
        natural_frequency: float = 1.0,
        phase: float = 0.0,
    ) -> None:
        for name, value in (("frequency_ratio", frequency_ratio), ("dt", dt), ("natural_frequency", natural_frequency)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be finite and > 0, got {value!r}")
        if not (math.isfinite(amplitude) and 0 <= amplitude <= 1):
            raise ValueError(f"amplitude must be in [0, 1], got {amplitude!r}")
        self.frequency_ratio = float(frequency_ratio)
        self.amplitude = float(amplitude)
        self.dt = float(dt)
        self.natural_frequency = float(natural_frequency)
        self.phase = float(phase)

    @classmethod
    def for_env(cls, env: Any, frequency_ratio: float = 1.0, amplitude: float = 1.0) -> CosinePolicy:
        """Read dt and omega_n from a SizeChangingSwimmer env (wrapped or not) or an SB3 VecEnv."""
        if hasattr(env, "get_attr"):
            dt = env.get_attr("dt")[0]
            omega = env.get_attr("params")[0].natural_frequency
        else:
            dt = env.unwrapped.dt
            omega = env.unwrapped.params.natural_frequency
        return cls(frequency_ratio, amplitude, dt=dt, natural_frequency=omega)

    def psi_fraction(self, t: np.ndarray) -> np.ndarray:
        """psi / psi_max at times t."""
        return self.amplitude * np.cos(self.frequency_ratio * self.natural_frequency * t + self.phase)

    def predict(
        self,
        observation: np.ndarray,
        state: np.ndarray | None = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, np.ndarray]:
        obs, batched = _batched(observation)
        n = len(obs)
        steps = np.zeros(n, dtype=np.int64) if state is None else np.asarray(state, dtype=np.int64).reshape(n).copy()
        if episode_start is not None:
            steps[np.asarray(episode_start, dtype=bool).reshape(n)] = 0
        actions = self.psi_fraction(steps * self.dt)
        return _out(actions, batched), steps + 1
