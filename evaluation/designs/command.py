"""``evaluate.py designs RUN_DIR ...``: argument handling and the printed summary."""

from __future__ import annotations

import sys
from typing import Any

from agents.optima import best_direct_speed
from evaluation.designs.compute import _space, grid_designs, group_runs, measure_designs, other_designs
from evaluation.designs.page import write_report
from evaluation.pages import TARGET_WORDS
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


def run_designs_command(args) -> int:
    for name in ("points", "size", "generations", "harmonics"):
        if getattr(args, name) < 1 or (name == "points" and args.points < 2):
            print(f"error: --{name} must be >= {2 if name == 'points' else 1}", file=sys.stderr)
            return 2
    try:
        groups = group_runs(args.runs, args.model_file)
        space = _space([r for runs in groups.values() for r in runs])
        generalist = _generalist(groups, args.generalist)
    except (ValueError, FileNotFoundError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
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
