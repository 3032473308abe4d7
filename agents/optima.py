"""The committed direct optima: for each vehicle, the best open-loop speed the direct optimizer found, read
from one data file, ``docs/direct_optima.json``.

``python evaluate.py direct_optima`` writes that file from the committed ``docs/**/optimize.json`` results (each
family's best speed, the best kept per vehicle; ``evaluation.direct_optima.compute``) and a test fails when it is
stale. ``train.py --stop-at`` and ``benchmarks/time_to_solve.py`` measure learned gaits against it.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from swimmer_env.vehicle import Vehicle

ROOT = Path(__file__).resolve().parent.parent
OPTIMA_FILE = ROOT / "docs" / "direct_optima.json"


@dataclass(frozen=True)
class DirectOptimum:
    """The best direct speed of a vehicle (U / (L omega_n)), the gait family (a key of the gait registry)
    and file (relative to the repository) that gave it, and the episode length in natural periods."""

    speed: float
    family: str
    periods: int
    source: str

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def load_optima(path: Path = OPTIMA_FILE) -> list[tuple[Vehicle, DirectOptimum]]:
    """Every committed (vehicle, optimum) pair of the data file."""
    entries = json.loads(path.read_text())["optima"]
    return [(Vehicle.from_record(e["vehicle"]), DirectOptimum(**e["optimum"])) for e in entries]


def best_direct_speed(vehicle: Vehicle, path: Path = OPTIMA_FILE) -> DirectOptimum:
    """The committed best direct speed of ``vehicle``; LookupError if there is none."""
    for known, optimum in load_optima(path):
        if known == vehicle:
            return optimum
    raise LookupError(
        f"no committed speed optimum in {path.name} for this vehicle ({vehicle.label()}, model "
        f"{vehicle.params.model!r}, {vehicle.steps_per_period} steps per period); committed optima exist for "
        "the default vehicle of each model (python evaluate.py optimize --objective speed --model M --out DIR, "
        "then python evaluate.py direct_optima)"
    )
