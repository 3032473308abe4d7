"""docs/design.md from what ``evaluate.py generalist`` and ``evaluate.py codesign`` wrote under docs/design/:
the generalist's per-design results and targets, the co-design results, and what a designer takes from
them (every number here is read from those files).

    python evaluate.py pages design [docs/design]
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from evaluation.claims import TARGET_WORDS, cell

DOCS = Path(__file__).resolve().parents[2] / "docs"
COMMANDS = """```bash
python train.py --config configs/ppo_speed_generalist.yaml --seed N --out trained/ppo_speed_generalist/seedN         # N = 0, 1, 2
python train.py --config configs/ppo_speed_generalist_blind.yaml --seed N --out trained/ppo_speed_generalist_blind/seedN
python evaluate.py generalist trained/ppo_speed_generalist/seed* trained/ppo_speed_generalist_blind/seed* trained/ppo_speed_fast/seed* --out docs/design/designs
python evaluate.py codesign --model printed --objective speed --out docs/design/codesign_printed_speed      # and cot; and --model consistent
python evaluate.py generalist ... --points 5 --off-grid 5 --generations 60 --size 32 --out docs/design/designs  # (the settings used)
python evaluate.py pages design
```"""


def _generalist_section(record: dict[str, Any]) -> list[str]:
    lines = [
        "## One policy for many vehicles",
        "",
        f"Grid: {record['ranges']} (5 x 5, invalid vehicles left out), off-grid vehicles drawn inside the ranges,"
        " and the paper's vehicle with its stiffness or drag 20 % off nominal (actuator bound kept). Policies:"
        f" {', '.join(record['groups'])}; the targets judge `{record['generalist']}`.",
        "",
        "| policy | kind | designs | mean run / optimum | worst |",
        "|---|---|---|---|---|",
    ]
    for group, kinds in record["summaries"].items():
        for kind, s in kinds.items():
            lines.append(f"| {group} | {kind} | {s['designs']} | {cell(s['mean'])} | {cell(s['worst'])} |")
    lines += ["", "| target | judged by | measured | verdict |", "|---|---|---|---|"]
    lines += [
        f"| {c['statement']} | {c['comparison']} | {c['value']} | {TARGET_WORDS.get(c['verdict'], c['verdict'])} |"
        for c in record["claims"]
    ]
    check = record.get("optimizer_check")
    if check:
        lines += [
            "",
            f"The batched per-design optimizer on the paper's vehicle finds {cell(check['batched_optimum_nominal'])}"
            f" against the committed single-vehicle optimum {cell(check['committed_optimum_nominal'])} (ratio"
            f" {cell(check['ratio'])}): a ratio run / optimum above 1 means the policy beat this optimizer.",
        ]
    return [
        *lines,
        "",
        "![per-design heatmaps](design/designs/designs.png)",
        "",
        "Every design: [design/designs/designs.md](design/designs/designs.md).",
        "",
    ]


def _optimum_range(record: dict[str, Any]) -> str:
    grid = [d for d in record["designs"] if d["kind"] == "grid" and d["valid"]]
    low, high = min(grid, key=lambda d: d["optimum"]), max(grid, key=lambda d: d["optimum"])
    label = lambda d: ", ".join(f"{k} = {v:.3g}" for k, v in d["values"].items())  # noqa: E731
    return (
        f"- Over the grid the direct optimum runs from {cell(low['optimum'])} ({label(low)}) to "
        f"{cell(high['optimum'])} ({label(high)}): a factor {cell(high['optimum'] / low['optimum'])}."
    )


def _resting_size_effect(record: dict[str, Any]) -> str:
    """How much the resting size moves the optimum at a fixed nozzle (the largest spread over the grid)."""
    by_nozzle: dict[float, list[float]] = {}
    for d in record["designs"]:
        if d["kind"] == "grid" and d["valid"]:
            by_nozzle.setdefault(d["values"]["exit_area"], []).append(d["optimum"])
    spread = max((max(v) - min(v)) / max(v) for v in by_nozzle.values() if len(v) > 1)
    return (
        f"- At a fixed nozzle the resting size moves the direct optimum by at most {100 * spread:.1f} % over the grid:"
        " with k_s = m_b and psi_max = 0.025 k_s the model scales with b0, and the nozzle area sets the speed."
    )


def _specialists(record: dict[str, Any]) -> list[str]:
    """Policies trained on one vehicle (their runs do not randomise the design) across the grid."""
    lines = []
    for group in record["groups"]:
        if group in (record["generalist"],) or group.endswith("_blind"):
            continue
        s = record["summaries"][group]["grid"]
        lines.append(
            f"- {group}, trained on the paper's vehicle alone, averages {cell(s['mean'])} of the optimum over the grid"
            f" (worst {cell(s['worst'])}): a policy does not carry over to other vehicles unless it was trained on them."
        )
    return lines


def _codesign_lines(reports: list[dict[str, Any]]) -> list[str]:
    lines = []
    for r in reports:
        d, bounds = r["codesign"]["design"], r["bounds"]
        near = {name: 0.05 * (high - low) for name, (low, high) in bounds.items()}  # within 5 % of the range
        at = [
            f"{name} at its {'lower' if abs(d[name] - low) <= near[name] else 'upper'} bound"
            for name, (low, high) in bounds.items()
            if abs(d[name] - low) <= near[name] or abs(d[name] - high) <= near[name]
        ]
        where = "; ".join(at) if at else "inside the bounds"
        lines.append(
            f"- {r['model']} model, objective {r['objective']}: the chosen vehicle has exit_area {cell(d['exit_area'])},"
            f" b0 {cell(d['b0'])} ({where}); margin over the paper's vehicle with its own best gait {cell(r['margin'])}."
        )
    return lines


def write_design_page(root: Path = DOCS / "design", page: Path = DOCS / "design.md") -> None:
    record = json.loads((root / "designs" / "designs.json").read_text())
    reports = [json.loads(p.read_text()) for p in sorted(root.glob("codesign_*/codesign.json"))]
    lines = [
        "# Designs: one policy for many vehicles, and the vehicle chosen with its gait",
        "",
        "Generated by `python evaluate.py pages design` from the files the commands below wrote.",
        "",
        COMMANDS,
        "",
    ]
    lines += _generalist_section(record)
    lines += ["## Co-design: the vehicle and its gait together", ""]
    for path in sorted(root.glob("codesign_*/codesign.md")):
        lines += [path.read_text().rstrip(), ""]
    lines += ["## What a designer takes from this", "", _optimum_range(record), _resting_size_effect(record)]
    lines += [*_codesign_lines(reports), *_specialists(record)]
    gen, blind = record["generalist"], [g for g in record["groups"] if g.endswith("_blind")]
    for b in blind:
        g, o = record["summaries"][gen]["grid"], record["summaries"][b]["grid"]
        lines.append(
            f"- Observing the design: {gen} averages {cell(g['mean'])} of each vehicle's optimum (worst {cell(g['worst'])}),"
            f" the blind {b} {cell(o['mean'])} (worst {cell(o['worst'])})."
        )
    page.write_text("\n".join(lines) + "\n")


def regenerate(docs: Path | None = None) -> None:
    """docs/design.md from the committed records (docs/design/)."""
    docs = docs or DOCS
    write_design_page(docs / "design", docs / "design.md")
