"""``evaluate.py tasks``: docs/tasks.md and tasks.json from the leaderboard's score reports (``--entries``) and
the benchmark's references, and a plot per task (its first evaluation episode: the trivial reference, the
first feedback baseline and a learned run under ``--trained``). Writes into ``--out`` (default runs/tasks;
``--out docs`` for the committed pages). The reports themselves come from ``evaluate.py leaderboard --build``."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from agents.runs import load_run
from agents.task_policies import BASELINES
from evaluation.leaderboard.compute import read_entries
from evaluation.plots import plt, save
from evaluation.references.command import benchmark_ids
from evaluation.references.compute import control_interval
from evaluation.tasks.page import plot_file, write
from swimmer_env.benchmark import EVALUATION_SEEDS, episode_records, reference
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.tasks import get_task


def _plot(trained: Path, docs: Path) -> None:
    """Each task's plot (its registry entry says what), one panel per model."""
    for task in dict.fromkeys(benchmark_id(i).task for i in benchmark_ids()):
        plot = get_task(task).plot
        ids = [i for i in benchmark_ids() if benchmark_id(i).task == task]
        if plot is None:
            continue
        fig, axes = plt.subplots(1, len(ids), figsize=(5.5 * len(ids), 3.6), squeeze=False)
        for ax, env_id in zip(axes[0], ids, strict=True):
            _panel(ax, env_id, plot, trained)
        save(fig, docs / plot_file(task))


def _panel(ax, env_id: str, plot, trained: Path) -> None:
    bench = benchmark_id(env_id)
    dt, candidates = control_interval(bench.model), reference(env_id, bench.start).record["candidates"]
    gaits = {}
    for key in bench.task_class.baselines[:2]:  # the trivial reference and the first feedback baseline
        if key in candidates and candidates[key]["kind"] == "baseline":
            gaits[BASELINES[key].label] = BASELINES[key].make(dt, **candidates[key]["parameters"])
    runs = sorted(trained.glob(f"{bench.model}_{bench.task}_ppo/seed0/model.zip"))
    if runs:
        gaits["PPO (seed 0)"] = load_run(runs[0].parent)
    for label, gait in gaits.items():
        records = episode_records(gait, env_id, seeds=EVALUATION_SEEDS[:1])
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
    ax.set_title(f"{env_id}, episode seed {EVALUATION_SEEDS[0]}", fontsize=9)
    ax.legend(fontsize=8)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--entries", type=Path, default=Path("docs/leaderboard"),
                        help="folder of score reports, <env id>/<policy>.json (default docs/leaderboard)")  # fmt: skip
    parser.add_argument("--out", type=Path, default=Path("runs/tasks"),
                        help="folder for tasks.md, tasks.json and the plots (default runs/tasks; docs for the committed pages)")  # fmt: skip
    parser.add_argument("--trained", type=Path, default=Path("trained/tasks"),
                        help="folder of the learned runs the plots show, <model>_<task>_<algo>/seed*/")  # fmt: skip
    parser.add_argument("--no-plots", action="store_true", help="the page without its plots")


def run(args: argparse.Namespace) -> int:
    for name, folder in (("--entries", args.entries), ("--trained", args.trained)):
        if not folder.is_dir():
            raise FileNotFoundError(f"{name} {folder}: no such folder")
    reports = read_entries(args.entries)
    args.out.mkdir(parents=True, exist_ok=True)
    claims = write(reports, args.out, args.command_line)
    if not args.no_plots:
        _plot(args.trained, args.out)
    for claim in claims:
        print(f"- {claim.statement}: {claim.value} ({claim.comparison}): {claim.verdict}")
    print(f"wrote {args.out}/tasks.md and tasks.json")
    return 0
