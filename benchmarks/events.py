"""Where the kernel's time goes: the event-free sub-step against the events. A sub-step with an event (a jet
switch, a hull contact or a lift-off) is redone on the scalar path with the event located by Newton
iterations. For each excitation schedule this measures the sub-steps with an event and the serial
kernel's ns per swimmer-step (the minimal info level, 200 swimmers, one core), then fits a line through
the held schedules (psi constant over a control step): the cost of a control step without events, and of
one event. A continuous excitation also evaluates a cosine at the three RK4 stage times of every sub-step
(24 per control step on the lane path); its cost above the line is reported beside it.

    python benchmarks/events.py [--seconds 2] [--rounds 3] [--json docs/events.json]

Events are counted by advancing the same swimmers one sub-step per call (the same sub-step length):
a sub-step has one where bdot changed sign off the hull, the membrane landed on or lifted off the
hull, or it touched the hull. Printed model, hull on, 8 sub-steps per control step of 2 pi / 16.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from swimmer_env import integrate as kernel
from swimmer_env.batch import SwimmerBatch
from swimmer_env.models import BASE_SUBSTEPS
from swimmer_env.params import SwimmerParams

PARAMS = SwimmerParams()
STEP = PARAMS.natural_period / 16
TABLES = 16  # excitation tables a schedule cycles through


def _held(values: Callable[[np.random.Generator, int], np.ndarray], fresh: bool):
    def tables(rng: np.random.Generator, n: int) -> list[np.ndarray]:
        drawn = [values(rng, n) for _ in range(TABLES)] if fresh else [values(rng, n)] * TABLES
        return [np.column_stack([v * PARAMS.psi_max, np.zeros((n, 3))]) for v in drawn]

    return tables


def _resonant(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    phase = rng.uniform(0.0, 2.0 * np.pi, n)
    row = np.column_stack([np.zeros(n), np.full(n, PARAMS.psi_max), np.full(n, PARAMS.natural_frequency), phase])
    return [row] * TABLES


# name: ((rng, n) -> the excitation tables (offset, amplitude, frequency, phase) it cycles through, held)
SCHEDULES = {
    "random: a new uniform action every step": (_held(lambda rng, n: rng.uniform(-1, 1, n), fresh=True), True),
    "held: one uniform action per swimmer": (_held(lambda rng, n: rng.uniform(-1, 1, n), fresh=False), True),
    "held outward: one action in [0.2, 1] per swimmer": (
        _held(lambda rng, n: rng.uniform(0.2, 1, n), fresh=False),
        True,
    ),
    "the cosine at omega_n (psi_max, random phases)": (_resonant, False),
}


def events_per_step(schedule, n: int = 2048, steps: int = 200) -> float:
    """Sub-steps with an event per control step (BASE_SUBSTEPS sub-steps each), averaged over swimmers."""
    rng = np.random.default_rng(0)
    batch = SwimmerBatch(PARAMS, n, STEP / BASE_SUBSTEPS, 1, level=kernel.LEVEL_MINIMAL)
    batch.reset(slice(None), rng)
    tables = schedule(rng, n)
    events = 0
    for step in range(steps):
        for _ in range(BASE_SUBSTEPS):
            bdot, on_hull = batch.bdot.copy(), batch.on_hull.copy()
            touched = batch.step_excitation(tables[step % TABLES]).hull_contact
            switched = (np.sign(bdot) != np.sign(batch.bdot)) & ~on_hull & ~batch.on_hull
            events += int(np.count_nonzero(switched | (on_hull != batch.on_hull) | (touched & ~on_hull)))
        ended = ~batch.valid
        if ended.any():
            batch.reset(np.flatnonzero(ended), rng)
    return events / (n * steps)


def kernel_ns(schedule, seconds: float, n: int = 200) -> float:
    """The serial kernel's ns per swimmer-step under the schedule (minimal level, default sub-steps)."""
    rng = np.random.default_rng(0)
    batch = SwimmerBatch(PARAMS, n, STEP, BASE_SUBSTEPS, level=kernel.LEVEL_MINIMAL)
    batch.reset(slice(None), rng)
    tables = schedule(rng, n)
    for k in range(3 * TABLES):  # warm-up: past the start's transient
        batch.step_excitation(tables[k % TABLES])
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        batch.step_excitation(tables[count % TABLES])
        count += 1
        if count % 64 == 0 and not batch.valid.all():
            batch.reset(np.flatnonzero(~batch.valid), rng)
    return (time.perf_counter() - start) / (count * n) * 1e9


def measure(seconds: float, rounds: int) -> dict:
    events = {name: events_per_step(schedule) for name, (schedule, _) in SCHEDULES.items()}
    times: dict[str, list[float]] = {name: [] for name in SCHEDULES}
    for _ in range(rounds):  # the schedules alternate within each round: the machine's drift hits all
        for name, (schedule, _) in SCHEDULES.items():
            times[name].append(kernel_ns(schedule, seconds))
    ns = {name: statistics.median(values) for name, values in times.items()}
    held = [name for name, (_, is_held) in SCHEDULES.items() if is_held]
    x, y = np.array([events[name] for name in held]), np.array([ns[name] for name in held])
    line = np.polyfit(x, y, 1)
    per_event, event_free = (float(c) for c in line)
    rows = [
        {
            "schedule": name,
            "held": is_held,
            "events_per_step": events[name],
            "ns_per_swimmer_step": ns[name],
            "event_share": per_event * events[name] / ns[name],
            "ns_above_the_line": ns[name] - float(np.polyval(line, events[name])),
        }
        for name, (_, is_held) in SCHEDULES.items()
    ]
    return {
        "substeps": BASE_SUBSTEPS,
        "swimmers": 200,
        "rounds": rounds,
        "schedules": rows,
        "ns_per_event": per_event,
        "ns_event_free_step": event_free,
        "fit_residual_ns": float(np.max(np.abs(np.polyval(line, x) - y))),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=2.0, help="timed seconds per schedule and round")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    result = measure(args.seconds, args.rounds)
    print(
        "| schedule | sub-steps with an event per control step | ns per swimmer-step | events' share | above the line |"
    )
    print("|---|---|---|---|---|")
    for row in result["schedules"]:
        print(
            f"| {row['schedule']} | {row['events_per_step']:.3f} | {row['ns_per_swimmer_step']:.0f} | "
            f"{row['event_share']:.0%} | {row['ns_above_the_line']:.0f} |"
        )
    print(
        f"fit through the held schedules: {result['ns_event_free_step']:.0f} ns per control step without events + "
        f"{result['ns_per_event']:.0f} ns per event (largest residual {result['fit_residual_ns']:.0f} ns)"
    )
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
