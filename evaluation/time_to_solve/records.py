"""docs/time_to_solve.md from what ``benchmarks/time_to_solve.py`` measured: the table, the targets of
the fast configs as computed claims (``evaluation.claims``) and the profile.

    python evaluate.py pages time_to_solve   (from docs/time_to_solve/: time_to_solve.json and the compare records)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from agents.gaits import GAITS
from evaluation.claims import Claim, above, below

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
