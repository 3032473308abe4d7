"""The regression guard: the engine's speed in the current tree against another commit, measured in the same
run. A worktree of ``--base`` is made in a temporary folder, then ``benchmarks/measure.py`` runs alternately
in the two trees (a warm-up each for numba's compilation, then ``--rounds`` rounds), each in a fresh process
with the tree on PYTHONPATH; the medians, the ratio current / base and each tree's multiple of
Pendulum-v1 (measured in the same process) are printed, and written as JSON with ``--json``.

    python benchmarks/regression.py --base 7c2847a [--rounds 3] [--seconds 1.0] [--quick] [--json FILE]
    python benchmarks/regression.py --base-tree PATH ...     # an existing tree instead of a commit

Lower is better for ``*_ns``, higher for the rest.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

from trees import ROOT, base_worktree, commit_label

MEASURE = ROOT / "benchmarks" / "measure.py"


def _run(tree: Path, seconds: float, quick: bool) -> dict[str, float]:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    command = [sys.executable, str(MEASURE), "--seconds", str(seconds), *(["--quick"] if quick else [])]
    result = subprocess.run(command, cwd=tree, env=env, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise SystemExit(f"error: benchmarks/measure.py failed in {tree}: {result.stderr.strip().splitlines()[-1:]}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def _table(base: list[dict], current: list[dict], labels: tuple[str, str]) -> tuple[str, dict]:
    keys = [k for k in current[0] if k in base[0] and not k.endswith("_x_pendulum")] + [
        k for k in current[0] if k not in base[0]
    ]
    lines = [f"| measurement | {labels[0]} | {labels[1]} | current / base |", "|---|---|---|---|"]
    summary = {}
    for key in keys:
        now = statistics.median(r[key] for r in current)
        before = statistics.median(r[key] for r in base) if key in base[0] else None
        ratio = None if before is None else now / before
        multiple = key.replace("_steps_per_s", "_x_pendulum")
        extra = ""
        if multiple != key and multiple in current[0]:
            now_x = statistics.median(r[multiple] for r in current)
            before_x = statistics.median(r[multiple] for r in base) if multiple in base[0] else None
            extra = f" ({now_x:.2f}x)" if before_x is None else f" ({before_x:.2f}x -> {now_x:.2f}x)"
        shown = "-" if before is None else f"{before:,.4g}"
        lines.append(f"| {key}{extra} | {shown} | {now:,.4g} | {'-' if ratio is None else f'{ratio:.2f}'} |")
    for key in current[0]:  # every measurement, the multiples of Pendulum-v1 included, in the JSON
        now = statistics.median(r[key] for r in current)
        before = statistics.median(r[key] for r in base) if key in base[0] else None
        summary[key] = {"base": before, "current": now, "ratio": None if before is None else now / before}
    return "\n".join(lines), summary


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--base", help="a commit (hash, tag or branch) to compare against")
    where.add_argument("--base-tree", type=Path, help="an existing tree to compare against")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    measured = commit_label(ROOT)  # what is measured: the tree as it is now (an edit during the run is not)
    with base_worktree(args.base, args.base_tree) as base_tree:
        trees = {"base": base_tree, "current": ROOT}
        for tree in trees.values():  # warm-up: numba compiles (or loads) each tree's kernels
            _run(tree, 0.2, args.quick)
        results: dict[str, list[dict]] = {"base": [], "current": []}
        for _ in range(args.rounds):
            for name, tree in trees.items():
                results[name].append(_run(tree, args.seconds, args.quick))
    labels = (args.base or str(args.base_tree), "current tree")
    table, summary = _table(results["base"], results["current"], labels)
    print(f"{args.rounds} rounds, medians; base {labels[0]} against the current tree, alternating")
    print(table)
    if args.json:
        record = {"base": labels[0], "current": measured, "rounds": args.rounds, "results": summary}
        args.json.write_text(json.dumps(record, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
