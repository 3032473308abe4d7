"""Model parameters of the size-changing swimmer and the quantities derived from them.

Everything here is nondimensional (lengths in the major semi-axis L, masses in rho L^3, time in the
reference time unit 1/omega_ref), except the two fields used for dimensional reporting.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from .models import ENERGY_TERMS, TERM_NAMES, get_model, model_names
from .parameter_table import BY_NAME

# Upper bound of the minor semi-axis: at b = 1 the prolate body has become a sphere (B = L). The model
# assumes a slender prolate ellipsoid (1D internal flow, inscribed-sphere added mass), so it is not
# valid beyond that.
MAX_MINOR_AXIS = 1.0

# Smallest exit location at which eq. 12's deformation inertia is positive: 2 ln(2/(1-x)) + x = 34/15.
MIN_EXIT_LOCATION = 0.264893


# Default excitation bound as a fraction of the stiffness: the paper's ||psi|| = 0.025 k_s (eq. 16).
PSI_MAX_PER_STIFFNESS = 0.025


def deformation_inertia_from_exit_location(exit_location: float) -> float:
    """Internal-flow added inertia of the deformation mode, I_f / (rho L^3) (paper eq. 12)."""
    return (16.0 / 9.0) * math.pi * (2.0 * math.log(2.0 / (1.0 - exit_location)) + exit_location - 34.0 / 15.0)


def friction_factor_from_reynolds(reynolds: float, exit_location: float) -> float:
    """Darcy friction factor C_F(Re, x_e) of paper eq. 14: laminar pipe loss plus an inlet loss of 1/2."""
    if not (math.isfinite(reynolds) and reynolds > 0):
        raise ValueError(f"reynolds must be finite and > 0, got {reynolds!r}")
    if not (math.isfinite(exit_location) and -1.0 < exit_location < 1.0):
        raise ValueError(f"exit_location must be in (-1, 1), got {exit_location!r}")
    return 32.0 / reynolds / math.sqrt(1.0 - exit_location**2) + 0.5


def _check(name: str, value: object, ok: bool, allowed: str) -> None:
    if not ok:
        raise ValueError(f"SwimmerParams.{name}={value!r} is invalid: allowed {allowed}")


def _check_field(name: str, value: object) -> None:
    """The check of the field's kind in the parameter table (its error says what is allowed)."""
    BY_NAME[name].check(value)


@dataclass(frozen=True)
class SwimmerParams:
    """Parameters of the 2-DOF size-changing swimmer (Weymouth & Giorgio-Serchi), nondimensional.

    Defaults are the paper's vehicle: b0 = 0.2, A_e/L^2 = 0.05, C_D = 0.05, C_F = 0.25, with the
    stiffness k_s set equal to the deformation inertia m_b so that omega_n = 1 (one natural period is
    2 pi time units) and psi_max = 0.025 k_s (the paper's excitation amplitude).

    ``stiffness=None`` means "equal to ``deformation_inertia``"; ``psi_max=None`` means
    ``0.025 * stiffness``. Both are resolved on construction, so the stored object always holds numbers.
    """

    b0: float = 0.2  # resting minor semi-axis B0 / L
    exit_area: float = 0.05  # nozzle area a_e = A_e / L^2
    drag_coefficient: float = 0.05  # C_D, quasi-steady drag of the slender ellipsoid
    friction_factor: float = 0.25  # C_F, Darcy friction factor of the internal flow (eq. 13-15)
    stiffness: float | None = None  # k_s (eq. 15); None -> deformation_inertia, so omega_n = 1
    psi_max: float | None = None  # bound of the excitation |psi|; None -> 0.025 * stiffness
    hull: bool = True  # rigid hull at b = b0 (the experiment's endoskeleton)
    body_length: float = 0.18  # L [m], for dimensional reporting only
    natural_frequency_rad_s: float | None = None
    """Dimensional value of the time unit [rad/s]: 1 time unit = 1/natural_frequency_rad_s seconds.
    For the default stiffness this is the vehicle's omega_n; used for body lengths per second.
    None: the calibration of ``model`` (its emptying time is 1 s)."""
    model: str = "printed"  # a key of the physics-model registry, swimmer_env.models ("printed", "consistent")
    jet_back_pressure: bool | None = None  # None: as the model; the jet's pressure on the wall (deformation eq.)
    added_mass_suction: bool | None = None  # None: as the model; (1/2) dm_a/db u^2 on the wall (deformation eq.)
    refill_momentum: float | None = None  # None: as the model; kappa in [0, 1], refill water brought to speed

    def __post_init__(self) -> None:
        _check_field("b0", self.b0)
        _check("b0", self.b0, self.b0 < MAX_MINOR_AXIS, f"b0 < {MAX_MINOR_AXIS} (a slender prolate body)")
        _check_field("exit_area", self.exit_area)
        resting_section = math.pi * self.b0**2
        _check(
            "exit_area",
            self.exit_area,
            self.exit_area < resting_section,
            f"0 < exit_area < pi*b0^2 = {resting_section:.6g} (the nozzle must be smaller than the "
            "resting cross-section)",
        )
        inertia = self.deformation_inertia
        if not inertia > 0:
            limit = resting_section * (1.0 - MIN_EXIT_LOCATION**2)
            raise ValueError(
                f"SwimmerParams.exit_area={self.exit_area!r} is invalid with b0={self.b0!r}: the exit location "
                f"x_e = {self.exit_location:.3f} is so far from the tip that eq. 12 gives m_b = {inertia:.3g} <= 0 "
                f"(its x_e ~ 1 approximation fails); allowed: exit_area < {limit:.6g} (x_e > {MIN_EXIT_LOCATION:.3f})"
            )
        _check_field("drag_coefficient", self.drag_coefficient)
        _check_field("friction_factor", self.friction_factor)
        if self.stiffness is None:
            object.__setattr__(self, "stiffness", self.deformation_inertia)
        _check_field("stiffness", self.stiffness)
        if self.psi_max is None:
            object.__setattr__(self, "psi_max", PSI_MAX_PER_STIFFNESS * self.stiffness)
        _check_field("psi_max", self.psi_max)
        _check_field("hull", self.hull)
        _check_field("body_length", self.body_length)
        self._resolve_model()
        _check_field("natural_frequency_rad_s", self.natural_frequency_rad_s)
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, int) and not isinstance(value, bool):
                object.__setattr__(self, f.name, float(value))

    def _resolve_model(self) -> None:
        """Fill the energy terms and the time unit from the model's registry entry where they are None."""
        _check("model", self.model, self.model in model_names(), f"one of {list(model_names())}")
        model = get_model(self.model)
        for term, value in model.term_values.items():
            if getattr(self, term) is None:
                object.__setattr__(self, term, value)
        for name in TERM_NAMES:
            _check_field(name, getattr(self, name))
        if self.natural_frequency_rad_s is None:
            object.__setattr__(self, "natural_frequency_rad_s", model.natural_frequency_rad_s)

    @property
    def energy_consistent(self) -> bool:
        """All three energy terms on with kappa = 1: the audit closes and eta <= 1 in steady swimming."""
        return all(getattr(self, term.name) == term.on for term in ENERGY_TERMS)

    # --- derived quantities -------------------------------------------------------------------
    @property
    def exit_location(self) -> float:
        """x_e: where the resting cross-section pi b0^2 (1 - x^2) equals the nozzle area.

        The paper prints the section as pi b^2 (1 - x); with R = L b sqrt(1 - x^2) (eq. 7) it is
        pi b^2 (1 - x^2), which the project uses (see docs/env.md).
        """
        return math.sqrt(1.0 - self.exit_area / (math.pi * self.b0**2))

    @property
    def deformation_inertia(self) -> float:
        """m_b = I_f / (rho L^3), eq. 12, evaluated at the resting size (constant)."""
        return deformation_inertia_from_exit_location(self.exit_location)

    @property
    def natural_frequency(self) -> float:
        """omega_n = sqrt(k_s / m_b) in units of the time unit (1 for the default stiffness)."""
        return math.sqrt(self.stiffness / self.deformation_inertia)

    @property
    def natural_period(self) -> float:
        """2 pi / omega_n, nondimensional."""
        return 2.0 * math.pi / self.natural_frequency

    @property
    def min_minor_axis(self) -> float:
        """b_min = sqrt(a_e / pi): below it the cross-section is smaller than the nozzle."""
        return math.sqrt(self.exit_area / math.pi)

    @property
    def max_minor_axis(self) -> float:
        """Upper end of the model's validity: the body becomes a sphere at b = 1."""
        return MAX_MINOR_AXIS

    @property
    def max_deformation_rate(self) -> float:
        """Bound on |bdot| for the observation space: twice the peak rate of a harmonic oscillation
        at omega_n spanning the whole valid range [b_min, b_max]."""
        return 2.0 * self.natural_frequency * (self.max_minor_axis - self.min_minor_axis)

    @property
    def max_speed(self) -> float:
        """Bound on |u|: twice the speed at which drag balances the largest jet thrust in the valid
        range, (8/3 pi b bdot)^2 / a_e = (1/2) C_D pi b^2 u^2 at |bdot| = max_deformation_rate (the
        margin covers the added-mass-variation thrust). Independent of b."""
        terminal_per_rate = math.sqrt(128.0 * math.pi / (9.0 * self.drag_coefficient * self.exit_area))
        return 2.0 * terminal_per_rate * self.max_deformation_rate

    @property
    def inflated_minor_axis(self) -> float:
        """b at 3.5 times the resting internal mass (the paper's inflated start): b0 sqrt(3.5)."""
        return self.b0 * math.sqrt(3.5)

    def speed_to_body_lengths_per_second(self, u: float) -> float:
        """Convert a nondimensional speed u = U / (L omega) to body lengths per second, U / L."""
        return u * self.natural_frequency_rad_s

    def time_to_seconds(self, t: float) -> float:
        return t / self.natural_frequency_rad_s

    def internal_mass_kg(self, b: float, water_density: float = 1000.0) -> float:
        """Body + internal fluid mass rho (4/3) pi L^3 b^2 in kg (eq. 4)."""
        return water_density * (4.0 / 3.0) * math.pi * self.body_length**3 * b**2


PARAM_NAMES: tuple[str, ...] = tuple(f.name for f in fields(SwimmerParams))
