"""The vehicle-parameter table: every ``SwimmerParams`` field once, with its unit, meaning, default, valid
range, whether it may be randomised per swimmer (``design_ranges``) or gridded by ``evaluate.py sweep``, and
on which scale. The randomisable fields and their scales, the sweep axes and their axis labels, and the
co-design bounds come from this table; a test keeps it in step with the SwimmerParams fields.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from .models import model_names

__all__ = [
    "BY_NAME",
    "DESIGN_BOUNDS",
    "KINDS",
    "PARAMETERS",
    "RANDOMISABLE",
    "SWEEPABLE",
    "VehicleParameter",
    "markdown_rows",
]


def _number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


# the checks a field's kind makes, and the words its error (and the docs) give for what is allowed
KINDS: dict[str, tuple[Callable[[object], bool], str]] = {
    "positive": (lambda v: _number(v) and v > 0, "a finite number > 0"),
    "non_negative": (lambda v: _number(v) and v >= 0, "a finite number >= 0"),
    "flag": (lambda v: isinstance(v, bool), "True or False"),
    "model_flag": (lambda v: isinstance(v, bool), "True, False or None (the model's)"),
    "model_fraction": (
        lambda v: _number(v) and 0 <= v <= 1,
        "a number in [0, 1] (kappa: the fraction of refill water brought to speed) or None",
    ),
    "model": (lambda v: v in model_names(), "a key of swimmer_env.models"),
}


@dataclass(frozen=True)
class VehicleParameter:
    name: str  # the SwimmerParams field
    unit: str  # nondimensional unless said (L, rho L^3, 1/omega_ref)
    meaning: str
    default: str  # as the docs state it
    kind: str  # its check (KINDS)
    relation: str = ""  # what else it must satisfy, checked in SwimmerParams (docs only)
    randomisable: bool = False  # may differ per swimmer: design_ranges and evaluate.py sweep
    scale: str = "uniform"  # how design_ranges draws it by default: uniform or log
    design_range: tuple[float, float] | None = None  # the generalist's and co-design's design space

    @property
    def allowed(self) -> str:
        return KINDS[self.kind][1] + (f"; {self.relation}" if self.relation else "")

    def check(self, value: object) -> None:
        """A one-line ValueError naming the field and what is allowed, unless ``value`` is of its kind."""
        ok, allowed = KINDS[self.kind]
        if not ok(value):
            raise ValueError(f"SwimmerParams.{self.name}={value!r} is invalid: allowed {allowed}")

    @property
    def sweepable(self) -> bool:
        return self.randomisable

    @property
    def axis_label(self) -> str:
        """For plot axes: the meaning, with the unit where the meaning does not already carry it."""
        return self.meaning if self.unit == "-" or "/" in self.meaning else f"{self.meaning} ({self.unit})"


FORCE = "rho L^4 omega_ref^2"
PARAMETERS: tuple[VehicleParameter, ...] = (
    VehicleParameter(
        "b0",
        "L",
        "resting minor semi-axis B0 / L",
        "0.2",
        "positive",
        "< 1 (a slender prolate body)",
        True,
        design_range=(0.15, 0.30),
    ),
    VehicleParameter(
        "exit_area",
        "L^2",
        "nozzle area A_e / L^2",
        "0.05",
        "positive",
        "< pi b0^2, and x_e > 0.265 so that eq. 12's m_b > 0",
        True,
        design_range=(0.02, 0.10),
    ),
    VehicleParameter("drag_coefficient", "-", "drag coefficient C_D", "0.05", "positive", "", True, "log"),
    VehicleParameter(
        "friction_factor", "-", "friction factor C_F of the internal flow", "0.25", "non_negative", "", True
    ),
    VehicleParameter(
        "stiffness",
        "rho L^3 omega_ref^2",
        "stiffness k_s",
        "m_b (16.13: omega_n = 1)",
        "positive",
        "None: m_b",
        True,
        "log",
    ),
    VehicleParameter(
        "psi_max", FORCE, "excitation bound psi_max", "0.025 k_s", "positive", "None: 0.025 k_s", True, "log"
    ),
    VehicleParameter("hull", "-", "rigid hull at b = b0", "True", "flag"),
    VehicleParameter("body_length", "m", "body length L (reporting only)", "0.18", "positive"),
    VehicleParameter(
        "natural_frequency_rad_s",
        "rad/s",
        "the time unit (reporting only)",
        "the model's calibration",
        "positive",
        "None: the model's",
    ),
    VehicleParameter("model", "-", "physics model", "printed", "model"),
    VehicleParameter("jet_back_pressure", "-", "the jet's pressure on the wall", "the model's", "model_flag"),
    VehicleParameter("added_mass_suction", "-", "(1/2) dm_a/db u^2 on the wall", "the model's", "model_flag"),
    VehicleParameter(
        "refill_momentum", "-", "kappa: refill water brought to speed", "the model's", "model_fraction", "", True
    ),
)
BY_NAME: dict[str, VehicleParameter] = {p.name: p for p in PARAMETERS}
RANDOMISABLE: dict[str, str] = {p.name: p.scale for p in PARAMETERS if p.randomisable}
SWEEPABLE: tuple[str, ...] = tuple(p.name for p in PARAMETERS if p.sweepable)
DESIGN_BOUNDS: dict[str, tuple[float, float]] = {p.name: p.design_range for p in PARAMETERS if p.design_range}


def markdown_rows() -> list[str]:
    """The parameter table as markdown rows (docs and README)."""
    rows = ["| parameter | unit | meaning | default | allowed | randomisable (scale) |", "|---|---|---|---|---|---|"]
    for p in PARAMETERS:
        random = f"yes ({p.scale})" if p.randomisable else "no"
        rows.append(f"| `{p.name}` | {p.unit} | {p.meaning} | {p.default} | {p.allowed} | {random} |")
    return rows
