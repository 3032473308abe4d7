"""Baselines for the feedback tasks (``swimmer_env.tasks``), as batched gaits of ``swimmer_env.runner``.

Each reads what the env observes: [u, b, bdot] then the task's components (u_cmd for track;
distance_left and time_left for stop), and the time since the reset.

* :class:`PICosine` (track): the cosine at omega_n with its amplitude set by a PI controller on the speed
  error, with anti-windup (the integral stops while the amplitude is saturated in the error's direction).
* :class:`PIBangBang` (track): a square wave at omega_n, psi = +psi_max for a fraction ``duty`` of each
  period and -psi_max for the rest, the duty cycle (in [0, 1/2]) set by the same PI law.
* :class:`StopRule` (stop): the cosine at omega_n with amplitude ``amplitude`` until the distance left
  falls below ``lead`` times the speed (the coast it predicts), then psi = ``after`` psi_max for the rest
  of the episode (-1: the membrane pressed on the hull, so it neither pumps nor jets).
* :class:`SequenceGait`: an open-loop sequence of held actions, one per control step (the direct
  optimizer's pulses for sprint, ``agents.planning``).
"""

from __future__ import annotations

import numpy as np

U, CMD = 0, 3  # observation columns: u, then the first task component
DISTANCE_LEFT = 3


class _Stateful:
    """A batched controller with per-swimmer memory, cleared where the time since the reset is 0."""

    def _memory(self, swimmers, size: int = 1) -> np.ndarray:
        n = len(swimmers.time)
        if getattr(self, "_state", None) is None or self._state.shape[0] != n:
            self._state = np.zeros((n, size))
        self._state[np.asarray(swimmers.time) == 0.0] = 0.0
        return self._state


class PICosine(_Stateful):
    """amplitude = clip(kp e + ki int e dt, 0, 1), e = u_cmd - u; psi = amplitude psi_max cos(omega_n t)."""

    def __init__(self, kp: float, ki: float, dt: float, upper: float = 1.0) -> None:
        self.kp, self.ki, self.dt, self.upper = float(kp), float(ki), float(dt), float(upper)

    def command(self, swimmers) -> np.ndarray:
        """The PI output in [0, upper] (updates the integral)."""
        memory = self._memory(swimmers)
        error = swimmers.observations[:, CMD].astype(float) - swimmers.observations[:, U].astype(float)
        raw = self.kp * error + self.ki * memory[:, 0]
        saturated = ((raw >= self.upper) & (error > 0)) | ((raw <= 0.0) & (error < 0))
        memory[:, 0] += np.where(saturated, 0.0, error * self.dt)
        return np.clip(raw, 0.0, self.upper)

    def actions(self, swimmers) -> np.ndarray:
        return self.command(swimmers) * np.cos(swimmers.natural_frequency * swimmers.time)


class PIBangBang(PICosine):
    """A square wave at omega_n whose duty cycle (the fraction of the period spent inflating, in [0, 1/2])
    is the PI output."""

    def __init__(self, kp: float, ki: float, dt: float) -> None:
        super().__init__(kp, ki, dt, upper=0.5)

    def actions(self, swimmers) -> np.ndarray:
        duty = self.command(swimmers)
        phase = np.mod(swimmers.natural_frequency * swimmers.time / (2 * np.pi), 1.0)
        return np.where(phase < duty, 1.0, -1.0)


class StopRule(_Stateful):
    """amplitude cos(omega_n t) until distance_left < lead u, then psi = after psi_max (latched)."""

    def __init__(self, lead: float, amplitude: float = 1.0, after: float = -1.0) -> None:
        self.lead, self.amplitude, self.after = float(lead), float(amplitude), float(after)

    def actions(self, swimmers) -> np.ndarray:
        stopped = self._memory(swimmers)
        u = swimmers.observations[:, U].astype(float)
        left = swimmers.observations[:, DISTANCE_LEFT].astype(float)
        stopped[:, 0] = np.maximum(stopped[:, 0], (left < self.lead * u).astype(float))
        cosine = self.amplitude * np.cos(swimmers.natural_frequency * swimmers.time)
        return np.where(stopped[:, 0] > 0, self.after, cosine)


class SequenceGait:
    """Open loop: action k of each swimmer's row of ``sequences`` at control step k (k = round(t / dt))."""

    def __init__(self, sequences: np.ndarray, dt: float) -> None:
        self.sequences = np.atleast_2d(np.asarray(sequences, dtype=float))
        self.dt = float(dt)

    def actions(self, swimmers) -> np.ndarray:
        k = np.minimum(np.round(np.asarray(swimmers.time) / self.dt).astype(int), self.sequences.shape[1] - 1)
        rows = np.arange(len(k)) % self.sequences.shape[0]
        return self.sequences[rows, k]
