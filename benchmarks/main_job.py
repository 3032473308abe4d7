"""The README's main job, timed as a user meets it: the command under "(1) the main job" in README.md, after
the set-up (``bash scripts/setup.sh`` is dropped: it installs, it does not run the job), run whole in a
fresh shell, first with an empty numba compile cache (``NUMBA_CACHE_DIR`` a new folder: a fresh install or
clone, the kernels compile) and then warm (the same folder again). Its outputs go to a scratch folder in
place of ``runs/quick``. The README's sentence on the main job's duration is generated from the record.

    python benchmarks/main_job.py [--rounds 1] [--json docs/performance_log/main_job.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from evaluation.provenance import head_commit  # noqa: E402

SETUP = "bash scripts/setup.sh"
OUTPUT = "runs/quick"


def main_job_command(readme: Path = ROOT / "README.md") -> str:
    """The README's main-job command without its set-up: the first command line after "(1) the main job"."""
    lines = readme.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if "(1) the main job" in line)
    command = next(line for line in lines[start:] if line.startswith(SETUP + " && "))
    return command[len(SETUP + " && ") :]


def timed_run(command: str, cache: Path, out: Path) -> float:
    """Seconds for ``command`` in a fresh bash, its output folder ``out``, the compile cache ``cache``."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "MPLBACKEND": "Agg"}
    start = time.perf_counter()
    done = subprocess.run(["bash", "-c", command.replace(OUTPUT, str(out))], cwd=ROOT, env=env,
                          capture_output=True, text=True)  # fmt: skip
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"the main job failed (exit {done.returncode}):\n{done.stderr[-2000:]}")
    return seconds


def measure(command: str, rounds: int) -> dict[str, list[float]]:
    """Each round: one cold run (a new compile cache) then one warm run (the same cache)."""
    cold, warm = [], []
    for _ in range(rounds):
        with tempfile.TemporaryDirectory() as scratch:
            cache = Path(scratch) / "numba_cache"
            cold.append(timed_run(command, cache, Path(scratch) / "cold"))
            warm.append(timed_run(command, cache, Path(scratch) / "warm"))
    return {"cold_s": cold, "warm_s": warm}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=1, help="cold-then-warm pairs (default 1)")
    parser.add_argument("--json", type=Path, help="write the timings, the command and the commit measured")
    args = parser.parse_args(argv)
    commit = head_commit()  # the code measured, read before anything runs
    command = main_job_command()
    times = measure(command, args.rounds)
    cold, warm = statistics.median(times["cold_s"]), statistics.median(times["warm_s"])
    print(f"main job: {cold:.1f} s with an empty compile cache, {warm:.1f} s warm (median of {args.rounds})")
    if args.json:
        record = {
            "commit": commit,
            "command": f"python benchmarks/main_job.py --rounds {args.rounds} --json {args.json}",
            "main_job": command,
            "cpus": os.cpu_count(),
            **times,
            "cold_median_s": cold,
            "warm_median_s": warm,
        }
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
