"""Training variants of one family on one task id, scored side by side with the benchmark's score function: per
run its config's differences from the first run's (the reference), and per start the normalised mean and IQM
over the 16 evaluation episodes, the share of steps at +-psi_max, the episodes above the best known and, where the
task has one, the success rate; per run its training wall clock (train_time.txt). docs/tasks.md shows each record
of docs/variants/.

    python scripts/score_variants.py --env SizeChangingSwimmerSprint-v0 --json docs/variants/printed_sprint_sac.json \\
        "ent_coef auto (as committed before)=trained/.../seed0" "ent_coef 0.001=runs/.../seed0" ...

A RUN may be a checkpoint, ``RUN_DIR/checkpoints/model_N_steps.zip`` (scored with its own statistics), so
that a record can hold a run's learning curve on the benchmark's score.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.checkpoints import checkpoint_at, model_timesteps
from agents.runs import load_policy, training_compute
from evaluation.provenance import head_commit
from evaluation.tasks.page import config_changes
from swimmer_env.benchmark import score
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.benchmark.references import REFERENCES_VERSION


def run_files(run: str) -> tuple[Path, dict[str, float]]:
    """A variant's run directory and its training compute: a run directory's (train_time.txt), or for a
    checkpoint (``RUN/checkpoints/model_N_steps.zip``, a point on the run's learning curve) its run's
    directory and its own step count (no wall clock: train_time.txt times the whole run)."""
    checkpoint = checkpoint_at(Path(run))
    if checkpoint is None:
        return Path(run), training_compute(run)
    return checkpoint[0], {"timesteps": float(model_timesteps(Path(run)))}


def scored(run_spec: str, env_id: str) -> dict[str, Any]:
    run = load_policy(run_spec)
    out = {}
    for start in benchmark_id(env_id).task_class.starts:
        report = score(run, env_id, start=start, name=run_spec)
        out[start] = {"normalized_mean": float(np.mean(report.normalized_scores)), "iqm": float(report.iqm),
                      "share_at_bounds": float(report.measures[0]["share_at_bounds"]),
                      "beats_best_known": int(report.beats_best_known)}  # fmt: skip
        if "success_rate" in report.measures[0]:
            out[start]["success_rate"] = float(report.measures[0]["success_rate"])
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--env", required=True, help="the task id")
    parser.add_argument("--json", type=Path, required=True, help="the record to write")
    parser.add_argument("--append", action="store_true",
                        help="keep the record's variants (their reference stays the first) and add these")  # fmt: skip
    parser.add_argument("runs", nargs="+", metavar="LABEL=RUN", help="the first is the reference")
    args = parser.parse_args()
    pairs = [item.split("=", 1) for item in args.runs]
    if any(len(p) != 2 for p in pairs):
        parser.error("each run is LABEL=RUN_DIR or LABEL=RUN_DIR/checkpoints/model_N_steps.zip")
    kept = json.loads(args.json.read_text()) if args.append else {"variants": []}
    if args.append and kept["env_id"] != args.env:
        parser.error(f"--append: {args.json} is a record of {kept['env_id']}, not of {args.env}")
    if args.append and kept["references_version"] != REFERENCES_VERSION:
        parser.error(f"--append: {args.json} was scored on references v{kept['references_version']}, these would be "
                     f"on v{REFERENCES_VERSION}")  # fmt: skip
    reference_config = kept.get("reference_config")
    if reference_config is None:
        reference_dir, _ = run_files(kept["variants"][0]["run"] if kept["variants"] else pairs[0][1])
        if not (reference_dir / "config.yaml").is_file():
            parser.error(f"--append: the record's reference run {reference_dir} is gone and the record holds no "
                         "reference_config")  # fmt: skip
        reference_config = yaml.safe_load((reference_dir / "config.yaml").read_text())
    variants = kept["variants"]
    for label, run in pairs:
        run_dir, training = run_files(run)
        config = yaml.safe_load((run_dir / "config.yaml").read_text())
        variants.append({"label": label, "run": run, "changes": config_changes(config, reference_config),
                         "starts": scored(run, args.env), "training": training})  # fmt: skip
        print(label, json.dumps(variants[-1]["starts"]))
    command = "python scripts/score_variants.py " + " ".join(f'"{a}"' if " " in a else a for a in sys.argv[1:])
    record = {"command": f"{kept['command']}; then {command}" if args.append else command,
              "commit": head_commit(), "env_id": args.env, "references_version": REFERENCES_VERSION,
              "reference_config": reference_config, "variants": variants}  # fmt: skip
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
