"""``evaluate.py score POLICY... --env ID``: score a policy with ``swimmer_env.benchmark.score`` (the function
the pages and the leaderboard use), print its table and write its report. POLICY is ``module:function``, a
run directory, a model.zip or a checkpoint's ``RUN/checkpoints/model_N_steps.zip``; several POLICY arguments
are one policy's runs (e.g. its training seeds)."""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from agents.runs import load_policy
from swimmer_env.benchmark import ENGINES, score


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "policy", nargs="+", help="module:function, a run directory, a model.zip or a checkpoint's zip (several: runs)"
    )
    parser.add_argument("--env", required=True, help="a task id, e.g. SizeChangingSwimmerStation-v1")
    parser.add_argument("--start", help="another start its references hold (the sprint's 'rest'); default the id's")
    parser.add_argument("--engine", choices=ENGINES, default="batched", help="how the episodes run (same numbers)")
    parser.add_argument("--name", help="the policy's name in the report (default: from the first POLICY)")
    parser.add_argument("--out", type=Path, help="the report's JSON file (default runs/scores/<name>-<env>.json)")


def _name(spec: str) -> str:
    """A file-safe name from a policy's words: the run folder's parent and its name, or the function's."""
    path = Path(spec)
    words = [path.parent.name, path.name] if path.exists() else [spec.replace(":", "-")]
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", "-".join(w for w in words if w)).strip("-")


def run(args: argparse.Namespace) -> int:
    policies = [load_policy(spec) for spec in args.policy]
    name = args.name or _name(args.policy[0])
    report = score(policies, args.env, name=name, start=args.start, engine=args.engine, labels=args.policy)
    print(report.table())
    out = args.out or Path("runs/scores") / f"{name}-{report.env_id}.json"
    report.write(out)
    print(f"wrote {out}", file=sys.stderr)
    return 0
