"""The paper's claims as records (``evaluation.claims``), judged on the reproduction's measurements.

How "~" is read: the paper rounds, so "~X" is judged as within a stated relative tolerance of X
(``ROUNDED``: 10 %; speeds read off the paper's figures: 15 %). Argmax claims are judged to half the
frequency grid's spacing.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

from evaluation.claims import Claim, above, approximately, below, calibrated, drops_on_both_sides, largest_at, spans
from swimmer_env.params import deformation_inertia_from_exit_location

ROUNDED = 0.10  # "~17", "~100", "approaches 25 %"
READ_OFF_A_FIGURE = 0.15  # "~4 L/s", "just above 90 %"
EMPTYING_SECONDS = 1.0  # the paper's T ~ 1 s, on which the time unit is calibrated
EXPERIMENT_KINETIC_FRACTION = 0.53  # Weymouth, Subramaniam & Triantafyllou 2015: over 53 % of the energy to the payload


def _values(sweep: list[dict[str, Any]], key: str) -> tuple[list[float], list[float]]:
    rows = [r for r in sweep if r["valid"]]
    return [r["frequency_ratio"] for r in rows], [math.nan if r[key] is None else r[key] for r in rows]


def inertia_claims() -> list[Claim]:
    m_b = deformation_inertia_from_exit_location(0.8)
    resting_mass = 4.0 / 3.0 * math.pi * 0.2**2  # M_s + M_f = (4/3) pi b^2 at b = 0.2 (eq. 4)
    return [
        approximately(
            "inertia",
            "I_f for b = 0.2, x_e = 0.8 (eq. 12)",
            "~17 rho L^3",
            m_b,
            17.0,
            ROUNDED,
            "rho L^3",
            "eq. 12 evaluated as printed",
        ),
        approximately(
            "inertia_ratio",
            "I_f against M_s + M_f at b = 0.2",
            "~100",
            m_b / resting_mass,
            100.0,
            ROUNDED,
            "",
            "M_s + M_f = (4/3) pi b^2 (eq. 4)",
        ),
    ]


def escape_claims(hull_on: dict[str, Any], hull_off: dict[str, Any]) -> list[Claim]:
    note_share = (
        "the ratio 9 a_e u / (32 pi abs(bdot)) of eqs. 5-6 grows as the body speeds up and as the outflow slows"
    )
    share = "escape: peak added-mass-variation force / jet force"
    return [
        calibrated(
            "emptying_time",
            "escape: emptying time",
            "T ~ 1 s",
            hull_on["emptying_time_s"],
            EMPTYING_SECONDS,
            1e-3,
            "s",
            f"the time unit is calibrated on it ({hull_on['natural_frequency_rad_s']} rad/s); not a prediction",
        ),
        above(
            "escape_peak_hull_on",
            "escape: peak speed, hull on",
            "> 10 L/s",
            hull_on["peak_speed_body_lengths_per_s"],
            10.0,
            "L/s",
        ),
        above(
            "escape_peak_hull_off",
            "escape: peak speed, hull off",
            "> 10 L/s",
            hull_off["peak_speed_body_lengths_per_s"],
            10.0,
            "L/s",
        ),
        approximately(
            "added_mass_share_hull_on",
            share + ", hull on",
            "-> 25 %",
            hull_on["peak_added_mass_to_jet_force_ratio"],
            0.25,
            ROUNDED,
            "",
            note_share,
        ),
        approximately(
            "added_mass_share_hull_off",
            share + ", hull off",
            "-> 25 %",
            hull_off["peak_added_mass_to_jet_force_ratio"],
            0.25,
            ROUNDED,
            "",
            note_share,
        ),
    ]


def kinetic_energy_claims(hull_on: dict[str, Any]) -> list[Claim]:
    """The escape's peak kinetic energy against the elastic energy stored at the start."""
    return [
        below(
            "kinetic_fraction_bound",
            "escape: peak kinetic energy / elastic energy stored at the start (hull on)",
            "< 1 (energy is conserved)",
            hull_on["peak_kinetic_energy_fraction"],
            1.0,
        ),
        above(
            "kinetic_fraction_experiment",
            "escape: peak kinetic energy / elastic energy stored at the start (hull on)",
            "> 0.53 (the robot's experiment)",
            hull_on["peak_kinetic_energy_fraction"],
            EXPERIMENT_KINETIC_FRACTION,
            "",
            "the experiment's available energy is not the model's elastic energy alone",
        ),
    ]


HULL_NOTE = "with the hull the shell cannot swing below b0 (an inelastic stop), unlike the linear oscillator"
ENERGY_NOTE = (
    "the printed model does not draw the jet's kinetic energy from the deformation, so P_tow/P_in is not bounded by 1"
)


def _half_step(ratios: list[float]) -> float:
    return 0.5 * min(b - a for a, b in itertools.pairwise(ratios))


def pulsed_speed_claims(sweep: list[dict[str, Any]], note: str = HULL_NOTE) -> list[Claim]:
    ratios, speed = _values(sweep, "mean_speed_body_lengths_per_s")
    at = dict(zip(ratios, speed, strict=True))
    below = [(r, v) for r, v in zip(ratios, speed, strict=True) if r < 1.0]
    name = "omega/omega_n"
    return [
        approximately(
            "pulsed_speed", "pulsed at omega_n: mean speed", "~4 L/s", at[1.0], 4.0, READ_OFF_A_FIGURE, "L/s", note
        ),
        spans(
            "speed_below",
            "pulsed below omega_n: mean speed falls to",
            "~2.5 L/s",
            [r for r, _ in below],
            [v for _, v in below],
            2.5,
            "L/s",
            "the paper does not say at which ratio it read its value",
        ),
        largest_at(
            "fastest",
            "pulsed: fastest at omega_n",
            "fastest at omega_n",
            ratios,
            speed,
            1.0,
            _half_step(ratios),
            name,
            note,
        ),
        drops_on_both_sides(
            "speed_off_resonance", "pulsed: speed drops off resonance", "drops on both sides", ratios, speed, 1.0, name
        ),
    ]


def pulsed_eta_claims(sweep: list[dict[str, Any]], note: str = ENERGY_NOTE) -> list[Claim]:
    ratios, eta = _values(sweep, "efficiency_eta")
    at = dict(zip(ratios, eta, strict=True))
    name = "omega/omega_n"
    return [
        approximately(
            "pulsed_eta",
            "pulsed at omega_n: eta = P_tow / P_in",
            "just above 0.9",
            at[1.0],
            0.9,
            READ_OFF_A_FIGURE,
            "",
            note,
        ),
        largest_at(
            "eta_peak",
            "pulsed: eta peaks at omega_n",
            "peak at omega_n",
            ratios,
            eta,
            1.0,
            _half_step(ratios),
            name,
            note,
        ),
        drops_on_both_sides(
            "eta_off_resonance", "pulsed: eta drops off resonance", "drops on both sides", ratios, eta, 1.0, name, note
        ),
    ]


CONSISTENT_ENERGY_NOTE = "all energy is paid for (the audit closes), so eta <= 1"


def paper_claims(
    escape_hull: dict[str, Any],
    escape_free: dict[str, Any],
    sweep_hull: list[dict[str, Any]],
    energy_consistent: bool = False,
) -> list[Claim]:
    energy_note = CONSISTENT_ENERGY_NOTE if energy_consistent else ENERGY_NOTE
    return (
        inertia_claims()
        + escape_claims(escape_hull, escape_free)
        + kinetic_energy_claims(escape_hull)
        + pulsed_speed_claims(sweep_hull)
        + pulsed_eta_claims(sweep_hull, energy_note)
    )
