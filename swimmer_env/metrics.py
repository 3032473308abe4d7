"""The one steady-window metrics function: every report's speed, eta and cost of transport.

The rule, once:

* the steady window is the last whole periods that fit in the second half of the run
  (``runner.steady_window``; periods of the natural frequency at the control rate, or of the
  excitation for the paper's continuous cosine);
* means over the window: speed (displacement / time), input power psi bdot, positive input power
  (psi bdot)^+, towing power P_tow;
* the gait is *steady* when it never left the valid range and the mean speeds of the window's two halves
  agree to 2 % (of the larger, at least 1e-3). A swimmer that strokes in the transient and then coasts
  is not steady: its window would show a cost of transport of 0;
* eta = mean P_tow / mean P_in, where P_in > 0 and the gait is steady; NaN otherwise;
* cost of transport = mean (psi bdot)^+ / mean u, where the gait is steady, swims (mean u > 1e-3) and
  puts positive work in; NaN otherwise;
* a swimmer that left the valid range has NaN for every mean.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from .runner import Run, run_gait

MIN_SWIMMING_SPEED = 1e-3
STEADY_TOLERANCE = 0.02


def is_steady(first_half_speed: np.ndarray, second_half_speed: np.ndarray) -> np.ndarray:
    first, second = np.asarray(first_half_speed, float), np.asarray(second_half_speed, float)
    scale = np.maximum(np.maximum(np.abs(first), np.abs(second)), MIN_SWIMMING_SPEED)
    return np.abs(second - first) <= STEADY_TOLERANCE * scale


def dominant_frequency(signal: np.ndarray, dt: float) -> np.ndarray:
    """Angular frequency of the largest non-DC peak of each column's spectrum (Hann window, parabolic
    refinement); 0 for a constant column. ``signal`` is (steps, N)."""
    y = signal - signal.mean(axis=0)
    steps = len(y)
    pad = 8 * steps
    spectrum = np.abs(np.fft.rfft(y * np.hanning(steps)[:, None], n=pad, axis=0))
    k = np.argmax(spectrum[1:], axis=0) + 1
    inner = (k >= 1) & (k < len(spectrum) - 1)
    kk = np.clip(k, 1, len(spectrum) - 2)
    cols = np.arange(y.shape[1])
    a, b, c = (np.log(spectrum[kk + d, cols] + 1e-300) for d in (-1, 0, 1))
    denom = a - 2 * b + c
    with np.errstate(divide="ignore", invalid="ignore"):
        shift = np.where(inner & (denom != 0), 0.5 * (a - c) / denom, 0.0)
    frequency = 2.0 * np.pi * (k + shift) / (pad * dt)
    return np.where(np.all(np.isclose(y, 0.0), axis=0), 0.0, frequency)


@dataclass
class SteadyMetrics:
    """Steady-window metrics of N swimmers, arrays of shape (N,)."""

    mean_speed: np.ndarray  # U / (L omega_n)
    mean_speed_body_lengths_per_s: np.ndarray  # U / L for the paper's vehicle
    efficiency_eta: np.ndarray  # mean P_tow / mean P_in
    cost_of_transport: np.ndarray  # mean (psi bdot)^+ / mean u
    mean_power_in: np.ndarray
    mean_power_in_positive: np.ndarray
    mean_power_tow: np.ndarray
    distance: np.ndarray  # x at the end of the run
    deformation_amplitude: np.ndarray  # (max b - min b) / 2 over the window
    dominant_frequency_ratio: np.ndarray  # dominant frequency of b(t) / omega_n
    steady_periods: np.ndarray
    steady: np.ndarray
    valid: np.ndarray

    def row(self, i: int) -> dict[str, float | bool]:
        """Swimmer i as plain Python values (NaN where a metric is undefined)."""
        return {key: values[i].item() for key, values in asdict(self).items()}


def steady_metrics(run: Run) -> SteadyMetrics:
    """The metrics of every swimmer of a run over its steady window."""
    window = run.window
    speed = run["mean_speed"][window]
    half = len(speed) // 2
    valid = run.valid
    steady = is_steady(speed[:half].mean(axis=0), speed[half:].mean(axis=0)) & valid
    mean = {
        name: np.where(valid, run[name][window].mean(axis=0), np.nan)
        for name in ("mean_speed", "power_in", "power_in_positive", "power_tow")
    }
    u, power_in, positive, tow = mean["mean_speed"], mean["power_in"], mean["power_in_positive"], mean["power_tow"]
    b = run["b"][window]
    omega_n = np.array([p.natural_frequency for p in run.params])
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = np.where((power_in > 0) & steady, tow / power_in, np.nan)
        cost = np.where((u > MIN_SWIMMING_SPEED) & steady & (positive > 0), positive / u, np.nan)
    return SteadyMetrics(
        mean_speed=u,
        mean_speed_body_lengths_per_s=u * np.array([p.natural_frequency_rad_s for p in run.params]),
        efficiency_eta=eta,
        cost_of_transport=cost,
        mean_power_in=power_in,
        mean_power_in_positive=positive,
        mean_power_tow=tow,
        distance=run["x"][-1].copy(),
        deformation_amplitude=np.where(valid, 0.5 * (b.max(axis=0) - b.min(axis=0)), np.nan),
        dominant_frequency_ratio=dominant_frequency(b, run.dt) / omega_n,
        steady_periods=np.full(len(u), (window.stop - window.start) / run.period_steps, dtype=float),
        steady=steady,
        valid=valid,
    )


def measure(gait, params, seeds, steps: int, **run_options) -> SteadyMetrics:
    """Run a gait through the batched runner (``runner.run_gait``, steady window recorded) and measure it."""
    return steady_metrics(run_gait(gait, params, seeds, steps, **run_options))
