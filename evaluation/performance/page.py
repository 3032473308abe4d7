"""docs/performance.md: the tables and sections, the claims (``records``) and the kernel log.

python evaluate.py pages performance
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from evaluation.claims import Claim, cell, targets_table
from evaluation.performance.records import (
    KERNEL_LOG,
    _value,
    cold_start_claims,
    cost_lines,
    performance_claims,
)

DOCS = Path(__file__).resolve().parents[2] / "docs"


def cold_start_rows(trees: dict[str, dict], labels: dict[str, str]) -> list[str]:
    """The table of benchmarks/cold_start.py: each case's first step per tree (and current / base with two)."""
    both = set(trees) == {"base", "current"}
    header = " | ".join(f"{labels[t]}: first step [s] (import / make / reset / step)" for t in trees)
    lines = [
        f"| case | cache | {header} |" + (" current / base |" if both else ""),
        "|---|---|" + "---|" * (len(trees) + both),
    ]
    for key in trees["current"]:
        for cache in ("cold", "warm"):
            cells = []
            for tree in trees:
                r = trees[tree][key][cache]
                parts = " / ".join(f"{r[p]:.2f}" for p in ("import_s", "make_s", "reset_s", "step_s"))
                cells.append(f"{r['first_step_s']:.2f} ({parts})")
            if both:
                now, before = (trees[t][key][cache]["first_step_s"] for t in ("current", "base"))
                cells.append(f"{now / before:.2f}")
            lines.append(f"| {key} | {cache} | " + " | ".join(cells) + " |")
    return lines


def _cold_start_section(cold: dict[str, Any]) -> list[str]:
    """What a new user waits for, cold and warm, in this tree (and the base tree when the run had one)."""
    trees = cold["results"]
    return [
        "## The first step: cold and warm compile cache",
        "",
        f"From `python benchmarks/cold_start.py{' --base ' + cold['trees']['base'] if 'base' in trees else ''} "
        "--json docs/cold_start.json`: each case in a fresh process, with an empty numba cache (`NUMBA_CACHE_DIR` a "
        "new folder, as a fresh install, clone or worktree has) and then warm; seconds of import / make / reset / "
        "first step, and their sum. Pendulum-v1 (nothing to compile) is the reference measured in the same run.",
        "",
        *cold_start_rows(trees, cold["trees"]),
    ]


def _results_table(regression: dict[str, Any]) -> list[str]:
    lines = [
        f"| measurement | {regression['base']} | {regression.get('current', 'this tree')} | this / base |",
        "|---|---|---|---|",
    ]
    for key, entry in regression["results"].items():
        if key.endswith("_x_pendulum"):
            continue
        multiple = key.replace("_steps_per_s", "_x_pendulum")
        shown = key
        if multiple != key and multiple in regression["results"]:
            before, now = (_value(regression["results"], multiple, w) for w in ("base", "current"))
            shown += f" ({cell(before)}x -> {cell(now)}x)"
        ratio = entry["ratio"]
        lines.append(
            f"| {shown} | {cell(entry['base'])} | {cell(entry['current'])} | {cell(ratio) if ratio else '-'} |"
        )
    return lines


def _scaling_table(scaling: dict[str, Any]) -> list[str]:
    lines = ["| N | ns per swimmer-step | x Pendulum-v1 | bytes per swimmer |", "|---|---|---|---|"]
    for row in scaling["rows"]:
        lines.append(
            f"| {row['n']} | {row['ns_per_swimmer_step']:,.0f} | {row['x_pendulum']:.2f} | {row['bytes_per_swimmer']:,.0f} |"
        )
    return lines


# the accuracy bar of one control step against solve_ivp (issue 20): b and bdot absolute, u relative
STEP_ERROR_BAR, SPEED_ERROR_BAR = 1e-6, 1e-5


def _substeps_section(substeps: dict[str, Any]) -> list[str]:
    """The consistent model's sub-step schemes, accuracy against cost (benchmarks/substeps.py)."""
    lines = [
        "## Sub-steps of the consistent model",
        "",
        "From `python benchmarks/substeps.py --json docs/substeps.json`:",
        f"{substeps['checked_steps']} control steps of {substeps['episodes']} {substeps['episode_steps']}-step v1 "
        "episodes (random actions, hull on and off, from rest and from the inflated start) against solve_ivp, and",
        "the mean sub-steps a control step takes over those episodes (the kernel's cost is about proportional to it).",
        f"The bar: {STEP_ERROR_BAR:g} in b and bdot, {SPEED_ERROR_BAR:g} relative in u. An embedded error estimate",
        "would cost right-hand sides on every sub-step; the stiffness rule costs one square root per swimmer and step.",
        "",
        "| scheme | worst b, bdot error | worst u error (relative) | within the bar | mean sub-steps from rest "
        "| from inflated |",
        "|---|---|---|---|---|---|",
    ]
    for s in substeps["schemes"]:
        within = s["worst_b_bdot_error"] <= STEP_ERROR_BAR and s["worst_u_relative_error"] <= SPEED_ERROR_BAR
        lines.append(
            f"| {s['scheme']} | {s['worst_b_bdot_error']:.2e} | {s['worst_u_relative_error']:.2e} | "
            f"{'yes' if within else 'no'} | {s['mean_substeps_from_rest']:.3f} | {s['mean_substeps_from_inflated']:.3f} |"
        )
    return lines


def _events_section(events: dict[str, Any]) -> list[str]:
    """The kernel's cost without events and per event, by excitation schedule (benchmarks/events.py)."""
    rows = {row["schedule"]: row for row in events["schedules"]}
    random = next(row for name, row in rows.items() if name.startswith("random"))
    lines = [
        "## Where the kernel's time goes: events",
        "",
        f"From `python benchmarks/events.py --rounds {events['rounds']} --json docs/events.json`: the serial kernel "
        f"({events['swimmers']} swimmers, one core, the minimal level, {events['substeps']} sub-steps) under four",
        "excitation schedules, and the sub-steps with an event each gives per control step. A line through the held",
        f"schedules (largest residual {events['fit_residual_ns']:.0f} ns): {events['ns_event_free_step']:.0f} ns per "
        f"control step without events, {events['ns_per_event']:.0f} ns per event. Random actions, the benchmark's",
        f"load, spend {random['event_share']:.0%} of the kernel's time on events. A continuous excitation also",
        "evaluates a cosine at the three RK4 stage times of every sub-step (one vectorized loop over the lanes since",
        "f995991; the scalar path's Newton iterations evaluate it too): its cost above the line.",
        "",
        "| schedule | sub-steps with an event per control step | ns per swimmer-step | events' share | ns above the line |",
        "|---|---|---|---|---|",
    ]
    for name, row in rows.items():
        lines.append(
            f"| {name} | {row['events_per_step']:.3f} | {row['ns_per_swimmer_step']:.0f} | {row['event_share']:.0%} "
            f"| {row['ns_above_the_line']:.0f} |"
        )
    return lines


def write_page(docs: Path, page: Path) -> list[Claim]:
    regression = json.loads((docs / "regression.json").read_text())
    scaling = json.loads((docs / "scaling.json").read_text())
    substeps = json.loads((docs / "substeps.json").read_text())
    events = json.loads((docs / "events.json").read_text())
    cold = json.loads((docs / "cold_start.json").read_text())
    cost = cost_lines(regression)
    claims = performance_claims(regression, scaling) + cold_start_claims(cold)
    lines = [
        "# Performance",
        "",
        "Generated by `python evaluate.py pages performance` from what five benchmarks measured on this project's",
        "2-core machine (absolute rates drift with the machine's load, so two runs' ns differ; each ratio is against",
        "a reference measured in the same run):",
        "",
        "```bash",
        f"python benchmarks/regression.py --base {regression['base']} --rounds {regression['rounds']} --json docs/regression.json",
        "python benchmarks/scaling.py --json docs/scaling.json",
        f"python benchmarks/events.py --rounds {events['rounds']} --json docs/events.json",
        "python benchmarks/substeps.py --json docs/substeps.json",
        "python benchmarks/cold_start.py --base COMMIT --json docs/cold_start.json",
        "```",
        "",
        "`benchmarks/regression.py` makes a worktree of the base commit and runs `benchmarks/measure.py` in the two",
        "trees alternately, each round in a fresh process (medians below). Random actions, printed model, hull on,",
        "default sub-steps and info level; `x` is the multiple of Pendulum-v1's single env (gymnasium.make)",
        "measured in the same process.",
        "",
        "## Targets",
        "",
        targets_table(claims),
        "",
        f"## {regression.get('current', 'This tree')} against {regression['base']}",
        "",
        *_results_table(regression),
        "",
        "## Scaling with the number of swimmers",
        "",
        *_scaling_table(scaling),
        "",
        *cost,
        "",
        *_events_section(events),
        "",
        *_substeps_section(substeps),
        "",
        *_cold_start_section(cold),
        "",
        "## Log of kernel and step-path changes",
        "",
        "Each run's whole output: [performance_log/](performance_log/).",
        "",
        "| commit | change | measured against the commit before it |",
        "|---|---|---|",
        *(f"| {commit} | {change} | {result} |" for commit, change, result in KERNEL_LOG),
        "",
    ]
    page.write_text("\n".join(lines))
    return claims


def regenerate(docs: Path | None = None) -> None:
    """docs/performance.md from the committed benchmark records (docs/*.json)."""
    docs = docs or DOCS
    write_page(docs, docs / "performance.md")
