"""The first step a new user waits for: in a fresh process, the time to import, make, reset and take the
first step of the single env (``gymnasium.make``), of a Gymnasium vector env (``gymnasium.make_vec``, 512
swimmers: the parallel kernel) and of the SB3 VecEnv ``train.py`` builds (128 swimmers, minimal info), for
both physics models; each with an empty numba compile cache (``NUMBA_CACHE_DIR`` a new folder: what a fresh
install, clone or worktree meets) and then warm (the same folder again). Pendulum-v1's own cold start
(Gymnasium's classic control, nothing to compile) is measured in the same run as the reference.

    python benchmarks/cold_start.py [--base COMMIT | --base-tree PATH] [--models printed,consistent]
                                    [--cases single,make_vec,sb3] [--rounds 1] [--json FILE]

Each phase is timed inside the process; ``process_s`` is the whole process from outside (the interpreter's
start included). With ``--base``, each case runs in the base commit's worktree right after the current tree.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from trees import ROOT, base_worktree, commit_label

from evaluation.performance.page import cold_start_rows

# the phases a case times, as Python run in a fresh process; MAKE is the case's construction
TEMPLATE = """
import json, time
t0 = time.perf_counter()
import gymnasium as gym, numpy as np
{imports}
t1 = time.perf_counter()
env = {make}
t2 = time.perf_counter()
env.reset({reset})
t3 = time.perf_counter()
env.step({action})
t4 = time.perf_counter()
print(json.dumps({{"import_s": t1 - t0, "make_s": t2 - t1, "reset_s": t3 - t2, "step_s": t4 - t3}}))
"""
CASES = {
    "single": dict(
        imports="import swimmer_env", make="gym.make({env_id!r})", reset="seed=0", action="np.zeros(1, np.float32)"
    ),
    "make_vec": dict(
        imports="import swimmer_env",
        make="gym.make_vec({env_id!r}, num_envs=512, vectorization_mode='vector_entry_point')",
        reset="seed=0",
        action="np.zeros((512, 1), np.float32)",
    ),
    "sb3": dict(
        imports="import swimmer_env\nfrom swimmer_env.vector import SwimmerVecEnv",
        make="SwimmerVecEnv(128, info_mode='minimal', **gym.spec({env_id!r}).kwargs)",
        reset="",
        action="np.zeros((128, 1), np.float32)",
    ),
}
PENDULUM = dict(imports="", make="gym.make('Pendulum-v1')", reset="seed=0", action="np.zeros(1, np.float32)")
ENV_IDS = {"printed": "SizeChangingSwimmer-v0", "consistent": "SizeChangingSwimmer-v1"}


def run_case(tree: Path, code: str, cache: Path) -> dict[str, float]:
    """One fresh process in ``tree`` with numba's cache in ``cache``: its phases, their total and the process."""
    env = {**os.environ, "PYTHONPATH": str(tree), "NUMBA_CACHE_DIR": str(cache)}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", code], cwd=tree, env=env, capture_output=True, text=True)
    process = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"error: a cold-start case failed in {tree}: {done.stderr.strip().splitlines()[-1:]}")
    phases = json.loads(done.stdout.strip().splitlines()[-1])
    return {**phases, "first_step_s": sum(phases.values()), "process_s": process}


def cold_and_warm(tree: Path, code: str) -> dict[str, dict[str, float]]:
    with tempfile.TemporaryDirectory() as cache:
        cold = run_case(tree, code, Path(cache))
        warm = run_case(tree, code, Path(cache))
    return {"cold": cold, "warm": warm}


def measure(trees: dict[str, Path], models: list[str], cases: list[str], rounds: int) -> dict:
    """{tree: {"model/case": {"cold"|"warm": medians over rounds}}}, Pendulum-v1 under "reference"."""
    runs: dict[str, dict[str, list]] = {name: {} for name in trees}
    for _ in range(rounds):
        for name, tree in trees.items():
            runs[name].setdefault("reference/pendulum", []).append(cold_and_warm(tree, TEMPLATE.format(**PENDULUM)))
        for model in models:
            for case in cases:
                spec = {k: v.format(env_id=ENV_IDS[model]) for k, v in CASES[case].items()}
                for name, tree in trees.items():  # alternating: the same machine state hits both
                    runs[name].setdefault(f"{model}/{case}", []).append(cold_and_warm(tree, TEMPLATE.format(**spec)))
    return {
        name: {
            key: {
                cache: {phase: statistics.median(r[cache][phase] for r in results) for phase in results[0][cache]}
                for cache in ("cold", "warm")
            }
            for key, results in per_tree.items()
        }
        for name, per_tree in runs.items()
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--base", help="a commit (hash, tag or branch) to measure beside the current tree")
    where.add_argument("--base-tree", type=Path, help="an existing tree instead of a commit")
    parser.add_argument("--models", default="printed,consistent", help=f"comma-separated, of {list(ENV_IDS)}")
    parser.add_argument("--cases", default=",".join(CASES), help=f"comma-separated, of {list(CASES)}")
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    models, cases = args.models.split(","), args.cases.split(",")
    for given, allowed, what in ((models, ENV_IDS, "--models"), (cases, CASES, "--cases")):
        unknown = sorted(set(given) - set(allowed))
        if unknown:
            parser.error(f"{what}: unknown {unknown}; allowed: {list(allowed)}")
    measured = commit_label(ROOT)
    compared = args.base is not None or args.base_tree is not None
    with base_worktree(args.base, args.base_tree) if compared else contextlib.nullcontext() as base_tree:
        trees = {"current": ROOT} if base_tree is None else {"base": base_tree, "current": ROOT}
        results = measure(trees, models, cases, args.rounds)
    print(f"cold start, {args.rounds} round(s), medians; current = {measured}, {os.cpu_count()} CPUs")
    labels = {"current": measured, "base": args.base or str(args.base_tree)}
    print("\n".join(cold_start_rows(results, labels)))
    if args.json:
        record = {"trees": {name: labels[name] for name in results}, "rounds": args.rounds, "results": results}
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
