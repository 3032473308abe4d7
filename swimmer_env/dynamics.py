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

import numpy as np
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


# cos(x) in arithmetic the compiler can vectorize (libm's cos is a call): x reduced by the nearest multiple
# k pi/2 (pi/2 split in three, exact products for |k| < 2^20: |x| up to about 1.6e6), then fdlibm's
# polynomials for cos and sin on [-pi/4, pi/4], the quadrant k mod 4 picking one by selects. Within
# 2.3e-16 of math.cos (tests/test_integrate.py).
_PI_2_PARTS = (1.57079632673412561417e00, 6.07710050630396597660e-11, 2.02226624871116645580e-21)
_COS_COEFFICIENTS = (
    4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05,
    -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11,
)  # fmt: skip
_SIN_COEFFICIENTS = (
    -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04,
    2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10,
)  # fmt: skip


@njit(cache=True, error_model="numpy")
def cosine(x: float) -> float:
    """cos(x) without a call: the kernel evaluates psi(t) of a continuous excitation side by side for 32
    swimmers at once (see the constants above)."""
    k = np.rint(x * (2.0 / PI))
    r = ((x - k * _PI_2_PARTS[0]) - k * _PI_2_PARTS[1]) - k * _PI_2_PARTS[2]
    z = r * r
    c0, c1, c2, c3, c4, c5 = _COS_COEFFICIENTS
    s0, s1, s2, s3, s4, s5 = _SIN_COEFFICIENTS
    cos_r = 1.0 - 0.5 * z + z * z * (c0 + z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * c5)))))
    sin_r = r + r * z * (s0 + z * (s1 + z * (s2 + z * (s3 + z * (s4 + z * s5)))))
    quadrant = k - 4.0 * np.floor(0.25 * k)
    if quadrant == 0.0:
        return cos_r
    if quadrant == 1.0:
        return -sin_r
    return -cos_r if quadrant == 2.0 else sin_r


@njit(cache=True, error_model="numpy")
def excitation(t: float, offset: float, amplitude: float, frequency: float, phase: float) -> float:
    """psi(t) = offset + amplitude cos(frequency t + phase): a held value (amplitude 0) or a cosine (eq. 16)."""
    if amplitude == 0.0:
        return offset
    return offset + amplitude * cosine(frequency * t + phase)
