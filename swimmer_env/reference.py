"""Reference solutions with scipy's adaptive ``solve_ivp``, written independently of the fixed-step
kernel (plain NumPy, the spec's equations with |bdot| and the jet switch taken literally), used to check
the integrator and to calibrate the dimensional time scale."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.integrate import solve_ivp

from .models import get_model
from .params import SwimmerParams


def reference_rhs(
    t: float, y: np.ndarray, params: SwimmerParams, psi: Callable[[float], float], on_hull: bool
) -> np.ndarray:
    """d/dt [x, u, b, bdot] of paper eqs. 1, 2, 6, 12, 15 (bdot frozen at 0 on the hull), with the
    energy-consistent variant's terms where ``params`` switches them on: the jet back-pressure
    (1/2) u_j^2 dV/db and the added-mass suction pi b^2 u^2 on the wall, and -kappa mdot u on the body
    while refilling."""
    _x, u, b, bdot = y
    if on_hull:
        bdot = 0.0
    m_u = 2.0 / 3.0 * math.pi * b**2 * (2.0 + b)
    c_u = math.pi * b**2 * (2.0 * bdot + 0.5 * params.drag_coefficient * abs(u))
    mdot = 8.0 / 3.0 * math.pi * b * bdot  # dV/dt, written here again: the reference shares no code with the kernel
    deflating = bdot < 0
    tau = mdot**2 / params.exit_area if deflating else 0.0
    refill = params.refill_momentum * mdot * u if bdot > 0 else 0.0
    du = (tau - c_u * u - refill) / m_u
    if on_hull:
        return np.array([u, du, 0.0, 0.0])
    wall = psi(t)
    if params.added_mass_suction:
        wall += math.pi * b**2 * u**2
    if params.jet_back_pressure and deflating:
        wall += 0.5 * (mdot / params.exit_area) ** 2 * 8.0 / 3.0 * math.pi * b
    c_b = 0.5 * params.friction_factor * abs(bdot)
    ddb = (wall - c_b * bdot - params.stiffness * (b - params.b0)) / params.deformation_inertia
    return np.array([u, du, bdot, ddb])


def net_push(t: float, y: np.ndarray, params: SwimmerParams, psi: Callable[[float], float]) -> float:
    """The outward force on a wall at rest: psi, the suction if on, minus the spring."""
    suction = math.pi * y[2] ** 2 * y[1] ** 2 if params.added_mass_suction else 0.0
    return psi(t) + suction - params.stiffness * (y[2] - params.b0)


def _events(params: SwimmerParams, psi: Callable[[float], float], y: np.ndarray, t0: float, on_hull: bool) -> list:
    """The terminal events of the smooth piece that starts at (t0, y): lift-off on the hull; off it,
    the jet switch (bdot = 0, so the solver never steps across the kink) and hull contact."""
    if on_hull:

        def lift(t, yy, *_):
            value = net_push(t, yy, params, psi)
            return value if value != 0.0 else -1e-300  # zero push keeps the membrane on the hull

        lift.terminal, lift.direction = True, 1
        return [lift]
    # the sign of bdot on this piece; at bdot = 0 the sign of the acceleration
    sign = np.sign(y[3]) or np.sign(net_push(t0, y, params, psi)) or 1.0

    def switch(t, yy, *_, sign=sign, t0=t0):
        return yy[3] if abs(t - t0) > 1e-14 else sign * 1e-300

    switch.terminal, switch.direction = True, -sign
    if not params.hull:
        return [switch]

    def contact(t, yy, *_):
        return yy[2] - params.b0

    contact.terminal, contact.direction = True, -1
    return [switch, contact]


def _apply_event(kind: str, y: np.ndarray, t: float, params: SwimmerParams, psi, on_hull: bool) -> bool:
    """Apply the event that ended a piece to y; returns the new contact state."""
    if kind == "switch":
        y[3] = 0.0
        return on_hull
    if kind == "contact":
        y[2], y[3] = params.b0, 0.0
        return net_push(t, y, params, psi) <= 0
    return False  # lift-off


def reference_solve(
    params: SwimmerParams,
    y0: np.ndarray,
    t_span: tuple[float, float],
    psi: Callable[[float], float] = lambda t: 0.0,
    on_hull: bool = False,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    max_events: int = 1000,
) -> tuple[np.ndarray, bool]:
    """Integrate from t_span[0] to t_span[1] with events at bdot = 0 (jet switch, restarted so the
    solver never steps across the kink), at b = b0 (inelastic hull contact) and at psi = 0 (lift-off).
    Returns (final [x, u, b, bdot], on_hull)."""
    t0, t1 = t_span
    y = np.asarray(y0, dtype=float).copy()
    if params.hull and not on_hull and y[2] <= params.b0 and y[3] <= 0:
        y[2], y[3] = params.b0, 0.0
        on_hull = net_push(t0, y, params, psi) <= 0
    elif on_hull and net_push(t0, y, params, psi) > 0:
        on_hull = False
    for _ in range(max_events):
        if t0 >= t1:
            break
        events = _events(params, psi, y, t0, on_hull)
        sol = solve_ivp(
            reference_rhs,
            (t0, t1),
            y,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            events=events,
            args=(params, psi, on_hull),
        )
        y = sol.y[:, -1].copy()
        if sol.status == 1:  # an event
            fired = next(i for i, te in enumerate(sol.t_events) if len(te))
            on_hull = _apply_event(events[fired].__name__, y, sol.t[-1], params, psi, on_hull)
        t0 = sol.t[-1]
    return y, on_hull


def emptying_time(params: SwimmerParams | None = None, fraction: float | None = None) -> float:
    """Time (nondimensional) from the inflated start (3.5x resting mass, psi = 0, at rest) until
    ``fraction`` of the excess internal water is expelled (default: the model's calibration rule,
    ``swimmer_env.models``; 1 is the first return to the resting size b0, with the hull the first contact); NaN when that much
    is not expelled within 40 natural periods."""
    params = params or SwimmerParams()
    fraction = get_model(params.model).emptying_fraction if fraction is None else fraction
    y0 = np.array([0.0, 0.0, params.inflated_minor_axis, 0.0])
    excess = params.inflated_minor_axis**2 - params.b0**2

    def expelled(t, y, *_):
        return y[2] ** 2 - params.b0**2 - (1.0 - fraction) * excess

    expelled.terminal, expelled.direction = True, -1
    sol = solve_ivp(
        reference_rhs,
        (0.0, 40.0 * params.natural_period),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
        events=[expelled],
        args=(params, lambda t: 0.0, False),
    )
    return float(sol.t_events[0][0]) if len(sol.t_events[0]) else math.nan  # nan: never empties that far


def calibrated_natural_frequency(params: SwimmerParams | None = None, emptying_seconds: float = 1.0) -> float:
    """omega_n in rad/s such that the model's emptying time equals ``emptying_seconds`` (paper: ~1 s)."""
    return emptying_time(params) / emptying_seconds
