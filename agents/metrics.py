"""Steady-state gait metrics from a recorded episode (the spec's definitions)."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from swimmer_env.params import SwimmerParams

MIN_SWIMMING_SPEED = 1e-3
# A gait is steady when the mean speeds of the two halves of the steady window agree to 2 %. A swimmer
# that strokes during the transient and then coasts (slowing under drag, no input) is not: its window
# would show a cost of transport of 0. Such gaits get NaN for COT and eta and steady = False; so does a
# window without positive input work (no steady swimming against drag is possible without it).
STEADY_TOLERANCE = 0.02


def is_steady(first_half_speed: np.ndarray | float, second_half_speed: np.ndarray | float) -> np.ndarray | bool:
    first, second = np.asarray(first_half_speed, float), np.asarray(second_half_speed, float)
    scale = np.maximum(np.maximum(np.abs(first), np.abs(second)), MIN_SWIMMING_SPEED)
    return np.abs(second - first) <= STEADY_TOLERANCE * scale


@dataclass
class Trajectory:
    """Per control step of one episode (arrays of equal length): time at the end of the step, state at
    the end of the step, the held psi, and the step means the environment reports in ``info``."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    b: np.ndarray
    bdot: np.ndarray
    psi: np.ndarray
    mean_speed: np.ndarray
    power_in: np.ndarray
    power_in_positive: np.ndarray
    power_tow: np.ndarray
    terminated: bool = False


@dataclass
class GaitMetrics:
    mean_speed: float  # mean u over the steady part (nondimensional, U / (L omega_n))
    mean_speed_body_lengths_per_s: float  # U / L for the paper's vehicle
    efficiency_eta: float  # mean P_tow / mean P_in (spec eq. 17 reading)
    cost_of_transport: float  # mean (psi bdot)^+ / mean u: positive input energy per body length
    mean_power_in: float  # mean psi bdot
    mean_positive_power_in: float  # mean (psi bdot)^+
    distance: float  # x at the end of the episode (body lengths)
    deformation_amplitude: float  # (max b - min b) / 2 over the steady part
    dominant_frequency_ratio: float  # dominant frequency of b(t) over omega_n
    steady_periods: float  # length of the steady window in natural periods
    steady: bool = True  # the two halves of the window agree (see STEADY_TOLERANCE)

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def steady_window(n_steps: int, steps_per_period: int, transient_fraction: float = 0.5) -> slice:
    """The whole natural periods after the transient (by default the second half of the episode)."""
    first = int(np.ceil(n_steps * transient_fraction / steps_per_period) * steps_per_period)
    whole = (n_steps - first) // steps_per_period * steps_per_period
    if whole <= 0:
        raise ValueError(f"episode of {n_steps} steps has no whole natural period after the transient")
    return slice(n_steps - whole, n_steps)


def dominant_frequency(signal: np.ndarray, dt: float) -> float:
    """Angular frequency of the largest non-DC peak of the spectrum (Hann window, parabolic refinement)."""
    y = np.asarray(signal, float) - np.mean(signal)
    if np.allclose(y, 0.0):
        return 0.0
    n = len(y)
    pad = 8 * n
    spectrum = np.abs(np.fft.rfft(y * np.hanning(n), n=pad))
    k = int(np.argmax(spectrum[1:]) + 1)
    if 1 <= k < len(spectrum) - 1:
        a, b, c = np.log(spectrum[k - 1 : k + 2] + 1e-300)
        denom = a - 2 * b + c
        k = k + (0.5 * (a - c) / denom if denom != 0 else 0.0)
    return 2.0 * np.pi * k / (pad * dt)


def gait_metrics(traj: Trajectory, params: SwimmerParams, dt: float, steps_per_period: int) -> GaitMetrics:
    window = steady_window(len(traj.t), steps_per_period)
    speed = float(np.mean(traj.mean_speed[window]))
    half = (window.stop - window.start) // 2
    steady = bool(
        is_steady(
            np.mean(traj.mean_speed[window.start : window.start + half]),
            np.mean(traj.mean_speed[window.start + half : window.stop]),
        )
    )
    power_in = float(np.mean(traj.power_in[window]))
    positive = float(np.mean(traj.power_in_positive[window]))
    tow = float(np.mean(traj.power_tow[window]))
    b = traj.b[window]
    return GaitMetrics(
        mean_speed=speed,
        mean_speed_body_lengths_per_s=params.speed_to_body_lengths_per_second(speed),
        efficiency_eta=tow / power_in if power_in > 0 and steady else float("nan"),
        # a swimmer that does not swim (mean u below 1e-3), or only coasts, has no cost of transport
        cost_of_transport=positive / speed if speed > MIN_SWIMMING_SPEED and steady and positive > 0 else float("nan"),
        mean_power_in=power_in,
        mean_positive_power_in=positive,
        distance=float(traj.x[-1]),
        deformation_amplitude=float(0.5 * (b.max() - b.min())),
        dominant_frequency_ratio=dominant_frequency(b, dt) / params.natural_frequency,
        steady_periods=(window.stop - window.start) / steps_per_period,
        steady=steady,
    )
