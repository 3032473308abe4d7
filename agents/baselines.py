"""The hand-made gaits, each written once, as batched policies of the runner (``swimmer_env.runner``)
with Stable-Baselines3's ``predict`` on top.

Every gait's ``actions(swimmers)`` maps a :class:`~swimmer_env.runner.Swimmers` view of N swimmers to
psi / psi_max, shape (N,); gait parameters may be scalars or arrays of shape (N,) (one gait per
swimmer, as the sweeps and the optimizer use them). ``predict(observation, state, episode_start,
deterministic)`` takes raw observations [u, b, bdot] of shape (3,) or (n_envs, 3) and returns actions
of shape (1,) or (n_envs, 1), so a gait works wherever an SB3 model does (``evaluate_policy``, the
vector envs). Gaits that read the time keep each environment's step count in SB3's recurrent ``state``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from swimmer_env.models import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import Swimmers

DEFAULT_CONTROL_INTERVAL = 2.0 * math.pi / DEFAULT_STEPS_PER_PERIOD  # the env's default dt


def _check(name: str, value: Any, ok, allowed: str) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if not (np.all(np.isfinite(array)) and np.all(ok(array))):
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return array if array.ndim else float(array)


def _batched(observation: np.ndarray) -> tuple[np.ndarray, bool]:
    obs = np.asarray(observation, dtype=np.float32)
    if obs.ndim == 1 and obs.shape == (3,):
        return obs[None, :], False
    if obs.ndim != 2 or obs.shape[1] != 3:
        raise ValueError(f"observation must have shape (3,) or (n_envs, 3), got {obs.shape}")
    return obs, True


class Gait:
    """Base of the hand-made gaits: ``actions`` (batched) and SB3's ``predict``."""

    uses_time = False  # reads the time since reset (kept per environment in predict's state)
    continuous = False  # psi(t) evaluated by the kernel rather than held over the step
    dt = DEFAULT_CONTROL_INTERVAL  # control interval assumed by predict
    natural_frequency = 1.0  # omega_n assumed by predict
    b0 = SwimmerParams().b0  # resting size assumed by predict

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        raise NotImplementedError

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        obs, batched = _batched(observation)
        n = len(obs)
        steps = np.zeros(n, dtype=np.int64)
        if self.uses_time and state is not None:
            steps = np.asarray(state, dtype=np.int64).reshape(n).copy()
        if self.uses_time and episode_start is not None:
            steps[np.asarray(episode_start, dtype=bool).reshape(n)] = 0
        swimmers = Swimmers.from_observations(obs, steps * self.dt, self.b0, self.natural_frequency)
        actions = np.clip(np.broadcast_to(self.actions(swimmers), (n,)), -1.0, 1.0).astype(np.float32).reshape(n, 1)
        return (actions if batched else actions[0]), (steps + 1 if self.uses_time else state)


class HeldPolicy(Gait):
    """psi = level psi_max from the first step on, held: the simplest open-loop input (a step). Under the
    printed model the step rings the shell, and the ring keeps swimming (docs/findings.md)."""

    def __init__(self, level: float = 1.0) -> None:
        self.level = float(level)

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        return np.full(len(swimmers.time), self.level)


class ZeroPolicy(Gait):
    """psi = 0: no excitation (the swimmer only relaxes from its start state)."""

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        return np.zeros(len(swimmers.time))


class BangBangPolicy(Gait):
    """psi = amplitude psi_max sign(sin(theta + phase)), theta the oscillator angle of
    (b - b0 - centre, bdot): phase 0 and centre 0 is psi_max sign(bdot) (sign(0) = +1), saturated
    velocity feedback, a self-excited resonant gait that puts in the most energy per cycle the bound
    allows (from rest it starts by inflating). sin(theta + phase) has the sign of
    bdot cos(phase) + (b - b0 - centre) sin(phase), which is what is evaluated."""

    def __init__(self, amplitude: Any = 1.0, phase: Any = 0.0, centre: Any = 0.0) -> None:
        self.amplitude = _check("amplitude", amplitude, lambda a: (a > 0) & (a <= 1), "in (0, 1]")
        self.phase = _check("phase", phase, lambda a: a == a, "finite")
        self.centre = _check("centre", centre, lambda a: a == a, "finite")

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        offset = swimmers.b - swimmers.b0 - self.centre
        push = swimmers.bdot * np.cos(self.phase) + offset * np.sin(self.phase)
        return self.amplitude * np.where(push >= 0.0, 1.0, -1.0)


class CosinePolicy(Gait):
    """The paper's gait (eq. 16): psi = amplitude psi_max cos(frequency_ratio omega_n t + phase);
    ``frequency_ratio=1`` is the cosine at the natural frequency. Held over each control step from its
    value at the step's start, or with ``continuous=True`` evaluated by the kernel at every instant
    (the paper's reading, used by the reproduction).

    In ``predict`` time is t = k dt, k the steps since the environment's last reset, counted per
    environment in the recurrent ``state`` (an int array of shape (n_envs,)) that SB3 hands back;
    ``episode_start`` sets a counter back to 0. Call with ``state=None`` at the first step."""

    uses_time = True

    def __init__(
        self,
        frequency_ratio: Any = 1.0,
        amplitude: Any = 1.0,
        dt: float = DEFAULT_CONTROL_INTERVAL,
        natural_frequency: float = 1.0,
        phase: Any = 0.0,
        continuous: bool = False,
    ) -> None:
        self.frequency_ratio = _check("frequency_ratio", frequency_ratio, lambda a: a > 0, "finite and > 0")
        self.amplitude = _check("amplitude", amplitude, lambda a: (a >= 0) & (a <= 1), "in [0, 1]")
        self.dt = _check("dt", dt, lambda a: a > 0, "finite and > 0")
        self.natural_frequency = _check("natural_frequency", natural_frequency, lambda a: a > 0, "finite and > 0")
        self.phase = _check("phase", phase, lambda a: a == a, "finite")
        self.continuous = bool(continuous)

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

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        return self.amplitude * np.cos(self.frequency_ratio * swimmers.natural_frequency * swimmers.time + self.phase)

    def excitation(self, swimmers: Swimmers) -> np.ndarray:
        """(N, 4) rows of psi(t) in psi units, for ``continuous=True``."""
        n = len(swimmers.time)
        rows = np.zeros((n, 4))
        rows[:, 1] = self.amplitude * swimmers.psi_max
        rows[:, 2] = self.frequency_ratio * swimmers.natural_frequency
        rows[:, 3] = self.phase
        return rows


class FourierGait(Gait):
    """Open-loop periodic psi / psi_max = clip(a0 + sum_k a_k cos(k w t) + b_k sin(k w t), -1, 1) with
    w = ratio omega_n: one row of ``z`` = [ratio, a0, a1..aK, b1..bK] per swimmer (or one for all)."""

    uses_time = True

    def __init__(self, z: Any) -> None:
        self.z = np.atleast_2d(np.asarray(z, dtype=float))
        if self.z.shape[1] < 2 or self.z.shape[1] % 2:
            raise ValueError(f"z must have 2K + 2 columns [ratio, a0, a1..aK, b1..bK], got shape {self.z.shape}")

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        z = self.z
        harmonics = (z.shape[1] - 2) // 2
        phase = z[:, 0] * swimmers.natural_frequency * swimmers.time
        value = z[:, 1].copy() if len(z) > 1 else np.full(len(swimmers.time), z[0, 1])
        for k in range(1, harmonics + 1):
            value += z[:, 1 + k] * np.cos(k * phase) + z[:, 1 + harmonics + k] * np.sin(k * phase)
        return np.clip(value, -1.0, 1.0)


class PiecewiseGait(Gait):
    """Open-loop periodic piecewise-constant psi / psi_max: K equal segments of the period 2 pi / w,
    w = ratio omega_n, each held at its own level; one row of ``z`` = [ratio, v1..vK] per swimmer (or
    one for all), levels clipped to [-1, 1]."""

    uses_time = True

    def __init__(self, z: Any) -> None:
        self.z = np.atleast_2d(np.asarray(z, dtype=float))
        if self.z.shape[1] < 3:
            raise ValueError(f"z must have K + 1 >= 3 columns [ratio, v1..vK], got shape {self.z.shape}")

    def actions(self, swimmers: Swimmers) -> np.ndarray:
        segments = self.z.shape[1] - 1
        cycle = self.z[:, 0] * swimmers.natural_frequency * swimmers.time / (2.0 * np.pi)
        index = np.minimum((np.mod(cycle, 1.0) * segments).astype(int), segments - 1)
        levels = self.z[:, 1:] if len(self.z) > 1 else np.broadcast_to(self.z[:, 1:], (len(swimmers.time), segments))
        return np.clip(levels[np.arange(len(index)), index], -1.0, 1.0)
