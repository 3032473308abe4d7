"""``evaluate.py tasks``: every task under every physics model, its baselines, MPPI, the open-loop bound
and the learned runs found under ``--trained`` (``<trained>/<model>_<task>_<algo>/seed*``), then
docs/tasks.md, tasks.json and two plots."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from agents.runs import load_run
from agents.task_policies import BASELINES
from evaluation.plots import plt, save
from evaluation.provenance import head_commit
from evaluation.tasks.compute import (
    CEM,
    EVAL_SEEDS,
    PolicyScore,
    baselines,
    control_interval,
    hindsight_bound,
    learned,
    mppi,
    mppi_seconds_per_step,
    run_policy,
)
from evaluation.tasks.page import plot_file, write
from swimmer_env.models import model_names
from swimmer_env.tasks import TASKS, get_task

# every task with baselines to measure against (cruise has none: evaluate.py compare measures it), from each
# of its starts
TASK_STARTS = tuple((name, start) for name, task in TASKS.items() if task.baselines for start in task.starts)


def _runs(trained: Path, model: str, task: str) -> dict[str, list[Path]]:
    """Run directories by algorithm: <trained>/<model>_<task>_<algo>/seed*/ with a model.zip."""
    found: dict[str, list[Path]] = {}
    for algo in ("ppo", "sac"):
        paths = sorted(p.parent for p in (trained / f"{model}_{task}_{algo}").glob("seed*/model.zip"))
        if paths:
            found[algo] = paths
    return found


def measure_references(model: str, task: str, start: str, quick: bool) -> list[PolicyScore]:
    """Everything but the learned runs: the baselines, MPPI and the bound, measured once and kept in
    docs/tasks.json, so that scoring a new policy (``--reuse``) is cheap."""
    results = baselines(model, task, start, {"samples": 64, "generations": 3} if quick else CEM)
    options = {"samples": 32, "horizon": 8} if quick else {}
    results.append(mppi(model, task, start, **options))
    if get_task(task).previews:  # else its bound is the open-loop optimum the baselines include
        results.append(hindsight_bound(model, task, start, quick))
    return results


def _reused(report: dict[str, Any] | None, model: str, task: str, start: str) -> list[PolicyScore] | None:
    """The references of (model, task, start) from an earlier report, if it holds them."""
    for entry in (report or {}).get("entries", []):
        if (entry["model"], entry["task"], entry["start"]) == (model, task, start):
            return [PolicyScore(**r) for r in entry["results"] if r["kind"] != "learned"]
    return None


def measure_entry(
    model: str, task: str, start: str, trained: Path, quick: bool, reuse: dict[str, Any] | None = None,
    remeasure: tuple[str, ...] = (), commit: str = "unknown",
) -> dict[str, Any]:  # fmt: skip
    results = _reused(reuse, model, task, start)
    if results is None:
        results = measure_references(model, task, start, quick)
    else:  # MPPI's compute per step timed again, in the same run as the learned policies' (a fair ratio)
        for r in results:
            if r.kind == "planner":
                r.details["seconds_per_step"] = mppi_seconds_per_step(model, task, start, r.details)
        if "hindsight_bound" in remeasure and get_task(task).previews:  # the bound searched again, as it is now
            results = [r for r in results if r.name != "hindsight_bound"]
            results.append(hindsight_bound(model, task, start, quick))
            results[-1].details["measured_at"] = commit  # not the reused references' commit
    for paths in _runs(trained, model, task).values():
        entry = learned(paths, model, task, start)
        if entry is not None:
            results.append(entry)
    return {"model": model, "task": task, "start": start, "results": [r.__dict__ for r in results]}


def _policy(entry: dict[str, Any], name: str):
    return next((r for r in entry["results"] if r["name"] == name), None)


def _plot(entries: list[dict[str, Any]], docs: Path) -> None:
    """Each task's plot (its registry entry says what): the first evaluation episode from the task's first
    start, its trivial reference and first feedback baseline against the first learned run, each model in
    its own panel."""
    for task in dict.fromkeys(e["task"] for e in entries):
        plot = get_task(task).plot
        chosen = [e for e in entries if e["task"] == task and e["start"] == get_task(task).starts[0]]
        if plot is None or not chosen:
            continue
        fig, axes = plt.subplots(1, len(chosen), figsize=(5.5 * len(chosen), 3.6), squeeze=False)
        for ax, entry in zip(axes[0], chosen, strict=True):
            _panel(ax, entry, plot)
        save(fig, docs / plot_file(task))


def _panel(ax, entry: dict[str, Any], plot) -> None:
    task, model, dt = entry["task"], entry["model"], control_interval(entry["model"])
    gaits = {}
    for key in get_task(task).baselines[:2]:  # the trivial reference and the first feedback baseline
        baseline, tuned = BASELINES[key], _policy(entry, key)["details"]
        gaits[baseline.label] = baseline.make(dt, **{k: tuned[k] for k in baseline.grid})
    learned_entry = next((r for r in entry["results"] if r["kind"] == "learned"), None)
    if learned_entry is not None:
        gaits[f"{learned_entry['name']} (seed 0)"] = load_run(learned_entry["details"]["runs"][0])
    for label, gait in gaits.items():
        records = run_policy(gait, model, task, EVAL_SEEDS[:1])
        t = dt * np.arange(1, len(records["x"]) + 1) / (2 * np.pi)
        ax.plot(t, records[plot.quantity][:, 0], label=label, lw=1.2)
    if plot.reference is not None:
        ax.plot(t, records[plot.reference][:, 0], "k--", lw=1, label="command")
    if plot.band is not None:
        ax.axhspan(-plot.band, plot.band, color="0.85", label=f"band (+-{plot.band:g} L)")
    if plot.ylim is not None:
        ax.set_ylim(*plot.ylim)
    ax.set_xlabel("time (natural periods)")
    ax.set_ylabel(plot.ylabel)
    ax.set_title(f"{get_task(task).label}, {model} model, episode seed {EVAL_SEEDS[0]}")
    ax.legend(fontsize=8)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--trained", type=Path, default=Path("trained/tasks"), help="folder of <model>_<task>_<algo>/seed*"
    )
    parser.add_argument("--out", type=Path, default=Path("docs"))
    parser.add_argument("--model", choices=model_names(), help="one physics model (default: every one)")
    parser.add_argument("--task", choices=sorted({t for t, _ in TASK_STARTS}), help="one task (default: every one)")
    parser.add_argument("--quick", action="store_true", help="a small MPPI and open-loop optimizer, for tests")
    parser.add_argument("--no-plots", action="store_true")
    parser.add_argument(
        "--reuse",
        type=Path,
        help="a tasks.json whose baselines, MPPI and bounds to keep (only the learned runs are measured again)",
    )
    parser.add_argument(
        "--remeasure",
        choices=("hindsight_bound",),
        action="append",
        default=[],
        help="with --reuse: measure this reference again (e.g. after its search changed); repeatable",
    )


def run(args: argparse.Namespace) -> int:
    models = [args.model] if args.model else list(model_names())
    commit = head_commit()  # the code that measures, read before anything runs
    reuse = json.loads(args.reuse.read_text()) if args.reuse else None
    entries = [
        measure_entry(m, task, start, args.trained, args.quick, reuse, tuple(args.remeasure), commit)
        for m in models
        for task, start in TASK_STARTS
        if args.task in (None, task)
    ]
    report = {"command": args.command_line, "commit": commit, "entries": entries}
    if reuse is not None:  # the baselines, MPPI and the bounds were measured then
        report["references_commit"] = reuse.get("references_commit", reuse.get("commit", "unknown"))
    args.out.mkdir(parents=True, exist_ok=True)
    claims = write(report, args.out, args.command_line)
    if not args.no_plots:
        _plot(entries, args.out)
    for claim in claims:
        print(f"- {claim.statement}: {claim.value} ({claim.comparison}): {claim.verdict}")
    print(f"wrote {args.out}/tasks.md and tasks.json")
    return 0
