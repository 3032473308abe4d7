"""``train.py --stop-at F``: stop training once the deterministic policy swims at F times the best direct
speed of its vehicle (``agents.optima``), judged every K steps by one batched rollout.

Each check runs the current policy, with the training VecNormalize statistics frozen at that moment, on
``swimmers`` swimmers (seeds 0..swimmers-1, the env's seeded start) of the training vehicle for as many
natural periods as the optimum was measured over, through the batched runner, and takes the steady mean
speed of the one metrics function. The run reaches the target when every swimmer is steady and the mean
over swimmers is at least F times the optimum. ``stop.json`` in the run directory records the target,
every check and where training stopped.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from swimmer_env.vehicle import Vehicle

from .checkpoints import write_text
from .config import Experiment
from .optima import best_direct_speed
from .runs import TrainedRun

STOP_FILE = "stop.json"
CHECK_SWIMMERS = 4


@dataclass
class StopTarget:
    """What a run stops at: ``fraction`` x the direct optimum ``reference_speed`` of its vehicle."""

    fraction: float
    reference_speed: float
    reference_family: str
    reference_source: str
    periods: int
    every: int  # env steps between checks
    time_limit_s: float | None = None  # end training unreached after this many seconds (studies)

    @property
    def speed(self) -> float:
        return self.fraction * self.reference_speed


@dataclass
class StopRecord:
    target: StopTarget
    checks: list[dict[str, Any]] = field(default_factory=list)
    reached: bool = False
    stopped_at_timesteps: int | None = None
    stopped_at_s: float | None = None  # seconds since training started

    def write(self, path: Path) -> None:
        write_text(path, json.dumps(asdict(self), indent=2) + "\n")


def stop_target(config: Experiment, fraction: float, every: int, time_limit_s: float | None = None) -> StopTarget:
    """The target for a config's vehicle; ValueError for a fraction outside (0, 2] or a vehicle without a
    committed optimum."""
    if not (math.isfinite(fraction) and 0.0 < fraction <= 2.0):
        raise ValueError(f"--stop-at {fraction}: expected a fraction of the direct optimum in (0, 2]")
    if every < 1:
        raise ValueError(f"--stop-every {every}: expected >= 1 env steps")
    if config.env.env_kwargs.get("design_ranges"):
        raise ValueError("--stop-at judges one vehicle; this config randomises the design (env.kwargs.design_ranges)")
    try:
        optimum = best_direct_speed(Vehicle.from_env_kwargs(config.env.env_kwargs))
    except LookupError as error:
        raise ValueError(f"--stop-at: {error}") from None
    return StopTarget(fraction, optimum.speed, optimum.family, optimum.source, optimum.periods, every, time_limit_s)


def policy_speed(model, venv, config: Experiment, periods: int, swimmers: int = CHECK_SWIMMERS) -> tuple:
    """(mean steady speed over swimmers, all steady) of ``model``'s deterministic policy on the config's
    vehicle, observations normalized with ``venv``'s current statistics (when it is a VecNormalize)."""
    rms = getattr(venv, "obs_rms", None) if getattr(venv, "norm_obs", False) else None
    mean = None if rms is None else np.array(rms.mean, dtype=np.float64)
    var = None if rms is None else np.array(rms.var, dtype=np.float64)
    clip, epsilon = float(getattr(venv, "clip_obs", 10.0)), float(getattr(venv, "epsilon", 1e-8))
    gait = TrainedRun(Path("."), model, config, mean, var, clip, epsilon)
    vehicle = Vehicle.from_env_kwargs(config.env.env_kwargs, periods)
    metrics, _ = vehicle.measure(gait, list(range(swimmers)), record="window")
    speed = float(np.mean(metrics.mean_speed))
    return (speed if math.isfinite(speed) else float("nan")), bool(np.all(metrics.steady))


def stop_callback(target: StopTarget, config: Experiment, run_dir: Path):
    """An SB3 callback that checks the target every ``target.every`` steps and ends training when met."""
    from stable_baselines3.common.callbacks import BaseCallback

    class StopAtSpeed(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.record = StopRecord(target)
            self.next_check = target.every
            self.started = time.perf_counter()

        def _on_training_start(self) -> None:
            self.started = time.perf_counter()
            self.next_check = self.num_timesteps + target.every

        def _on_step(self) -> bool:
            if self.num_timesteps < self.next_check:
                limit = target.time_limit_s
                return limit is None or time.perf_counter() - self.started < limit
            self.next_check = self.num_timesteps + target.every
            began = time.perf_counter()
            speed, steady = policy_speed(self.model, self.model.get_env(), config, target.periods)
            reached = steady and speed >= target.speed
            self.record.checks.append(
                {
                    "timesteps": int(self.num_timesteps),
                    "elapsed_s": round(began - self.started, 3),
                    "check_s": round(time.perf_counter() - began, 3),
                    "mean_speed": speed,
                    "fraction_of_optimum": speed / target.reference_speed,
                    "steady": steady,
                }
            )
            if reached:
                self.record.reached = True
                self.record.stopped_at_timesteps = int(self.num_timesteps)
                self.record.stopped_at_s = round(time.perf_counter() - self.started, 3)
            self.record.write(run_dir / STOP_FILE)
            return not reached

    return StopAtSpeed()


def describe(record: StopRecord) -> str:
    """One line on where a run with a stop target ended."""
    target = record.target
    last = record.checks[-1] if record.checks else None
    if record.reached:
        return (
            f"reached {target.fraction:g} x the direct optimum ({last['mean_speed']:.4f} >= {target.speed:.4f}) "
            f"at {record.stopped_at_timesteps} steps, {record.stopped_at_s:.1f} s into training"
        )
    seen = "no check ran" if last is None else f"last check {last['mean_speed']:.4f} at {last['timesteps']} steps"
    return f"did not reach {target.fraction:g} x the direct optimum ({target.speed:.4f}): {seen}"


def time_to_solve_score(record: StopRecord, elapsed_s: float) -> float:
    """A study's time-to-solve objective (seconds, lower is better): the training time to the target when
    reached; otherwise the time it ran scaled up by how far it fell short, target / best fraction
    reached, so an unreached trial always scores worse than its time and nearer misses score better."""
    if record.reached:
        return float(record.stopped_at_s)
    fractions = [
        c["fraction_of_optimum"] for c in record.checks if c["steady"] and math.isfinite(c["fraction_of_optimum"])
    ]
    best = max(fractions, default=0.0)
    return float(elapsed_s * record.target.fraction / max(best, 0.01))
