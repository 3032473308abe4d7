"""docs/tasks.md and docs/tasks.json: per task and physics model, every policy's score (learned: per seed,
the worst one judged), the targets as claims with computed verdicts, how each policy acts, and plots of a
tracked profile and of a stop."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.claims import Claim, above, below, cell, targets_table
from evaluation.tasks.compute import EVAL_SEEDS, HIGHER_IS_BETTER, MPPI_SEEDS, SCORE_NAMES, PolicyScore
from swimmer_env.tasks import TASKS

COMPUTE_FRACTION = 0.1  # "a small fraction of MPPI's compute per step": at most a tenth of its wall time


def target_record(model: str, claim: Claim, ratio: float) -> dict[str, Any]:
    """A target as docs/tasks.json holds it: the claim (its value formatted) and the measured ratio."""
    return {"model": model, **claim.as_dict(), "ratio": ratio}


def _by_name(results: list[PolicyScore]) -> dict[str, PolicyScore]:
    return {r.name: r for r in results}


def claims(model: str, task: str, start: str, results: list[PolicyScore]) -> list[tuple[Claim, float]]:
    """The targets for one (model, task, start) and each learned algorithm, judged on its worst seed, with
    the measured ratio."""
    found: list[tuple[Claim, float]] = []
    for learned in (r for r in results if r.kind == "learned"):
        found += _claims_of(learned, model, task, start, _by_name(results))
    return found


def _claims_of(learned: PolicyScore, model: str, task: str, start: str, named: dict) -> list[tuple[Claim, float]]:
    algo = learned.name.removeprefix("learned_")
    tag = f"{model}_{task}" + ("" if start == "rest" else f"_{start}") + f"_{algo}"
    who = f"{model}, {algo.upper()}" + ("" if start == "rest" else f", from {start}")
    out: list[tuple[Claim, float]] = []
    if task == "track":
        ratio = learned.worst / named["pi_cosine"].worst
        out.append((below(f"{tag}_vs_pi", f"{who}: learned tracking error / the PI cosine's", "<= 0.7 (30 % below)",
                          ratio, 0.7 + 1e-12), ratio))  # fmt: skip
        planner = named.get("mppi")
        if planner is not None:
            ratio = learned.worst / planner.worst
            out.append((below(f"{tag}_vs_mppi", f"{who}: learned tracking error / MPPI's", "<= 1.1 (within 10 %)",
                              ratio, 1.1 + 1e-12), ratio))  # fmt: skip
            ratio = learned.details["seconds_per_step"] / planner.details["seconds_per_step"]
            out.append((below(f"{tag}_compute", f"{who}: learned compute per step / MPPI's", "a small fraction",
                              ratio, COMPUTE_FRACTION), ratio))  # fmt: skip
    elif task == "sprint":
        bound = named["open_loop_bound"]
        ratio = learned.worst / bound.worst
        note = (
            (
                "the learned policy beats the best sequence the optimizer found, so that sequence is a lower "
                "bound on the open-loop optimum, not the optimum"
            )
            if ratio > 1
            else ""
        )
        out.append((above(f"{tag}_vs_bound", f"{who}: learned distance / the best open-loop pulse", ">= 0.98",
                          ratio, 0.98 - 1e-12, note=note), ratio))  # fmt: skip
    else:
        ratio = learned.worst / named["stop_rule"].worst
        out.append((below(f"{tag}_vs_rule", f"{who}: learned final error / the tuned stop rule's", "< 1",
                          ratio, 1.0 - 1e-12), ratio))  # fmt: skip
    return out


def _table(task: str, results: list[PolicyScore]) -> list[str]:
    better = "higher" if HIGHER_IS_BETTER[task] else "lower"
    lines = [
        f"| policy | kind | {SCORE_NAMES[task]} ({better} is better) | per seed | mean abs(psi) / psi_max | "
        "share of steps at +-psi_max | parameters |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in results:
        d = r.details
        params = {k: v for k, v in d.items() if k in ("kp", "ki", "lead", "amplitude", "samples", "horizon")}
        per_seed = ", ".join(cell(s) for s in r.scores) if len(r.scores) > 1 else ""
        shown = ", ".join(f"{k} {cell(v)}" for k, v in params.items())
        if "seconds_per_step" in d:
            shown += (", " if shown else "") + f"{1e3 * d['seconds_per_step']:.3g} ms per step"
        acts = f"{cell(d.get('mean_abs_action', float('nan')))} | {cell(d.get('share_at_bounds', float('nan')))}"
        lines.append(f"| {r.name} | {r.kind} | {cell(r.worst)} | {per_seed} | {acts} | {shown} |")
    return lines


def write(report: dict[str, Any], docs: Path, command: str) -> list[Claim]:
    all_claims: list[Claim] = []
    targets: list[dict[str, Any]] = []
    sections: list[str] = []
    for entry in report["entries"]:
        results = [PolicyScore(**r) for r in entry["results"]]
        found = claims(entry["model"], entry["task"], entry["start"], results)
        all_claims += [c for c, _ in found]
        targets += [target_record(entry["model"], c, v) for c, v in found]
        task = TASKS[entry["task"]]
        start = "" if entry["start"] == "rest" else f", from the {entry['start']} start"
        sections += [f"### {task.label}, {entry['model']} model{start}", "", *_table(entry["task"], results), ""]
    lines = [
        "# Tasks where feedback matters",
        "",
        f"Generated by `{command}`. Each policy is measured on the same {len(EVAL_SEEDS)} held-out episodes",
        f"(MPPI on {len(MPPI_SEEDS)} of them), each started as `env.reset(seed=s)` for the seeds of",
        "`evaluation/tasks/compute.py`; a learned entry's score is its worst seed. The tasks, their observations",
        "and rewards are in [env.md](env.md) and `swimmer_env/tasks.py`.",
        "",
        "## Targets",
        "",
        targets_table(all_claims) if all_claims else "No learned runs were found, so no target is judged.",
        "",
        "## Scores",
        "",
        *sections,
        "![a tracked speed profile](tasks_track.png)",
        "",
        "![a stop at a mark](tasks_stop.png)",
        "",
        "What the stop task measures: the vehicle has no brake but drag and, while it inflates, the added-mass",
        "force (and in the consistent model the refill water's momentum); a stroke that brakes must be followed",
        "by one that jets, and quadratic drag slows a coasting body only as 1 / t, so no policy",
        "here comes to rest in the horizon. The plot shows the tuned rule's way through: swim gently and pass",
        "the mark close to the horizon's end, which the final error rewards. A task that asks for rest needs a",
        "speed criterion at the end or a longer horizon; it is left as it is, measured as it is.",
    ]
    (docs / "tasks.md").write_text("\n".join(lines) + "\n")
    report = {**report, "targets": targets}
    (docs / "tasks.json").write_text(json.dumps(report, indent=2, default=_plain) + "\n")
    return all_claims


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON: {type(value).__name__}")
