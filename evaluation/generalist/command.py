"""``evaluate.py generalist RUN_DIR ...``: how close policies trained over many vehicles come to each vehicle's
direct optimum, on a grid and off it; the printed summary."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from agents.optima import best_direct_speed
from evaluation.arguments import periods_argument
from evaluation.claims import TARGET_WORDS
from evaluation.generalist.compute import _space, grid_designs, group_runs, measure_designs, other_designs
from evaluation.generalist.page import write_report
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle


def _generalist(groups, requested: str | None) -> str:
    if requested is not None:
        if requested not in groups:
            raise ValueError(f"--generalist {requested!r}: not among the runs' groups {list(groups)}")
        return requested
    observing = [name for name, runs in groups.items() if runs[0].env_kwargs.get("observe_design")]
    return (observing or list(groups))[0]


def _optimizer_check(designs, facts: dict[str, Any]) -> None:
    """How close the batched optimizer comes to the committed optimum of the paper's vehicle."""
    nominal = next(d for d in designs if d.kind == "nominal")
    try:
        committed = best_direct_speed(Vehicle(SwimmerParams(**vars(nominal.params))))
    except LookupError:
        return
    facts["optimizer_check"] = {
        "batched_optimum_nominal": nominal.results["optimum"],
        "committed_optimum_nominal": committed.speed,
        "committed_source": committed.source,
        "ratio": nominal.results["optimum"] / committed.speed,
    }


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="+", type=Path, help="run directories (one design-randomised run at least)")
    parser.add_argument("--points", type=int, default=5, help="grid points per randomised field (two fields)")
    parser.add_argument("--off-grid", type=int, default=5, help="vehicles drawn inside the ranges, off the grid")
    parser.add_argument("--episodes", type=int, default=3, help="evaluation seeds per run and design")
    parser.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    parser.add_argument("--harmonics", type=int, default=3, help="Fourier harmonics of the direct optimum")
    parser.add_argument("--size", type=int, default=24, help="differential-evolution population per design")
    parser.add_argument(
        "--generations", type=int, default=40, help="optimizer generations per vehicle's direct optimum"
    )
    parser.add_argument("--generalist", help="the group judged against the targets (default: the first observing one)")
    parser.add_argument("--model-file", default="model.zip", help="the SB3 model file inside each run directory")
    parser.add_argument("--out", type=Path, default=Path("runs/designs"), help="folder for the records and plots")
    periods_argument(parser)


def run(args) -> int:
    for name in ("points", "size", "generations", "harmonics"):
        if getattr(args, name) < 1 or (name == "points" and args.points < 2):
            raise ValueError(f"--{name} must be >= {2 if name == 'points' else 1}")
    groups = group_runs(args.runs, args.model_file)
    space = _space([r for runs in groups.values() for r in runs])
    generalist = _generalist(groups, args.generalist)
    designs = grid_designs(space, args.points) + other_designs(space, args.off_grid)
    seeds = list(range(args.seed, args.seed + args.episodes))
    optimizer = {"harmonics": args.harmonics, "size": args.size, "generations": args.generations}
    facts = measure_designs(designs, groups, seeds, args.periods, optimizer)
    facts |= {
        "command": args.command_line,
        "periods": args.periods,
        "seeds": seeds,
        "optimizer": optimizer,
        "ranges": {r.name: [r.low, r.high, r.scale] for r in space.ranges},
    }
    _optimizer_check(designs, facts)
    claims = write_report(args.out, designs, list(groups), generalist, facts)
    for claim in claims:
        print(f"- {claim.statement}: {claim.value} ({claim.comparison}): {TARGET_WORDS[claim.verdict]}")
    if "optimizer_check" in facts:
        print(f"- batched optimum / committed optimum on the paper's vehicle: {facts['optimizer_check']['ratio']:.4f}")
    print(f"wrote {args.out}/designs.md, designs.json, designs.png")
    return 0
