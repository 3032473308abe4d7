"""The physics-model registry: every physics model of the swimmer is one frozen entry here.

An entry names which of the energy terms (``ENERGY_TERMS``) it switches on, its calibration (the emptying
rule and the natural frequency in rad/s that it gives), its default energy-cost weight and episode length,
and the Gymnasium id it is registered under. The SwimmerParams presets, the solve_ivp reference's
calibration, the env ids, every ``--model`` choice list and the analyses' loops over models are generated
from this table; a model is only ever named by its key.

A new model that reuses the existing terms is one ``PhysicsModel`` passed to ``register_model``; a new
physical term is one ``EnergyTerm`` here plus its lines in the kernel (``swimmer_env.integrate``; in
``stiff_substeps`` too if it damps the wall) and the reference (``swimmer_env.reference``).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

DEFAULT_STEPS_PER_PERIOD = 16  # control steps per natural period
# The default sub-steps of every model: BASE_SUBSTEPS RK4 sub-steps per control step, more for a swimmer whose
# wall is stiff at the step's start, so that h lambda <= STIFFNESS_LIMIT (lambda: the rate of the wall's
# damping, swimmer_env.integrate.stiff_substeps). With the jet back-pressure on an inflated body (the
# consistent model's start) the outflow relaxes to its Bernoulli rate at lambda ~ 16 per time unit, and 13
# sub-steps keep that control step within 1e-6 of solve_ivp where 8 give 3.6e-6; elsewhere 8 do.
BASE_SUBSTEPS = 8
STIFFNESS_LIMIT = 0.5
# A swimmer about to jet from a standstill (|u| < START_SPEED with its wall stretched beyond (1 + START_STRETCH)
# b0: the first deflation from rest) gains most of its speed within one control step; a model's start_substeps
# are the least sub-steps it takes there (benchmarks/accuracy_from_rest.py: the consistent model's first jet
# under bang-bang was 1.9e-5 off solve_ivp in u at 8 sub-steps, against the 1e-5 the kernel keeps).
START_SPEED = 0.05
START_STRETCH = 0.1
ENV_NAME = "SizeChangingSwimmer"


@dataclass(frozen=True)
class EnergyTerm:
    """One term of the energy-consistent variant, named as its SwimmerParams field."""

    name: str
    label: str  # for tables and plots, never a key
    off: bool | float  # the field's value when the term is off
    on: bool | float  # ... and when a model switches it on
    description: str


ENERGY_TERMS: tuple[EnergyTerm, ...] = (
    EnergyTerm(
        "jet_back_pressure", "jet back-pressure", False, True, "the jet's pressure (1/2) u_j^2 dV/db on the wall"
    ),
    EnergyTerm(
        "added_mass_suction", "added-mass suction", False, True, "the added-mass suction (1/2) dm_a/db u^2 on the wall"
    ),
    EnergyTerm(
        "refill_momentum",
        "refill momentum",
        0.0,
        1.0,
        "kappa: the fraction of refill water brought to the body's speed",
    ),
)
TERM_NAMES = tuple(term.name for term in ENERGY_TERMS)


@dataclass(frozen=True)
class PhysicsModel:
    """One physics model: its energy terms, its calibration and its env defaults."""

    name: str  # the key: SwimmerParams(model=name), --model name
    label: str  # for tables and plots, never a key
    description: str  # one line
    terms: tuple[str, ...]  # the ENERGY_TERMS it switches on
    emptying_fraction: float  # calibration: the fraction of the inflated start's excess water expelled ...
    natural_frequency_rad_s: float  # ... in 1 s gives this time unit (a test recomputes it)
    energy_cost_weight: float  # 0.5 / COT of the cosine at omega_n (benchmarks/reward_weight.py --model NAME)
    episode_periods: int  # default episode length in natural periods
    env_version: int | None = None  # registered as SizeChangingSwimmer-v{env_version}; None: not registered
    # the steady speed (L omega_n) of the cosine at omega_n, full amplitude, held at 16 steps per period: the
    # scale of the tasks' commands and targets (swimmer_env.tasks; a test recomputes it); None: no tasks
    cosine_speed: float | None = None
    start_substeps: int = 0  # the least sub-steps of a jet from a standstill (START_SPEED); 0: no floor

    def __post_init__(self) -> None:
        unknown = sorted(set(self.terms) - set(TERM_NAMES))
        if unknown:
            raise ValueError(f"PhysicsModel {self.name!r}: unknown energy term(s) {unknown}; allowed: {TERM_NAMES}")
        if not 0.0 < self.emptying_fraction <= 1.0:
            raise ValueError(f"PhysicsModel {self.name!r}: emptying_fraction must be in (0, 1]")
        if not (math.isfinite(self.natural_frequency_rad_s) and self.natural_frequency_rad_s > 0):
            raise ValueError(f"PhysicsModel {self.name!r}: natural_frequency_rad_s must be finite and > 0")

    @property
    def term_values(self) -> dict[str, bool | float]:
        """The SwimmerParams energy-term fields this model sets."""
        return {term.name: term.on if term.name in self.terms else term.off for term in ENERGY_TERMS}

    @property
    def max_episode_steps(self) -> int:
        return self.episode_periods * DEFAULT_STEPS_PER_PERIOD

    @property
    def env_id(self) -> str | None:
        return None if self.env_version is None else f"{ENV_NAME}-v{self.env_version}"

    @property
    def energy_consistent(self) -> bool:
        return set(self.terms) == set(TERM_NAMES)


PRINTED = PhysicsModel(
    name="printed",
    label="printed",
    description="the paper's equations as printed (reproduces the paper; creates energy, eta > 1)",
    terms=(),
    # the first return to b0 (the hull contact) from the inflated start, psi = 0: 1.57125 time units
    emptying_fraction=1.0,
    natural_frequency_rad_s=1.57125,
    energy_cost_weight=270.0,
    episode_periods=32,
    env_version=0,
    cosine_speed=2.0588,
)
CONSISTENT = PhysicsModel(
    name="consistent",
    label="energy-consistent",
    description="the printed equations plus the three energy terms: every joule accounted for, eta <= 1",
    terms=TERM_NAMES,
    # it approaches b0 only asymptotically (the back-pressure slows the last of the outflow): 99 % of the
    # excess water is expelled after 9.58739 time units
    emptying_fraction=0.99,
    natural_frequency_rad_s=9.58739,
    energy_cost_weight=71.0,
    episode_periods=64,  # its transient is slower: compare, optimize and pareto measure it over 64 periods
    env_version=1,
    cosine_speed=0.6714,
    start_substeps=16,
)

_MODELS: dict[str, PhysicsModel] = {PRINTED.name: PRINTED, CONSISTENT.name: CONSISTENT}


def model_names() -> tuple[str, ...]:
    """The registered model keys, in registration order (the choices of every --model)."""
    return tuple(_MODELS)


def models() -> tuple[PhysicsModel, ...]:
    return tuple(_MODELS.values())


def get_model(name: str) -> PhysicsModel:
    """The registered model ``name``, or a one-line ValueError naming the allowed keys."""
    try:
        return _MODELS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown physics model {name!r}; allowed: {list(_MODELS)}") from None


def model_of_env_id(env_id: str) -> PhysicsModel:
    """The model an env id (with or without the ``swimmer_env:`` prefix) is registered for."""
    bare = env_id.split(":", 1)[-1]
    for model in _MODELS.values():
        if model.env_id == bare:
            return model
    raise ValueError(f"unknown env id {env_id!r}; allowed: {env_ids()}")


def env_ids() -> list[str]:
    """Every registered env id, bare and with the ``swimmer_env:`` prefix."""
    bare = [m.env_id for m in _MODELS.values() if m.env_id is not None]
    return bare + [f"swimmer_env:{i}" for i in bare]


def register_model(model: PhysicsModel) -> None:
    """Add a model to the registry (its env id, if any, is registered by ``swimmer_env.register_envs``)."""
    if model.name in _MODELS:
        raise ValueError(f"physics model {model.name!r} is already registered")
    _MODELS[model.name] = model


@contextmanager
def temporary_model(model: PhysicsModel) -> Iterator[PhysicsModel]:
    """Register ``model`` for the duration of a with-block (tests and experiments)."""
    register_model(model)
    try:
        yield model
    finally:
        del _MODELS[model.name]
