"""Direct integration of the model with a continuous excitation psi(t) = offset + amplitude cos(omega t +
phase) (no control-rate hold), sampled on a uniform grid: the tool behind the paper reproduction and
the open-loop sweeps. Any number of swimmers at once, each with its own parameters and excitation."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import integrate as kernel
from .params import SwimmerParams


@dataclass
class SampledRun:
    """Arrays of shape (N, n_samples + 1) for states (index 0 = start) and (N, n_samples) for the
    interval means; ``status``/``stopped_at`` say whether and when a swimmer left the valid range."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    b: np.ndarray
    bdot: np.ndarray
    psi: np.ndarray
    on_hull: np.ndarray
    means: np.ndarray  # (N, n_samples, N_MEANS): integrate.M_* columns over each interval
    status: np.ndarray  # (N,) final status
    stopped_at: np.ndarray  # (N,) time at which the swimmer stopped (inf if it did not)

    def mean(self, column: int) -> np.ndarray:
        return self.means[:, :, column]


def excitation_rows(offset, amplitude, frequency, phase, n: int) -> np.ndarray:
    table = np.zeros((n, 4))
    table[:, kernel.E_OFFSET] = offset
    table[:, kernel.E_AMPLITUDE] = amplitude
    table[:, kernel.E_FREQUENCY] = frequency
    table[:, kernel.E_PHASE] = phase
    return table


def simulate(
    params: SwimmerParams | Sequence[SwimmerParams],
    initial_state: np.ndarray,
    excitation: np.ndarray,
    duration: float,
    sample_interval: float,
    substeps_per_sample: int = 4,
) -> SampledRun:
    """Integrate N swimmers from ``initial_state`` (N, 4: x, u, b, bdot) under ``excitation`` (N, 4:
    offset, amplitude, frequency, phase of psi(t)) for ``duration``, sampling every ``sample_interval``.
    A swimmer that leaves the valid range stops there (its later samples repeat its last valid state)."""
    state = np.array(initial_state, dtype=float, ndmin=2).copy()
    n = state.shape[0]
    plist = [params] * n if isinstance(params, SwimmerParams) else list(params)
    if len(plist) != n:
        raise ValueError(f"{len(plist)} parameter sets for {n} swimmers")
    if not (np.isfinite(duration) and duration > 0 and np.isfinite(sample_interval) and sample_interval > 0):
        raise ValueError("duration and sample_interval must be finite and > 0")
    table = np.stack([kernel.params_row(p) for p in plist])
    excitation = np.array(excitation, dtype=float, ndmin=2)
    if excitation.shape != (n, 4):
        raise ValueError(f"excitation must have shape ({n}, 4), got {excitation.shape}")
    n_samples = round(duration / sample_interval)
    contact = np.zeros(n, dtype=bool)
    hull = table[:, kernel.P_HULL] != 0
    # a start at or below the hull is on it
    time = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    touched = np.zeros(n, dtype=bool)
    means = np.zeros((n, n_samples, kernel.N_MEANS))
    record = np.zeros((n, n_samples + 1, 4))
    on_hull = np.zeros((n, n_samples + 1), dtype=bool)
    times = np.zeros((n, n_samples + 1))
    record[:, 0] = state
    on_hull[:, 0] = hull & (state[:, kernel.B] <= table[:, kernel.P_B0])
    stopped_at = np.full(n, np.inf)
    step_means = np.zeros((n, kernel.N_MEANS))
    for k in range(n_samples):
        was_valid = status == kernel.STATUS_VALID
        kernel.advance(
            state, contact, time, table, excitation, sample_interval, substeps_per_sample, step_means, touched, status
        )
        means[:, k] = step_means
        record[:, k + 1] = state
        on_hull[:, k + 1] = contact
        times[:, k + 1] = time
        newly = was_valid & (status != kernel.STATUS_VALID)
        stopped_at[newly] = time[newly]
    psi = excitation[:, [kernel.E_OFFSET]] + excitation[:, [kernel.E_AMPLITUDE]] * np.cos(
        excitation[:, [kernel.E_FREQUENCY]] * times + excitation[:, [kernel.E_PHASE]]
    )
    return SampledRun(
        t=times,
        x=record[:, :, kernel.X],
        u=record[:, :, kernel.U],
        b=record[:, :, kernel.B],
        bdot=record[:, :, kernel.BDOT],
        psi=psi,
        on_hull=on_hull,
        means=means,
        status=status.copy(),
        stopped_at=stopped_at,
    )
