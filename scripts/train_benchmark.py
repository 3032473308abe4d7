#!/usr/bin/env python
"""Train every benchmark config for its seeds (two at a time on a 2-core machine) and copy the small,
loadable part of each run (model.zip, vecnormalize.pkl, config.yaml, train_time.txt, eval log) to
trained/<config>/seed<N>/. No replay buffers or checkpoints are copied.

    python scripts/train_benchmark.py [--configs ppo_speed sac_speed ...] [--workers 2]
    python scripts/train_benchmark.py --energy-cost-weights 100,200,400,600,1000   # the Pareto study's agents
    python scripts/train_benchmark.py --configs consistent_ppo_speed consistent_sac_speed ...
    python scripts/train_benchmark.py --energy-cost-weights 25,50,100,150,250 --base consistent_ppo_efficiency
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ["ppo_speed", "ppo_efficiency", "sac_speed", "sac_efficiency"]
KEEP = ["model.zip", "vecnormalize.pkl", "config.yaml", "train_time.txt", "stop.json"]


def train_one(
    name: str, seed: int, runs: Path, trained: Path, config_name: str | None = None, overrides: tuple[str, ...] = ()
) -> str:
    config_name = config_name or name
    run_dir = runs / name / f"seed{seed}"
    if run_dir.exists():
        shutil.rmtree(run_dir)
    start = time.time()
    with open(runs / f"{name}_seed{seed}.log", "w") as log:
        code = subprocess.call(
            [
                sys.executable,
                str(ROOT / "train.py"),
                "--config",
                str(ROOT / "configs" / f"{config_name}.yaml"),
                "--seed",
                str(seed),
                "--out",
                str(run_dir),
                "--no-progress",
                *[arg for override in overrides for arg in ("--set", override)],
            ],
            stdout=log,
            stderr=subprocess.STDOUT,
            cwd=ROOT,
        )
    if code != 0:
        return f"{name} seed {seed}: FAILED (exit {code}), see {runs}/{name}_seed{seed}.log"
    dest = trained / name / f"seed{seed}"
    dest.mkdir(parents=True, exist_ok=True)
    for file in KEEP:
        if (run_dir / file).is_file():
            shutil.copy2(run_dir / file, dest / file)
    if (run_dir / "eval" / "evaluations.npz").is_file():
        shutil.copy2(run_dir / "eval" / "evaluations.npz", dest / "evaluations.npz")
    return f"{name} seed {seed}: {time.time() - start:.0f} s"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--configs", nargs="*", default=CONFIGS)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--runs", type=Path, default=ROOT / "runs" / "benchmark")
    parser.add_argument("--trained", type=Path, default=ROOT / "trained")
    parser.add_argument(
        "--energy-cost-weights",
        default="",
        help="comma-separated weights: train the --base config at each into trained/<base>_w<W>/ (the Pareto study)",
    )
    parser.add_argument("--base", default="ppo_efficiency", help="the efficiency config the weights apply to")
    args = parser.parse_args()
    args.runs.mkdir(parents=True, exist_ok=True)
    jobs = []
    if args.energy_cost_weights:
        config = yaml.safe_load((ROOT / "configs" / f"{args.base}.yaml").read_text())
        for weight in args.energy_cost_weights.split(","):
            name = f"{args.base}_w{int(float(weight))}"
            jobs += [
                (name, seed, args.base, (f"env.kwargs.energy_cost_weight={float(weight)}",)) for seed in config["seeds"]
            ]
    else:
        for name in args.configs:
            config = yaml.safe_load((ROOT / "configs" / f"{name}.yaml").read_text())
            jobs += [(name, seed, name, ()) for seed in config.get("seeds", [0])]
    # longest first (SAC), so the two workers finish together
    jobs.sort(key=lambda job: job[0].startswith("ppo"))
    with ThreadPoolExecutor(args.workers) as pool:
        for line in pool.map(lambda job: train_one(job[0], job[1], args.runs, args.trained, job[2], job[3]), jobs):
            print(line, flush=True)


if __name__ == "__main__":
    main()
