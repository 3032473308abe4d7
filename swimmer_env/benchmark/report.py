"""What :func:`swimmer_env.benchmark.score` returns: the per-episode raw and normalised scores, their
interquartile mean and mean with 95 % stratified-bootstrap confidence intervals (rliable, seeded so that the
interval repeats), the task's further measures and the protocol the episodes ran under; it writes JSON.

The aggregates follow from the raw scores and the references alone: :func:`aggregates` recomputes them, and
the leaderboard's test does so for every committed report.
"""

from __future__ import annotations

import contextlib
import json
import warnings
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

BOOTSTRAP = {"reps": 2000, "seed": 0, "confidence": 0.95, "method": "percentile"}


@contextlib.contextmanager
def seeded_bootstrap(seed: int) -> Iterator[np.random.RandomState]:
    """rliable 1.2's StratifiedBootstrap draws its resamples from NumPy's global generator (``np.random.choice``)
    whatever ``random_state`` it is given, and arch warns that ``random_state`` is deprecated: the global
    generator is seeded here (and restored after), so that an interval repeats exactly."""
    saved = np.random.get_state()  # noqa: NPY002 (rliable reads the legacy global generator)
    np.random.seed(seed)  # noqa: NPY002
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="random_state is deprecated", category=FutureWarning)
            yield np.random.RandomState(seed)
    finally:
        np.random.set_state(saved)  # noqa: NPY002


def interval_estimates(matrices: dict[str, np.ndarray], bootstrap: dict[str, Any] = BOOTSTRAP) -> dict[str, Any]:
    """rliable's IQM and mean of each (rows, tasks) matrix of normalised scores, with stratified-bootstrap
    confidence intervals (rows resampled within each task); {name: {"iqm": {...}, "mean": {...}}}."""
    from rliable import library, metrics

    def both(scores: np.ndarray) -> np.ndarray:
        return np.array([metrics.aggregate_iqm(scores), metrics.aggregate_mean(scores)])

    with seeded_bootstrap(bootstrap["seed"]) as random_state:
        points, intervals = library.get_interval_estimates(
            matrices, both, method=bootstrap["method"], reps=bootstrap["reps"],
            confidence_interval_size=bootstrap["confidence"], random_state=random_state,
        )  # fmt: skip
    out = {}
    for name in matrices:
        out[name] = {}
        for i, metric in enumerate(("iqm", "mean")):
            low, high = intervals[name][:, i]
            out[name][metric] = {"value": float(points[name][i]), "low": float(low), "high": float(high)}
    return out


def aggregates(normalized: list[list[float]], bootstrap: dict[str, Any] = BOOTSTRAP) -> dict[str, Any]:
    """The IQM and mean of one report's normalised scores over every (run, episode), with their intervals."""
    column = np.asarray(normalized, dtype=float).reshape(-1, 1)
    return interval_estimates({"report": column}, bootstrap)["report"]


@dataclass
class Report:
    """One policy (one or several runs, e.g. training seeds) scored on one task id's evaluation episodes."""

    policy: str
    env_id: str
    start: str
    runs: list[str]  # a label per run
    raw_scores: list[list[float]]  # (runs, episodes), the task's score (its name in ``score_name``)
    normalized_scores: list[list[float]]
    aggregates: dict[str, Any]  # {"iqm": {"value", "low", "high"}, "mean": {...}} of the normalised scores
    measures: list[dict[str, float]]  # per run: the task's further measures and how the policy acts
    beats_best_known: int  # (run, episode) pairs above the best known
    score_name: str
    higher_is_better: bool
    protocol: dict[str, Any] = field(default_factory=dict)

    @property
    def iqm(self) -> float:
        return self.aggregates["iqm"]["value"]

    def run_means(self) -> list[float]:
        """Each run's mean raw score over the episodes."""
        return [float(np.mean(r)) for r in self.raw_scores]

    def worst_run(self) -> int:
        """The run with the lowest mean normalised score (the one the project's targets judge)."""
        return int(np.argmin([np.mean(n) for n in self.normalized_scores]))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def write(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=1) + "\n")
        return path

    @classmethod
    def read(cls, path: str | Path) -> Report:
        return cls(**json.loads(Path(path).read_text()))

    def table(self) -> str:
        """A few lines for a terminal: the aggregates and each run's mean."""
        iqm, mean = self.aggregates["iqm"], self.aggregates["mean"]
        lines = [
            f"{self.policy} on {self.env_id} (start {self.start}), {len(self.raw_scores[0])} episodes x "
            f"{len(self.runs)} run(s); references v{self.protocol.get('references_version')}",
            f"  normalised IQM {iqm['value']:.4g} [{iqm['low']:.4g}, {iqm['high']:.4g}], mean {mean['value']:.4g} "
            f"[{mean['low']:.4g}, {mean['high']:.4g}] (95 % stratified bootstrap)",
            f"  episodes above the best known: {self.beats_best_known}",
        ]
        for label, value, measures in zip(self.runs, self.run_means(), self.measures, strict=True):
            extra = ", ".join(f"{k} {v:.4g}" for k, v in measures.items())
            lines.append(f"  {label}: {self.score_name} {value:.4g} ({extra})")
        return "\n".join(lines)
