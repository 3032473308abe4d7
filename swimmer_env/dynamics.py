"""Right-hand side of the 2-DOF model: the named forces and powers, one swimmer at a time.

Every function is a scalar kernel compiled by numba, so the integrator can run it in a loop over any
number of swimmers (one for the environment, thousands for a sweep) with the same code. The functions
are also callable from Python with floats. Nondimensional throughout (see ``swimmer_env.params``).

Paper equations (Weymouth & Giorgio-Serchi):
    m_u du/dt + c_u u = tau                          (1), (6)
    m_b b'' + c_b b' + k_s (b - b0) = psi            (2), (15)
"""

from __future__ import annotations

import math

from numba import njit

PI = math.pi


@njit(cache=True, error_model="numpy")
def translation_inertia(b: float) -> float:
    """m_u = (2/3) pi b^2 (2 + b): body + internal fluid (4/3 pi b^2) + added mass (2/3 pi b^3), eq. 6."""
    return (2.0 / 3.0) * PI * b * b * (2.0 + b)


@njit(cache=True, error_model="numpy")
def volume_rate(b: float, bdot: float) -> float:
    """dV/dt = (8/3) pi b bdot, the internal volume rate (dM_f/dT in rho L^3 omega units, eq. 4)."""
    return (8.0 / 3.0) * PI * b * bdot


@njit(cache=True, error_model="numpy")
def jet_thrust(b: float, bdot: float, inverse_exit_area: float, deflating: bool) -> float:
    """tau = (1/a_e) ((8/3) pi b bdot)^2 while deflating, 0 while inflating (eq. 6)."""
    if not deflating:
        return 0.0
    rate = volume_rate(b, bdot)
    return inverse_exit_area * rate * rate


@njit(cache=True, error_model="numpy")
def added_mass_force(b: float, bdot: float, u: float) -> float:
    """-dM_xx/dt u = -2 pi b^2 bdot u: a thrust while deflating (eq. 5)."""
    return -2.0 * PI * b * b * bdot * u


@njit(cache=True, error_model="numpy")
def drag_force(b: float, u: float, drag_coefficient: float) -> float:
    """Quasi-steady drag -(1/2) C_D pi b^2 |u| u on the frontal area (eq. 3)."""
    return -0.5 * drag_coefficient * PI * b * b * abs(u) * u


@njit(cache=True, error_model="numpy")
def towing_power(u: float, b0: float, drag_coefficient: float) -> float:
    """P_tow = (1/2) C_D pi b0^2 |u| u^2: power to tow the body at its resting size (eq. 17)."""
    return 0.5 * drag_coefficient * PI * b0 * b0 * abs(u) * u * u


@njit(cache=True, error_model="numpy")
def deformation_acceleration(
    b: float,
    bdot: float,
    psi: float,
    b0: float,
    friction_factor: float,
    stiffness: float,
    deformation_inertia: float,
    direction: float,
) -> float:
    """b'' from eq. 2 with c_b = (1/2) C_F |bdot| (eq. 15).

    ``direction`` is the sign of bdot on the current smooth piece (+1 inflating, -1 deflating); the
    damping is written as direction * bdot^2 so the right-hand side is smooth within a piece and the
    integrator keeps its order (the switch of sign is located as an event).
    """
    damping = 0.5 * friction_factor * direction * bdot * bdot
    return (psi - damping - stiffness * (b - b0)) / deformation_inertia


@njit(cache=True, error_model="numpy")
def excitation(t: float, offset: float, amplitude: float, frequency: float, phase: float) -> float:
    """psi(t) = offset + amplitude cos(frequency t + phase): a held value (amplitude 0) or a cosine (eq. 16)."""
    if amplitude == 0.0:
        return offset
    return offset + amplitude * math.cos(frequency * t + phase)
