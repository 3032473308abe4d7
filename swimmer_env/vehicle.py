"""What a policy is measured on: a vehicle (model parameters and control rate) and its episode length, as
the env keywords of a run describe it; how a results file records it."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from .core import DEFAULT_EPISODE_PERIODS, DEFAULT_STEPS_PER_PERIOD
from .metrics import SteadyMetrics, steady_metrics
from .params import PARAM_NAMES, SwimmerParams
from .runner import Run, run_gait

EPISODE_PERIODS = DEFAULT_EPISODE_PERIODS  # natural periods per evaluation episode, as v0's time limit


@dataclass(frozen=True)
class Vehicle:
    """What a policy is measured on: the model parameters and the control rate (``spec``: the keywords
    that made it, for its label)."""

    params: SwimmerParams
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD
    substeps: int | None = None  # None: the env's default for the model
    spec: tuple = field(default=(), compare=False)
    periods: int = field(default=EPISODE_PERIODS, compare=False)  # natural periods per evaluation episode

    @classmethod
    def from_env_kwargs(cls, kwargs: dict[str, Any], periods: int = EPISODE_PERIODS) -> Vehicle:
        given = {k: v for k, v in kwargs.items() if k in PARAM_NAMES}
        spec = tuple(sorted(given.items()))
        if "steps_per_period" in kwargs:
            spec += (("steps_per_period", kwargs["steps_per_period"]),)
        if kwargs.get("substeps") is not None:
            spec += (("substeps", kwargs["substeps"]),)
        steps_per_period = kwargs.get("steps_per_period", DEFAULT_STEPS_PER_PERIOD)
        return cls(SwimmerParams(**given), steps_per_period, kwargs.get("substeps"), spec, periods)

    def label(self) -> str:
        if not self.spec:
            return "default vehicle"
        return ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in self.spec)

    def measure(self, gait: Any, seeds: list[int], record: str = "all") -> tuple[SteadyMetrics, Run]:
        """One episode per seed (one swimmer each, all in one batch)."""
        run = run_gait(
            gait,
            self.params,
            seeds,
            self.periods * self.steps_per_period,
            steps_per_period=self.steps_per_period,
            substeps=self.substeps,
            record=record,
        )
        return steady_metrics(run), run

    def record(self) -> dict[str, Any]:
        """How a results file (optimize.json, the direct optima) records the vehicle."""
        return {"params": asdict(self.params), "steps_per_period": self.steps_per_period, "substeps": self.substeps}

    @classmethod
    def from_record(cls, record: dict[str, Any]) -> Vehicle:
        return cls(SwimmerParams(**record["params"]), record["steps_per_period"], record["substeps"])
