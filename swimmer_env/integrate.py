"""Fixed-step RK4 integrator with located events, over a batch of swimmers.

One call of :func:`advance` moves N swimmers (N = 1 for the environment) by the same duration, each in
equal RK4 sub-steps: ``substeps`` of them, or, with a ``stiffness_limit``, more for a swimmer whose wall
is stiff at the start of the call (the jet back-pressure on an inflated body; :func:`stiff_substeps`).
Inside a sub-step three events are located to round-off on the RK4 flow (safeguarded Newton on the step
fraction), and the sub-step is split there:

* jet switch: bdot changes sign. The jet (tau ~ bdot^2 only while deflating) and the quadratic damping
  (|bdot| bdot) are not smooth at bdot = 0; integrating across it would drop RK4 to low order, so each
  smooth piece is integrated with a fixed ``direction`` and the switch is an event.
* hull contact (hull on): b reaches b0 from above. Perfectly inelastic: bdot -> 0; the membrane stays
  on the hull while the net push at b0 (which is psi) is inward or zero, and lifts off when it is outward.
* lift-off under a time-varying excitation: psi(t) turns outward while on the hull.

Swimmers are integrated LANES at a time, side by side (structure of arrays). Each sub-step first takes the
event-free RK4 step of every lane at once (:func:`_rk4_lanes`, a loop the compiler vectorizes across
swimmers), for the lanes whose contact state and direction are known at its start; a lane whose step
crossed an event, or whose start needs a decision (bdot = 0, landing, lift-off), redoes the sub-step on the
scalar path with events located (:func:`_substep`). Both paths run the same arithmetic on the same piece,
so the result is the same bit for bit as one swimmer at a time. A continuous excitation's psi at the RK4 stage
times is one loop over the lanes too: its cosine is :func:`dynamics.cosine`, a polynomial (libm's is a call,
which the compiler cannot vectorize). The kernel is compiled without numba's
runtime (``_nrt=False``: no reference counts; its work space comes from :func:`work_arrays`).

After each sub-step the state is checked against the model's valid range (b_min < b < b_max,
|bdot| <= bdot_max, |u| <= u_max, all finite). A swimmer that leaves it is put back to the start of that
sub-step, gets a non-zero ``status`` and is not advanced again: no state outside the range is returned.

Arrays (N = number of swimmers):
    state       (N, 4) float64  x, u, b, bdot                                        in/out
    on_hull     (N,)   bool     membrane resting on the hull                          in/out
    time        (N,)   float64  time of each swimmer (the excitation is psi(time))    in/out
    params      (N, N_PARAMS)   see the P_* columns and :func:`params_row`
    excitation  (N, 4)          offset, amplitude, frequency, phase of psi(t)
    means       (N, N_MEANS) out: means over the call (M_* columns: mean speed, powers, forces) and the
                                time actually advanced (M_ELAPSED, less than duration if status != 0);
                                all means are 0 where nothing was advanced
    hull_contact (N,)  bool     out: on or hit the hull at any time during the call
    status      (N,)   int64    in/out: 0 valid; STATUS_* otherwise
    active      (N,)   bool     in: the swimmers to advance (the others are left as they are, means 0);
                                by default those with status 0
"""

from __future__ import annotations

import types
from collections import namedtuple
from collections.abc import Callable

import numba
import numpy as np
from numba import njit, prange

from .compile_notice import NOTICE
from .dynamics import (
    PI,
    added_mass_force,
    deformation_acceleration,
    drag_force,
    excitation,
    jet_thrust,
    towing_power,
    translation_inertia,
    volume_rate,
)
from .models import START_SPEED, START_STRETCH, get_model
from .params import SwimmerParams
from .quantities import INFO_LEVELS, KERNEL_MEANS, MEAN_COLUMN

# state columns
X, U, B, BDOT = 0, 1, 2, 3
# params columns: one per entry of the kernel's parameter table, packed by name from a SwimmerParams
KERNEL_PARAMETERS: tuple[tuple[str, Callable[[SwimmerParams], float]], ...] = (
    ("b0", lambda p: p.b0),
    ("inverse_exit_area", lambda p: 1.0 / p.exit_area),
    ("drag_coefficient", lambda p: p.drag_coefficient),
    ("friction_factor", lambda p: p.friction_factor),
    ("stiffness", lambda p: p.stiffness),
    ("deformation_inertia", lambda p: p.deformation_inertia),
    ("hull", lambda p: float(p.hull)),
    ("min_minor_axis", lambda p: p.min_minor_axis),
    ("max_minor_axis", lambda p: p.max_minor_axis),
    ("max_deformation_rate", lambda p: p.max_deformation_rate),
    ("max_speed", lambda p: p.max_speed),
    ("jet_back_pressure", lambda p: float(p.jet_back_pressure)),  # 1: the jet's pressure pushes the wall out
    ("added_mass_suction", lambda p: float(p.added_mass_suction)),  # 1: (1/2) dm_a/db u^2 on the wall
    ("refill_momentum", lambda p: p.refill_momentum),  # kappa: the fraction of refill water brought to speed
    ("start_substeps", lambda p: float(get_model(p.model).start_substeps)),  # the floor of a jet from rest
)
PARAM_COLUMN = {name: column for column, (name, _) in enumerate(KERNEL_PARAMETERS)}
N_PARAMS = len(KERNEL_PARAMETERS)
P_B0 = PARAM_COLUMN["b0"]
P_INVERSE_EXIT_AREA = PARAM_COLUMN["inverse_exit_area"]
P_DRAG_COEFFICIENT = PARAM_COLUMN["drag_coefficient"]
P_FRICTION_FACTOR = PARAM_COLUMN["friction_factor"]
P_STIFFNESS = PARAM_COLUMN["stiffness"]
P_DEFORMATION_INERTIA = PARAM_COLUMN["deformation_inertia"]
P_HULL = PARAM_COLUMN["hull"]
P_MIN_MINOR_AXIS = PARAM_COLUMN["min_minor_axis"]
P_MAX_MINOR_AXIS = PARAM_COLUMN["max_minor_axis"]
P_MAX_DEFORMATION_RATE = PARAM_COLUMN["max_deformation_rate"]
P_MAX_SPEED = PARAM_COLUMN["max_speed"]
P_JET_BACK_PRESSURE = PARAM_COLUMN["jet_back_pressure"]
P_ADDED_MASS_SUCTION = PARAM_COLUMN["added_mass_suction"]
P_REFILL_MOMENTUM = PARAM_COLUMN["refill_momentum"]
P_START_SUBSTEPS = PARAM_COLUMN["start_substeps"]
# the parameters the right-hand side reads, by name (a named tuple compiles to the same scalars as a tuple)
RhsParameters = namedtuple(
    "RhsParameters",
    (
        "b0",
        "inverse_exit_area",
        "drag_coefficient",
        "friction_factor",
        "stiffness",
        "deformation_inertia",
        "added_mass_suction",
        "jet_back_pressure",
        "refill_momentum",
    ),
)
# excitation columns
E_OFFSET, E_AMPLITUDE, E_FREQUENCY, E_PHASE = range(4)
# means columns come from the table of step quantities: the mean speed (from x), the time integrals the
# kernel accumulates (I_* = M_* - 1, integrated after the state in y), divided by the elapsed time, then
# the elapsed time itself
M_SPEED = MEAN_COLUMN["mean_speed"]
M_POWER_IN = MEAN_COLUMN["power_in"]
M_POWER_IN_POSITIVE = MEAN_COLUMN["power_in_positive"]
M_POWER_TOW = MEAN_COLUMN["power_tow"]
M_THRUST_JET = MEAN_COLUMN["thrust_jet"]
M_FORCE_ADDED_MASS = MEAN_COLUMN["force_added_mass"]
M_FORCE_DRAG = MEAN_COLUMN["force_drag"]
M_POWER_DRAG = MEAN_COLUMN["power_drag"]
M_POWER_FRICTION = MEAN_COLUMN["power_friction"]
M_POWER_JET = MEAN_COLUMN["power_jet"]
M_POWER_REFILL = MEAN_COLUMN["power_refill"]
M_POWER_INFLOW = MEAN_COLUMN["power_inflow"]
M_ENERGY_HULL = MEAN_COLUMN["energy_hull"]
M_ELAPSED = MEAN_COLUMN["elapsed"]
M_ENERGY = MEAN_COLUMN["energy"]
M_ENERGY_RESIDUAL = MEAN_COLUMN["energy_residual"]
N_MEANS = len(MEAN_COLUMN)
N_INTEGRALS = M_ELAPSED - 1  # columns 1 .. M_ELAPSED - 1 are time integrals (I_* = M_* - 1)
I_WORK_IN = M_POWER_IN - 1  # int psi bdot dt
I_WORK_IN_POSITIVE = M_POWER_IN_POSITIVE - 1  # int (psi bdot)^+ dt
I_TOWING_WORK = M_POWER_TOW - 1  # int P_tow dt
I_JET_IMPULSE = M_THRUST_JET - 1  # int tau dt
I_ADDED_MASS_IMPULSE = M_FORCE_ADDED_MASS - 1  # int -2 pi b^2 bdot u dt
I_DRAG_IMPULSE = M_FORCE_DRAG - 1  # int drag dt
I_DRAG_WORK = M_POWER_DRAG - 1
I_FRICTION_WORK = M_POWER_FRICTION - 1
I_JET_ENERGY = M_POWER_JET - 1
I_REFILL_ENERGY = M_POWER_REFILL - 1
I_INFLOW_ENERGY = M_POWER_INFLOW - 1
I_HULL_ENERGY = M_ENERGY_HULL - 1  # a sum over the hull contacts (its integrand is 0), not divided by dt
# What each info level integrates: the integrals are ordered by level in the table of step quantities, so a
# level's integrals are a prefix (minimal: the powers the rewards and metrics read; forces: + the forces;
# audit: + the energy channels and the hull's losses, then E and the residual at the end).
LEVEL_INTEGRALS = tuple(
    sum(1 for q in KERNEL_MEANS[1:M_ELAPSED] if INFO_LEVELS.index(q.level) <= level)
    for level in range(len(INFO_LEVELS))
)
assert [INFO_LEVELS.index(q.level) for q in KERNEL_MEANS[1:M_ELAPSED]] == sorted(
    INFO_LEVELS.index(q.level) for q in KERNEL_MEANS[1:M_ELAPSED]
), "the table's integrals must be ordered by level"
LEVEL_MINIMAL, LEVEL_FORCES, LEVEL_AUDIT = range(3)
# The module-level compilation below is the audit level; ``_kernels(level)`` compiles the others from the
# same source with these three constants changed (numba freezes globals at compile time, so the unused
# integrals and their branches are gone from the machine code).
N_Y = 4 + N_INTEGRALS  # integrated vector: state then integrals
FORCES = True
AUDIT = True

STATUS_VALID = 0
STATUS_BELOW_MIN_MINOR_AXIS = 1
STATUS_ABOVE_MAX_MINOR_AXIS = 2
STATUS_DEFORMATION_RATE_OUT_OF_RANGE = 3
STATUS_SPEED_OUT_OF_RANGE = 4
STATUS_NON_FINITE = 5
STATUS_NAMES = {
    STATUS_VALID: "valid",
    STATUS_BELOW_MIN_MINOR_AXIS: "b_below_min: cross-section smaller than the nozzle (b <= sqrt(a_e/pi))",
    STATUS_ABOVE_MAX_MINOR_AXIS: "b_above_max: body no longer a slender prolate ellipsoid (b >= 1)",
    STATUS_DEFORMATION_RATE_OUT_OF_RANGE: "bdot_out_of_range: |bdot| above the model's bound",
    STATUS_SPEED_OUT_OF_RANGE: "speed_out_of_range: |u| above the model's bound",
    STATUS_NON_FINITE: "non_finite: the state is not finite",
}

EVENT_NONE, EVENT_SWITCH, EVENT_HULL, EVENT_LIFT_OFF = 0, 1, 2, 3
MAX_EVENTS_PER_SUBSTEP = 8


def params_row(params: SwimmerParams) -> np.ndarray:
    """The P_* column vector of one parameter set (KERNEL_PARAMETERS, in its order)."""
    return np.array([read(params) for _, read in KERNEL_PARAMETERS], dtype=float)


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _psi(t, e):
    return excitation(t, e[E_OFFSET], e[E_AMPLITUDE], e[E_FREQUENCY], e[E_PHASE])


# The helpers called from _rhs take scalars only: a call with array arguments in the right-hand side
# (four times per RK4 step) costs about two thirds of the kernel's throughput.
@njit(cache=True, error_model="numpy", _nrt=False)
def _wall_force(u, b, mdot, direction, suction, back_pressure, inverse_exit_area):
    """Forces on the wall beyond psi in the energy-consistent variant: the added-mass suction
    (1/2) dm_a/db u^2 = pi b^2 u^2 and, while deflating, the jet back-pressure (1/2) u_j^2 dV/db."""
    force = 0.0
    if suction != 0.0:
        force += PI * b * b * u * u
    if back_pressure != 0.0 and direction < 0.0:
        jet_speed = -mdot * inverse_exit_area
        force += 0.5 * jet_speed * jet_speed * (8.0 / 3.0) * PI * b
    return force


@njit(cache=True, error_model="numpy", _nrt=False)
def _energy_channels(u, bdot, mdot, direction, f_drag, kappa, friction_factor, inverse_exit_area):
    """The energy audit's channels: (drag, friction, jet kinetic energy, refill mixing, inflow) powers."""
    drag = -f_drag * u
    friction = 0.5 * friction_factor * direction * bdot * bdot * bdot
    if direction < 0.0:
        relative = -mdot * inverse_exit_area - u  # u_j - u
        return drag, friction, -0.5 * mdot * relative * relative, 0.0, 0.0
    moving = (1.0 - kappa) * u
    return drag, friction, 0.0, 0.5 * kappa * kappa * mdot * u * u, 0.5 * mdot * moving * moving


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _rhs_values(u, b, bdot, psi, direction, on_hull, q):
    """dy/dt on one smooth piece (fixed direction and contact state) as a tuple of scalars: the state's
    derivatives, then the integrands (all of them; a level stores its first N_Y). Scalars in and out, so
    that the scalar path and the lane path (:func:`_rk4_lanes`) run the same arithmetic.
    q: the parameters it reads (RhsParameters)."""
    b0, inverse_exit_area, drag_coefficient, friction_factor = (
        q.b0,
        q.inverse_exit_area,
        q.drag_coefficient,
        q.friction_factor,
    )
    stiffness, deformation_inertia, kappa = q.stiffness, q.deformation_inertia, q.refill_momentum
    suction, back_pressure = q.added_mass_suction, q.jet_back_pressure
    mdot = volume_rate(b, bdot)
    jet = jet_thrust(b, bdot, inverse_exit_area, direction < 0.0)
    f_added_mass = added_mass_force(b, bdot, u)
    f_drag = drag_force(b, u, drag_coefficient)
    force = jet + f_added_mass + f_drag
    if kappa != 0.0 and direction > 0.0:
        force += -kappa * mdot * u  # refill water brought to the body's speed
    acceleration = force / translation_inertia(b)
    deformation = 0.0
    if not on_hull:
        drive = psi
        if suction != 0.0 or back_pressure != 0.0:
            drive = psi + _wall_force(u, b, mdot, direction, suction, back_pressure, inverse_exit_area)
        deformation = deformation_acceleration(
            b, bdot, drive, b0, friction_factor, stiffness, deformation_inertia, direction
        )
    power_in = psi * bdot
    # (psi bdot)^+ with the sign of bdot taken from the piece's direction, so it is smooth in a piece
    positive = power_in if psi * direction > 0.0 else 0.0
    tow = towing_power(u, b0, drag_coefficient)
    drag, friction, jet_energy, refill, inflow = _energy_channels(
        u, bdot, mdot, direction, f_drag, kappa, friction_factor, inverse_exit_area
    )
    return (
        u, acceleration, 0.0 if on_hull else bdot, deformation, power_in, positive, tow, jet, f_added_mass,
        f_drag, drag, friction, jet_energy, refill, inflow, 0.0,
    )  # fmt: skip


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _rhs_parameters(p, lane, stride):
    """The parameters the right-hand side reads, from a row (lane 0, stride 1) or from the lane arrays."""
    return RhsParameters(
        b0=p[P_B0 * stride + lane],
        inverse_exit_area=p[P_INVERSE_EXIT_AREA * stride + lane],
        drag_coefficient=p[P_DRAG_COEFFICIENT * stride + lane],
        friction_factor=p[P_FRICTION_FACTOR * stride + lane],
        stiffness=p[P_STIFFNESS * stride + lane],
        deformation_inertia=p[P_DEFORMATION_INERTIA * stride + lane],
        added_mass_suction=p[P_ADDED_MASS_SUCTION * stride + lane],
        jet_back_pressure=p[P_JET_BACK_PRESSURE * stride + lane],
        refill_momentum=p[P_REFILL_MOMENTUM * stride + lane],
    )


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _rhs(t, y, out, direction, on_hull, p, e):
    """dy/dt on one smooth piece into ``out`` (its first N_Y components)."""
    q = _rhs_parameters(p, 0, 1)
    values = _rhs_values(y[U], y[B], 0.0 if on_hull else y[BDOT], _psi(t, e), direction, on_hull, q)
    for i in range(N_Y):
        out[i] = values[i]


@njit(cache=True, error_model="numpy", _nrt=False)
def mechanical_energy(y, p):
    """E = (1/2) (m_f + m_a) u^2 + (1/2) m_b bdot^2 + (1/2) k_s (b - b0)^2."""
    b = y[B]
    stretch = b - p[P_B0]
    return 0.5 * (
        translation_inertia(b) * y[U] * y[U]
        + p[P_DEFORMATION_INERTIA] * y[BDOT] * y[BDOT]
        + p[P_STIFFNESS] * stretch * stretch
    )


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _net_push_of(psi, u, b, suction, stiffness, b0):
    """The outward force on a wall at rest (bdot = 0): psi, the suction if on, minus the spring.
    On the hull (b = b0) the membrane lifts off when it turns positive."""
    value = psi
    if suction != 0.0:
        value = value + PI * b * b * u * u
    return value - stiffness * (b - b0)


@njit(cache=True, error_model="numpy", _nrt=False)
def _net_push(t, y, p, e):
    return _net_push_of(_psi(t, e), y[U], y[B], p[P_ADDED_MASS_SUCTION], p[P_STIFFNESS], p[P_B0])


@njit(cache=True, error_model="numpy", _nrt=False)
def _land(y, p):
    """Put the membrane on the hull (b = b0, bdot = 0), counting the energy the inelastic contact removes."""
    before = mechanical_energy(y, p) if AUDIT else 0.0
    y[B] = p[P_B0]
    y[BDOT] = 0.0
    if AUDIT:
        y[4 + I_HULL_ENERGY] += before - mechanical_energy(y, p)


# rows of the scalar path's work space (out, full, candidate, deriv, k1 .. k4, tmp: sliced once per chunk in
# _advance_chunk and passed down, so the hot loop takes no views)
N_WORK_ROWS = 9


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _rk4(t, y, h, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp):
    """One classical RK4 step of size h from (t, y) into out. The integrands never read the
    integrals, so the stages need only the state (the first 4 components); the integrals are
    combined at the end with the same weights (compile-time lengths, so the loops unroll)."""
    _rhs(t, y, k1, direction, on_hull, p, e)
    for i in range(4):
        tmp[i] = y[i] + 0.5 * h * k1[i]
    _rhs(t + 0.5 * h, tmp, k2, direction, on_hull, p, e)
    for i in range(4):
        tmp[i] = y[i] + 0.5 * h * k2[i]
    _rhs(t + 0.5 * h, tmp, k3, direction, on_hull, p, e)
    for i in range(4):
        tmp[i] = y[i] + h * k3[i]
    _rhs(t + h, tmp, k4, direction, on_hull, p, e)
    for i in range(N_Y):
        out[i] = y[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@njit(cache=True, error_model="numpy", _nrt=False)
def _direction(t, y, on_hull, p, e):
    """Sign of bdot on the piece that starts at (t, y); at bdot = 0 the sign of b''."""
    if on_hull:
        return 1.0
    if y[BDOT] < 0.0:
        return -1.0
    if y[BDOT] > 0.0:
        return 1.0
    return -1.0 if _net_push(t, y, p, e) < 0.0 else 1.0


@njit(cache=True, error_model="numpy", _nrt=False)
def _event_value(kind, t, y, p, e):
    if kind == EVENT_SWITCH:
        return y[BDOT]
    if kind == EVENT_HULL:
        return y[B] - p[P_B0]
    return _net_push(t, y, p, e)  # EVENT_LIFT_OFF (b = b0 on the hull)


@njit(cache=True, error_model="numpy", _nrt=False)
def _event_slope(kind, t, h, y, direction, on_hull, p, e, deriv):
    """d(event value)/d(step fraction) at (t, y): h times its time derivative."""
    _rhs(t, y, deriv, direction, on_hull, p, e)
    if kind == EVENT_SWITCH:
        return deriv[BDOT] * h
    if kind == EVENT_HULL:
        return deriv[B] * h
    dt = 1e-7 * h
    slope = (_psi(t + dt, e) - _psi(t - dt, e)) / (2 * dt)
    if p[P_ADDED_MASS_SUCTION] != 0.0:  # d/dt (pi b0^2 u^2) on the hull
        slope += 2.0 * PI * y[B] * y[B] * y[U] * deriv[U]
    return slope * h


@njit(cache=True, error_model="numpy", _nrt=False)
def _locate(kind, t, y0, h, g0, g1, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp, deriv):
    """Fraction theta in (0, 1] of the step h where the event function crosses zero on the RK4 flow.

    Safeguarded Newton on g(theta) = event(RK4(y0, theta h)), bracket [0, 1] kept, bisection fallback.
    Leaves the RK4 state at the returned fraction in ``out``.
    """
    lo, hi = 0.0, 1.0
    glo = g0
    theta = g0 / (g0 - g1)  # linear interpolation as the start
    for _ in range(40):
        _rk4(t, y0, theta * h, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp)
        g = _event_value(kind, t + theta * h, out, p, e)
        if g == 0.0:
            return theta
        if (g > 0.0) == (glo > 0.0):
            lo, glo = theta, g
        else:
            hi = theta
        slope = _event_slope(kind, t + theta * h, h, out, direction, on_hull, p, e, deriv)
        new_theta = theta - g / slope if slope != 0.0 else -1.0
        if not (lo < new_theta < hi):
            new_theta = 0.5 * (lo + hi)
        if abs(new_theta - theta) < 1e-13 or hi - lo < 1e-13:
            theta = new_theta
            break
        theta = new_theta
    _rk4(t, y0, theta * h, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp)
    return theta


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _status_of(x, u, b, bdot, min_minor_axis, max_minor_axis, max_deformation_rate, max_speed):
    """The status of a state against the valid range (scalars: per-lane code calls no function with arrays,
    each of which costs two atomic reference counts)."""
    if not (np.isfinite(x) and np.isfinite(u) and np.isfinite(b) and np.isfinite(bdot)):
        return STATUS_NON_FINITE
    if b <= min_minor_axis:
        return STATUS_BELOW_MIN_MINOR_AXIS
    if b >= max_minor_axis:
        return STATUS_ABOVE_MAX_MINOR_AXIS
    if abs(bdot) > max_deformation_rate:
        return STATUS_DEFORMATION_RATE_OUT_OF_RANGE
    if abs(u) > max_speed:
        return STATUS_SPEED_OUT_OF_RANGE
    return STATUS_VALID


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _check_valid(y, p):
    limits = p[P_MIN_MINOR_AXIS], p[P_MAX_MINOR_AXIS], p[P_MAX_DEFORMATION_RATE], p[P_MAX_SPEED]
    return _status_of(y[X], y[U], y[B], y[BDOT], limits[0], limits[1], limits[2], limits[3])


@njit(cache=True, error_model="numpy", _nrt=False)
def _settle_on_hull(t, y, on_hull, p, e):
    """Contact state at the start of a piece: land on the hull, stay, or lift off."""
    if p[P_HULL] == 0.0:
        return False
    if on_hull:
        return _net_push(t, y, p, e) <= 0.0
    if y[B] <= p[P_B0] and y[BDOT] <= 0.0:
        _land(y, p)
        return _net_push(t, y, p, e) <= 0.0
    return False


@njit(cache=True, error_model="numpy", _nrt=False)
def _take_event(t, y, remaining, direction, on_hull, p, e, out, full, candidate, k1, k2, k3, k4, tmp, deriv):
    """Locate the first event on the piece, move y there and apply it; returns (on_hull, t, lifted,
    hit the hull). Called only when one is ahead."""
    if on_hull:
        g0, g1 = _net_push(t, y, p, e), _net_push(t + remaining, full, p, e)
        kind = np.int64(EVENT_LIFT_OFF)  # an int64, not a literal: one compilation of _locate for every kind
        theta = _locate(kind, t, y, remaining, g0, g1, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp, deriv)
    else:
        kind, theta = np.int64(EVENT_NONE), 1.0
        if direction * full[BDOT] < 0.0:
            kind = np.int64(EVENT_SWITCH)
            g0, g1 = y[BDOT], full[BDOT]
            theta = _locate(kind, t, y, remaining, g0, g1, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp, deriv)
        if p[P_HULL] != 0.0 and full[B] < p[P_B0]:
            g0, g1 = y[B] - p[P_B0], full[B] - p[P_B0]
            theta_hull = _locate(
                np.int64(EVENT_HULL), t, y, remaining, g0, g1, direction, on_hull, p, e, candidate, k1, k2, k3, k4,
                tmp, deriv,
            )  # fmt: skip
            if kind == EVENT_NONE or theta_hull < theta:
                kind, theta = np.int64(EVENT_HULL), theta_hull
                for i in range(N_Y):
                    out[i] = candidate[i]
    for i in range(N_Y):
        y[i] = out[i]
    t = t + theta * remaining
    if kind == EVENT_SWITCH:
        y[BDOT] = 0.0
        return on_hull, t, False, False
    if kind == EVENT_HULL:
        _land(y, p)
        return _net_push(t, y, p, e) <= 0.0, t, False, True
    return False, t, True, False  # lift-off


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _substep(y, on_hull, t, t_end, h, hull_contact, p, e, w, full_ready):
    """One sub-step of one swimmer from t to t_end = t + h, events located and applied; returns
    (on_hull, hull_contact). y (state + integrals) is advanced in place; the caller checks validity.
    w: the work rows (out, full, candidate, deriv, k1 .. k4, tmp). ``full_ready``: the full RK4 step of the
    first piece is already in ``full`` (the lane path computed it; it is the same arithmetic)."""
    out, full, candidate, deriv, k1, k2, k3, k4, tmp = w
    remaining = h
    lifted = False
    for piece in range(MAX_EVENTS_PER_SUBSTEP):
        if not lifted:  # just after a located lift-off psi may be -1e-17: do not land again
            on_hull = _settle_on_hull(t, y, on_hull, p, e)
        hull_contact = hull_contact or on_hull
        direction = _direction(t, y, on_hull, p, e)
        if piece > 0 or not full_ready:
            _rk4(t, y, remaining, direction, on_hull, p, e, full, k1, k2, k3, k4, tmp)
        if on_hull:  # an event ahead: lift-off on the hull, a jet switch or hull contact off it
            event = _net_push(t + remaining, full, p, e) > 0.0
        else:
            event = direction * full[BDOT] < 0.0 or (p[P_HULL] != 0.0 and full[B] < p[P_B0])
        if not event:
            for i in range(N_Y):
                y[i] = full[i]
            return on_hull, hull_contact
        on_hull, t, lifted, hit = _take_event(
            t, y, remaining, direction, on_hull, p, e, out, full, candidate, k1, k2, k3, k4, tmp, deriv
        )
        hull_contact = hull_contact or hit
        remaining = t_end - t
        if remaining <= 1e-14 * h:
            return on_hull, hull_contact
    for i in range(N_Y):  # pathological number of events in one sub-step: finish it without event handling
        y[i] = full[i]
    return on_hull, hull_contact


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _lane_offsets():
    """Offsets in the lane buffer, rows of LANES: the state and integrals (N_Y rows), the full step (N_Y),
    psi at the three stage times (3), the direction (1), on the hull (1), the sub-step length (1), the
    parameters (N_PARAMS)."""
    full = N_Y * LANES
    psi = 2 * N_Y * LANES
    direction = psi + 3 * LANES
    hull_lanes = direction + LANES
    step = hull_lanes + LANES
    return 0, full, psi, direction, hull_lanes, step, step + LANES


LANE_BUFFER_ROWS = 2 * (4 + N_INTEGRALS) + 3 + 1 + 1 + 1 + N_PARAMS  # at the largest N_Y


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _rk4_lanes(buf, n):
    """The event-free RK4 sub-step of n swimmers side by side (structure of arrays: buf[Y + component * LANES +
    lane]): a loop over lanes of scalar code with no calls and no branches the compiler cannot turn into
    selects, which it vectorizes across swimmers. The same arithmetic as :func:`_rk4` on the same piece.
    buf is the lane buffer (:func:`_lane_offsets`): one array, so that the compiler sees every access at a
    constant offset from one pointer and needs no run-time alias checks (with separate arrays it needs more
    than it allows, and gives up at the audit level). psi holds psi(t), psi(t + h/2), psi(t + h) of each
    lane; hull_lanes is 1 where the lane is on the hull; the sub-step row holds each lane's h. Writes the
    step into the ``full`` rows."""
    Y, F, PSI, D, HL, H, P = _lane_offsets()
    for lane in range(n):
        h = buf[H + lane]
        half = 0.5 * h
        sixth = h / 6.0
        d, on_hull = buf[D + lane], buf[HL + lane] != 0.0
        q = _rhs_parameters(buf, P + lane, LANES)
        u, b = buf[Y + U * LANES + lane], buf[Y + B * LANES + lane]
        bdot = 0.0 if on_hull else buf[Y + BDOT * LANES + lane]
        k1 = _rhs_values(u, b, bdot, buf[PSI + lane], d, on_hull, q)
        u2, b2, bdot2 = u + half * k1[U], b + half * k1[B], bdot + half * k1[BDOT]
        k2 = _rhs_values(u2, b2, 0.0 if on_hull else bdot2, buf[PSI + LANES + lane], d, on_hull, q)
        u3, b3, bdot3 = u + half * k2[U], b + half * k2[B], bdot + half * k2[BDOT]
        k3 = _rhs_values(u3, b3, 0.0 if on_hull else bdot3, buf[PSI + LANES + lane], d, on_hull, q)
        u4, b4, bdot4 = u + h * k3[U], b + h * k3[B], bdot + h * k3[BDOT]
        k4 = _rhs_values(u4, b4, 0.0 if on_hull else bdot4, buf[PSI + 2 * LANES + lane], d, on_hull, q)
        # component by component: a loop here would make the lane loop an outer loop, which the compiler
        # does not vectorize (the level's constants drop the rows it does not integrate)
        buf[F + lane] = buf[Y + lane] + sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        buf[F + LANES + lane] = buf[Y + LANES + lane] + sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        buf[F + 2 * LANES + lane] = buf[Y + 2 * LANES + lane] + sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        buf[F + 3 * LANES + lane] = buf[Y + 3 * LANES + lane] + sixth * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
        buf[F + 4 * LANES + lane] = buf[Y + 4 * LANES + lane] + sixth * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4])
        buf[F + 5 * LANES + lane] = buf[Y + 5 * LANES + lane] + sixth * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5])
        buf[F + 6 * LANES + lane] = buf[Y + 6 * LANES + lane] + sixth * (k1[6] + 2.0 * k2[6] + 2.0 * k3[6] + k4[6])
        if FORCES:
            buf[F + 7 * LANES + lane] = buf[Y + 7 * LANES + lane] + sixth * (k1[7] + 2.0 * k2[7] + 2.0 * k3[7] + k4[7])
            buf[F + 8 * LANES + lane] = buf[Y + 8 * LANES + lane] + sixth * (k1[8] + 2.0 * k2[8] + 2.0 * k3[8] + k4[8])
            buf[F + 9 * LANES + lane] = buf[Y + 9 * LANES + lane] + sixth * (k1[9] + 2.0 * k2[9] + 2.0 * k3[9] + k4[9])
        if AUDIT:
            buf[F + 10 * LANES + lane] = buf[Y + 10 * LANES + lane] + sixth * (
                k1[10] + 2.0 * k2[10] + 2.0 * k3[10] + k4[10]
            )
            buf[F + 11 * LANES + lane] = buf[Y + 11 * LANES + lane] + sixth * (
                k1[11] + 2.0 * k2[11] + 2.0 * k3[11] + k4[11]
            )
            buf[F + 12 * LANES + lane] = buf[Y + 12 * LANES + lane] + sixth * (
                k1[12] + 2.0 * k2[12] + 2.0 * k3[12] + k4[12]
            )
            buf[F + 13 * LANES + lane] = buf[Y + 13 * LANES + lane] + sixth * (
                k1[13] + 2.0 * k2[13] + 2.0 * k3[13] + k4[13]
            )
            buf[F + 14 * LANES + lane] = buf[Y + 14 * LANES + lane] + sixth * (
                k1[14] + 2.0 * k2[14] + 2.0 * k3[14] + k4[14]
            )
            buf[F + 15 * LANES + lane] = buf[Y + 15 * LANES + lane] + sixth * (
                k1[15] + 2.0 * k2[15] + 2.0 * k3[15] + k4[15]
            )


@njit(cache=True, error_model="numpy", _nrt=False)
def _audit(row, energy_start, y, p):
    """E at the end of the call and the audit residual: the change of E minus the work balance
    int (psi bdot - drag - friction - jet - refill + inflow) dt minus the hull's losses."""
    energy = mechanical_energy(y, p)
    balance = (
        y[4 + I_WORK_IN]
        - y[4 + I_DRAG_WORK]
        - y[4 + I_FRICTION_WORK]
        - y[4 + I_JET_ENERGY]
        - y[4 + I_REFILL_ENERGY]
        + y[4 + I_INFLOW_ENERGY]
        - y[4 + I_HULL_ENERGY]
    )
    row[M_ENERGY] = energy
    row[M_ENERGY_RESIDUAL] = energy - energy_start - balance


LANES = 32  # swimmers integrated side by side (the vector width the compiler fills)
CHUNK = 256  # the most swimmers per parallel task (one work-buffer row each; fewer where N is small)
# rows of the lanes' bookkeeping arrays
L_TIME, L_START_TIME, L_ENERGY_START = range(3)
F_ALIVE, F_FAST, F_ON_HULL, F_HULL_CONTACT, F_STATUS, F_SUBSTEPS = range(6)
MAX_SUBSTEPS = 1024  # the most sub-steps the stiffness rule gives one swimmer in one call


@njit(cache=True, error_model="numpy", _nrt=False)
def stiff_substeps(y, p, e, duration, substeps, stiffness_limit):
    """Sub-steps for one swimmer's call: ``substeps``, or more where the wall's damping is stiff, so that
    h lambda <= ``stiffness_limit``. The wall's damping force is D bdot^2 with D = (1/2) C_F + (1/2)
    (8/3 pi)^3 b^3 / a_e^2 with the jet back-pressure ((1/2) u_j^2 dV/db, u_j = dV/dt / a_e), so its rate is
    lambda = 2 D |bdot| / m_b; bdot relaxes towards the rate where D bdot^2 balances the net push on the
    wall, so lambda is taken at the larger of |bdot| and that rate (a swimmer at rest about to deflate).
    A swimmer about to jet from a standstill (models.START_SPEED, START_STRETCH) takes at least its model's
    ``start_substeps``."""
    b, bdot, u = y[B], y[BDOT], y[U]
    damping = 0.5 * p[P_FRICTION_FACTOR]
    if p[P_JET_BACK_PRESSURE] != 0.0:
        dv_db = (8.0 / 3.0) * PI * b
        damping += 0.5 * dv_db * dv_db * dv_db * p[P_INVERSE_EXIT_AREA] * p[P_INVERSE_EXIT_AREA]
    push = abs(e[E_OFFSET]) + abs(e[E_AMPLITUDE]) + p[P_STIFFNESS] * abs(b - p[P_B0])
    if p[P_ADDED_MASS_SUCTION] != 0.0:
        push += PI * b * b * u * u
    rate = 2.0 * max(damping * abs(bdot), np.sqrt(damping * push)) / p[P_DEFORMATION_INERTIA]
    if abs(u) < START_SPEED and b > (1.0 + START_STRETCH) * p[P_B0]:  # about to jet from a standstill
        substeps = max(substeps, int(p[P_START_SUBSTEPS]))
    needed = duration * rate / stiffness_limit
    if needed >= MAX_SUBSTEPS:
        return max(substeps, MAX_SUBSTEPS)
    if not needed > substeps:  # also NaN (the status check stops such a swimmer)
        return substeps
    return int(np.ceil(needed))


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _lane_psi(t, ex, lane):
    return excitation(t, ex[lane], ex[LANES + lane], ex[2 * LANES + lane], ex[3 * LANES + lane])


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _classify_lanes(y, psi, direction, hull_lanes, step_length, p, ex, lanes, flags, n, step, continuous):
    """Which lanes can take the lane path in sub-step ``step``, with their direction, contact state and psi
    at the RK4 stage times: those off the hull with bdot != 0 that are not about to land, and those resting
    on the hull that stay there (what :func:`_settle_on_hull` and :func:`_direction` would decide without
    an event). A lane takes part while it is alive and has sub-steps left. Returns False where none does."""
    if continuous:  # psi at the RK4 stage times: no calls, so vectorized across lanes
        for lane in range(n):
            t, h = lanes[L_TIME * LANES + lane], step_length[lane]
            psi[lane] = _lane_psi(t, ex, lane)
            psi[LANES + lane] = _lane_psi(t + 0.5 * h, ex, lane)
            psi[2 * LANES + lane] = _lane_psi(t + h, ex, lane)
    else:  # every lane's psi held: its offset (what excitation() gives at amplitude 0)
        for lane in range(n):
            psi[lane] = psi[LANES + lane] = psi[2 * LANES + lane] = ex[E_OFFSET * LANES + lane]
    any_alive = False
    for lane in range(n):
        fast = False
        direction[lane], hull_lanes[lane] = 1.0, 0.0
        if flags[F_ALIVE * LANES + lane] and step < flags[F_SUBSTEPS * LANES + lane]:
            any_alive = True
            u, b, bdot = y[U * LANES + lane], y[B * LANES + lane], y[BDOT * LANES + lane]
            hull, b0 = p[P_HULL * LANES + lane] != 0.0, p[P_B0 * LANES + lane]
            if flags[F_ON_HULL * LANES + lane]:
                suction, stiffness = p[P_ADDED_MASS_SUCTION * LANES + lane], p[P_STIFFNESS * LANES + lane]
                fast = hull and _net_push_of(psi[lane], u, b, suction, stiffness, b0) <= 0.0
                hull_lanes[lane] = 1.0
            elif bdot != 0.0 and not (hull and b <= b0 and bdot <= 0.0):
                fast = True
                direction[lane] = -1.0 if bdot < 0.0 else 1.0
        flags[F_FAST * LANES + lane] = fast
    return any_alive


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _finish_substeps(
    y, full, direction, hull_lanes, step_length, p, psi, lanes, flags, params, excitation_table, k0, n, step, w, y1
):
    """Each live lane's sub-step: the lane path's result unless it crossed an event (lift-off on the hull,
    a jet switch or hull contact off it), else the scalar path with events from the sub-step's start;
    then validity (an invalid lane stays at the start)."""
    for lane in range(n):
        if not flags[F_ALIVE * LANES + lane] or step >= flags[F_SUBSTEPS * LANES + lane]:
            continue
        h = step_length[lane]
        t_end = lanes[L_START_TIME * LANES + lane] + (step + 1) * h
        on_hull, hull_contact = flags[F_ON_HULL * LANES + lane] != 0, flags[F_HULL_CONTACT * LANES + lane] != 0
        u, b, bdot = full[U * LANES + lane], full[B * LANES + lane], full[BDOT * LANES + lane]
        b0 = p[P_B0 * LANES + lane]
        if not flags[F_FAST * LANES + lane]:
            event = True
        elif hull_lanes[lane] != 0.0:
            suction, stiffness = p[P_ADDED_MASS_SUCTION * LANES + lane], p[P_STIFFNESS * LANES + lane]
            event = _net_push_of(psi[2 * LANES + lane], u, b, suction, stiffness, b0) > 0.0  # psi(t + h)
        else:
            event = direction[lane] * bdot < 0.0 or (p[P_HULL * LANES + lane] != 0.0 and b < b0)
        if event:
            k = k0 + lane
            fast = flags[F_FAST * LANES + lane] != 0
            for i in range(N_Y):
                y1[i] = y[i * LANES + lane]
                if fast:
                    w[1][i] = full[i * LANES + lane]
            t = lanes[L_TIME * LANES + lane]
            on_hull, hull_contact = _substep(
                y1, on_hull, t, t_end, h, hull_contact, params[k], excitation_table[k], w, fast
            )
            x, u, b, bdot = y1[X], y1[U], y1[B], y1[BDOT]
        else:
            x = full[X * LANES + lane]
        flags[F_HULL_CONTACT * LANES + lane] = hull_contact
        status = _status_of(
            x, u, b, bdot, p[P_MIN_MINOR_AXIS * LANES + lane], p[P_MAX_MINOR_AXIS * LANES + lane],
            p[P_MAX_DEFORMATION_RATE * LANES + lane], p[P_MAX_SPEED * LANES + lane],
        )  # fmt: skip
        if status != STATUS_VALID:
            flags[F_ALIVE * LANES + lane] = False
            flags[F_STATUS * LANES + lane] = status
            continue
        if event:
            for i in range(N_Y):
                y[i * LANES + lane] = y1[i]
        else:
            for i in range(N_Y):
                y[i * LANES + lane] = full[i * LANES + lane]
        flags[F_ON_HULL * LANES + lane] = on_hull
        lanes[L_TIME * LANES + lane] = t_end


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _any_continuous(ex, n):
    """Whether any of the n lanes has a time-varying psi (a bool, where a flag set in a loop would reach
    _classify_lanes first as a literal and compile it twice)."""
    for lane in range(n):
        if ex[E_AMPLITUDE * LANES + lane] != 0.0:
            return True
    return False


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _advance_lanes(
    buf, y, full, psi, direction, hull_lanes, step_length, p, ex, lanes, flags, params, excitation_table, k0, n,
    most_substeps, w, y1,
):  # fmt: skip
    """Advance the n (<= LANES) swimmers loaded into the lane arrays by the call's duration, each in its own
    number of sub-steps (F_SUBSTEPS, at most ``most_substeps``): per sub-step the lane path for all of them
    at once, then the scalar path for those with an event."""
    continuous = _any_continuous(ex, n)
    for step in range(most_substeps):
        if not _classify_lanes(y, psi, direction, hull_lanes, step_length, p, ex, lanes, flags, n, step, continuous):
            break
        _rk4_lanes(buf, n)
        _finish_substeps(
            y, full, direction, hull_lanes, step_length, p, psi, lanes, flags, params, excitation_table, k0, n, step,
            w, y1,
        )  # fmt: skip


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _load_lanes(
    state, on_hull, time, params, excitation_table, status, active, y, p, ex, lanes, flags, step_length, k0, n, y1,
    duration, substeps, stiffness_limit,
):  # fmt: skip
    """Load n swimmers into the lanes with their sub-step counts and lengths; returns the largest count."""
    most = 1
    for lane in range(n):
        k = k0 + lane
        for j in range(4):
            ex[j * LANES + lane] = excitation_table[k, j]
        for j in range(4):
            y[j * LANES + lane] = state[k, j]
        for j in range(4, N_Y):
            y[j * LANES + lane] = 0.0
        for j in range(N_PARAMS):
            p[j * LANES + lane] = params[k, j]
        lanes[L_TIME * LANES + lane] = lanes[L_START_TIME * LANES + lane] = time[k]
        flags[F_ALIVE * LANES + lane] = active[k]
        flags[F_ON_HULL * LANES + lane] = flags[F_HULL_CONTACT * LANES + lane] = on_hull[k]
        flags[F_STATUS * LANES + lane] = status[k]
        count = substeps
        if active[k] and stiffness_limit > 0.0:
            count = stiff_substeps(state[k], params[k], excitation_table[k], duration, substeps, stiffness_limit)
        flags[F_SUBSTEPS * LANES + lane] = count
        step_length[lane] = duration / count
        if active[k]:
            most = max(most, count)
        if AUDIT:
            for j in range(4):
                y1[j] = state[k, j]
            lanes[L_ENERGY_START * LANES + lane] = mechanical_energy(y1, params[k])
    return most


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _store_lanes(state, on_hull, time, params, means, hull_contact, status, active, y, lanes, flags, k0, n, y1):
    for lane in range(n):
        k = k0 + lane
        for j in range(N_MEANS):
            means[k, j] = 0.0
        if not active[k]:
            hull_contact[k] = False
            continue
        for j in range(N_Y):
            y1[j] = y[j * LANES + lane]
        dt = lanes[L_TIME * LANES + lane] - lanes[L_START_TIME * LANES + lane]
        if dt > 0.0:
            means[k, M_SPEED] = (y1[X] - state[k, X]) / dt
            for j in range(N_Y - 4):
                means[k, 1 + j] = y1[4 + j] / dt
            if AUDIT:
                means[k, M_ENERGY_HULL] = y1[4 + I_HULL_ENERGY]
        means[k, M_ELAPSED] = dt
        if AUDIT:
            _audit(means[k], lanes[L_ENERGY_START * LANES + lane], y1, params[k])
        for j in range(4):
            state[k, j] = y1[j]
        on_hull[k] = flags[F_ON_HULL * LANES + lane] != 0
        time[k] = lanes[L_TIME * LANES + lane]
        hull_contact[k] = flags[F_HULL_CONTACT * LANES + lane] != 0
        status[k] = flags[F_STATUS * LANES + lane]


# The kernel's work space, one row per chunk, allocated by the caller: the kernel is compiled without numba's
# runtime (``_nrt=False``), so no array view or call with arrays costs the two atomic reference counts it
# would otherwise (more than half the time of the lane kernel). Sized for the largest level (N_Y = 16).
_MAX_N_Y = 4 + N_INTEGRALS
_LANE_FLOATS = (LANE_BUFFER_ROWS + 4 + 3) * LANES
WORK_FLOATS = (N_WORK_ROWS + 1) * _MAX_N_Y + _LANE_FLOATS
WORK_INTS = 6 * LANES


def work_arrays(num_swimmers: int) -> tuple[np.ndarray, np.ndarray]:
    """The (float, int) work arrays of a parallel kernel call over ``num_swimmers`` swimmers (reusable across
    calls): one row per parallel task. Each task takes CHUNK swimmers, or fewer where that leaves a thread
    idle (N = 256 on 2 threads: 2 tasks of 128); the kernel splits the swimmers evenly over the rows."""
    per_thread = -(-num_swimmers // max(1, numba.get_num_threads()))
    chunk = min(CHUNK, max(LANES, -(-per_thread // LANES) * LANES))
    n_chunks = max(1, -(-num_swimmers // chunk))
    return np.empty((n_chunks, WORK_FLOATS)), np.empty((n_chunks, WORK_INTS), dtype=np.int64)


def kernel_call(level: int, num_swimmers: int) -> tuple:
    """(kernel, trailing arguments) for calls over ``num_swimmers`` swimmers at an info level: the call is
    ``kernel(state, on_hull, ..., active, *trailing)`` (reusable across calls). From PARALLEL_THRESHOLD
    swimmers on, the parallel kernel over the rows of :func:`work_arrays`; below, the chunk function itself
    on one chunk of every swimmer (so no serial loop around it needs compiling)."""
    chunk_function, parallel = level_kernels(level)
    if num_swimmers >= PARALLEL_THRESHOLD:
        return parallel, work_arrays(num_swimmers)
    work, iwork = np.empty((1, WORK_FLOATS)), np.empty((1, WORK_INTS), dtype=np.int64)
    return chunk_function, (0, -(-max(1, num_swimmers) // LANES) * LANES, work, iwork)


@njit(cache=True, error_model="numpy", forceinline=True, _nrt=False)
def _slice(w, offset, size):
    return w[offset : offset + size], offset + size


@njit(cache=True, error_model="numpy", _nrt=False)
def _advance_chunk(
    state, on_hull, time, params, excitation_table, duration, substeps, stiffness_limit, means, hull_contact, status,
    active, c, chunk, work, iwork,
):  # fmt: skip
    """Advance the swimmers of chunk c (``chunk`` of them), LANES at a time, in work row c. Below
    PARALLEL_THRESHOLD swimmers it is the kernel itself (one chunk of every swimmer, :func:`kernel_call`); the
    parallel kernel calls it once per task (inlined into that loop it runs 2.4 times slower)."""
    n = state.shape[0]
    w = work[c]
    out, o = _slice(w, 0, N_Y)
    full_scalar, o = _slice(w, o, N_Y)
    candidate, o = _slice(w, o, N_Y)
    deriv, o = _slice(w, o, N_Y)
    k1, o = _slice(w, o, N_Y)
    k2, o = _slice(w, o, N_Y)
    k3, o = _slice(w, o, N_Y)
    k4, o = _slice(w, o, N_Y)
    tmp, o = _slice(w, o, N_Y)
    y1, o = _slice(w, o, N_Y)
    buf, o = _slice(w, o, LANE_BUFFER_ROWS * LANES)
    Y, F, PSI, D, HL, H, P = _lane_offsets()
    y, full, psi = buf[Y:F], buf[F:PSI], buf[PSI:D]
    direction, hull_lanes, step_length, p = buf[D:HL], buf[HL:H], buf[H:P], buf[P : P + N_PARAMS * LANES]
    ex, o = _slice(w, o, 4 * LANES)
    lanes, o = _slice(w, o, 3 * LANES)
    flags = iwork[c]
    rows = (out, full_scalar, candidate, deriv, k1, k2, k3, k4, tmp)
    for k0 in range(c * chunk, min(n, (c + 1) * chunk), LANES):
        m = min(LANES, n - k0)
        most = _load_lanes(
            state, on_hull, time, params, excitation_table, status, active, y, p, ex, lanes, flags, step_length, k0, m,
            y1, duration, substeps, stiffness_limit,
        )  # fmt: skip
        _advance_lanes(
            buf, y, full, psi, direction, hull_lanes, step_length, p, ex, lanes, flags, params, excitation_table, k0, m,
            most, rows, y1,
        )  # fmt: skip
        _store_lanes(state, on_hull, time, params, means, hull_contact, status, active, y, lanes, flags, k0, m, y1)


def _advance_impl(
    state, on_hull, time, params, excitation_table, duration, substeps, stiffness_limit, means, hull_contact, status,
    active, work, iwork,
):  # fmt: skip
    n_chunks = work.shape[0]  # one per row of the work space, LANES-aligned, covering every swimmer
    per_chunk = (state.shape[0] + n_chunks - 1) // n_chunks
    chunk = (per_chunk + LANES - 1) // LANES * LANES
    for c in prange(n_chunks):  # c as an int64 (prange's own is unsigned): one compilation of _advance_chunk
        _advance_chunk(
            state, on_hull, time, params, excitation_table, duration, substeps, stiffness_limit, means, hull_contact,
            status, active, np.int64(c), chunk, work, iwork,
        )  # fmt: skip


def _named_copy(function, name: str, namespace: dict | None = None):
    """The same function under another name (and, for another info level, other globals): numba's on-disk
    cache is keyed by the function's name, so two compilations of one source must not share it (the
    parallel one would load the serial machine code, a lean level the audit's)."""
    copy = types.FunctionType(
        function.__code__,
        function.__globals__ if namespace is None else namespace,
        name,
        function.__defaults__,
        function.__closure__,
    )
    copy.__qualname__ = name
    return copy


_advance_parallel = njit(cache=True, parallel=True, error_model="numpy", _nrt=False)(
    _named_copy(_advance_impl, "_advance_parallel")
)

LEVEL_CONSTANTS = ("N_Y", "FORCES", "AUDIT")  # the globals a level changes


def _global_names(code: types.CodeType) -> set[str]:
    """The global names a function's code reads (its nested code objects' too)."""
    names = set(code.co_names)
    for constant in code.co_consts:
        if isinstance(constant, types.CodeType):
            names |= _global_names(constant)
    return names


def level_dependent_functions() -> tuple[str, ...]:
    """The compiled functions of this module whose machine code depends on the level: those that read a
    LEVEL_CONSTANTS global, and those that call one of them (a fixed point over the call graph the code's
    global names give), so that none is kept by hand (a test walks each level's calls to check it)."""
    compiled = {
        name: _global_names(value.py_func.__code__)
        for name, value in globals().items()
        if isinstance(value, numba.core.registry.CPUDispatcher) and value.py_func.__module__ == __name__
    }
    dependent = {name for name, reads in compiled.items() if reads & set(LEVEL_CONSTANTS)}
    while True:
        callers = {name for name, reads in compiled.items() if reads & dependent} - dependent
        if not callers:  # the parallel kernel is compiled per level on its own (level_kernels)
            return tuple(sorted(dependent - {"_advance_parallel"}))
        dependent |= callers


_KERNELS: dict[int, tuple] = {}
PARALLEL_THRESHOLD = 256


def _register_kernels(level: int, chunk_function, parallel) -> None:
    """A level's kernels, and their labels in the line that says they are compiling."""
    _KERNELS[level] = (chunk_function, parallel)
    NOTICE.kernels[chunk_function] = f"info level {INFO_LEVELS[level]!r}, up to {PARALLEL_THRESHOLD - 1} swimmers"
    NOTICE.kernels[parallel] = f"info level {INFO_LEVELS[level]!r}, {PARALLEL_THRESHOLD} swimmers or more, parallel"


_register_kernels(LEVEL_AUDIT, _advance_chunk, _advance_parallel)


def level_kernels(level: int) -> tuple:
    """(chunk function, parallel kernel) of one info level, compiled from the same source on first use."""
    if level not in _KERNELS:
        namespace = dict(globals())
        namespace.update(N_Y=4 + LEVEL_INTEGRALS[level], FORCES=level >= LEVEL_FORCES, AUDIT=level >= LEVEL_AUDIT)
        suffix = INFO_LEVELS[level]
        for name in level_dependent_functions():
            dispatcher = globals()[name]
            options = {k: v for k, v in dispatcher.targetoptions.items() if k in ("error_model", "forceinline", "_nrt")}
            copy = _named_copy(dispatcher.py_func, f"{name}_{suffix}", namespace)
            namespace[name] = njit(cache=True, **options)(copy)
        parallel = njit(cache=True, parallel=True, error_model="numpy", _nrt=False)(
            _named_copy(_advance_impl, f"_advance_parallel_{suffix}", namespace)
        )
        _register_kernels(level, namespace["_advance_chunk"], parallel)
    return _KERNELS[level]


def advance(
    state: np.ndarray,
    on_hull: np.ndarray,
    time: np.ndarray,
    params: np.ndarray,
    excitation_table: np.ndarray,
    duration: float,
    substeps: int,
    means: np.ndarray,
    hull_contact: np.ndarray,
    status: np.ndarray,
    active: np.ndarray | None = None,
    level: int = LEVEL_AUDIT,
    stiffness_limit: float = 0.0,
) -> None:
    """Advance every swimmer by ``duration`` in place (see the module docstring for the arrays).
    ``active`` (bool, N) selects the swimmers to advance; by default those whose status is valid.
    ``level`` (an index of ``quantities.INFO_LEVELS``) is what the kernel integrates: the means of the
    quantities above it stay 0. ``stiffness_limit`` > 0: each swimmer takes at least ``substeps`` sub-steps,
    more where its wall's damping rate lambda needs them for h lambda <= stiffness_limit (:func:`stiff_substeps`);
    0: exactly ``substeps``."""
    if active is None:
        active = status == STATUS_VALID
    kernel, trailing = kernel_call(level, state.shape[0])
    kernel(
        state,
        on_hull,
        time,
        params,
        excitation_table,
        float(duration),
        int(substeps),
        float(stiffness_limit),
        means,
        hull_contact,
        status,
        active,
        *trailing,
    )
