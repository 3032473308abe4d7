"""MPPI on a task id's evaluation episodes, scored by the benchmark's score function: at the references' options, or
with another number of samples per step (what a DAgger config's planner_samples labels with).

    python scripts/score_mppi.py --env SizeChangingSwimmerTrack-v0 [--start rest] [--samples 1024]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from evaluation.leaderboard.compute import mppi_report
from swimmer_env.benchmark.protocol import benchmark_id


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", required=True, help="a task id, e.g. SizeChangingSwimmerTrack-v0")
    parser.add_argument("--start", help="another start its references hold (default the id's)")
    parser.add_argument("--samples", type=int, help="MPPI's samples per step (default the references')")
    args = parser.parse_args(argv)
    if args.samples is not None and args.samples < 2:
        parser.error(f"--samples must be at least 2, got {args.samples}")
    started = time.perf_counter()
    report = mppi_report(args.env, args.start or benchmark_id(args.env).start, args.samples)
    print(report.table())
    print(f"samples per step: {args.samples or 'the references'}; {time.perf_counter() - started:.0f} s")


if __name__ == "__main__":
    main()
