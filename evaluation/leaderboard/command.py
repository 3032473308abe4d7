"""``evaluate.py leaderboard``: docs/leaderboard.md and its performance profile from the score reports under
``--entries`` (default docs/leaderboard), written into ``--out`` (default runs/pages; ``--out docs`` for the
committed page). ``--build DIR`` first scores every committed policy (baselines, MPPI, the learned runs
under ``--trained``; only those ``--policy`` names) into reports under DIR."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.leaderboard.compute import committed_reports, entry_file, read_entries, starts
from evaluation.leaderboard.page import check_report, plot_profile, write
from evaluation.references.command import benchmark_ids


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--entries", type=Path, default=Path("docs/leaderboard"),
                        help="folder of score reports, <env id>/<policy>.json (default docs/leaderboard)")  # fmt: skip
    parser.add_argument("--out", type=Path, default=Path("runs/pages"),
                        help="folder for leaderboard.md and its profile (default runs/pages; docs for the committed page)")  # fmt: skip
    parser.add_argument("--build", type=Path, metavar="DIR",
                        help="score the committed policies into reports under DIR first (e.g. docs/leaderboard)")  # fmt: skip
    parser.add_argument("--trained", type=Path, default=Path("trained/tasks"),
                        help="with --build: folder of the learned runs, <model>_<task>_<algo>/seed*/")  # fmt: skip
    parser.add_argument(
        "--env", action="append", choices=benchmark_ids(), help="with --build: one task id (repeatable)"
    )
    parser.add_argument("--policy", action="append",
                        help="with --build: only this policy's report (a baseline, mppi or a learned family; repeatable)")  # fmt: skip
    parser.add_argument("--no-plots", action="store_true", help="the page without its performance profile")


def build(folder: Path, trained: Path, env_ids: list[str], policies: set[str] | None = None) -> None:
    if not trained.is_dir():
        raise FileNotFoundError(f"--trained {trained}: no such folder")
    for env_id in env_ids:
        for start in starts(env_id):
            for report in committed_reports(env_id, start, trained, policies):
                path = report.write(entry_file(folder, report))
                print(f"{path}: IQM {report.iqm:.4g}, {report.beats_best_known} above the best known")


def run(args: argparse.Namespace) -> int:
    if args.build is not None:
        build(args.build, args.trained, args.env or benchmark_ids(), set(args.policy) if args.policy else None)
    if not args.entries.is_dir():
        raise FileNotFoundError(f"--entries {args.entries}: no such folder")
    reports = read_entries(args.entries)
    wrong = {f"{r.policy} on {r.env_id}": p for r in reports if (p := check_report(r))}
    if wrong:
        raise ValueError(f"reports whose numbers do not follow from their raw scores: {wrong}")
    args.out.mkdir(parents=True, exist_ok=True)
    page = write(reports, args.out, args.command_line)
    if not args.no_plots:
        plot_profile(reports, args.out)
    print(f"wrote {page} ({len(reports)} reports)")
    return 0
