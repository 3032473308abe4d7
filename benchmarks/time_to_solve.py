"""Time to solve: the whole-process wall time of ``train.py`` from start to saved model, to reach
``--stop-at F`` (default 0.98) of the vehicle's best direct speed, over several seeds per config, with
the ratio of every config's median against the reference config's (``configs/ppo_speed.yaml``, measured
in the same run). The numba cache is warmed first; the first-run compile time (a fresh numba cache) is
reported separately. ``--profile`` runs one training of the first non-reference config under cProfile and
says where its time goes.

    python benchmarks/time_to_solve.py configs/ppo_speed_fast.yaml [configs/sac_speed_fast.yaml ...]
        [--reference configs/ppo_speed.yaml] [--seeds 0,1,2] [--stop-at 0.98] [--profile] [--json FILE]

A seed that does not reach the target within its config's n_timesteps (or ``--timesteps``) counts with
the time it ran, marked as not reached: the median is then a lower bound, and so is any ratio over it.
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
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from evaluation.provenance import head_commit  # noqa: E402

WARM_UP = """
import numpy as np
from swimmer_env.vector import SwimmerVecEnv
from swimmer_env.runner import run_gait
from swimmer_env.params import SwimmerParams
from agents.baselines import CosinePolicy
for n in (1, 256):
    venv = SwimmerVecEnv(n)
    venv.reset()
    venv.step(np.zeros((n, 1), np.float32))
run_gait(CosinePolicy(), SwimmerParams(), [0, 1], 32)
"""


def warm_numba(cache_dir: str | None = None) -> float:
    """Seconds for a process that imports the env and steps its kernels once (with ``cache_dir``, a fresh
    numba cache: the first-run compile)."""
    env = dict(os.environ, **({"NUMBA_CACHE_DIR": cache_dir} if cache_dir else {}))
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", WARM_UP], cwd=ROOT, env=env, check=True)
    return time.perf_counter() - start


IMPORTS = "import torch, torch._dynamo, stable_baselines3, swimmer_env.vector"


def torch_import() -> float:
    """Seconds for a process that only imports torch (the issue's yardstick for a whole training process)."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import torch"], cwd=ROOT, check=True)
    return time.perf_counter() - start


def import_floor() -> float:
    """Seconds for a process that only imports what every training process imports (torch imports
    torch._dynamo at the first optimizer step): a floor under any train.py run."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", IMPORTS], cwd=ROOT, check=True)
    return time.perf_counter() - start


def train_once(config: str, seed: int, fraction: float, timesteps: int | None, out: Path) -> dict[str, Any]:
    """One ``train.py --stop-at`` process: its wall time and what stop.json recorded."""
    command = [sys.executable, str(ROOT / "train.py"), "--config", config, "--seed", str(seed)]
    command += ["--out", str(out), "--no-progress", "--stop-at", str(fraction)]
    if timesteps is not None:
        command += ["--timesteps", str(timesteps)]
    start = time.perf_counter()
    subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    stop = json.loads((out / "stop.json").read_text())
    last = stop["checks"][-1] if stop["checks"] else {}
    steps = stop["stopped_at_timesteps"] or last.get("timesteps", 0)
    training = stop["stopped_at_s"] or last.get("elapsed_s", float("nan"))
    return {
        "seed": seed,
        "reached": stop["reached"],
        "process_s": wall,
        "training_s": training,
        "timesteps": steps,
        "steps_per_s": steps / training if training else float("nan"),
        "fraction_of_optimum": last.get("fraction_of_optimum", float("nan")),
        "checks": len(stop["checks"]),
    }


def summarize(config: str, rows: list[dict[str, Any]]) -> dict[str, Any]:
    times = [r["process_s"] for r in rows]
    return {
        "config": config,
        "seeds": [r["seed"] for r in rows],
        "all_reached": all(r["reached"] for r in rows),
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "median_training_s": statistics.median(r["training_s"] for r in rows),
        "median_timesteps": statistics.median(r["timesteps"] for r in rows),
        "median_steps_per_s": statistics.median(r["steps_per_s"] for r in rows),
        "runs": rows,
    }


def _profiled_functions(algo: str) -> dict[str, list]:
    """Where a training run's time can go: each bucket is the cumulative time of these functions."""
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.buffers import ReplayBuffer, RolloutBuffer
    from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback
    from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
    from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
    from stable_baselines3.common.policies import ActorCriticPolicy
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv

    from agents import solve

    common = {
        "environment (VecEnv.step: kernel, VecNormalize, VecMonitor)": [VecEnv.step],
        "stop checks (batched rollouts of the policy)": [solve.policy_speed],
        "EvalCallback and checkpoints": [EvalCallback._on_step, CheckpointCallback._on_step],
    }
    if algo == "ppo":
        return {
            "learn (all of training)": [OnPolicyAlgorithm.learn],
            "collect_rollouts": [OnPolicyAlgorithm.collect_rollouts],
            **common,
            "policy forward passes (acting)": [ActorCriticPolicy.forward],
            "rollout buffer (add, returns, batches)": [
                RolloutBuffer.add,
                RolloutBuffer.compute_returns_and_advantage,
                RolloutBuffer.get,
            ],
            "gradient steps (PPO.train)": [PPO.train],
        }
    return {
        "learn (all of training)": [OffPolicyAlgorithm.learn],
        "collect_rollouts": [OffPolicyAlgorithm.collect_rollouts],
        **common,
        "policy forward passes (acting)": [OffPolicyAlgorithm._sample_action],
        "replay buffer (add, sample)": [ReplayBuffer.add, ReplayBuffer.sample],
        "gradient steps (SAC.train)": [SAC.train],
    }


def profile_run(config: str, algo: str, seed: int, fraction: float, work: Path) -> dict[str, Any]:
    """One train.py process under cProfile: seconds per bucket (cProfile's overhead inflates Python-heavy
    parts, so the shares are indicative) and the process total."""
    import pstats

    out = work / "profile"
    command = [sys.executable, "-m", "cProfile", "-o", str(work / "train.prof"), str(ROOT / "train.py")]
    command += ["--config", config, "--seed", str(seed), "--out", str(out), "--no-progress"]
    command += ["--stop-at", str(fraction)]
    subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    stats = pstats.Stats(str(work / "train.prof")).stats  # (file, line, name) -> (cc, nc, tt, ct, callers)
    total = sum(entry[2] for entry in stats.values())

    def cumulative(functions: list) -> float:
        keys = [(f.__code__.co_filename, f.__code__.co_firstlineno, f.__code__.co_name) for f in functions]
        return sum(stats[k][3] for k in keys if k in stats)

    buckets = {name: cumulative(functions) for name, functions in _profiled_functions(algo).items()}
    buckets["process start (imports, env and model set-up) and saving"] = total - buckets["learn (all of training)"]
    return {"config": config, "seed": seed, "total_s": total, "buckets_s": buckets}


def _algo(config: str) -> str:
    from agents.config import load_config

    return load_config(config).algo


def _print_summary(summaries: list[dict[str, Any]], reference: dict[str, Any]) -> None:
    print("\n| config | seeds | all reached | median s | min s | max s | median steps | steps/s | ref / this |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in summaries:
        ratio = reference["median_s"] / s["median_s"]
        bound = "" if s["all_reached"] and reference["all_reached"] else " (bound)"
        print(
            f"| {s['config']} | {len(s['seeds'])} | {s['all_reached']} | {s['median_s']:.1f} | {s['min_s']:.1f} | "
            f"{s['max_s']:.1f} | {s['median_timesteps']:.0f} | {s['median_steps_per_s']:.0f} | {ratio:.1f}{bound} |"
        )


def _print_profile(profile: dict[str, Any]) -> None:
    print(f"\nprofile of {profile['config']} seed {profile['seed']} (cProfile, {profile['total_s']:.1f} s):")
    for name, seconds in profile["buckets_s"].items():
        print(f"  {name:<62} {seconds:7.2f} s  {100 * seconds / profile['total_s']:5.1f} %")


def _write(report: dict[str, Any], path: Path | None) -> None:
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(report, indent=2) + "\n")


def _print_claims(report: dict[str, Any]) -> None:
    from evaluation.claims import TARGET_WORDS
    from evaluation.time_to_solve.records import time_to_solve_claims

    for claim in time_to_solve_claims(report):
        print(f"{TARGET_WORDS.get(claim.verdict)}: {claim.statement}: {claim.value} (target {claim.comparison})")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("configs", nargs="+")
    parser.add_argument("--reference", default="configs/ppo_speed.yaml")
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated training seeds (>= 3 for the figures)")
    parser.add_argument("--stop-at", type=float, default=0.98)
    parser.add_argument("--timesteps", type=int, help="step budget of every run (default: each config's)")
    parser.add_argument("--profile", action="store_true", help="profile one run of every *_fast config")
    parser.add_argument("--json", type=Path, help="write every figure here")
    parser.add_argument("--markdown", type=Path, help="and the report (evaluation/time_to_solve_report.py)")
    parser.add_argument(
        "--runs", type=Path, help="keep the run directories here (<config>/seed<N>; default: a temp dir)"
    )
    args = parser.parse_args(argv)
    seeds = [int(s) for s in args.seeds.split(",")]
    commit = head_commit()  # the code measured, read before anything runs
    warm_numba()  # compile into the cache once
    with tempfile.TemporaryDirectory() as cold:
        compile_s = warm_numba(cold) - warm_numba()
    print(f"first-run numba compile: {compile_s:.1f} s (fresh cache minus warm cache, same script)")
    floor = min(import_floor() for _ in range(3))
    print(f"a process that only imports torch, torch._dynamo, SB3 and the env: {floor:.1f} s")
    torch_s = min(torch_import() for _ in range(3))
    print(f"a process that only imports torch: {torch_s:.2f} s")
    report: dict[str, Any] = {
        "commit": commit,
        "stop_at": args.stop_at,
        "numba_compile_s": compile_s,
        "import_floor_s": floor,
        "torch_import_s": torch_s,
        "configs": [],
    }
    with tempfile.TemporaryDirectory() as scratch:
        work = args.runs or Path(scratch)
        for config in [args.reference, *[c for c in args.configs if c != args.reference]]:
            rows = []
            for seed in seeds:
                rows.append(
                    train_once(config, seed, args.stop_at, args.timesteps, work / Path(config).stem / f"seed{seed}")
                )
                print(json.dumps({"config": config, **rows[-1]}), flush=True)
            report["configs"].append(summarize(config, rows))
            _write(report, args.json)  # an interrupted benchmark keeps the configs it finished
        reference = report["configs"][0]
        for summary in report["configs"]:
            summary["reference_over_this"] = reference["median_s"] / summary["median_s"]
        _print_summary(report["configs"], reference)
        report["profiles"] = []
        for config in [c for c in args.configs if args.profile and Path(c).stem.endswith("_fast")]:
            report["profiles"].append(profile_run(config, _algo(config), seeds[0], args.stop_at, Path(scratch)))
            _print_profile(report["profiles"][-1])
    report["command"] = "python benchmarks/time_to_solve.py " + " ".join(sys.argv[1:] if argv is None else argv)
    _print_claims(report)
    _write(report, args.json)
    if args.markdown:
        from evaluation.time_to_solve.page import write_markdown

        write_markdown(report, args.markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main())
