"""Reference solutions with scipy's adaptive ``solve_ivp``, written independently of the fixed-step
kernel (plain NumPy, the spec's equations with |bdot| and the jet switch taken literally), used to check
the integrator and to calibrate the dimensional time scale."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.integrate import solve_ivp

from .params import SwimmerParams


def reference_rhs(
    t: float, y: np.ndarray, params: SwimmerParams, psi: Callable[[float], float], on_hull: bool
) -> np.ndarray:
    """d/dt [x, u, b, bdot] of paper eqs. 1, 2, 6, 12, 15 (bdot frozen at 0 on the hull)."""
    _x, u, b, bdot = y
    if on_hull:
        bdot = 0.0
    m_u = 2.0 / 3.0 * math.pi * b**2 * (2.0 + b)
    c_u = math.pi * b**2 * (2.0 * bdot + 0.5 * params.drag_coefficient * abs(u))
    alpha = 1.0 / params.exit_area if bdot < 0 else 0.0
    tau = alpha * (8.0 / 3.0 * math.pi * b * bdot) ** 2
    du = (tau - c_u * u) / m_u
    if on_hull:
        return np.array([u, du, 0.0, 0.0])
    c_b = 0.5 * params.friction_factor * abs(bdot)
    ddb = (psi(t) - c_b * bdot - params.stiffness * (b - params.b0)) / params.deformation_inertia
    return np.array([u, du, bdot, ddb])


def _events(params: SwimmerParams, psi: Callable[[float], float], y: np.ndarray, t0: float, on_hull: bool) -> list:
    """The terminal events of the smooth piece that starts at (t0, y): lift-off on the hull; off it,
    the jet switch (bdot = 0, so the solver never steps across the kink) and hull contact."""
    if on_hull:

        def lift(t, yy, *_):
            value = psi(t)
            return value if value != 0.0 else -1e-300  # zero push keeps the membrane on the hull

        lift.terminal, lift.direction = True, 1
        return [lift]
    # the sign of bdot on this piece; at bdot = 0 the sign of the acceleration
    sign = np.sign(y[3]) or np.sign(psi(t0) - params.stiffness * (y[2] - params.b0)) or 1.0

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
        return psi(t) <= 0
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
        on_hull = psi(t0) <= 0
    elif on_hull and psi(t0) > 0:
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


def emptying_time(params: SwimmerParams | None = None) -> float:
    """Time (nondimensional) from the inflated start (3.5x resting mass, psi = 0, at rest) to the
    first return to the resting size b0 (with the hull: first contact)."""
    params = params or SwimmerParams()
    y0 = np.array([0.0, 0.0, params.inflated_minor_axis, 0.0])

    def at_rest_size(t, y, *_):
        return y[2] - params.b0

    at_rest_size.terminal, at_rest_size.direction = True, -1
    sol = solve_ivp(
        reference_rhs,
        (0.0, 20.0 * params.natural_period),
        y0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
        events=[at_rest_size],
        args=(params, lambda t: 0.0, False),
    )
    return float(sol.t_events[0][0])


def calibrated_natural_frequency(params: SwimmerParams | None = None, emptying_seconds: float = 1.0) -> float:
    """omega_n in rad/s such that the model's emptying time equals ``emptying_seconds`` (paper: ~1 s)."""
    return emptying_time(params) / emptying_seconds
