"""``evaluate.py consistent``: docs/consistent.md, the learned and resonant gaits under the energy-
consistent model, assembled from what ``compare``, ``optimize`` and ``pareto`` wrote (under
``docs/consistent/``) beside the printed model's results. Every target is a claim record with a
computed verdict (``evaluation.claims``)."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path
from typing import Any

from evaluation.claims import Claim, above, below, largest_at
from evaluation.findings.records import SPEED_OVER_COSINE
from evaluation.pareto.compute import family_label

MIN_SPEED_FRACTION = 0.5  # efficiency agents must keep at least half the cosine's speed
DIRECT_FRACTION = 0.98  # the best learned speed agent against the best direct speed


def _load(path: Path) -> Any:
    return json.loads(path.read_text())


# the reproduction judges the paper's continuous cosine from the inflated start; the env's held cosine from rest
# on the pareto's grid, by the same rule (largest within half the grid step), is another run of the same claim
CADENCE_NOTE = "the env's held cosine from rest, on the pareto's grid"


def _reproduction_claim(root: Path, claim_id: str) -> dict[str, Any]:
    """The consistent model's claim ``claim_id`` as the reproduction judged it (docs/reproduction/)."""
    record = _load(root.parent / "reproduction" / "reproduction.json")
    return next(c for c in record["models"]["consistent"]["claims"] if c["id"] == claim_id)


def _cosine_questions(pareto: dict[str, Any], root: Path) -> list[Claim]:
    """Full-amplitude cosines: is omega_n the fastest (the reproduction's verdict: one verdict per claim, the
    held cosine's own peak in the note), is it the cheapest per distance?"""
    full = [r for r in pareto["families"]["cosine"] if r["amplitude"] == 1.0]
    ratios = [r["frequency_ratio"] for r in full]
    half_step = 0.5 * min(b - a for a, b in itertools.pairwise(sorted(ratios)))
    cost = [-r["cost_of_transport"] if _finite(r["cost_of_transport"]) else math.nan for r in full]
    held = largest_at("cosine_fastest_held", "", "", ratios, [r["mean_speed"] for r in full], 1.0, half_step,
                      "omega/omega_n")  # fmt: skip
    judged = _reproduction_claim(root, "fastest")
    return [
        Claim(
            "fastest",
            "fastest cosine at omega_n",
            "the paper: fastest at omega_n",
            judged["comparison"] + " (the reproduction's)",
            judged["value"],
            judged["verdict"],
            f"the reproduction's verdict (docs/reproduction/reproduction.md); {CADENCE_NOTE}: {held.value}",
        ),
        largest_at(
            "cosine_cheapest",
            "cheapest cosine per distance (lowest COT, shown negated) at omega_n",
            "the paper: most efficient at omega_n",
            ratios,
            cost,
            1.0,
            half_step,
            "omega/omega_n",
        ),
    ]


def _finite(value: Any) -> bool:
    return isinstance(value, (int, float)) and math.isfinite(value)


def _groups(compare: dict[str, Any]) -> tuple[dict[str, Any], list[dict], list[dict]]:
    policies = compare["policies"]
    cosine = next(p for p in policies if p["name"] == "cosine at omega_n")
    learned = [p for p in policies if p["kind"] == "learned"]
    return cosine, [p for p in learned if p["reward"] == "speed"], [p for p in learned if p["reward"] == "efficiency"]


def _speed_targets(compare: dict[str, Any], best_direct: float) -> list[Claim]:
    cosine, speed, _ = _groups(compare)
    claims = [
        above(
            f"{p['name']}_faster_than_cosine",
            f"{p['name']}: slowest seed / cosine at omega_n",
            f">= {SPEED_OVER_COSINE:g} (the benchmark's target, as docs/findings.md judges it)",
            min(p["mean_speed_per_seed"]) / cosine["mean_speed"],
            SPEED_OVER_COSINE - 1e-12,
        )
        for p in speed
    ]
    best = max(speed, key=lambda p: p["mean_speed"])
    claims.append(
        above(
            "learned_over_direct",
            f"best learned speed ({best['name']}) / best direct speed",
            f">= {DIRECT_FRACTION}",
            best["mean_speed"] / best_direct,
            DIRECT_FRACTION - 1e-12,
        )
    )
    return claims


def _efficiency_targets(compare: dict[str, Any]) -> list[Claim]:
    cosine, speed, efficiency = _groups(compare)
    costs = [p["cost_of_transport"] for p in speed if _finite(p["cost_of_transport"])]
    cheapest_speed_agent = min(costs) if costs else math.nan  # NaN: no speed agent is steady
    claims = []
    for p in efficiency:
        claims += [
            below(
                f"{p['name']}_cot_vs_cosine",
                f"{p['name']}: COT / cosine's COT",
                "< 1",
                p["cost_of_transport"] / cosine["cost_of_transport"],
                1.0,
            ),
            below(
                f"{p['name']}_cot_vs_speed",
                f"{p['name']}: COT / the cheapest speed agent's",
                "< 1",
                p["cost_of_transport"] / cheapest_speed_agent,
                1.0,
            ),
            above(
                f"{p['name']}_speed",
                f"{p['name']}: speed / cosine's",
                f">= {MIN_SPEED_FRACTION}",
                p["mean_speed"] / cosine["mean_speed"],
                MIN_SPEED_FRACTION - 1e-12,
            ),
        ]
    return claims


def _eta_claims(compare: dict[str, Any], pareto: dict[str, Any]) -> tuple[list[Claim], dict[str, Any]]:
    points = [(p["efficiency_eta"], p["name"]) for p in compare["policies"] if _finite(p["efficiency_eta"])]
    for family, rows in pareto["families"].items():
        label = family_label(family)
        points += [(r["efficiency_eta"], f"{label}: {_gait(r)}") for r in rows if _finite(r["efficiency_eta"])]
    eta, where = max(points)
    claim = below(
        "eta_bound",
        "the highest eta of any gait (every reported eta)",
        "<= 1 under consistent physics",
        eta,
        1.0 + 1e-12,
    )
    return [claim], {"highest_eta": eta, "where": where}


def _gait(row: dict[str, Any]) -> str:
    keys = ("amplitude", "frequency_ratio", "phase", "centre", "energy_cost_weight", "run")
    return ", ".join(
        f"{k}={row[k]:.3g}" if isinstance(row[k], float) else f"{k}={row[k]}" for k in keys if row.get(k) is not None
    )


def consistent_claims(root: Path) -> tuple[list[Claim], dict[str, Any]]:
    compare = _load(root / "benchmark" / "compare.json")
    pareto = _load(root / "pareto" / "pareto.json")
    summary = _load(root / "pareto" / "pareto_summary.json")
    optimize = _load(root / "optimize_speed" / "optimize.json")
    direct = [
        optimize["fourier"]["mean_speed"],
        optimize["bangbang"]["best"]["mean_speed"],
        summary["best_direct_speed"],
    ]
    piecewise_path = root / "optimize_piecewise" / "optimize.json"
    if piecewise_path.is_file():  # the open-loop piecewise-constant family
        optimize["piecewise"] = _load(piecewise_path)["piecewise"]
        direct.append(optimize["piecewise"]["mean_speed"])
    best_direct = max(direct)
    eta_claims, eta_where = _eta_claims(compare, pareto)
    front = above(
        "front",
        "learned front covers every cosine front point (1 = yes)",
        "= 1",
        float(summary.get("learned_front_dominates_cosine_front", False)),
        0.5,
    )
    claims = (
        _cosine_questions(pareto, root)
        + _speed_targets(compare, best_direct)
        + _efficiency_targets(compare)
        + [front]
        + eta_claims
    )
    facts = {"best_direct_speed": best_direct, "optimize": optimize, "summary": summary, **eta_where}
    return claims, facts
