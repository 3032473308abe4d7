"""``evaluate.py references``: measure the benchmark's references (``evaluation.references.compute``) and write
them as a references file with its best-known actions: into ``--out`` (default runs/references), or with
``--write`` into the package (``swimmer_env/benchmark/data``) as the references version this package reads.
Every best known is replayed before it is written and must give its number again."""

from __future__ import annotations

import argparse
import datetime
import json
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.provenance import head_commit
from evaluation.references.compute import (
    QUICK,
    Candidate,
    baselines,
    best_of,
    learned,
    mppi,
    previous,
    refined,
    replayed,
    search,
    tune_mppi,
)
from swimmer_env import env_ids
from swimmer_env.benchmark import EVALUATION_SEEDS, TUNING_SEEDS
from swimmer_env.benchmark.protocol import BenchmarkId, benchmark_id
from swimmer_env.benchmark.references import DATA, REFERENCES_VERSION
from swimmer_env.tasks import get_task


def benchmark_ids() -> list[str]:
    """Every task id the benchmark scores (a task with baselines), in the registry's order."""
    return [i for i, (_, task) in env_ids().items() if get_task(task).baselines]


def _summary(candidate: Candidate) -> dict[str, Any]:
    return {"kind": candidate.kind, "parameters": candidate.parameters,
            "episode_scores": [float(v) for v in candidate.scores]}  # fmt: skip


def measure(bench: BenchmarkId, start: str, trained: Path, quick: bool) -> tuple[dict[str, Any], np.ndarray]:
    """One (task id, start): its references file entry and its best-known actions (episodes, steps)."""
    task = bench.task_class
    found = baselines(bench, start)
    tuning = None if quick else tune_mppi(bench, start)
    options = QUICK["mppi"] if quick else {"horizon": task.planning_horizon, **tuning["options"]}
    found += [mppi(bench, start, options), search(bench, start, quick), *previous(bench, start),
              *learned(bench, start, trained)]  # fmt: skip
    scores, actions, sources = best_of(found, task.higher_is_better)
    better = refined(bench, start, actions, quick)
    if better is not None:
        found.append(better)
        scores, actions, sources = best_of(found, task.higher_is_better)
    check = replayed(actions, bench, start, "check", "check")  # the witness gives its number again
    if not np.array_equal(check.scores, scores):
        raise RuntimeError(f"{bench.env_id}: a best-known sequence does not replay to its score")
    zero = next(c for c in found if c.name == task.baselines[0])
    entry = {
        "env_id": bench.env_id, "start": start, "task": bench.task, "model": bench.model,
        "task_revision": task.revision, "score_name": task.score_name, "higher_is_better": task.higher_is_better,
        "zero": {"policy": zero.name, "statement": "the best fixed-amplitude cosine at omega_n (no feedback), its "
                 "amplitude chosen on the tuning episodes", "parameters": zero.parameters,
                 "episode_scores": [float(v) for v in zero.scores]},
        "best_known": {"episode_scores": [float(v) for v in scores], "sources": sources,
                       "method": "per episode the best of the candidates below (their actions replayed), the "
                       "sprint's refined by the cross-entropy optimizer warm-started from the best of the others",
                       "mppi_tuning": tuning},
        "candidates": {c.name: _summary(c) for c in found},
    }  # fmt: skip
    return entry, actions


def updated(bench: BenchmarkId, start: str, trained: Path, entry: dict[str, Any]) -> tuple[dict[str, Any], np.ndarray]:
    """An entry of the file brought up to date without re-running its searches: per episode the best of its
    last best known (the previous version's actions, replayed), MPPI at its recorded options and every committed
    run; its 0 and its other candidates as recorded."""
    task = bench.task_class
    found = [*previous(bench, start), mppi(bench, start, entry["candidates"]["mppi"]["parameters"]),
             *learned(bench, start, trained)]  # fmt: skip
    scores, actions, sources = best_of(found, task.higher_is_better)
    check = replayed(actions, bench, start, "check", "check")
    if not np.array_equal(check.scores, scores):
        raise RuntimeError(f"{bench.env_id}: a best-known sequence does not replay to its score")
    best = {**entry["best_known"], "episode_scores": [float(v) for v in scores], "sources": sources,
            "updated": "the best of the last version's best known, MPPI now and the committed runs now; the "
                       "searches not re-run"}  # fmt: skip
    return {
        **entry,
        "best_known": best,
        "candidates": {**entry["candidates"], **{c.name: _summary(c) for c in found}},
    }, actions


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--trained", type=Path, default=Path("trained/tasks"),
                        help="folder of committed runs, <model>_<task>_<algo>/seed*/ (their episodes are candidates)")  # fmt: skip
    parser.add_argument("--out", type=Path, default=Path("runs/references"),
                        help="folder to write references-v<N>.json and its actions into (default runs/references)")  # fmt: skip
    parser.add_argument("--write", action="store_true", help="write into the package (swimmer_env/benchmark/data)")
    parser.add_argument("--env", action="append", choices=[*benchmark_ids(), "none"], default=None,
                        help="one task id (repeatable; default every one); the file's other entries are kept")  # fmt: skip
    parser.add_argument("--start", action="append", default=None,
                        help="with --env: only this start (repeatable; default every start the task has)")  # fmt: skip
    parser.add_argument("--merge", action="append", type=Path, default=[], metavar="DIR",
                        help="take the entries of references this command wrote into DIR (repeatable; builds run "
                        "side by side, one task id each); --env none measures nothing more")  # fmt: skip
    parser.add_argument("--quick", action="store_true", help="tiny searches, for tests")
    parser.add_argument("--update", action="store_true",
                        help="with --env: bring the file's entries up to date (the last best known, MPPI now, the "
                        "committed runs now) without re-running the searches")  # fmt: skip


def _existing(out: Path, version: int = REFERENCES_VERSION) -> tuple[dict[str, Any] | None, dict[str, np.ndarray]]:
    file = out / f"references-v{version}.json"
    if not file.is_file():
        return None, {}
    with np.load(out / f"best-known-actions-v{version}.npz") as npz:
        return json.loads(file.read_text()), {k: npz[k] for k in npz.files}


def _starting_point(out: Path, update: bool) -> tuple[dict[str, Any] | None, dict[str, np.ndarray]]:
    """The file this version's entries start from: its own where it exists; for ``--update`` of a version not
    yet written, the previous version's (a new version is the last one with some entries brought up to date)."""
    old, arrays = _existing(out)
    if old is None and update and REFERENCES_VERSION > 1:
        old, arrays = _existing(out, REFERENCES_VERSION - 1)
        if old is None:
            raise FileNotFoundError(f"--update: neither version {REFERENCES_VERSION} nor {REFERENCES_VERSION - 1} "
                                    f"of the references in {out}")  # fmt: skip
        old = {**old, "made": {**old["made"], "references_version": old["references_version"]}}
    return old, arrays


def run(args: argparse.Namespace) -> int:
    if not args.trained.is_dir():
        raise FileNotFoundError(f"--trained {args.trained}: no such folder")
    out = DATA if args.write else args.out
    commit = head_commit()
    old, arrays = _starting_point(out, args.update)
    entries = {(e["env_id"], e["start"]): e for e in (old or {}).get("entries", [])}
    made = [] if old is None else [old["made"]]
    for folder in args.merge:
        other, other_arrays = _existing(folder)
        if other is None:
            raise FileNotFoundError(f"--merge {folder}: no references-v{REFERENCES_VERSION}.json there")
        entries.update({(e["env_id"], e["start"]): e for e in other["entries"]})
        arrays.update(other_arrays)
        made.append(other["made"])
    chosen = [] if args.merge and args.env == ["none"] else (args.env or benchmark_ids())
    for env_id in chosen:
        bench = benchmark_id(env_id)
        for start in (s for s in bench.task_class.starts if args.start is None or s in args.start):
            if args.update:
                if (env_id, start) not in entries:
                    raise KeyError(f"--update {env_id} from {start}: the file has no entry to update")
                entry, actions = updated(bench, start, args.trained, entries[(env_id, start)])
            else:
                entry, actions = measure(bench, start, args.trained, args.quick)
            entry["measured_at"] = commit
            entries[(env_id, start)] = entry
            arrays[f"{env_id}|{start}"] = actions.astype(np.float32)
            print(f"{env_id} from {start}: best known {np.mean(entry['best_known']['episode_scores']):.4g} "
                  f"(sources {sorted(set(entry['best_known']['sources']))})")  # fmt: skip
    data = {
        "references_version": REFERENCES_VERSION,
        "made": {
            "command": args.command_line,
            "commit": commit,
            "date": datetime.date.today().isoformat(),
            **({"from": made} if made else {}),
        },
        "protocol": {"evaluation_seeds": list(EVALUATION_SEEDS), "tuning_seeds": list(TUNING_SEEDS)},
        "entries": [entries[k] for k in sorted(entries)],
    }
    out.mkdir(parents=True, exist_ok=True)
    (out / f"references-v{REFERENCES_VERSION}.json").write_text(json.dumps(data, indent=1) + "\n")
    np.savez_compressed(out / f"best-known-actions-v{REFERENCES_VERSION}.npz", **arrays)
    print(f"wrote {out}/references-v{REFERENCES_VERSION}.json")
    return 0
