"""The best direct speed of a vehicle, read from the committed optimizer results.

``evaluate.py optimize --objective speed`` writes ``optimize.json`` with the best speed of each gait
family it searched (phased bang-bang, open-loop Fourier, open-loop piecewise-constant) and the vehicle it
searched on. The best direct speed of a vehicle is the largest of those speeds over every committed
``docs/**/optimize.json`` written for that vehicle; ``train.py --stop-at`` and
``benchmarks/time_to_solve.py`` measure learned gaits against it.

Results written before the vehicle was recorded in the file are for the default vehicle of their
``model``: the optimize command then had no vehicle option, only ``--model``.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.params import SwimmerParams

from .vehicle import Vehicle

DOCS = Path(__file__).resolve().parent.parent / "docs"


@dataclass(frozen=True)
class DirectOptimum:
    """The best direct speed of a vehicle (U / (L omega_n)), the family and file that gave it and the
    episode length (natural periods) it was measured over."""

    speed: float
    family: str
    periods: int
    source: Path


def vehicle_record(vehicle: Vehicle) -> dict[str, Any]:
    """How optimize.json records the vehicle it searched on."""
    return {
        "params": asdict(vehicle.params),
        "steps_per_period": vehicle.steps_per_period,
        "substeps": vehicle.substeps,
    }


def recorded_vehicle(report: dict[str, Any]) -> Vehicle:
    """The vehicle an optimize.json was written for (its model's default vehicle in older files)."""
    record = report.get("vehicle")
    if record is None:
        return Vehicle(SwimmerParams(model=report.get("model", "printed")), DEFAULT_STEPS_PER_PERIOD)
    return Vehicle(SwimmerParams(**record["params"]), record["steps_per_period"], record["substeps"])


def family_speeds(report: dict[str, Any]) -> dict[str, float]:
    """The best mean speed of each family in one optimize.json."""
    speeds = {}
    if "bangbang" in report:
        speeds["bang-bang (phased)"] = report["bangbang"]["best"]["mean_speed"]
    for family in ("fourier", "piecewise"):
        if family in report:
            speeds[family] = report[family]["mean_speed"]
    return speeds


def best_direct_speed(vehicle: Vehicle, root: Path = DOCS) -> DirectOptimum:
    """The best direct speed committed under ``root`` for ``vehicle``; LookupError if there is none."""
    best: DirectOptimum | None = None
    for path in sorted(root.glob("**/optimize.json")):
        report = json.loads(path.read_text())
        if report.get("objective") != "speed" or recorded_vehicle(report) != vehicle:
            continue
        for family, speed in family_speeds(report).items():
            if best is None or speed > best.speed:
                best = DirectOptimum(float(speed), family, int(report["periods"]), path)
    if best is None:
        raise LookupError(
            f"no committed speed optimum under {root} for this vehicle ({vehicle.label()}, model "
            f"{vehicle.params.model!r}, {vehicle.steps_per_period} steps per period); committed optima exist for "
            "the default vehicle of each model (python evaluate.py optimize --objective speed --model M --out DIR)"
        )
    return best
