"""docs/time_to_solve.md from what ``benchmarks/time_to_solve.py`` measured: the table, the targets of
the fast configs as computed claims (``evaluation.pages``) and the profile.

    python evaluate.py pages time_to_solve   (from docs/time_to_solve/: time_to_solve.json and the compare records)
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from agents.gaits import GAITS
from agents.optima import best_direct_speed
from evaluation.pages import Claim, above, below, targets_table
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle

# the targets of the fast configs: (config, its slow counterpart, the least ratio of medians)
RATIO_TARGETS = (
    ("configs/ppo_speed_fast.yaml", "configs/ppo_speed.yaml", 10.0),
    ("configs/sac_speed_fast.yaml", "configs/sac_speed.yaml", 3.0),
)
EVERY_SEED_WITHIN_S = {"configs/ppo_speed_fast.yaml": 60.0}
# the whole process's median time, at most this multiple of a process that only imports torch (same run)
TORCH_IMPORT_MULTIPLES = {"configs/ppo_speed_fast.yaml": 2.0}


def compare_claims(compare: dict[str, Any], optimum: float, fraction: float) -> list[Claim]:
    """The benchmark's targets for the agents the fast configs produced (``evaluate.py compare`` of them),
    judged as every project target is, on the worst seed: faster than bang-bang, and at least ``fraction``
    of the direct optimum; the mean over seeds is in the note."""
    policies = {p["name"]: p for p in compare["policies"]}
    bang_bang = policies[GAITS["bangbang"].label]["mean_speed"]
    claims = []
    for p in compare["policies"]:
        if p["kind"] != "learned":
            continue
        worst = min(p["mean_speed_per_seed"])
        note = f"mean over seeds: {p['mean_speed'] / bang_bang:.4f} of bang-bang, {p['mean_speed'] / optimum:.4f} of the optimum"
        claims.append(
            above(
                f"{p['name']}_vs_bang_bang",
                f"{p['name']}: worst seed's speed / bang-bang",
                "> 1",
                worst / bang_bang,
                1.0,
                note=note,
            )
        )
        claims.append(
            above(
                f"{p['name']}_vs_optimum",
                f"{p['name']}: worst seed's speed / best direct speed ({optimum:.5g})",
                f">= {fraction:g}",
                worst / optimum,
                fraction - 1e-12,
                note=note,
            )
        )
    return claims


def _by_config(report: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {c["config"]: c for c in report["configs"]}


def _ratio_note(fast: dict[str, Any], slow: dict[str, Any]) -> str:
    training = slow["median_training_s"] / fast["median_training_s"]
    rest = fast["median_s"] - fast["median_training_s"]
    note = (
        f"training alone: {training:.1f} x; outside training (process start, set-up, saving) the fast run "
        f"spends {rest:.1f} of its {fast['median_s']:.1f} s"
    )
    if not (fast["all_reached"] and slow["all_reached"]):
        note += "; a seed did not reach the target: the ratio is a bound"
    return note


def time_to_solve_claims(report: dict[str, Any]) -> list[Claim]:
    """The targets that this run measured (a config not in the run has no claim)."""
    configs, claims = _by_config(report), []
    for fast_name, slow_name, least in RATIO_TARGETS:
        if fast_name not in configs or slow_name not in configs:
            continue
        fast, slow = configs[fast_name], configs[slow_name]
        claims.append(
            above(
                f"{Path(fast_name).stem}_ratio",
                f"median time to {report['stop_at']:g} x the optimum, {slow_name} / {fast_name} (whole process)",
                f">= {least:g}",
                slow["median_s"] / fast["median_s"],
                least - 1e-12,
                note=_ratio_note(fast, slow),
            )
        )
    for name, limit in EVERY_SEED_WITHIN_S.items():
        if name in configs:
            worst = max(r["process_s"] if r["reached"] else float("inf") for r in configs[name]["runs"])
            claims.append(
                below(
                    f"{Path(name).stem}_every_seed",
                    f"every seed of {name} reaches the target within {limit:g} s (whole process)",
                    f"<= {limit:g} s",
                    worst,
                    limit + 1e-12,
                    "s",
                )
            )
    for name, most in TORCH_IMPORT_MULTIPLES.items():
        if name in configs and report.get("torch_import_s"):
            claims.append(
                below(
                    f"{Path(name).stem}_torch_multiple",
                    f"median time of {name} to the target / a process that only imports torch (whole processes)",
                    f"<= {most:g}",
                    configs[name]["median_s"] / report["torch_import_s"],
                    most + 1e-12,
                    note=f"import torch: {report['torch_import_s']:.2f} s (fastest of 3)",
                )
            )
    return claims


def _results_table(report: dict[str, Any]) -> list[str]:
    reference = report["configs"][0]
    lines = [
        "| config | seeds | all reached | median [s] | min [s] | max [s] | median training [s] | median steps "
        f"| steps/s | {reference['config']} / this |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in report["configs"]:
        lines.append(
            f"| {c['config']} | {', '.join(map(str, c['seeds']))} | {c['all_reached']} | {c['median_s']:.1f} | "
            f"{c['min_s']:.1f} | {c['max_s']:.1f} | {c['median_training_s']:.1f} | {c['median_timesteps']:.0f} | "
            f"{c['median_steps_per_s']:.0f} | {reference['median_s'] / c['median_s']:.1f} |"
        )
    return lines


def _runs_table(report: dict[str, Any]) -> list[str]:
    lines = [
        "| config | seed | reached | process [s] | training [s] | steps | fraction of the optimum at the end |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in report["configs"]:
        for r in c["runs"]:
            lines.append(
                f"| {c['config']} | {r['seed']} | {r['reached']} | {r['process_s']:.1f} | {r['training_s']:.1f} | "
                f"{r['timesteps']} | {r['fraction_of_optimum']:.4f} |"
            )
    return lines


def _profile_lines(profile: dict[str, Any]) -> list[str]:
    total = profile["total_s"]
    lines = [
        f"### {profile['config']}, seed {profile['seed']} ({total:.1f} s under cProfile)",
        "",
        "| where | seconds | share of the process |",
        "|---|---|---|",
    ]
    for name, seconds in profile["buckets_s"].items():
        lines.append(f"| {name} | {seconds:.2f} | {100 * seconds / total:.0f} % |")
    return [*lines, ""]


def write_markdown(
    report: dict[str, Any], path: Path, compare: dict[str, Any] | None = None, efficiency: dict[str, Any] | None = None
) -> None:
    lines = [
        "# Time to solve",
        "",
        "Generated by `python benchmarks/time_to_solve.py` (the command is in the JSON beside this file); the",
        "whole-process wall time of `train.py --stop-at F` from start to saved model, numba cache warm, on this",
        "project's 2-core machine. A run stops at the first check (every `eval.stop_every` steps, one batched",
        "rollout of the deterministic policy on 4 swimmers) whose steady mean speed is at least F times the best",
        "direct speed committed for the vehicle. Ratios are of medians measured in the same run.",
        "",
        f"Target: {report['stop_at']:g} x the direct optimum. First-run numba compile (fresh cache, reported "
        f"apart): {report['numba_compile_s']:.1f} s."
        + (
            f" A process that only imports torch, torch._dynamo (imported at the first optimizer step), SB3 and"
            f" the env takes {report['import_floor_s']:.1f} s: a floor under every run."
            if "import_floor_s" in report
            else ""
        ),
        "",
        *_results_table(report),
        "",
        "## Every run",
        "",
        *_runs_table(report),
        "",
        "## Targets",
        "",
        targets_table(time_to_solve_claims(report)),
        "",
        *_compare_lines(report, compare),
        *efficiency_lines(efficiency),
        "## Where the time goes",
        "",
        "Buckets overlap where one holds another (collect_rollouts holds the environment, the acting forward",
        "passes and the stop checks); cProfile's overhead inflates Python-heavy parts.",
        "",
    ]
    for profile in report.get("profiles", []):
        lines += _profile_lines(profile)
    path.write_text("\n".join(lines).rstrip() + "\n")


def efficiency_lines(compare: dict[str, Any] | None) -> list[str]:
    """The efficiency counterparts (``evaluate.py compare`` of configs/ppo_efficiency.yaml's runs and the
    fast config's): each group's mean speed and cost of transport, and whether it swims at all."""
    if compare is None:
        return []
    lines = [
        "## The efficiency counterparts",
        "",
        "`configs/ppo_efficiency_fast.yaml` takes the fast speed config's hyperparameters unchanged (no study",
        "tuned it). `python evaluate.py compare trained/ppo_efficiency/seed* trained/ppo_efficiency_fast/seed*`",
        "([time_to_solve/compare_efficiency/compare.md](time_to_solve/compare_efficiency/compare.md)):",
        "",
        "| policy | seeds | mean u | COT | swims (mean u > 1e-3) |",
        "|---|---|---|---|---|",
    ]
    for p in compare["policies"]:
        if p["kind"] == "learned":
            cot = p["cost_of_transport"]
            cot_text = f"{cot:.4g}" if cot == cot else "-"
            lines.append(
                f"| {p['name']} | {p['n_models']} | {p['mean_speed']:.4g} | {cot_text} | {p['mean_speed'] > 1e-3} |"
            )
    return [*lines, ""]


def _compare_lines(report: dict[str, Any], compare: dict[str, Any] | None) -> list[str]:
    if compare is None:
        return []
    optimum = best_direct_speed(Vehicle(SwimmerParams())).speed  # the fast configs' vehicle: the default one
    return [
        "## The agents the fast configs produced",
        "",
        "`python evaluate.py compare` of the benchmark's fast runs (committed under `trained/`), against the",
        "benchmark's targets; the whole table is [time_to_solve/compare/compare.md](time_to_solve/compare/compare.md).",
        "",
        targets_table(compare_claims(compare, optimum, report["stop_at"])),
        "",
    ]


def write_page(folder: Path, page: Path) -> None:
    """docs/time_to_solve.md from the committed report and the compare records beside it."""
    records = [folder / name / "compare.json" for name in ("compare", "compare_efficiency")]
    compare, efficiency = (json.loads(p.read_text()) if p.is_file() else None for p in records)
    write_markdown(json.loads((folder / "time_to_solve.json").read_text()), page, compare, efficiency)
