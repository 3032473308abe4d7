"""Fixed-step RK4 integrator with located events, over a batch of swimmers.

One call of :func:`advance` moves N swimmers (N = 1 for the environment) by the same duration, in
``substeps`` equal RK4 sub-steps. Inside a sub-step three events are located to round-off on the RK4
flow (safeguarded Newton on the step fraction), and the sub-step is split there:

* jet switch: bdot changes sign. The jet (tau ~ bdot^2 only while deflating) and the quadratic damping
  (|bdot| bdot) are not smooth at bdot = 0; integrating across it would drop RK4 to low order, so each
  smooth piece is integrated with a fixed ``direction`` and the switch is an event.
* hull contact (hull on): b reaches b0 from above. Perfectly inelastic: bdot -> 0; the membrane stays
  on the hull while the net push at b0 (which is psi) is inward or zero, and lifts off when it is outward.
* lift-off under a time-varying excitation: psi(t) turns outward while on the hull.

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

import numpy as np
from numba import njit, prange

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
from .params import SwimmerParams
from .quantities import INFO_LEVELS, KERNEL_MEANS, MEAN_COLUMN

# state columns
X, U, B, BDOT = 0, 1, 2, 3
# params columns
(
    P_B0,
    P_INVERSE_EXIT_AREA,
    P_DRAG_COEFFICIENT,
    P_FRICTION_FACTOR,
    P_STIFFNESS,
    P_DEFORMATION_INERTIA,
    P_HULL,
    P_MIN_MINOR_AXIS,
    P_MAX_MINOR_AXIS,
    P_MAX_DEFORMATION_RATE,
    P_MAX_SPEED,
    P_JET_BACK_PRESSURE,  # 1: the jet's pressure pushes the wall outward while deflating
    P_ADDED_MASS_SUCTION,  # 1: (1/2) dm_a/db u^2 on the wall
    P_REFILL_MOMENTUM,  # kappa: the fraction of refill water brought to the body's speed
) = range(14)
N_PARAMS = 14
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
    """The P_* column vector of one parameter set."""
    row = np.empty(N_PARAMS)
    row[P_B0] = params.b0
    row[P_INVERSE_EXIT_AREA] = 1.0 / params.exit_area
    row[P_DRAG_COEFFICIENT] = params.drag_coefficient
    row[P_FRICTION_FACTOR] = params.friction_factor
    row[P_STIFFNESS] = params.stiffness
    row[P_DEFORMATION_INERTIA] = params.deformation_inertia
    row[P_HULL] = 1.0 if params.hull else 0.0
    row[P_MIN_MINOR_AXIS] = params.min_minor_axis
    row[P_MAX_MINOR_AXIS] = params.max_minor_axis
    row[P_MAX_DEFORMATION_RATE] = params.max_deformation_rate
    row[P_MAX_SPEED] = params.max_speed
    row[P_JET_BACK_PRESSURE] = 1.0 if params.jet_back_pressure else 0.0
    row[P_ADDED_MASS_SUCTION] = 1.0 if params.added_mass_suction else 0.0
    row[P_REFILL_MOMENTUM] = params.refill_momentum
    return row


@njit(cache=True, error_model="numpy", inline="always")
def _psi(t, e):
    return excitation(t, e[E_OFFSET], e[E_AMPLITUDE], e[E_FREQUENCY], e[E_PHASE])


# The helpers called from _rhs take scalars only: a call with array arguments in the right-hand side
# (four times per RK4 step) costs about two thirds of the kernel's throughput.
@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
def _energy_channels(u, bdot, mdot, direction, f_drag, kappa, friction_factor, inverse_exit_area):
    """The energy audit's channels: (drag, friction, jet kinetic energy, refill mixing, inflow) powers."""
    drag = -f_drag * u
    friction = 0.5 * friction_factor * direction * bdot * bdot * bdot
    if direction < 0.0:
        relative = -mdot * inverse_exit_area - u  # u_j - u
        return drag, friction, -0.5 * mdot * relative * relative, 0.0, 0.0
    moving = (1.0 - kappa) * u
    return drag, friction, 0.0, 0.5 * kappa * kappa * mdot * u * u, 0.5 * mdot * moving * moving


@njit(cache=True, error_model="numpy", inline="always")
def _rhs(t, y, out, direction, on_hull, p, e):
    """dy/dt on one smooth piece (fixed direction and contact state)."""
    u = y[U]
    b = y[B]
    bdot = 0.0 if on_hull else y[BDOT]
    psi = _psi(t, e)
    mdot = volume_rate(b, bdot)
    jet = jet_thrust(b, bdot, p[P_INVERSE_EXIT_AREA], direction < 0.0)
    f_added_mass = added_mass_force(b, bdot, u)
    f_drag = drag_force(b, u, p[P_DRAG_COEFFICIENT])
    force = jet + f_added_mass + f_drag
    kappa = p[P_REFILL_MOMENTUM]
    if kappa != 0.0 and direction > 0.0:
        force += -kappa * mdot * u  # refill water brought to the body's speed
    out[X] = u
    out[U] = force / translation_inertia(b)
    if on_hull:
        out[B] = 0.0
        out[BDOT] = 0.0
    else:
        drive = psi
        suction, back_pressure = p[P_ADDED_MASS_SUCTION], p[P_JET_BACK_PRESSURE]
        if suction != 0.0 or back_pressure != 0.0:
            drive = psi + _wall_force(u, b, mdot, direction, suction, back_pressure, p[P_INVERSE_EXIT_AREA])
        out[B] = bdot
        out[BDOT] = deformation_acceleration(
            b, bdot, drive, p[P_B0], p[P_FRICTION_FACTOR], p[P_STIFFNESS], p[P_DEFORMATION_INERTIA], direction
        )
    power_in = psi * bdot
    out[4 + I_WORK_IN] = power_in
    # (psi bdot)^+ with the sign of bdot taken from the piece's direction, so it is smooth in a piece
    out[4 + I_WORK_IN_POSITIVE] = power_in if psi * direction > 0.0 else 0.0
    out[4 + I_TOWING_WORK] = towing_power(u, p[P_B0], p[P_DRAG_COEFFICIENT])
    if FORCES:
        out[4 + I_JET_IMPULSE] = jet
        out[4 + I_ADDED_MASS_IMPULSE] = f_added_mass
        out[4 + I_DRAG_IMPULSE] = f_drag
    if AUDIT:
        kappa_, ff, ia = kappa, p[P_FRICTION_FACTOR], p[P_INVERSE_EXIT_AREA]
        channels = _energy_channels(u, bdot, mdot, direction, f_drag, kappa_, ff, ia)
        out[4 + I_DRAG_WORK], out[4 + I_FRICTION_WORK], out[4 + I_JET_ENERGY] = channels[0], channels[1], channels[2]
        out[4 + I_REFILL_ENERGY], out[4 + I_INFLOW_ENERGY], out[4 + I_HULL_ENERGY] = channels[3], channels[4], 0.0


@njit(cache=True, error_model="numpy")
def mechanical_energy(y, p):
    """E = (1/2) (m_f + m_a) u^2 + (1/2) m_b bdot^2 + (1/2) k_s (b - b0)^2."""
    b = y[B]
    stretch = b - p[P_B0]
    return 0.5 * (
        translation_inertia(b) * y[U] * y[U]
        + p[P_DEFORMATION_INERTIA] * y[BDOT] * y[BDOT]
        + p[P_STIFFNESS] * stretch * stretch
    )


@njit(cache=True, error_model="numpy")
def _net_push(t, y, p, e):
    """The outward force on a wall at rest (bdot = 0): psi, the suction if on, minus the spring.
    On the hull (b = b0) the membrane lifts off when it turns positive."""
    value = _psi(t, e)
    if p[P_ADDED_MASS_SUCTION] != 0.0:
        value = value + PI * y[B] * y[B] * y[U] * y[U]
    return value - p[P_STIFFNESS] * (y[B] - p[P_B0])


@njit(cache=True, error_model="numpy")
def _land(y, p):
    """Put the membrane on the hull (b = b0, bdot = 0), counting the energy the inelastic contact removes."""
    before = mechanical_energy(y, p) if AUDIT else 0.0
    y[B] = p[P_B0]
    y[BDOT] = 0.0
    if AUDIT:
        y[4 + I_HULL_ENERGY] += before - mechanical_energy(y, p)


# rows of the per-swimmer work buffer (views of them are taken once per swimmer and passed down
# explicitly: taking row views inside the hot loop costs 30 % of the kernel's throughput)
W_OUT, W_K1, W_K2, W_K3, W_K4, W_TMP, W_DERIV, W_START, W_FULL, W_CANDIDATE = range(10)
N_WORK_ROWS = 10


@njit(cache=True, error_model="numpy", inline="always")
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


@njit(cache=True, error_model="numpy")
def _direction(t, y, on_hull, p, e):
    """Sign of bdot on the piece that starts at (t, y); at bdot = 0 the sign of b''."""
    if on_hull:
        return 1.0
    if y[BDOT] < 0.0:
        return -1.0
    if y[BDOT] > 0.0:
        return 1.0
    return -1.0 if _net_push(t, y, p, e) < 0.0 else 1.0


@njit(cache=True, error_model="numpy")
def _event_value(kind, t, y, p, e):
    if kind == EVENT_SWITCH:
        return y[BDOT]
    if kind == EVENT_HULL:
        return y[B] - p[P_B0]
    return _net_push(t, y, p, e)  # EVENT_LIFT_OFF (b = b0 on the hull)


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy", inline="always")
def _check_valid(y, p):
    b = y[B]
    for i in range(4):
        if not np.isfinite(y[i]):
            return STATUS_NON_FINITE
    if b <= p[P_MIN_MINOR_AXIS]:
        return STATUS_BELOW_MIN_MINOR_AXIS
    if b >= p[P_MAX_MINOR_AXIS]:
        return STATUS_ABOVE_MAX_MINOR_AXIS
    if abs(y[BDOT]) > p[P_MAX_DEFORMATION_RATE]:
        return STATUS_DEFORMATION_RATE_OUT_OF_RANGE
    if abs(y[U]) > p[P_MAX_SPEED]:
        return STATUS_SPEED_OUT_OF_RANGE
    return STATUS_VALID


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
def _take_event(t, y, remaining, direction, on_hull, p, e, out, full, candidate, k1, k2, k3, k4, tmp, deriv):
    """Locate the first event on the piece, move y there and apply it; returns (on_hull, t, lifted,
    hit the hull). Called only when one is ahead."""
    if on_hull:
        g0, g1 = _net_push(t, y, p, e), _net_push(t + remaining, full, p, e)
        theta = _locate(
            EVENT_LIFT_OFF, t, y, remaining, g0, g1, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp, deriv
        )
        kind = EVENT_LIFT_OFF
    else:
        kind, theta = EVENT_NONE, 1.0
        if direction * full[BDOT] < 0.0:
            kind = EVENT_SWITCH
            g0, g1 = y[BDOT], full[BDOT]
            theta = _locate(kind, t, y, remaining, g0, g1, direction, on_hull, p, e, out, k1, k2, k3, k4, tmp, deriv)
        if p[P_HULL] != 0.0 and full[B] < p[P_B0]:
            g0, g1 = y[B] - p[P_B0], full[B] - p[P_B0]
            theta_hull = _locate(
                EVENT_HULL, t, y, remaining, g0, g1, direction, on_hull, p, e, candidate, k1, k2, k3, k4, tmp, deriv
            )
            if kind == EVENT_NONE or theta_hull < theta:
                kind, theta = EVENT_HULL, theta_hull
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


@njit(cache=True, error_model="numpy")
def _advance_one(y, on_hull, t, duration, substeps, p, e, w):
    """Advance one swimmer; returns (on_hull, t, elapsed, hull_contact, status). y holds state + integrals.

    The event-free path of a sub-step stays in this function (calls with many array arguments cost
    about half the kernel's throughput when taken every sub-step); events go to ``_take_event``."""
    out, full, candidate, deriv, y_start = w[W_OUT], w[W_FULL], w[W_CANDIDATE], w[W_DERIV], w[W_START]
    k1, k2, k3, k4, tmp = w[W_K1], w[W_K2], w[W_K3], w[W_K4], w[W_TMP]
    h = duration / substeps
    t_start = t
    hull_contact = on_hull
    for step in range(substeps):
        for i in range(N_Y):
            y_start[i] = y[i]
        t_substep, on_hull_substep = t, on_hull
        t_end = t_start + (step + 1) * h
        remaining = h
        lifted = False
        for _ in range(MAX_EVENTS_PER_SUBSTEP):
            if not lifted:  # just after a located lift-off psi may be -1e-17: do not land again
                on_hull = _settle_on_hull(t, y, on_hull, p, e)
            hull_contact = hull_contact or on_hull
            direction = _direction(t, y, on_hull, p, e)
            _rk4(t, y, remaining, direction, on_hull, p, e, full, k1, k2, k3, k4, tmp)
            if on_hull:  # an event ahead: lift-off on the hull, a jet switch or hull contact off it
                event = _net_push(t + remaining, full, p, e) > 0.0
            else:
                event = direction * full[BDOT] < 0.0 or (p[P_HULL] != 0.0 and full[B] < p[P_B0])
            if not event:
                for i in range(N_Y):
                    y[i] = full[i]
                break
            on_hull, t, lifted, hit = _take_event(
                t, y, remaining, direction, on_hull, p, e, out, full, candidate, k1, k2, k3, k4, tmp, deriv
            )
            hull_contact = hull_contact or hit
            remaining = t_end - t
            if remaining <= 1e-14 * h:
                break
        else:  # pathological number of events in one sub-step: finish it without event handling
            for i in range(N_Y):
                y[i] = full[i]
        t = t_end
        status = _check_valid(y, p)
        if status != STATUS_VALID:
            for i in range(N_Y):
                y[i] = y_start[i]
            return on_hull_substep, t_substep, t_substep - t_start, hull_contact, status
    return on_hull, t, t - t_start, hull_contact, STATUS_VALID


@njit(cache=True, error_model="numpy")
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


CHUNK = 64  # swimmers per work-buffer allocation (and per parallel task)


def _advance_impl(
    state, on_hull, time, params, excitation_table, duration, substeps, means, hull_contact, status, active
):
    n = state.shape[0]
    n_chunks = (n + CHUNK - 1) // CHUNK
    for c in prange(n_chunks):
        work = np.empty((N_WORK_ROWS, N_Y))
        y = np.empty(N_Y)
        for k in range(c * CHUNK, min(n, (c + 1) * CHUNK)):
            for j in range(N_MEANS):
                means[k, j] = 0.0
            if not active[k]:
                hull_contact[k] = False
                continue
            for j in range(4):
                y[j] = state[k, j]
            for j in range(4, N_Y):
                y[j] = 0.0
            energy_start = mechanical_energy(y, params[k]) if AUDIT else 0.0
            on_hull_k, t, dt, hit, st = _advance_one(
                y, on_hull[k], time[k], duration, substeps, params[k], excitation_table[k], work
            )
            if dt > 0.0:
                means[k, M_SPEED] = (y[X] - state[k, X]) / dt
                for j in range(N_Y - 4):
                    means[k, 1 + j] = y[4 + j] / dt
                if AUDIT:
                    means[k, M_ENERGY_HULL] = y[4 + I_HULL_ENERGY]
            means[k, M_ELAPSED] = dt
            if AUDIT:
                _audit(means[k], energy_start, y, params[k])
            for j in range(4):
                state[k, j] = y[j]
            on_hull[k] = on_hull_k
            time[k] = t
            hull_contact[k] = hit
            status[k] = st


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


_advance_serial = njit(cache=True, error_model="numpy")(_named_copy(_advance_impl, "_advance_serial"))
_advance_parallel = njit(cache=True, parallel=True, error_model="numpy")(
    _named_copy(_advance_impl, "_advance_parallel")
)

# the functions whose machine code depends on the level (they size, fill or read the integrals)
_LEVEL_DEPENDENT = (
    "_rhs",
    "_land",
    "_rk4",
    "_event_slope",
    "_locate",
    "_settle_on_hull",
    "_take_event",
    "_advance_one",
)
_KERNELS: dict[int, tuple] = {LEVEL_AUDIT: (_advance_serial, _advance_parallel)}


def level_kernels(level: int) -> tuple:
    """(serial, parallel) kernels of one info level, compiled from the same source on first use."""
    if level not in _KERNELS:
        namespace = dict(globals())
        namespace.update(N_Y=4 + LEVEL_INTEGRALS[level], FORCES=level >= LEVEL_FORCES, AUDIT=level >= LEVEL_AUDIT)
        suffix = INFO_LEVELS[level]
        for name in _LEVEL_DEPENDENT:
            dispatcher = globals()[name]
            options = {k: v for k, v in dispatcher.targetoptions.items() if k in ("error_model", "inline")}
            copy = _named_copy(dispatcher.py_func, f"{name}_{suffix}", namespace)
            namespace[name] = njit(cache=True, **options)(copy)
        serial = njit(cache=True, error_model="numpy")(
            _named_copy(_advance_impl, f"_advance_serial_{suffix}", namespace)
        )
        parallel = njit(cache=True, parallel=True, error_model="numpy")(
            _named_copy(_advance_impl, f"_advance_parallel_{suffix}", namespace)
        )
        _KERNELS[level] = (serial, parallel)
    return _KERNELS[level]


PARALLEL_THRESHOLD = 256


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
) -> None:
    """Advance every swimmer by ``duration`` in place (see the module docstring for the arrays).
    ``active`` (bool, N) selects the swimmers to advance; by default those whose status is valid.
    ``level`` (an index of ``quantities.INFO_LEVELS``) is what the kernel integrates: the means of the
    quantities above it stay 0."""
    if active is None:
        active = status == STATUS_VALID
    serial, parallel = level_kernels(level)
    kernel = parallel if state.shape[0] >= PARALLEL_THRESHOLD else serial
    kernel(
        state,
        on_hull,
        time,
        params,
        excitation_table,
        float(duration),
        int(substeps),
        means,
        hull_contact,
        status,
        active,
    )
