"""``evaluate.py pareto``, records: each family's non-dominated front, and the summary (does the learned
front cover the cosine front; the best learned speed against the best direct one)."""

from __future__ import annotations

from typing import Any

import numpy as np

from evaluation.pareto.compute import FAMILIES, LEARNED, dominates_front, pareto_front


def fronts_report(families: dict[str, list[dict[str, Any]]]) -> dict[str, Any]:
    """pareto.json: every family's gaits and its non-dominated front (keys of ``FAMILIES``)."""
    fronts = {}
    for key, rows in families.items():
        if rows:
            speed, cost = _points(rows)
            fronts[key] = [rows[i] for i in pareto_front(speed, cost)]
    return {"families": families, "fronts": fronts}


def _points(rows: list[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray]:
    return np.array([r["mean_speed"] for r in rows]), np.array([r["cost_of_transport"] for r in rows])


def pareto_summary(report: dict[str, Any]) -> dict[str, Any]:
    """Does the learned front (every learned family together) dominate the cosine front, and how close
    does the best learned speed come to the best direct one."""
    learned = [r for key in LEARNED for r in report["families"].get(key, [])]
    summary: dict[str, Any] = {}
    if learned:
        ok, missing = dominates_front(_points(learned), _points(report["fronts"]["cosine"]))
        summary["learned_front_dominates_cosine_front"] = ok
        summary["cosine_front_points_not_covered"] = missing
    direct = [key for key, family in FAMILIES.items() if family.direct]
    summary["best_direct_speed"] = max(max(r["mean_speed"] for r in report["families"][k]) for k in direct)
    if learned:
        summary["best_learned_speed"] = max(r["mean_speed"] for r in learned)
        summary["learned_over_direct"] = summary["best_learned_speed"] / summary["best_direct_speed"]
    return summary
