"""``evaluate.py pareto``, page: the fronts' figure and table from a pareto.json report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from evaluation.pareto.compute import FAMILIES, family_label, pareto_front
from evaluation.plots import plt, save


def plot_fronts(path: Path, report: dict[str, Any]) -> None:
    fig, ax = plt.subplots(figsize=(8.5, 5.5))
    for key, rows in report["families"].items():
        if not rows:
            continue
        speed = np.array([r["mean_speed"] for r in rows])
        cost = np.array([r["cost_of_transport"] for r in rows])
        family = FAMILIES.get(key)
        marker, color, name = (family.marker, family.color, family.label) if family else ("x", "k", key)
        front = pareto_front(speed, cost)
        ax.scatter(
            cost,
            speed,
            marker=marker,
            color=color,
            alpha=0.25 if len(rows) > 30 else 0.8,
            s=14 if len(rows) > 30 else 36,
            label=f"{name} ({len(rows)} gaits)",
        )
        ax.plot(cost[front], speed[front], "-", color=color, lw=1.8, label=f"{name}: non-dominated front")
    ax.set(
        xlabel="cost of transport: mean (psi bdot)^+ / mean u  [positive input energy per body length]",
        ylabel="mean speed u [L omega_n]",
        title="Speed against cost of transport (up and left is better)",
    )
    ax.legend(fontsize=8, loc="lower right")
    save(fig, path)


def write_page(out: Path, report: dict[str, Any]) -> None:
    """pareto.png and pareto.md (the fronts' table) from a pareto.json report."""
    plot_fronts(out / "pareto.png", report)
    lines = ["| family | mean u | COT | eta | gait |", "|---|---|---|---|---|"]
    for key, rows in report["fronts"].items():
        name = family_label(key)
        for r in rows:
            gait = ", ".join(
                f"{k}={v:.3g}"
                for k, v in r.items()
                if k in ("amplitude", "frequency_ratio", "phase", "centre", "energy_cost_weight") and v is not None
            )
            gait = gait or r.get("run", "")
            lines.append(
                f"| {name} | {r['mean_speed']:.4g} | {r['cost_of_transport']:.4g} | {r['efficiency_eta']:.4g} | {gait} |"
            )
    (out / "pareto.md").write_text("\n".join(lines) + "\n")
