"""docs/tasks.md and docs/tasks.json: per task and physics model, every policy's score (learned: per seed,
the worst one judged), the targets as claims with computed verdicts, how each policy acts, and plots of a
tracked profile and of station keeping."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.claims import Claim, above, below, cell, targets_table
from evaluation.tasks.compute import EVAL_SEEDS, MPPI_SEEDS, PolicyScore, bound_violations, normalized
from swimmer_env.tasks import TASKS, StationTask, get_task

COMPUTE_FRACTION = 1 / 20  # the learned policy's compute per control step, at most this fraction of MPPI's


def target_record(model: str, claim: Claim, ratio: float) -> dict[str, Any]:
    """A target as docs/tasks.json holds it: the claim (its value formatted) and the measured ratio."""
    return {"model": model, **claim.as_dict(), "ratio": ratio}


def _by_name(results: list[PolicyScore]) -> dict[str, PolicyScore]:
    return {r.name: r for r in results}


def claims(model: str, task: str, start: str, results: list[PolicyScore]) -> list[tuple[Claim, float]]:
    """The targets for one (model, task, start) and each learned algorithm, judged on its worst seed, with
    the measured ratio."""
    tag = f"{model}_{task}" + ("" if start == "rest" else f"_{start}")
    who = f"{model}, {get_task(task).label}" + ("" if start == "rest" else f", from {start}")
    count = bound_violations(task, results)
    claim = below(f"{tag}_bound", f"{who}: episodes where a policy beats the bound estimate", "0 (a bound)", count, 1.0)
    found: list[tuple[Claim, float]] = [(claim, count)]
    for learned in (r for r in results if r.kind == "learned"):
        found += _claims_of(learned, model, task, start, _by_name(results))
    return found


def _claims_of(learned: PolicyScore, model: str, task: str, start: str, named: dict) -> list[tuple[Claim, float]]:
    algo = learned.name.removeprefix("learned_")
    tag = f"{model}_{task}" + ("" if start == "rest" else f"_{start}") + f"_{algo}"
    who = f"{model}, {algo.upper()}" + ("" if start == "rest" else f", from {start}")
    out: list[tuple[Claim, float]] = []
    planner = named.get("mppi")
    if planner is not None:  # every task: the normalised score against MPPI's, at a twentieth of its compute
        norm = normalized(task, list(named.values()))
        margin = norm[learned.name] - norm["mppi"]
        out.append((above(f"{tag}_vs_mppi", f"{who}: learned normalised score - MPPI's", ">= 0", margin, 0.0),
                    margin))  # fmt: skip
        ratio = learned.details["seconds_per_step"] / planner.details["seconds_per_step"]
        out.append((below(f"{tag}_compute", f"{who}: learned compute per step / MPPI's", "<= 1/20", ratio,
                          COMPUTE_FRACTION + 1e-12), ratio))  # fmt: skip
    if task == "track":
        ratio = learned.worst / named["pi_cosine"].worst
        out.append((below(f"{tag}_vs_pi", f"{who}: learned tracking error / the PI cosine's", "<= 0.7 (30 % below)",
                          ratio, 0.7 + 1e-12), ratio))  # fmt: skip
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
    elif task == "station":
        ratio = learned.worst / named["station_pi"].worst
        out.append((below(f"{tag}_vs_pi", f"{who}: learned position error after arrival / the PI cosine's",
                          "<= 0.5", ratio, 0.5 + 1e-12), ratio))  # fmt: skip
        success = learned.details["success_rate"]
        out.append((above(f"{tag}_success", f"{who}: learned success rate (worst seed)", ">= 0.9", success,
                          0.9 - 1e-12), success))  # fmt: skip
    return out


def _table(task: str, results: list[PolicyScore]) -> list[str]:
    entry = get_task(task)
    better = "higher" if entry.higher_is_better else "lower"
    extra = entry.score_detail_names
    norm = normalized(task, results)
    lines = [
        f"| policy | kind | {entry.score_name} ({better} is better) | normalised (0: fixed cosine, 1: bound) | "
        "per seed | mean abs(psi) / psi_max | share of steps at +-psi_max | "
        + "".join(f"{name.replace('_', ' ')} | " for name in extra)
        + "parameters |",
        "|---|---|---|---|---|---|---|" + "---|" * len(extra) + "---|",
    ]
    for r in results:
        d = r.details
        params = {k: v for k, v in d.items() if k in ("amplitude", "kp", "ki", "kd", "samples", "horizon")}
        per_seed = ", ".join(cell(s) for s in r.scores) if len(r.scores) > 1 else ""
        shown = ", ".join(f"{k} {cell(v)}" for k, v in params.items())
        if "seconds_per_step" in d:
            shown += (", " if shown else "") + f"{1e3 * d['seconds_per_step']:.3g} ms per step"
        acts = f"{cell(d.get('mean_abs_action', float('nan')))} | {cell(d.get('share_at_bounds', float('nan')))}"
        measures = "".join(f"{cell(d.get(name, float('nan')))} | " for name in extra)
        lines.append(
            f"| {r.name} | {r.kind} | {cell(r.worst)} | {cell(norm[r.name])} | {per_seed} | {acts} | {measures}{shown} |"
        )
    return lines


def _bound_lines(results: list[PolicyScore]) -> list[str]:
    """How the hindsight bound was searched, and what more search gave on its first episodes."""
    bound = next((r for r in results if r.name == "hindsight_bound"), None)
    if bound is None:
        return []
    d, check = bound.details, bound.details["check"]
    change = (check["score"] - check["score_with_the_search"]) / abs(check["score_with_the_search"])
    return [
        f"The hindsight bound is an estimate: MPPI that knows the whole episode in advance, {d['samples']} "
        f"sampled sequences over a {d['horizon']}-step horizon at every step. With {check['samples']} samples and "
        f"a {check['horizon']}-step horizon on the first {check['episodes']} episodes it scores "
        f"{cell(check['score'])} against {cell(check['score_with_the_search'])} ({100 * change:+.2g} %).",
        "",
    ]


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
        sections += _bound_lines(results)
    lines = [
        "# Tasks where feedback matters",
        "",
        f"Generated by `{command}`. Each policy is measured on the same {len(EVAL_SEEDS)} held-out episodes",
        f"(MPPI on {len(MPPI_SEEDS)} of them), each started as `env.reset(seed=s)` for the seeds of",
        "`evaluation/tasks/compute.py`; a learned entry's score is its worst seed. The tasks, their observations",
        "and rewards are in [env.md](env.md) and `swimmer_env/tasks.py`.",
        "",
        "Every score is also normalised: 0 is the task's trivial reference, the best fixed-amplitude cosine at",
        "omega_n (no feedback; its amplitude tuned on the tuning episodes), 1 is the hindsight bound, an",
        "estimate of the best any controller could do knowing the whole episode in advance (the command",
        "profile, the current): MPPI with that preview, or for the sprint, whose episodes hold nothing to",
        "preview, the best open-loop pulse the batched optimizer finds. The bound's search and a check with",
        "more search are given under each table.",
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
        "![station keeping against a current](tasks_station.png)",
        "",
        "Station keeping replaced the stop at a mark: in still water the vehicle has no brake but drag, and",
        "quadratic drag slows a coast only as 1 / t, so no policy could come to rest there. Against a current",
        "the current is the brake. The vehicle observes its position error against the mark, not the",
        f"current; the band is +-{StationTask.BAND:g} L (it holds the position ripple of the cosine holding the",
        "strongest current with the ripple's own size to spare on either side), success means inside it at every "
        "step of the last "
        f"{StationTask.SUCCESS_PERIODS:g} periods.",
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
