"""The one table of step quantities: every value a control step reports, written once.

Each row names a quantity (its ``info`` key), where it comes from, its unit and its meaning. The kernel's
output columns, the single env's ``info``, the SB3 VecEnv's info dicts and ``step_quantities``, the
Gymnasium dict-of-arrays infos, recorded trajectories and the list of info keys in docs/env.md are all made
from this table (``python evaluate.py sections`` writes that list).

Sources:
* ``mean``: a time mean over the step, integrated by the kernel (``column`` in its means array);
* ``total``: a sum over the step (an energy), from the kernel;
* ``end``: the value at the end of the step;
* ``applied``: the excitation held over the step, after clipping;
* ``flag``: a boolean over the step;
* ``reward``: a reward term.

Units are nondimensional: lengths in L, masses in rho L^3, time in 1/omega_n, so forces are in
rho L^4 omega_n^2 and powers in rho L^5 omega_n^3.
"""

from __future__ import annotations

from dataclasses import dataclass

FORCE = "rho L^4 omega_n^2"
POWER = "rho L^5 omega_n^3"


# What a consumer asks the kernel for, cheapest first: each level gives its quantities and every lower
# level's. ``minimal``: what the rewards, the observations and the steady-window metrics read (the powers
# in and to tow); ``forces``: + the jet, added-mass and drag forces (the info of v0 before the audit, the
# envs' default); ``audit``: + the energy audit (loss channels, inflow, hull losses, E, the residual).
INFO_LEVELS = ("minimal", "forces", "audit")


@dataclass(frozen=True)
class StepQuantity:
    name: str
    source: str  # mean | end | applied | flag | reward
    unit: str
    meaning: str
    in_info: bool = True  # an ``info`` key (the kernel's bookkeeping columns are not)
    at_reset: bool = False  # in the reset info too (as 0 / False)
    level: str = "minimal"  # the cheapest info level that gives it (INFO_LEVELS)


# The kernel's output columns, in order: the mean speed, the time integrals it accumulates (divided by
# the elapsed time, except the hull's energy, a sum), the elapsed time, then E at the end and the
# audit residual over the step.
KERNEL_MEANS: tuple[StepQuantity, ...] = (
    StepQuantity("mean_speed", "mean", "L omega_n", "displacement / elapsed time (the speed reward)", in_info=False),
    StepQuantity("power_in", "mean", POWER, "psi bdot: power put into the deformation by the excitation"),
    StepQuantity("power_in_positive", "mean", POWER, "(psi bdot)^+: positive input power (no recovery)"),
    StepQuantity("power_tow", "mean", POWER, "(1/2) C_D pi b0^2 abs(u) u^2: power to tow the resting body (eq. 17)"),
    StepQuantity(
        "thrust_jet",
        "mean",
        FORCE,
        "jet thrust tau = ((8/3) pi b bdot)^2 / a_e while deflating (eq. 6)",
        level="forces",
    ),
    StepQuantity(
        "force_added_mass", "mean", FORCE, "-2 pi b^2 bdot u: added-mass-variation force (eq. 5)", level="forces"
    ),
    StepQuantity("force_drag", "mean", FORCE, "-(1/2) C_D pi b^2 abs(u) u: quasi-steady drag (eq. 3)", level="forces"),
    StepQuantity("power_drag", "mean", POWER, "loss to drag, (1/2) C_D pi b^2 abs(u) u^2", level="audit"),
    StepQuantity(
        "power_friction", "mean", POWER, "loss to internal friction, (1/2) C_F abs(bdot) bdot^2", level="audit"
    ),
    StepQuantity(
        "power_jet",
        "mean",
        POWER,
        "kinetic energy left in the jet, (1/2) abs(mdot) (u_j - u)^2 while deflating",
        level="audit",
    ),
    StepQuantity("power_refill", "mean", POWER, "refill mixing, (1/2) kappa^2 mdot u^2 while inflating", level="audit"),
    StepQuantity(
        "power_inflow",
        "mean",
        POWER,
        "energy of refill water already moving, (1/2) mdot ((1 - kappa) u)^2",
        level="audit",
    ),
    StepQuantity(
        "energy_hull",
        "total",
        "rho L^5 omega_n^2",
        "energy removed by inelastic hull contacts in the step",
        level="audit",
    ),
    StepQuantity("elapsed", "mean", "1/omega_n", "time actually advanced (less than dt on termination)", in_info=False),
    StepQuantity(
        "energy",
        "end",
        "rho L^5 omega_n^2",
        "E = (1/2) m_u u^2 + (1/2) m_b bdot^2 + (1/2) k_s (b - b0)^2 at the end",
        level="audit",
    ),
    StepQuantity(
        "energy_residual",
        "total",
        "rho L^5 omega_n^2",
        "audit residual: change of E minus the step's balance (round-off when consistent, energy created if printed)",
        level="audit",
    ),
)
MEAN_COLUMN: dict[str, int] = {q.name: i for i, q in enumerate(KERNEL_MEANS)}
N_MEANS = len(KERNEL_MEANS)

STEP_QUANTITIES: tuple[StepQuantity, ...] = (
    StepQuantity("t", "end", "1/omega_n", "time at the end of the step", at_reset=True),
    StepQuantity("x", "end", "L", "position at the end of the step", at_reset=True),
    StepQuantity("psi", "applied", FORCE, "excitation held over the step, after clipping", at_reset=True),
    *KERNEL_MEANS,
    StepQuantity(
        "hull_contact", "flag", "-", "the membrane touched or rested on the hull during the step", at_reset=True
    ),
    StepQuantity("reward_forward", "reward", "L omega_n", "forward term: the mean speed over the step"),
    StepQuantity("reward_energy", "reward", POWER, "energy term: energy_cost_weight x power_in_positive"),
)
INFO_QUANTITIES: tuple[StepQuantity, ...] = tuple(q for q in STEP_QUANTITIES if q.in_info)
INFO_KEYS: tuple[str, ...] = tuple(q.name for q in INFO_QUANTITIES)
DEFAULT_INFO_LEVEL = "forces"


def info_level_index(level: str) -> int:
    """The index of an info level, or a one-line ValueError naming the allowed ones."""
    if level not in INFO_LEVELS:
        raise ValueError(f"info_level must be one of {list(INFO_LEVELS)}, got {level!r}")
    return INFO_LEVELS.index(level)


def info_quantities(level: str) -> tuple[StepQuantity, ...]:
    """The ``info`` quantities an info level gives (its own and every cheaper level's)."""
    index = info_level_index(level)
    return tuple(q for q in INFO_QUANTITIES if INFO_LEVELS.index(q.level) <= index)


def info_keys_markdown() -> str:
    """The table of ``info`` keys (docs/env.md)."""
    lines = ["| key | unit | info level | meaning |", "|---|---|---|---|"]
    lines += [f"| `{q.name}` | {q.unit} | {q.level} | {q.meaning} |" for q in INFO_QUANTITIES]
    return "\n".join(lines)
