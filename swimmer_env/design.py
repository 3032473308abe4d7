"""Design randomisation: the vehicle of each swimmer drawn at reset from ranges of ``SwimmerParams`` fields,
or set to exact values on demand.

* ``design_ranges={"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)}``: each listed field is drawn at every
  reset, uniformly or log-uniformly (``RANDOMISABLE`` gives each field's default scale; a third entry
  ``"uniform"`` or ``"log"`` states it), from the environment's ``np_random`` (each swimmer's own generator
  in the vector envs), in the order the fields are listed, before the start-state noise.
* A draw outside the model's range of validity (a nozzle wider than the resting cross-section, or so wide
  that eq. 12's deformation inertia is not positive) is drawn again: the design is uniform over the valid
  part of the ranges.
* The stiffness rule: k_s follows the drawn design's deformation inertia m_b, so omega_n = 1 and the
  control interval stays 2 pi / 16, unless the base vehicle sets its own stiffness or ``stiffness`` is
  itself randomised; the excitation bound follows as psi_max = 0.025 k_s unless the base sets it or it is
  randomised. With a randomised stiffness omega_n varies and the control interval stays the base
  vehicle's (a real controller does not know the true stiffness).
* ``reset(options={"params": {"exit_area": 0.035, "b0": 0.17}})`` sets those fields exactly for that
  episode (any field of ``RANDOMISABLE``; fields of ``design_ranges`` left out are drawn).
* ``observe_design=True`` appends the randomised fields, scaled to [-1, 1] over their ranges (in log
  space for log-uniform fields), to the observation.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from itertools import product
from typing import Any

import numpy as np

from .parameter_table import RANDOMISABLE
from .params import PSI_MAX_PER_STIFFNESS, SwimmerParams

# The fields that can differ between the swimmers of one batch, with their default scale: the parameter table.
SCALES = ("uniform", "log")
MAX_REDRAWS = 1000
ENVELOPE_POINTS = 5  # grid points per randomised field for the observation box


@dataclass(frozen=True)
class DesignRange:
    """One randomised field: drawn in [low, high], uniformly or log-uniformly."""

    name: str
    low: float
    high: float
    scale: str

    @classmethod
    def parse(cls, name: str, spec: Any) -> DesignRange:
        if name not in RANDOMISABLE:
            raise ValueError(f"design_ranges: {name!r} cannot vary per swimmer; allowed: {list(RANDOMISABLE)}")
        if not isinstance(spec, (tuple, list)) or len(spec) not in (2, 3):
            raise ValueError(
                f"design_ranges[{name!r}]: expected (low, high) or (low, high, 'uniform'|'log'), got {spec!r}"
            )
        low, high, *rest = spec
        scale = rest[0] if rest else RANDOMISABLE[name]
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in (low, high))
        if not numbers or not low < high:
            raise ValueError(f"design_ranges[{name!r}]: expected finite numbers low < high, got {spec!r}")
        if scale not in SCALES:
            raise ValueError(f"design_ranges[{name!r}]: scale must be one of {SCALES}, got {scale!r}")
        if scale == "log" and low <= 0:
            raise ValueError(f"design_ranges[{name!r}]: a log-uniform range needs low > 0, got {low!r}")
        return cls(name, float(low), float(high), scale)

    def _unit(self, value: float) -> float:
        if self.scale == "log":
            return (math.log(value) - math.log(self.low)) / (math.log(self.high) - math.log(self.low))
        return (value - self.low) / (self.high - self.low)

    def from_unit(self, unit: float) -> float:
        if self.scale == "log":
            return math.exp(math.log(self.low) + unit * (math.log(self.high) - math.log(self.low)))
        return self.low + unit * (self.high - self.low)

    def scaled(self, value: float) -> float:
        """The value mapped to [-1, 1] over the range."""
        return 2.0 * self._unit(value) - 1.0


class DesignSpace:
    """The vehicles a batch may hold: a base vehicle and the ranges of its randomised fields."""

    def __init__(self, base: SwimmerParams, ranges: Mapping[str, Any] | None = None) -> None:
        if ranges is not None and not isinstance(ranges, Mapping):
            raise ValueError(f"design_ranges must be a dict of field -> (low, high[, scale]), got {ranges!r}")
        self.base = base
        self.ranges = tuple(DesignRange.parse(name, spec) for name, spec in (ranges or {}).items())
        self.fields = tuple(r.name for r in self.ranges)
        # the stiffness rule: derived values of the base follow the drawn design
        self._stiffness_follows = math.isclose(base.stiffness, base.deformation_inertia, rel_tol=1e-12)
        self._psi_max_follows = math.isclose(base.psi_max, PSI_MAX_PER_STIFFNESS * base.stiffness, rel_tol=1e-12)
        if self.ranges and len(self.grid()) == 1:
            raise ValueError(f"design_ranges {dict(ranges)}: no valid vehicle on a grid over these ranges")

    def params(self, values: Mapping[str, float]) -> SwimmerParams:
        """The base vehicle with ``values``; ValueError (SwimmerParams's own message) if it is not valid."""
        kwargs = asdict(self.base)
        if self._stiffness_follows and "stiffness" not in values:
            kwargs["stiffness"] = None
        if self._psi_max_follows and "psi_max" not in values:
            kwargs["psi_max"] = None
        kwargs.update({k: float(v) for k, v in values.items()})
        return SwimmerParams(**kwargs)

    def draw(self, rng: np.random.Generator, exact: Mapping[str, float] | None = None) -> SwimmerParams:
        """A valid vehicle: ``exact`` fields as given, the other randomised fields drawn from ``rng``."""
        exact = dict(exact or {})
        for _ in range(MAX_REDRAWS):
            values = {r.name: r.from_unit(float(rng.uniform())) for r in self.ranges if r.name not in exact}
            try:
                return self.params({**values, **exact})
            except ValueError:
                if len(values) == 0:
                    raise
        raise ValueError(f"no valid vehicle in {MAX_REDRAWS} draws from the design ranges with {exact}")

    def check_exact(self, values: Any) -> dict[str, float]:
        """Validate ``reset(options={"params": ...})``: fields of the design ranges, finite numbers inside
        their ranges (the observation space covers the ranges, and observe_design scales over them)."""
        if not isinstance(values, Mapping):
            raise ValueError(f"options['params'] must be a dict of SwimmerParams fields, got {values!r}")
        unknown = sorted(set(values) - set(self.fields))
        if unknown:
            raise ValueError(f"options['params']: {unknown} not among the design_ranges fields {list(self.fields)}")
        for r in self.ranges:
            if r.name not in values:
                continue
            value = values[r.name]
            if not (isinstance(value, (int, float)) and not isinstance(value, bool) and r.low <= value <= r.high):
                raise ValueError(
                    f"options['params'][{r.name!r}] must be a number in its range [{r.low:g}, {r.high:g}], got {value!r}"
                )
        if len(values) == len(self.fields):
            self.params(values)  # a clear error now for an invalid vehicle
        return {k: float(v) for k, v in values.items()}

    def values(self, params: SwimmerParams) -> dict[str, float]:
        """The randomised fields of a vehicle."""
        return {name: float(getattr(params, name)) for name in self.fields}

    def observation(self, params: SwimmerParams) -> np.ndarray:
        return np.array([r.scaled(getattr(params, r.name)) for r in self.ranges], dtype=np.float32)

    def grid(self, points: int = ENVELOPE_POINTS) -> list[SwimmerParams]:
        """The valid vehicles of a grid over the ranges (with the base vehicle)."""
        vehicles = [self.base]
        for units in product(np.linspace(0.0, 1.0, points), repeat=len(self.ranges)):
            try:
                vehicles.append(self.params({r.name: r.from_unit(u) for r, u in zip(self.ranges, units, strict=True)}))
            except ValueError:
                continue
        return vehicles
