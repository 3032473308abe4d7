"""The station-keeping band (``swimmer_env.tasks.StationTask.BAND``) from the position ripple of a steady gait:
for each physics model, the cosine at omega_n whose steady speed through the water equals the strongest
current the task draws (0.55 x the model's cosine speed), its ground position's ripple over the last eight
periods (peak to peak, about the mean drift). The band (+-BAND) must hold that ripple with its own size to
spare on either side: 2 BAND >= 3 x the ripple.

    python benchmarks/station_band.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from agents.baselines import CosinePolicy  # noqa: E402
from swimmer_env.models import DEFAULT_STEPS_PER_PERIOD, models  # noqa: E402
from swimmer_env.params import SwimmerParams  # noqa: E402
from swimmer_env.runner import run_gait  # noqa: E402
from swimmer_env.tasks import StationTask  # noqa: E402

PERIODS = 64


def steady(model: str, amplitude: float) -> tuple[float, float]:
    """(mean speed, ripple peak to peak in L) of the cosine at this amplitude over the last 8 periods."""
    run = run_gait(CosinePolicy(amplitude=amplitude), SwimmerParams(model=model), [0], PERIODS * 16, record="all")
    x = run["x"][-8 * DEFAULT_STEPS_PER_PERIOD :, 0]
    steps = np.arange(len(x))
    drift = np.polyfit(steps, x, 1)
    ripple = x - np.polyval(drift, steps)
    return float(drift[0] * DEFAULT_STEPS_PER_PERIOD / (2 * np.pi)), float(ripple.max() - ripple.min())


def main() -> int:
    strongest = StationTask.CURRENT_MEAN[1] + len(StationTask.CURRENT_PERIODS) * StationTask.CURRENT_RIPPLE
    print(f"strongest current: {strongest:g} x the cosine speed; band: +-{StationTask.BAND:g} L")
    print("| model | amplitude holding it | ripple p-p (L) | 3 x the ripple (L) | within 2 BAND |")
    print("|---|---|---|---|---|")
    for model in models():
        if model.cosine_speed is None:
            continue
        target = strongest * model.cosine_speed
        amplitude = brentq(lambda a, m=model.name, v=target: steady(m, a)[0] - v, 0.05, 1.0, xtol=1e-3)
        _, ripple = steady(model.name, amplitude)
        print(
            f"| {model.name} | {amplitude:.3f} | {ripple:.3f} | {3 * ripple:.3f} | {3 * ripple <= 2 * StationTask.BAND} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
