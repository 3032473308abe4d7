"""The report of ``evaluate.py generalist``: JSON, Markdown tables, heatmaps and the generalist's targets as
computed claims (``evaluation.claims``)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import GAITS
from evaluation.claims import Claim, above, cell, targets_table
from evaluation.generalist.compute import Design, summary
from evaluation.plots import plt, save

MEAN_TARGET, WORST_TARGET, OFF_GRID_TOLERANCE = 0.95, 0.90, 0.01


def design_claims(designs: list[Design], generalist: str) -> list[Claim]:
    grid, off = summary(designs, "grid", generalist), summary(designs, "off-grid", generalist)
    return [
        above(
            "generalist_mean",
            f"{generalist}: mean over the grid of run / direct optimum",
            f">= {MEAN_TARGET:g}",
            grid["mean"],
            MEAN_TARGET - 1e-12,
        ),
        above(
            "generalist_worst",
            f"{generalist}: worst grid point of run / direct optimum",
            f">= {WORST_TARGET:g}",
            grid["worst"],
            WORST_TARGET - 1e-12,
        ),
        above(
            "off_grid_as_good",
            f"{generalist}: mean over off-grid designs minus the grid's mean (run / optimum)",
            f"as good as on-grid (within {OFF_GRID_TOLERANCE:g})",
            off["mean"] - grid["mean"],
            -OFF_GRID_TOLERANCE,
        ),
    ]


def _grid_axes(designs: list[Design]) -> tuple[str, str, np.ndarray, np.ndarray]:
    grid = [d for d in designs if d.kind == "grid"]
    first, second = list(grid[0].values)
    xs = sorted({d.values[first] for d in grid})
    ys = sorted({d.values[second] for d in grid})
    return first, second, np.array(xs), np.array(ys)


def _grid_values(designs: list[Design], value) -> np.ndarray:
    first, second, xs, ys = _grid_axes(designs)
    table = np.full((len(ys), len(xs)), np.nan)
    for d in designs:
        if d.kind == "grid" and d.params is not None:
            table[list(ys).index(d.values[second]), list(xs).index(d.values[first])] = value(d)
    return table


def plot_heatmaps(path: Path, designs: list[Design], groups: list[str]) -> None:
    first, second, xs, ys = _grid_axes(designs)
    panels = [("direct optimum [U / (L omega_n)]", lambda d: d.results["optimum"], "viridis", {})]
    for g in groups:
        panels.append(
            (
                f"{g} / optimum",
                lambda d, g=g: d.results["runs"][g]["over_optimum"],
                "RdYlGn",
                {"vmin": 0.8, "vmax": 1.0},
            )
        )
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 4.2), squeeze=False)
    for ax, (title, value, cmap, limits) in zip(axes[0], panels, strict=True):
        table = _grid_values(designs, value)
        image = ax.imshow(table, origin="lower", cmap=cmap, aspect="auto", **limits)
        for (row, col), v in np.ndenumerate(table):
            if math.isfinite(v):
                ax.text(col, row, f"{v:.2f}", ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(xs)), [f"{x:.3g}" for x in xs])
        ax.set_yticks(range(len(ys)), [f"{y:.3g}" for y in ys])
        ax.set(xlabel=f"{first} (A_e / L^2)", ylabel=f"{second} (B0 / L)", title=title)
        ax.grid(False)
        fig.colorbar(image, ax=ax, shrink=0.85)
    fig.suptitle("Per-design steady speed: the direct optimum, and each policy against it (blank: not a valid vehicle)")
    save(fig, path)


def _design_table(designs: list[Design], groups: list[str]) -> list[str]:
    head = "| kind | design | direct optimum (family) | cosine at omega_n | bang-bang | " + " | ".join(groups) + " |"
    lines = [head, "|" + "---|" * (5 + len(groups))]
    for d in designs:
        if d.params is None:
            lines.append(f"| {d.kind} | {d.label} | not a valid vehicle |" + " |" * (2 + len(groups)))
            continue
        r = d.results
        runs = " | ".join(f"{cell(r['runs'][g]['mean'])} ({cell(r['runs'][g]['over_optimum'])})" for g in groups)
        lines.append(
            f"| {d.kind} | {d.label} | {cell(r['optimum'])} ({GAITS[r['optimum_family']].label}) | {cell(r['cosine'])} | "
            f"{cell(r['bang_bang'])} | {runs} |"
        )
    return lines


def _summary_table(designs: list[Design], groups: list[str]) -> list[str]:
    lines = [
        "| policy | grid: mean run / optimum | grid: worst | off-grid: mean | off-grid: worst | robustness: mean | robustness: worst |",
        "|---|---|---|---|---|---|---|",
    ]
    for g in groups:
        cells = []
        for kind in ("grid", "off-grid", "robustness"):
            s = summary(designs, kind, g)
            cells += [cell(s["mean"]), cell(s["worst"])]
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    return lines


def write_report(
    out: Path, designs: list[Design], groups: list[str], generalist: str, facts: dict[str, Any]
) -> list[Claim]:
    out.mkdir(parents=True, exist_ok=True)
    claims = design_claims(designs, generalist)
    plot_heatmaps(out / "designs.png", designs, groups)
    record = {
        **facts,
        "groups": groups,
        "generalist": generalist,
        "designs": [{"kind": d.kind, "values": d.values, "valid": d.params is not None, **d.results} for d in designs],
        "summaries": {g: {k: summary(designs, k, g) for k in ("grid", "off-grid", "robustness")} for g in groups},
        "claims": [c.as_dict() for c in claims],
    }
    (out / "designs.json").write_text(json.dumps(record, indent=2) + "\n")
    lines = [
        "# One policy for many vehicles",
        "",
        f"Generated by `{facts['command']}`. Steady mean speed U / (L omega_n) over the second half of "
        f"{facts['periods']}-period runs from rest, each policy over its evaluation seeds {facts['seeds']}; "
        "in brackets, the run's speed over the design's direct optimum (a design where a policy is not "
        "steady counts as 0).",
        "",
        *_summary_table(designs, groups),
        "",
        targets_table(claims),
        "",
        "![per-design heatmaps](designs.png)",
        "",
        *_design_table(designs, groups),
    ]
    (out / "designs.md").write_text("\n".join(lines) + "\n")
    return claims
