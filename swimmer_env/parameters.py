"""The vehicle-parameter table: every ``SwimmerParams`` field once, with its unit, meaning, default, valid
range, whether it may be randomised per swimmer (``design_ranges``) or gridded by ``evaluate.py sweep``, and
on which scale. The randomisable fields and their scales, the sweep axes and their axis labels, and the
co-design bounds come from this table; a test keeps it in step with the SwimmerParams fields.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class VehicleParameter:
    name: str  # the SwimmerParams field
    unit: str  # nondimensional unless said (L, rho L^3, 1/omega_ref)
    meaning: str
    default: str  # as the docs state it
    allowed: str  # its valid range in words (SwimmerParams' errors say the same)
    randomisable: bool = False  # may differ per swimmer: design_ranges and evaluate.py sweep
    scale: str = "uniform"  # how design_ranges draws it by default: uniform or log
    design_range: tuple[float, float] | None = None  # the generalist's and co-design's design space

    @property
    def sweepable(self) -> bool:
        return self.randomisable

    @property
    def axis_label(self) -> str:
        """For plot axes: the meaning, with the unit where the meaning does not already carry it."""
        return self.meaning if self.unit == "-" or "/" in self.meaning else f"{self.meaning} ({self.unit})"


PARAMETERS: tuple[VehicleParameter, ...] = (
    VehicleParameter("b0", "L", "resting minor semi-axis B0 / L", "0.2", "0 < b0 < 1", True, design_range=(0.15, 0.30)),
    VehicleParameter(
        "exit_area",
        "L^2",
        "nozzle area A_e / L^2",
        "0.05",
        "0 < exit_area < pi b0^2 (and x_e > 0.265)",
        True,
        design_range=(0.02, 0.10),
    ),
    VehicleParameter("drag_coefficient", "-", "drag coefficient C_D", "0.05", "finite > 0", True, "log"),
    VehicleParameter("friction_factor", "-", "friction factor C_F of the internal flow", "0.25", "finite >= 0", True),
    VehicleParameter(
        "stiffness", "rho L^3 omega_ref^2", "stiffness k_s", "m_b (16.13: omega_n = 1)", "finite > 0", True, "log"
    ),
    VehicleParameter(
        "psi_max", "rho L^4 omega_ref^2", "excitation bound psi_max", "0.025 k_s", "finite > 0", True, "log"
    ),
    VehicleParameter("hull", "-", "rigid hull at b = b0", "True", "True or False"),
    VehicleParameter("body_length", "m", "body length L (reporting only)", "0.18", "finite > 0"),
    VehicleParameter(
        "natural_frequency_rad_s", "rad/s", "the time unit (reporting only)", "the model's calibration", "finite > 0"
    ),
    VehicleParameter("model", "-", "physics model (swimmer_env.models)", "printed", "a registered model key"),
    VehicleParameter("jet_back_pressure", "-", "the jet's pressure on the wall", "the model's", "True, False or None"),
    VehicleParameter("added_mass_suction", "-", "(1/2) dm_a/db u^2 on the wall", "the model's", "True, False or None"),
    VehicleParameter(
        "refill_momentum", "-", "kappa: refill water brought to speed", "the model's", "[0, 1] or None", True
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
