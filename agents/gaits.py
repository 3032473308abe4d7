"""The gait registry: every hand-made gait of ``agents.baselines`` once, by name.

Each entry is a key (what a CLI takes and a results file stores), a display label (for tables and plots,
never a key), the class, its parameters, the sweep axes it takes, and for the direct optimizer's families
the section of ``optimize.json`` that holds its result. Every CLI gait choice, label and name-to-gait map
is generated from this table; a trained run is a gait too (``agents.runs.TrainedRun``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .baselines import BangBangPolicy, CosinePolicy, FourierGait, HeldPolicy, PiecewiseGait, ZeroPolicy


@dataclass(frozen=True)
class GaitEntry:
    """One gait: ``name`` is its key, ``label`` only for display."""

    name: str
    label: str
    cls: type
    parameters: tuple[str, ...]  # constructor keywords
    description: str
    baseline: bool = False  # a fixed hand-made baseline (compare, video, robustness)
    sweep_axes: tuple[str, ...] = ()  # the gait parameters `evaluate.py sweep` may grid
    optimize_key: str | None = None  # its section of optimize.json (a direct optimizer family)
    best_speed: Callable[[dict[str, Any]], float] | None = None  # its best speed in an optimize.json

    @property
    def family(self) -> str:
        """How optimize.json names the family (its section key)."""
        return self.optimize_key or self.name

    def make(self, **parameters: Any) -> Any:
        unknown = sorted(set(parameters) - set(self.parameters))
        if unknown:
            raise ValueError(f"gait {self.name!r}: unknown parameter(s) {unknown}; allowed: {list(self.parameters)}")
        return self.cls(**parameters)


GAITS: dict[str, GaitEntry] = {
    entry.name: entry
    for entry in (
        GaitEntry("zero", "zero", ZeroPolicy, (), "psi = 0: the vehicle coasts", baseline=True),
        GaitEntry(
            "held",
            "held step",
            HeldPolicy,
            ("level",),
            "psi = +psi_max from the first step on, held: the simplest open-loop input. Under the printed model "
            "the step rings the shell and the ring keeps swimming (its quadratic damping is tiny at small "
            "amplitude, and the printed thrust does not drain the ring's energy); under the consistent model it "
            "rings down",
            baseline=True,
        ),
        GaitEntry(
            "cosine",
            "cosine at omega_n",
            CosinePolicy,
            ("frequency_ratio", "amplitude", "dt"),
            "the paper's psi = psi_max cos(omega t) (eq. 16), held per step",
            baseline=True,
            sweep_axes=("frequency_ratio", "amplitude"),
        ),
        GaitEntry(
            "bangbang",
            "bang-bang",
            BangBangPolicy,
            ("amplitude", "phase", "centre"),
            "psi = +-amplitude psi_max by the sign of bdot (deflate while shrinking)",
            baseline=True,
            sweep_axes=("amplitude",),
        ),
        GaitEntry(
            "phased_bangbang",
            "bang-bang (phased)",
            BangBangPolicy,
            ("amplitude", "phase", "centre"),
            "bang-bang switched at a phase of the oscillation, the direct optimizer's grid",
            optimize_key="bangbang",
            best_speed=lambda report: report["bangbang"]["best"]["mean_speed"],
        ),
        GaitEntry(
            "fourier",
            "open-loop Fourier",
            FourierGait,
            ("z",),
            "open-loop Fourier series in time, the direct optimizer's differential evolution",
            optimize_key="fourier",
            best_speed=lambda report: report["fourier"]["mean_speed"],
        ),
        GaitEntry(
            "piecewise",
            "open-loop piecewise-constant",
            PiecewiseGait,
            ("z",),
            "open-loop piecewise-constant psi over a period, seeded with square waves",
            optimize_key="piecewise",
            best_speed=lambda report: report["piecewise"]["mean_speed"],
        ),
    )
}
BASELINES: tuple[str, ...] = tuple(name for name, entry in GAITS.items() if entry.baseline)
SWEEPABLE: tuple[str, ...] = tuple(name for name, entry in GAITS.items() if entry.sweep_axes)
DIRECT_FAMILIES: dict[str, GaitEntry] = {name: e for name, e in GAITS.items() if e.optimize_key is not None}


def get_gait(name: str) -> GaitEntry:
    """The registered gait ``name``, or a one-line ValueError naming the allowed keys."""
    try:
        return GAITS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown gait {name!r}; allowed: {list(GAITS)}") from None


def label(name: str) -> str:
    return get_gait(name).label
