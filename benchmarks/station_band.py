"""The station-keeping band (``swimmer_env.tasks.StationTask.BAND``) from the position ripple of a steady gait:
for each physics model, the cosine at omega_n whose steady speed through the water equals the strongest
current the task draws (0.55 x the model's cosine speed), its ground position's ripple over the last eight
periods (peak to peak, about the mean drift). The band (+-BAND) must hold that ripple with its own size to
spare on either side: 2 BAND >= 3 x the ripple.

And the current's pace against the vehicle's: the time the speed through the water takes to cover 1 - 1/e
of a step in the cosine's amplitude (from the amplitude holding the weakest mean current to the one holding
the strongest current), in natural periods. No controller can follow a current that changes faster than the
vehicle's speed can; the current's fastest sinusoid (CURRENT_PERIODS[0]) must be several of these.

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


class _StepGait:
    """The cosine at omega_n at amplitude ``before`` for ``switch`` periods, then ``after``."""

    def __init__(self, before: float, after: float, switch: int) -> None:
        self.before, self.after, self.switch = before, after, switch

    def actions(self, swimmers) -> np.ndarray:
        t, w = np.asarray(swimmers.time), swimmers.natural_frequency
        return np.where(t < self.switch * 2 * np.pi / w, self.before, self.after) * np.cos(w * t)


def response_periods(model: str, before: float, after: float, switch: int = 32) -> float:
    """Natural periods for the period-mean speed to cover 1 - 1/e of the step before -> after (measured at the
    end of 32 periods at ``after``), by linear interpolation between period means."""
    run = run_gait(_StepGait(before, after, switch), SwimmerParams(model=model), [0], 2 * switch * 16, record="all")
    means = run["u"][:, 0].reshape(2 * switch, DEFAULT_STEPS_PER_PERIOD).mean(axis=1)
    start, end = means[switch - 1], means[-1]
    progress = (means[switch:] - start) / (end - start)
    k = int(np.argmax(progress >= 1 - np.exp(-1)))
    below = progress[k - 1] if k else 0.0
    return float(k + (1 - np.exp(-1) - below) / (progress[k] - below))


def _holding(model, speed: float) -> float:
    """The cosine's amplitude whose steady speed through the water is ``speed`` (L omega_n)."""
    return brentq(lambda a: steady(model.name, a)[0] - speed, 0.02, 1.0, xtol=1e-3)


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
    weakest = StationTask.CURRENT_MEAN[0] - len(StationTask.CURRENT_PERIODS) * StationTask.CURRENT_RIPPLE
    fastest = StationTask.CURRENT_PERIODS[0]
    print(f"\nthe current's pace: its fastest sinusoid's period, {fastest:g} natural periods, against the vehicle's")
    print(f"speed response (1 - 1/e of a step between the amplitudes holding {weakest:g} and {strongest:g} x the")
    print("cosine speed)")
    print("| model | step in amplitude | response (periods) | fastest current period / response |")
    print("|---|---|---|---|")
    for model in models():
        if model.cosine_speed is None:
            continue
        low, high = (_holding(model, f * model.cosine_speed) for f in (weakest, strongest))
        response = response_periods(model.name, low, high)
        print(f"| {model.name} | {low:.3f} -> {high:.3f} | {response:.2f} | {fastest / response:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
