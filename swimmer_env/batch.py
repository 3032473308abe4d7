"""A batch of swimmers advanced together at the control rate: the state arrays, the initial states,
and the per-step quantities the environments turn into observations, rewards and ``info``.

Both the single environment (N = 1) and the vector environments use this class, so they share every
line of physics, reward and reset logic.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import integrate as kernel
from .params import SwimmerParams
from .quantities import MEAN_COLUMN

START_STATES = ("rest", "inflated")
# "either": rest or inflated, drawn at each reset with equal odds; "stroke": mid-stroke, the state a cosine of
# random amplitude reaches from rest after a random time (``swimmer_env.core.STROKE_START``); "stroke_or_rest":
# mid-stroke or rest, drawn at each reset with equal odds (a sprint policy trained on both of its starts)
START_CHOICES = (*START_STATES, "either", "stroke", "stroke_or_rest")
# The mixed starts: one uniform draw u per swimmer first, then each listed start, in this order, resets the swimmers
# whose draw falls on its side ((start, u < 0.5)); the order and sides keep every seeded reset as it always was.
MIXED_STARTS: dict[str, tuple[tuple[str, bool], ...]] = {
    "either": (("rest", False), ("inflated", True)),
    "stroke_or_rest": (("rest", True), ("stroke", False)),
}
DEFAULT_RESET_NOISE = 1e-3
STATE_FIELDS = ("x", "u", "b", "bdot")  # a swimmer's state, in this order wherever it is one array
_STATE_COLUMN = {"x": kernel.X, "u": kernel.U, "b": kernel.B, "bdot": kernel.BDOT}


def is_valid(status: np.ndarray) -> np.ndarray:
    """(N,) bool: the swimmers whose kernel status is valid (not stopped at the edge of validity)."""
    return np.asarray(status) == kernel.STATUS_VALID


def termination_reasons() -> list[str]:
    """Every ``termination_reason`` a swimmer can end with (the kernel's statuses but the valid one)."""
    return [name for status, name in kernel.STATUS_NAMES.items() if status != kernel.STATUS_VALID]


def status_name(status: int) -> str:
    """The ``termination_reason`` of a kernel status: "valid", "below_min_minor_axis", ..."""
    return kernel.STATUS_NAMES[int(status)]


@dataclass(frozen=True)
class BatchSnapshot:
    """A copy of a batch's swimmers (their state, hull contact, clock and status), to restore or copy from."""

    state: np.ndarray  # (N, 4): STATE_FIELDS
    on_hull: np.ndarray
    time: np.ndarray
    status: np.ndarray

    def field(self, name: str) -> np.ndarray:
        """(N,) one of STATE_FIELDS at the snapshot."""
        return self.state[:, _STATE_COLUMN[name]]


class StepQuantities:
    """The kernel's outputs for the control step just taken, shape (N,) each: every mean of the table
    of step quantities as an attribute (``q.power_in``, ``q.mean_speed``, ...), ``hull_contact`` (on or
    hit the hull during the step) and ``status`` (``integrate.STATUS_*``)."""

    __slots__ = ("hull_contact", "means", "status")

    def __init__(self, means: np.ndarray, hull_contact: np.ndarray, status: np.ndarray) -> None:
        self.means = means
        self.hull_contact = hull_contact
        self.status = status

    @property
    def valid(self) -> np.ndarray:
        return is_valid(self.status)

    def termination_reason(self, i: int) -> str | None:
        """Swimmer i's ``termination_reason``, or None while it is valid (Python scalars: the single env's path)."""
        status = int(self.status[i])
        return None if status == kernel.STATUS_VALID else kernel.STATUS_NAMES[status]

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.means[:, MEAN_COLUMN[name]]
        except KeyError:
            raise AttributeError(f"no step quantity {name!r}; the kernel's means are {list(MEAN_COLUMN)}") from None


def _as_param_list(params: SwimmerParams | Sequence[SwimmerParams], n: int) -> list[SwimmerParams]:
    if isinstance(params, SwimmerParams):
        return [params] * n
    params = list(params)
    if len(params) != n:
        raise ValueError(f"got {len(params)} SwimmerParams for {n} swimmers; pass one, or one per swimmer")
    for p in params:
        if not isinstance(p, SwimmerParams):
            raise TypeError(f"params must be SwimmerParams, got {type(p).__name__}")
    return params


def params_table(params: Sequence[SwimmerParams]) -> np.ndarray:
    """(N, N_PARAMS) the kernel's parameter rows of these vehicles."""
    return np.stack([kernel.params_row(p) for p in params])


def observation_bounds(params_table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(low, high), each (N, 3) float32, of [u, b, bdot] over each row's range of validity."""
    hull = params_table[:, kernel.P_HULL] != 0.0
    low_b = np.where(hull, params_table[:, kernel.P_B0], params_table[:, kernel.P_MIN_MINOR_AXIS])
    speed, rate = params_table[:, kernel.P_MAX_SPEED], params_table[:, kernel.P_MAX_DEFORMATION_RATE]
    low = np.stack([-speed, low_b, -rate], axis=1).astype(np.float32)
    high = np.stack([speed, params_table[:, kernel.P_MAX_MINOR_AXIS], rate], axis=1).astype(np.float32)
    return low, high


def uniform_draws(rng: np.random.Generator | Sequence[np.random.Generator], idx: np.ndarray, size: int) -> np.ndarray:
    """(len(idx), size) uniform draws at a reset: from one generator in index order, or each swimmer from its
    own (``rng[i]``), so a swimmer of a vector env draws what it would as a single env with the same seed."""
    if isinstance(rng, np.random.Generator):
        return rng.uniform(size=(len(idx), size))
    if not len(idx):
        return np.zeros((0, size))
    return np.concatenate([rng[i].uniform(size=(1, size)) for i in idx])


class SwimmerBatch:
    """N swimmers, each with its own state and (optionally) its own parameters."""

    def __init__(
        self,
        params: SwimmerParams | Sequence[SwimmerParams],
        num_swimmers: int,
        control_interval: float,
        substeps: int,
        level: int = kernel.LEVEL_AUDIT,
        stiffness_limit: float = 0.0,
    ) -> None:
        """``level``: what the kernel integrates (an index of ``quantities.INFO_LEVELS``); ``stiffness_limit``
        > 0: at least ``substeps`` per control step, more where a swimmer's wall is stiff (``integrate.advance``);
        0: exactly ``substeps``."""
        if not (isinstance(num_swimmers, (int, np.integer)) and num_swimmers >= 1):
            raise ValueError(f"num_swimmers must be an integer >= 1, got {num_swimmers!r}")
        if not (np.isfinite(control_interval) and control_interval > 0):
            raise ValueError(f"control_interval must be finite and > 0, got {control_interval!r}")
        if not (isinstance(substeps, (int, np.integer)) and substeps >= 1):
            raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
        if not (np.isfinite(stiffness_limit) and stiffness_limit >= 0):
            raise ValueError(f"stiffness_limit must be finite and >= 0, got {stiffness_limit!r}")
        n = int(num_swimmers)
        self.num_swimmers = n
        self.params = _as_param_list(params, n)
        self.control_interval = float(control_interval)
        self.substeps = int(substeps)
        self.stiffness_limit = float(stiffness_limit)
        self.level = int(level)
        self.params_table = params_table(self.params)
        self.psi_max = np.array([p.psi_max for p in self.params])
        self.b0 = self.params_table[:, kernel.P_B0].copy()
        self.hull = self.params_table[:, kernel.P_HULL] != 0.0
        self.state = np.zeros((n, 4))  # STATE_FIELDS; changed in place only, so the views below stay its columns
        self.state[:, kernel.B] = self.b0
        # the swimmers by name, (N,) views of the state: position, speed, minor axis, deformation rate
        self.x, self.u, self.b, self.bdot = (self.state[:, _STATE_COLUMN[name]] for name in STATE_FIELDS)
        self.on_hull = np.zeros(n, dtype=bool)
        self.time = np.zeros(n)
        self.status = np.zeros(n, dtype=np.int64)
        self.excitation = np.zeros((n, 4))
        self._means = np.zeros((n, kernel.N_MEANS))
        self._hull_contact = np.zeros(n, dtype=bool)
        self._active = np.ones(n, dtype=bool)
        self._kernel, self._work = kernel.kernel_call(self.level, n)  # chosen once: N and the level do not change
        self.observation_low, self.observation_high = observation_bounds(self.params_table)

    def set_params(
        self,
        indices: np.ndarray,
        params: Sequence[SwimmerParams],
        box: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> None:
        """Give the swimmers ``indices`` new parameters (reset them next). With ``box`` (low, high of
        [u, b, bdot]) their range of validity is intersected with it, so that their observations stay in
        an observation space that covers every design."""
        indices = np.asarray(indices)
        rows = params_table(params)
        if box is not None:
            low, high = box
            rows[:, kernel.P_MAX_SPEED] = np.minimum(rows[:, kernel.P_MAX_SPEED], np.minimum(high[0], -low[0]))
            rows[:, kernel.P_MIN_MINOR_AXIS] = np.maximum(rows[:, kernel.P_MIN_MINOR_AXIS], low[1])
            rows[:, kernel.P_MAX_MINOR_AXIS] = np.minimum(rows[:, kernel.P_MAX_MINOR_AXIS], high[1])
            rate = rows[:, kernel.P_MAX_DEFORMATION_RATE]
            rows[:, kernel.P_MAX_DEFORMATION_RATE] = np.minimum(rate, np.minimum(high[2], -low[2]))
        for i, p in zip(indices, params, strict=True):
            self.params[i] = p
        self.params_table[indices] = rows
        self.psi_max[indices] = [p.psi_max for p in params]
        self.b0[indices] = rows[:, kernel.P_B0]
        self.hull[indices] = rows[:, kernel.P_HULL] != 0.0
        self.observation_low[indices], self.observation_high[indices] = observation_bounds(rows)

    # --- reset ------------------------------------------------------------------------------
    def reset(
        self,
        indices: np.ndarray | slice,
        rng: np.random.Generator | Sequence[np.random.Generator],
        start: str = "rest",
        noise: float = DEFAULT_RESET_NOISE,
    ) -> None:
        """Put the swimmers ``indices`` at the start state with seeded noise.

        rest: b = b0, u = bdot = 0; inflated: b = b0 sqrt(3.5) (3.5 times the resting mass). Noise:
        b += noise * U(0, 1) (never below b0, so a hull start is valid), u and bdot += noise * U(-1, 1).
        ``rng`` is one generator for all of them, or one per swimmer of the batch (indexed like the
        batch), each drawing its own three numbers, so a swimmer of a vector env gets exactly the
        start it would get as a single env with the same seed.
        """
        if start not in START_STATES:
            raise ValueError(f"start must be one of {START_STATES}, got {start!r}")
        if not (isinstance(noise, (int, float, np.floating)) and np.isfinite(noise) and 0 <= noise <= 0.01):
            raise ValueError(f"noise must be a number in [0, 0.01], got {noise!r}")
        idx = np.arange(self.num_swimmers)[indices]
        b_start = self.b0[idx] * (np.sqrt(3.5) if start == "inflated" else 1.0)
        draws = uniform_draws(rng, idx, 3)
        self.state[idx, kernel.X] = 0.0
        self.state[idx, kernel.U] = noise * (2.0 * draws[:, 0] - 1.0)
        self.state[idx, kernel.B] = b_start + noise * draws[:, 1]
        self.state[idx, kernel.BDOT] = noise * (2.0 * draws[:, 2] - 1.0)
        self.on_hull[idx] = False
        self.time[idx] = 0.0
        self.status[idx] = kernel.STATUS_VALID

    # --- step ---------------------------------------------------------------------------------
    def step(self, actions: np.ndarray, skip: np.ndarray | None = None) -> StepQuantities:
        """Hold psi = action * psi_max (actions already clipped to [-1, 1]) over one control step.
        ``skip`` (bool, N) leaves those swimmers as they are this step (their means are 0).

        The returned arrays are overwritten by the next step; copy what you keep."""
        return self.step_psi(actions * self.psi_max, skip)

    def step_psi(self, psi: np.ndarray | float, skip: np.ndarray | None = None) -> StepQuantities:
        """Hold psi (psi units, (N,) or one value for all) over one control step."""
        self.excitation[:, kernel.E_OFFSET] = psi
        return self.advance(skip)

    def step_single(self, psi: float) -> StepQuantities:
        """N = 1: hold psi (psi units) over one control step (the single env's lean path)."""
        self.excitation[0, kernel.E_OFFSET] = psi
        return self.advance(None)

    def step_excitation(self, excitation: np.ndarray, skip: np.ndarray | None = None) -> StepQuantities:
        """One control step under psi(t) = offset + amplitude cos(frequency t + phase), the (N, 4)
        ``excitation`` rows in psi units, evaluated continuously by the kernel (no hold)."""
        self.excitation[:] = excitation
        return self.advance(skip)

    def advance(self, skip: np.ndarray | None = None) -> StepQuantities:
        """One control step under the excitation rows already set (``step``, ``step_psi`` and
        ``step_excitation`` set them first)."""
        active = np.equal(self.status, kernel.STATUS_VALID, out=self._active)
        if skip is not None:
            active &= ~skip
        self._kernel(  # integrate.advance without its per-call checks (the arrays are this batch's own)
            self.state,
            self.on_hull,
            self.time,
            self.params_table,
            self.excitation,
            self.control_interval,
            self.substeps,
            self.stiffness_limit,
            self._means,
            self._hull_contact,
            self.status,
            active,
            *self._work,
        )
        return StepQuantities(self._means, self._hull_contact, self.status)

    def observations(self) -> np.ndarray:
        """(N, 3) float32 [u, b, bdot]. The integrator never returns a state outside the valid range,
        which is the observation box, so no clipping is needed (a test checks it)."""
        return self.state[:, kernel.U : kernel.BDOT + 1].astype(np.float32)

    # --- the swimmers by name -----------------------------------------------------------------
    @property
    def valid(self) -> np.ndarray:
        """(N,) bool: the swimmers still inside their range of validity."""
        return is_valid(self.status)

    def termination_reason(self, i: int) -> str:
        return status_name(self.status[i])

    def set_state(self, states: np.ndarray) -> None:
        """Every swimmer's state from an (N, 4) array of STATE_FIELDS, exactly (no noise, no checks)."""
        self.state[:] = np.asarray(states, dtype=float).reshape(self.num_swimmers, len(STATE_FIELDS))

    def snapshot(self) -> BatchSnapshot:
        return BatchSnapshot(self.state.copy(), self.on_hull.copy(), self.time.copy(), self.status.copy())

    def restore(self, snapshot: BatchSnapshot) -> None:
        self.copy_swimmers(snapshot, slice(None), slice(None))

    def copy_swimmers(
        self, source: SwimmerBatch | BatchSnapshot, src: np.ndarray | slice, dst: np.ndarray | slice
    ) -> None:
        """Swimmers ``dst`` of this batch take the state, contact, clock and status of ``source``'s ``src``
        (the parameters stay: a planner copies a plant into samples of the same vehicle)."""
        self.state[dst], self.on_hull[dst] = source.state[src], source.on_hull[src]
        self.time[dst], self.status[dst] = source.time[src], source.status[src]
