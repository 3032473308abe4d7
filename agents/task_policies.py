"""Baselines for the feedback tasks (``swimmer_env.tasks``), as batched gaits of ``swimmer_env.runner``.

Each reads what the env observes: [u, b, bdot] then the task's components (u_cmd for track;
position_error for station), and the time since the reset.

``BASELINES`` is their registry, by name: a task names its baselines (``swimmer_env.tasks``), each entry says
how to build one from the control interval and which grid of its free parameters the tuning searches.

* :class:`PICosine` (track): the cosine at omega_n with its amplitude set by a PI controller on the speed
  error, with anti-windup (the integral stops while the amplitude is saturated in the error's direction).
* :class:`PIBangBang` (track): a square wave at omega_n, psi = +psi_max for a fraction ``duty`` of each
  period and -psi_max for the rest, the duty cycle (in [0, 1/2]) set by the same PI law.
* :class:`StationPI` (station): the cosine at omega_n with its amplitude set by a PID law on the position
  error (the integral learns the current the vehicle does not observe).
* :class:`SequenceGait`: an open-loop sequence of held actions, one per control step (the direct
  optimizer's pulses for sprint, ``agents.planning``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from agents.baselines import CosinePolicy, ZeroPolicy

U, CMD = 0, 3  # observation columns: u, then the first task component
POSITION_ERROR = 3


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


class StationPI(_Stateful):
    """The PI cosine on the position error: amplitude = clip(kp e + ki int e dt + kd de/dt, 0, 1) with
    e = -position_error (how far behind the mark, L) and de/dt its backward difference over the last step
    (0 at the first); psi = amplitude psi_max cos(omega_n t). The integral, with anti-windup, learns the
    thrust the unobserved current asks for."""

    def __init__(self, kp: float, ki: float, dt: float, kd: float = 0.0) -> None:
        self.kp, self.ki, self.kd, self.dt = float(kp), float(ki), float(kd), float(dt)

    def actions(self, swimmers) -> np.ndarray:
        memory = self._memory(swimmers, 2)  # the integral, the last error
        error = -swimmers.observations[:, POSITION_ERROR].astype(float)
        first = np.asarray(swimmers.time) == 0.0
        rate = np.where(first, 0.0, (error - memory[:, 1]) / self.dt)
        raw = self.kp * error + self.ki * memory[:, 0] + self.kd * rate
        saturated = ((raw >= 1.0) & (error > 0)) | ((raw <= 0.0) & (error < 0))
        memory[:, 0] += np.where(saturated, 0.0, error * self.dt)
        memory[:, 1] = error
        return np.clip(raw, 0.0, 1.0) * np.cos(swimmers.natural_frequency * swimmers.time)


class SequenceGait:
    """Open loop: action k of each swimmer's row of ``sequences`` at control step k (k = round(t / dt))."""

    def __init__(self, sequences: np.ndarray, dt: float) -> None:
        self.sequences = np.atleast_2d(np.asarray(sequences, dtype=float))
        self.dt = float(dt)

    def actions(self, swimmers) -> np.ndarray:
        k = np.minimum(np.round(np.asarray(swimmers.time) / self.dt).astype(int), self.sequences.shape[1] - 1)
        rows = np.arange(len(k)) % self.sequences.shape[0]
        return self.sequences[rows, k]


@dataclass(frozen=True)
class Baseline:
    """A task baseline: ``make(dt, **point)`` builds it for a grid point; ``kind`` "bound" marks the open-loop
    sequence the batched optimizer searches (``agents.planning.best_sequence``), which has no ``make``."""

    name: str
    label: str  # for tables and plots, never a key
    description: str = ""  # in words, for the glossary
    kind: str = "baseline"
    make: Callable[..., Any] | None = None
    grid: dict[str, tuple] = field(default_factory=dict)
    uses_start: bool = False  # measured from the task's start (rest or inflated) rather than from rest


FIXED_AMPLITUDES = {"amplitude": tuple(round(0.1 * k, 1) for k in range(1, 11))}  # the trivial reference: no feedback
PI_GAINS = {"kp": (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0), "ki": (0.0, 0.05, 0.1, 0.2, 0.4)}
STATION_GAINS = {"kp": (0.03, 0.1, 0.3, 1.0), "ki": (0.001, 0.003, 0.01, 0.03), "kd": (0.3, 1.0, 3.0, 10.0)}
BASELINES: dict[str, Baseline] = {
    b.name: b
    for b in (
        Baseline(
            "fixed_cosine",
            "the best fixed-amplitude cosine at omega_n",
            "the cosine at omega_n at one amplitude, the best on the tuning episodes, with no feedback: the tasks' "
            "trivial reference (normalised score 0)",
            make=lambda dt, amplitude: CosinePolicy(amplitude=amplitude, dt=dt),
            grid=FIXED_AMPLITUDES,
            uses_start=True,
        ),
        Baseline(
            "pi_cosine",
            "PI cosine",
            "the cosine at omega_n whose amplitude a PI controller sets from the speed error (track)",
            make=lambda dt, kp, ki: PICosine(kp, ki, dt),
            grid=PI_GAINS,
        ),
        Baseline(
            "pi_bang_bang",
            "PI bang-bang",
            "a square wave at omega_n whose duty cycle a PI controller sets from the speed error (track)",
            make=lambda dt, kp, ki: PIBangBang(kp, ki, dt),
            grid=PI_GAINS,
        ),
        Baseline(
            "escape",
            "escape (psi = 0)",
            "no excitation: the inflated body empties through the nozzle on its own (sprint)",
            make=lambda dt: ZeroPolicy(),
            uses_start=True,
        ),
        Baseline(
            "cosine",
            "cosine at omega_n",
            "the paper's cosine at full amplitude (sprint)",
            make=lambda dt: CosinePolicy(dt=dt),
            uses_start=True,
        ),
        Baseline(
            "open_loop_bound",
            "best open-loop pulse",
            "the sequence of held actions over the whole sprint that "
            "the batched cross-entropy optimizer finds; the sprint's bound (normalised score 1)",
            kind="bound",
            uses_start=True,
        ),
        Baseline(
            "station_pi",
            "PI cosine on the position error",
            "the cosine at omega_n whose amplitude a PID law sets from the position error; its integral learns the "
            "thrust the unobserved current asks for (station)",
            make=lambda dt, kp, ki, kd: StationPI(kp, ki, dt, kd),
            grid=STATION_GAINS,
        ),
    )
}
