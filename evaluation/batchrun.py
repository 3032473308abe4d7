"""Run N swimmers with a vectorized gait at the control rate and measure them over the steady window:
the engine shared by the design sweep and the direct gait optimizer."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from gymnasium.utils import seeding

from agents.metrics import MIN_SWIMMING_SPEED, is_steady
from swimmer_env import integrate as kernel
from swimmer_env.batch import SwimmerBatch
from swimmer_env.env import DEFAULT_STEPS_PER_PERIOD, DEFAULT_SUBSTEPS
from swimmer_env.params import SwimmerParams

# (batch, step index) -> actions psi / psi_max of shape (N,)
GaitFunction = Callable[[SwimmerBatch, int], np.ndarray]


@dataclass
class SteadyMeans:
    """Means over the whole natural periods of the second half of the run, shape (N,) each; NaN where
    the swimmer left the valid range (``valid`` False)."""

    mean_speed: np.ndarray
    power_in: np.ndarray
    power_in_positive: np.ndarray
    power_tow: np.ndarray
    deformation_amplitude: np.ndarray
    valid: np.ndarray
    steady: np.ndarray  # the two halves of the window agree (agents.metrics.is_steady)
    trace: dict[str, np.ndarray] | None = None  # with record=True: t, psi, b per step, shape (steps, N)

    @property
    def cost_of_transport(self) -> np.ndarray:
        ok = (self.mean_speed > MIN_SWIMMING_SPEED) & self.steady & (self.power_in_positive > 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(ok, self.power_in_positive / self.mean_speed, np.nan)

    @property
    def efficiency_eta(self) -> np.ndarray:
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where((self.power_in > 0) & self.steady, self.power_tow / self.power_in, np.nan)


def run_gait_batch(
    params: SwimmerParams | Sequence[SwimmerParams],
    n: int,
    gait: GaitFunction,
    periods: int = 32,
    seed: int = 0,
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
    record: bool = False,
) -> SteadyMeans:
    """Every swimmer starts from the env's seeded rest state ``reset(seed=seed)`` and is driven by
    ``gait`` (clipped to [-1, 1]) for ``periods`` reference natural periods. ``record`` keeps the time
    at the start of each step, the applied psi / psi_max and b at its end."""
    dt = 2 * math.pi / steps_per_period
    batch = SwimmerBatch(params, n, dt, DEFAULT_SUBSTEPS)
    batch.reset(slice(None), [seeding.np_random(seed)[0] for _ in range(n)])
    n_steps = periods * steps_per_period
    first_steady = n_steps - (n_steps // 2) // steps_per_period * steps_per_period
    sums = np.zeros((n, 4))
    half_speed = np.zeros(n)  # speed summed over the first half of the window
    valid = np.ones(n, dtype=bool)
    b_min, b_max = np.full(n, np.inf), np.full(n, -np.inf)
    trace = (
        {"t": np.zeros((n_steps, n)), "psi": np.zeros((n_steps, n)), "b": np.zeros((n_steps, n))} if record else None
    )
    for step in range(n_steps):
        actions = np.clip(np.asarray(gait(batch, step), dtype=np.float64).reshape(n), -1.0, 1.0)
        if trace is not None:
            trace["t"][step], trace["psi"][step] = batch.time, actions
        q = batch.step(actions)
        if trace is not None:
            trace["b"][step] = batch.state[:, kernel.B]
        valid &= q.status == kernel.STATUS_VALID
        if step >= first_steady:
            if step < first_steady + (n_steps - first_steady) // 2:
                half_speed += q.mean_speed
            sums[:, 0] += q.mean_speed
            sums[:, 1] += q.power_in
            sums[:, 2] += q.power_in_positive
            sums[:, 3] += q.power_tow
            b_min = np.minimum(b_min, batch.state[:, kernel.B])
            b_max = np.maximum(b_max, batch.state[:, kernel.B])
    window = n_steps - first_steady
    mean = sums / window
    mean[~valid] = np.nan
    first_half = half_speed / (window // 2)
    second_half = (sums[:, 0] - half_speed) / (window - window // 2)
    amplitude = np.where(valid, 0.5 * (b_max - b_min), np.nan)
    steady = is_steady(first_half, second_half) & valid
    return SteadyMeans(mean[:, 0], mean[:, 1], mean[:, 2], mean[:, 3], amplitude, valid, steady, trace)


def cosine_gait(frequency_ratio: np.ndarray, amplitude: np.ndarray, natural_frequency: np.ndarray) -> GaitFunction:
    """psi / psi_max = amplitude cos(ratio omega_n t), sampled at the start of each control step."""

    def gait(batch: SwimmerBatch, step: int) -> np.ndarray:
        return amplitude * np.cos(frequency_ratio * natural_frequency * batch.time)

    return gait


def bang_bang_gait(
    amplitude: np.ndarray, phase: np.ndarray | float = 0.0, centre: np.ndarray | float = 0.0
) -> GaitFunction:
    """psi / psi_max = amplitude sign(sin(theta + phase)), theta the oscillator angle of
    (b - b0 - centre, bdot / omega_n): phase 0 is sign(bdot), the plain bang-bang (sign(0) = +1)."""

    def gait(batch: SwimmerBatch, step: int) -> np.ndarray:
        b = batch.state[:, kernel.B] - batch.b0 - centre
        bdot = batch.state[:, kernel.BDOT]
        theta = np.arctan2(bdot, b)  # bdot = +|.| at theta = pi/2: sin(theta) has the sign of bdot
        return amplitude * np.where(np.sin(theta + phase) >= 0.0, 1.0, -1.0)

    return gait
