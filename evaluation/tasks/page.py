"""docs/tasks.md and docs/tasks.json: per task and physics model, every policy's score (learned: per seed,
the worst one judged), the targets as claims with computed verdicts, how each policy acts, and plots of a
tracked profile and of station keeping."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from evaluation.claims import Claim, above, below, cell, targets_table
from evaluation.tasks.compute import EVAL_SEEDS, MPPI_SEEDS, MPPI_TUNE_SEEDS, PolicyScore, bound_violations, normalized
from swimmer_env.tasks import TASKS, TaskTarget, get_task

COMPUTE_FRACTION = 1 / 20  # the learned policy's compute per control step, at most this fraction of MPPI's


def plot_file(task: str) -> str:
    return f"tasks_{task}.png"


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
    for target in get_task(task).targets:  # the task's own, from its registry entry
        out.append(_target_claim(target, learned, named, tag, who))
    return out


def _target_claim(target: TaskTarget, learned: PolicyScore, named: dict, tag: str, who: str) -> tuple[Claim, float]:
    if target.kind == "ratio":
        value = learned.worst / named[target.reference].worst
    else:
        value = learned.details[target.reference]
    note = target.note_above_one if value > 1 else ""
    judge, margin = (above, -1e-12) if target.above else (below, 1e-12)
    words = f"{'>=' if target.above else '<='} {target.threshold:g}"
    claim = judge(f"{tag}_{target.key}", f"{who}: {target.statement}", words, value, target.threshold + margin,
                  note=note)  # fmt: skip
    return claim, value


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
        params = {
            k: v
            for k, v in d.items()
            if k in ("amplitude", "kp", "ki", "kd", "samples", "horizon", "temperature", "noise")
        }
        per_seed = ", ".join(cell(s) for s in r.scores) if len(r.scores) > 1 else ""
        if "iqm" in d:
            per_seed += f" (IQM {cell(d['iqm'])})"
        shown = ", ".join(f"{k} {cell(v)}" for k, v in params.items())
        if "seconds_per_step" in d:
            shown += (", " if shown else "") + f"{1e3 * d['seconds_per_step']:.3g} ms per step"
        shown += _training(d.get("training", []))
        acts = f"{cell(d.get('mean_abs_action', float('nan')))} | {cell(d.get('share_at_bounds', float('nan')))}"
        measures = "".join(f"{cell(d.get(name, float('nan')))} | " for name in extra)
        lines.append(
            f"| {r.name} | {r.kind} | {cell(r.worst)} | {cell(norm[r.name])} | {per_seed} | {acts} | {measures}{shown} |"
        )
    return lines


def normalized_records(entry: dict[str, Any], results: list[PolicyScore]) -> list[dict[str, Any]]:
    """Each policy's normalised score for one (model, task, start) (a learned one's worst seed), as
    docs/tasks.json holds them for the findings."""
    norm = normalized(entry["task"], results)
    where = {key: entry[key] for key in ("model", "task", "start")}
    return [{**where, "policy": r.name, "kind": r.kind, "normalized": norm[r.name]} for r in results]


def _training(runs: list[dict[str, float]]) -> str:
    """A learned entry's training compute: its steps and the median wall clock over its seeds."""
    done = [r for r in runs if "wall_clock_s" in r]
    if not done:
        return ""
    steps = np.median([r["timesteps"] for r in done])
    return f"; trained {steps / 1e6:.3g} M steps in {np.median([r['wall_clock_s'] for r in done]):.0f} s (median of {len(done)})"


OUTLIER = 0.5  # a seed this much worse than the median of its siblings (relative to the median) is named


def _outlier_lines(task: str, learned: list[PolicyScore]) -> list[str]:
    """The seeds that score far from their siblings, each with how it acts against them, not hidden."""
    lines = []
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    for r in learned:
        median = float(np.median(r.scores))
        actions = r.details.get("seed_actions", [])
        for k, value in enumerate(r.scores):
            worse = sign * (median - value) / abs(median) if median else 0.0
            if worse <= OUTLIER or len(actions) != len(r.scores):
                continue
            others = [a for j, a in enumerate(actions) if j != k]
            typical = {key: float(np.median([a[key] for a in others])) for key in actions[k]}
            lines.append(
                f"An outlier: {r.name}'s {Path(r.details['runs'][k]).name} scores {cell(value)} against its siblings' "
                f"median {cell(median)}; it acts with mean abs(psi) {cell(actions[k]['mean_abs_action'])} and "
                f"{100 * actions[k]['share_at_bounds']:.0f} % of steps at the bounds, the others "
                f"{cell(typical['mean_abs_action'])} and {100 * typical['share_at_bounds']:.0f} %."
            )
    return [*lines, ""] if lines else []


def _acting_lines(task: str, results: list[PolicyScore]) -> list[str]:
    """How the learned policies act against the first feedback baseline and the bound: the mean |psi| and the
    share of steps at +-psi_max (a learned entry's worst seed)."""
    named = _by_name(results)
    learned = [r for r in results if r.kind == "learned"]
    if not learned:
        return []
    feedback = get_task(task).baselines[1:2]
    others = [named[n] for n in (*feedback, "mppi") if n in named] + [r for r in results if r.kind == "bound"]

    def acts(r: PolicyScore) -> str:
        d = r.details
        return f"{r.name} {cell(d['mean_abs_action'])} and {100 * d['share_at_bounds']:.0f} %"

    return [
        *_outlier_lines(task, learned),
        "How they act (mean abs(psi) / psi_max, and the share of steps at +-psi_max): "
        + "; ".join(acts(r) for r in learned + others)
        + ".",
        "",
    ]


def _bound_lines(task: str, results: list[PolicyScore]) -> list[str]:
    """How the hindsight bound was searched, and what more search gave on its first episodes: in the score's
    own units and on the normalised scale (the span from the trivial reference to the bound)."""
    bound = next((r for r in results if r.name == "hindsight_bound"), None)
    if bound is None:
        return []
    d, check = bound.details, bound.details["check"]
    change = (check["score"] - check["score_with_the_search"]) / abs(check["score_with_the_search"])
    trivial = _by_name(results)[get_task(task).baselines[0]].worst
    sign = 1.0 if get_task(task).higher_is_better else -1.0
    gain = sign * (check["score"] - check["score_with_the_search"]) / abs(bound.worst - trivial)
    return [
        f"The hindsight bound is an estimate: MPPI that knows the whole episode in advance, {d['samples']} "
        f"sampled sequences over a {d['horizon']}-step horizon at every step. With {check['samples']} samples and "
        f"a {check['horizon']}-step horizon on the first {check['episodes']} episodes it scores "
        f"{cell(check['score'])} against {cell(check['score_with_the_search'])} ({100 * change:+.2g} %; "
        f"{gain:+.3f} on the normalised scale, where more search {'helps' if gain > 0 else 'does not help'}).",
        "",
    ]


SWEEPS = Path(__file__).resolve().parents[2] / "docs" / "sweeps"
CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "tasks"
SEARCH_MODEL = "consistent"  # the model each (task, algorithm) search ran on; its values serve both


def _applied(config: dict[str, Any], params: dict[str, Any]) -> bool:
    """Whether a config holds a study's best values (to the 4 digits the configs keep)."""
    for key, value in params.items():
        held: Any = config
        for part in key.split("."):
            held = held.get(part) if isinstance(held, dict) else None
        if not _same(held, value):
            return False
    return True


def _same(held: Any, value: Any) -> bool:
    """Equal, floats to the 4 digits the configs keep."""
    return held == value or (isinstance(value, float) and isinstance(held, float) and f"{held:.4g}" == f"{value:.4g}")


TRAINING_KEYS = ("n_timesteps", "n_envs", "hyperparams", "policy_kwargs", "env")  # what a search can set


def _flat(config: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    flat = {}
    for key, value in config.items():
        name = f"{prefix}{key}"
        flat.update(_flat(value, name + ".") if isinstance(value, dict) else {name: value})
    return flat


def changed_after_search(config: dict[str, Any], best: dict[str, Any]) -> list[str]:
    """The training settings where a config differs from its study's best trial (docs/sweeps/*/best_config.yaml):
    what was set after the search, each as "key: best -> now"."""
    now = _flat({k: config[k] for k in TRAINING_KEYS if k in config})
    then = _flat({k: best[k] for k in TRAINING_KEYS if k in best})
    now.pop("env.id", None)  # the model: one search serves both
    return [
        f"`{key}` {then.get(key)} -> {value}" for key, value in sorted(now.items()) if not _same(value, then.get(key))
    ]


def _run_trials(summary: dict[str, Any]) -> str:
    """The trials a study ran (completed and pruned), and how many it was asked for where it stopped short."""
    states = summary.get("states", {})
    ran = states.get("COMPLETE", 0) + states.get("PRUNED", 0)
    asked = summary.get("trials", ran)
    return f"{ran}" + (f" of {asked} (stopped for time)" if asked > ran else "")


def config_search_lines(algos: tuple[str, ...] = ("ppo", "sac")) -> list[str]:
    """How each (task, algorithm)'s config was chosen, from its study's record (docs/sweeps/) and the config:
    the trials, the config as given (the first trial) against the best, and whether the best was applied."""
    lines = [
        "| task | algorithm | study | trials run | the config as given (trial 0) | best | best applied to |",
        "|---|---|---|---|---|---|---|",
    ]
    after: list[str] = []
    for name, task in TASKS.items():
        for algo in algos if task.baselines else ():
            study = f"{SEARCH_MODEL}_{name}_{algo}-{algo}_task"
            record = SWEEPS / study / "study.json"
            if not record.is_file():
                lines.append(f"| {task.label} | {algo.upper()} | none (not searched) | | | | |")
                continue
            summary = json.loads(record.read_text())
            configs = {
                p.stem.split("_")[0]: yaml.safe_load(p.read_text()) for p in CONFIGS.glob(f"*_{name}_{algo}.yaml")
            }
            holding = sorted(m for m, c in configs.items() if _applied(c, summary.get("best_params", {})))
            applied = f"yes: {', '.join(holding)}" if holding else "no: the config as given kept"
            if summary.get("best_trial") == 0:
                applied = "the config as given is the best"
            states = summary.get("states", {})
            if states.get("COMPLETE", 0) + states.get("PRUNED", 0) <= 1:
                applied = "none: only the config as given ran"
            lines.append(
                f"| {task.label} | {algo.upper()} | [{study}](sweeps/{study}/trials.md) | {_run_trials(summary)} | "
                f"{cell(summary.get('first_trial_value', float('nan')))} | {cell(summary['best_value'])} "
                f"(trial {summary['best_trial']}) | {applied} |"
            )
            best = yaml.safe_load((SWEEPS / study / "best_config.yaml").read_text())
            for model in holding if summary.get("best_trial") != 0 else sorted(configs):
                if changed := changed_after_search(configs[model], best):
                    after.append(f"- {task.label}, {algo.upper()}, {model}: {'; '.join(changed)}")
    notes = ["", "Set after the search (the best trial's values -> the config's; its comments say why):", *after]
    return lines + (notes if after else [])


def _provenance(report: dict[str, Any]) -> str:
    line = f"Measured at commit {report.get('commit', 'unknown')}"
    if "references_commit" not in report:
        return line + "."
    again = sorted(
        {(e["task"], r["details"]["measured_at"]) for e in report["entries"] for r in e["results"]
         if "measured_at" in r.get("details", {})}
    )  # fmt: skip
    later = "".join(f"; the hindsight bound of {TASKS[t].label} searched again at {c}" for t, c in again)
    return (
        line + f"; the baselines, MPPI and the bounds at {report['references_commit']} (reused with `--reuse`){later}."
    )


def _intro_lines(report: dict[str, Any], command: str) -> list[str]:
    """The page's opening: how it was made, the episodes, the normalisation and what MPPI knows."""
    return [
        "# Tasks where feedback matters",
        "",
        f"Generated by `{command}`. Each policy is measured on the same {len(EVAL_SEEDS)} held-out episodes",
        f"(MPPI on {len(MPPI_SEEDS)} of them), each started as `env.reset(seed=s)` for the seeds of",
        "`evaluation/tasks/compute.py`; a learned entry's score is its worst seed. The tasks, their observations",
        "and rewards are in [env.md](env.md) and `swimmer_env/tasks.py`.",
        "",
        _provenance(report),
        "",
        "Every score is also normalised: 0 is the task's trivial reference, the best fixed-amplitude cosine at",
        "omega_n (no feedback; its amplitude tuned on the tuning episodes), 1 is the hindsight bound, an",
        "estimate of the best any controller could do knowing the whole episode in advance (the command",
        "profile, the current): MPPI with that preview, or for the sprint, whose episodes hold nothing to",
        "preview, the best open-loop pulse the batched optimizer finds. The bound's search and a check with",
        "more search are given under each table.",
        "",
        "MPPI (the planner baseline) knows the model and the vehicle's state but not what is to come: under",
        "station keeping it estimates the current as its mean over the last control step and holds that",
        "estimate over its horizon, and it adds a terminal cost for the drift past its horizon",
        "(`StationTask.terminal_reward`). Its horizon, temperature and noise are chosen per task and model by a",
        f"coordinate search on {len(MPPI_TUNE_SEEDS)} tuning episodes (`MPPI_SEARCH` in `evaluation/tasks/compute.py`;",
        "the points tried are in tasks.json); its samples stay at 256.",
        "",
    ]


def write(report: dict[str, Any], docs: Path, command: str) -> list[Claim]:
    all_claims: list[Claim] = []
    targets: list[dict[str, Any]] = []
    scores: list[dict[str, Any]] = []
    sections: list[str] = []
    for entry in report["entries"]:
        results = [PolicyScore(**r) for r in entry["results"]]
        scores += normalized_records(entry, results)
        found = claims(entry["model"], entry["task"], entry["start"], results)
        all_claims += [c for c, _ in found]
        targets += [target_record(entry["model"], c, v) for c, v in found]
        task = TASKS[entry["task"]]
        start = "" if entry["start"] == "rest" else f", from the {entry['start']} start"
        sections += [f"### {task.label}, {entry['model']} model{start}", "", *_table(entry["task"], results), ""]
        sections += _acting_lines(entry["task"], results)
        sections += _bound_lines(entry["task"], results)
    lines = [
        *_intro_lines(report, command),
        "## Targets",
        "",
        targets_table(all_claims) if all_claims else "No learned runs were found, so no target is judged.",
        "",
        "## How the learned configs were chosen",
        "",
        "One Optuna study per (task, algorithm) on the consistent model, its values applied to both models where "
        "they beat the config as given (`bash scripts/sweep_tasks.sh TASK ALGO`, `configs/search/*_task.yaml`): "
        "each trial trains the config's first seed and is scored by its mean return on its evaluation episodes "
        "(seeds 10000 and up, never the held-out episodes below); the first trial is the config as given.",
        "",
        *config_search_lines(),
        "",
        "## Scores",
        "",
        *sections,
        *[f"![{t.plot.caption}]({plot_file(t.name)})\n" for t in TASKS.values() if t.plot is not None and t.baselines],
        *[t.page_note + "\n" for t in TASKS.values() if t.page_note and t.baselines],
    ]
    (docs / "tasks.md").write_text("\n".join(lines) + "\n")
    report = {**report, "targets": targets, "normalized": scores}
    (docs / "tasks.json").write_text(json.dumps(report, indent=2, default=_plain) + "\n")
    return all_claims


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON: {type(value).__name__}")
