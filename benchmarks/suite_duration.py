"""How long the test suites take, as the README states them: the README's test command (the full suite,
``python -m pytest -q``) with an empty numba compile cache (as CI meets it on a fresh clone), and the
edit-test loop (``-m "not slow"``) cold and then warm. Each in a fresh process; pytest's own summary line
(passed, skipped) is kept with the time. The README's sentences on both durations come from the record.

    python benchmarks/suite_duration.py [--json docs/performance_log/suite_duration.json] [--skip-full]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from evaluation.provenance import head_commit  # noqa: E402

SUITES = {"full": [], "fast": ["-m", "not slow"]}  # the README's test command; the edit-test loop


def run_suite(extra: list[str], cache: Path) -> dict[str, object]:
    """One pytest run in a fresh process: its seconds and its summary line."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "MPLBACKEND": "Agg"}
    command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *extra]
    start = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    lines = [line for line in done.stdout.splitlines() if re.search(r"\d+ (passed|failed)", line)]
    summary = lines[-1].strip("= ") if lines else "no summary"
    if done.returncode != 0:
        raise SystemExit(f"pytest {' '.join(extra)} failed (exit {done.returncode}): {summary}")
    return {"seconds": seconds, "summary": summary}


def measure(skip_full: bool) -> dict[str, dict[str, object]]:
    results = {}
    with tempfile.TemporaryDirectory() as scratch:
        results["fast_cold"] = run_suite(SUITES["fast"], Path(scratch) / "fast")
        results["fast_warm"] = run_suite(SUITES["fast"], Path(scratch) / "fast")
        if not skip_full:
            results["full_cold"] = run_suite(SUITES["full"], Path(scratch) / "full")
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", type=Path, help="write the durations, the summaries and the commit measured")
    parser.add_argument("--skip-full", action="store_true", help="time only the edit-test loop")
    args = parser.parse_args(argv)
    commit = head_commit()  # the code measured, read before anything runs
    results = measure(args.skip_full)
    for name, result in results.items():
        print(f"{name}: {result['seconds']:.1f} s ({result['summary']})")
    if args.json:
        command = "python benchmarks/suite_duration.py --json " + str(args.json) + (" --skip-full" * args.skip_full)
        record = {"commit": commit, "command": command, "cpus": os.cpu_count(), **results}
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
