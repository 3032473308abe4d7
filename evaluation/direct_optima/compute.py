"""``evaluate.py direct_optima``: the data file of committed direct optima (``agents.optima``) from the committed
optimizer results.

``evaluate.py optimize --objective speed`` writes ``optimize.json`` with the best speed of each gait family
it searched and the vehicle it searched on. The best direct speed of a vehicle is the largest of those
speeds over every committed ``docs/**/optimize.json`` written for that vehicle. Results written before
the vehicle was recorded in the file are for the default vehicle of their ``model``: the optimize command
then had no vehicle option, only ``--model``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from agents.gaits import DIRECT_FAMILIES
from agents.optima import OPTIMA_FILE, ROOT, DirectOptimum
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle

DOCS = ROOT / "docs"


def recorded_vehicle(report: dict[str, Any]) -> Vehicle:
    """The vehicle an optimize.json was written for (its model's default vehicle in older files)."""
    record = report.get("vehicle")
    if record is None:
        return Vehicle(SwimmerParams(model=report.get("model", "printed")), DEFAULT_STEPS_PER_PERIOD)
    return Vehicle.from_record(record)


def family_speeds(report: dict[str, Any]) -> dict[str, float]:
    """The best mean speed of each direct family (gait-registry key) in one optimize.json."""
    return {
        name: family.best_speed(report) for name, family in DIRECT_FAMILIES.items() if family.optimize_key in report
    }


def collect_optima(root: Path = DOCS) -> list[tuple[Vehicle, DirectOptimum]]:
    """The best committed speed of every vehicle with an optimize.json under ``root`` (first seen first)."""
    best: dict[Vehicle, DirectOptimum] = {}
    for path in sorted(root.glob("**/optimize.json")):
        report = json.loads(path.read_text())
        if report.get("objective") != "speed":
            continue
        vehicle = recorded_vehicle(report)
        for family, speed in family_speeds(report).items():
            if vehicle not in best or speed > best[vehicle].speed:
                source = str(path.resolve().relative_to(ROOT))
                best[vehicle] = DirectOptimum(float(speed), family, int(report["periods"]), source)
    return list(best.items())


def optima_document(root: Path = DOCS) -> dict[str, Any]:
    entries = [{"vehicle": v.record(), "optimum": o.as_dict()} for v, o in collect_optima(root)]
    return {
        "about": "best direct (open-loop) speed per vehicle, from docs/**/optimize.json; python evaluate.py direct_optima",
        "optima": entries,
    }


def write_optima(path: Path = OPTIMA_FILE, root: Path = DOCS) -> dict[str, Any]:
    document = optima_document(root)
    path.write_text(json.dumps(document, indent=2) + "\n")
    return document
