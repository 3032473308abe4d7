"""The text of docs/consistent.md: fixed prose around tables made from the generated results."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from evaluation.claims import Claim, markdown_table
from evaluation.consistent.records import consistent_claims

COMMANDS = """```bash
python scripts/train_benchmark.py --configs consistent_ppo_speed consistent_ppo_efficiency consistent_sac_speed consistent_sac_efficiency
python scripts/train_benchmark.py --energy-cost-weights 20,40,100,150,250 --base consistent_ppo_efficiency
python evaluate.py compare trained/consistent_{ppo,sac}_{speed,efficiency}/seed{0,1,2} --episodes 5 --periods 64 --out docs/consistent/benchmark
python evaluate.py optimize --model consistent --harmonics 4 --restarts 4 --maxiter 80 --popsize 12 --phases 144 --periods 64 --out docs/consistent/optimize_speed
python evaluate.py optimize --model consistent --family piecewise --restarts 4 --maxiter 80 --periods 64 --out docs/consistent/optimize_piecewise
python evaluate.py pareto --model consistent trained/consistent_ppo_speed/seed{0,1,2} trained/consistent_ppo_efficiency*/seed{0,1,2} --periods 64 --out docs/consistent/pareto
python evaluate.py consistent --out docs/consistent     # this page
```"""


def _fmt(value: Any) -> str:
    return (
        f"{value:.4g}"
        if isinstance(value, float) and math.isfinite(value)
        else "-"
        if isinstance(value, float)
        else str(value)
    )


def _cosine_table(pareto: dict[str, Any]) -> list[str]:
    full = sorted(
        (r for r in pareto["families"]["cosine"] if r["amplitude"] == 1.0), key=lambda r: r["frequency_ratio"]
    )
    lines = ["| omega/omega_n | mean u | COT | eta |", "|---|---|---|---|"]
    lines += [
        f"| {r['frequency_ratio']:.2f} | {_fmt(r['mean_speed'])} | {_fmt(r['cost_of_transport'])} | {_fmt(r['efficiency_eta'])} |"
        for r in full[::3]
    ]
    return lines


def _summary_table(printed: dict[str, Any], consistent: dict[str, Any]) -> list[str]:
    keys = ("best_direct_speed", "best_learned_speed", "learned_over_direct", "learned_front_dominates_cosine_front")
    lines = ["| front summary | printed | consistent |", "|---|---|---|"]
    lines += [f"| {k} | {_fmt(printed.get(k, '-'))} | {_fmt(consistent.get(k, '-'))} |" for k in keys]
    lines += [
        "",
        "The front summary's best direct speed is the pareto run's own (its coarser optimizer and the phased",
        "bang-bang grid); the targets above use the committed direct optimum of optimize.json",
        "(docs/direct_optima.json), so the two best direct speeds and learned/direct ratios differ by that much.",
    ]
    return lines


def page(claims: list[Claim], facts: dict[str, Any], root: Path, printed_benchmark: Path, printed_pareto: Path) -> str:
    folder = root.name
    pareto = json.loads((root / "pareto" / "pareto.json").read_text())
    fourier = facts["optimize"]["fourier"]
    lines = [
        "# Learned against resonant gaits under energy-consistent physics",
        "",
        "Every number below is written by the commands that produced it (the last one writes this page);",
        '`model="consistent"` is the energy-consistent variant of docs/energy.md, in which eta <= 1. The agents',
        "train on `SizeChangingSwimmer-v0` with `model: consistent`: `SizeChangingSwimmer-v1`'s env with v0's",
        "shorter episode ([docs/env.md](env.md#the-environment-ids)); the commands measure over v1's 64 periods.",
        "",
        COMMANDS,
        "",
        "## Targets and questions, judged by the code",
        "",
        markdown_table(claims),
        "",
        "## The cosine family (full amplitude, every third ratio of the Pareto grid)",
        "",
        *_cosine_table(pareto),
        "",
        "## The best direct gait and what the learned agents do",
        "",
        f"Open-loop Fourier (K = {fourier['harmonics']}, period free): mean u {_fmt(fourier['mean_speed'])} at w = "
        f"{_fmt(fourier['frequency_ratio'])} omega_n, COT {_fmt(fourier['cost_of_transport'])}, eta {_fmt(fourier['efficiency_eta'])};",
        f"phased bang-bang grid best: mean u {_fmt(facts['optimize']['bangbang']['best']['mean_speed'])}"
        + (
            f"; open-loop piecewise-constant (K = {facts['optimize']['piecewise']['segments']} levels, period free): mean u "
            f"{_fmt(facts['optimize']['piecewise']['mean_speed'])} at w = {_fmt(facts['optimize']['piecewise']['frequency_ratio'])} omega_n."
            if "piecewise" in facts["optimize"]
            else "."
        ),
        "",
        f"![best direct gaits]({folder}/optimize_speed/best_gaits.png)",
        "",
        f"![learned and baseline gaits]({folder}/benchmark/gait.png)",
        "",
        "## Fronts: speed against cost of transport",
        "",
        f"![Pareto fronts]({folder}/pareto/pareto.png)",
        "",
        f"The highest eta of any gait measured here: {_fmt(facts['highest_eta'])} ({facts['where']}).",
        "",
        "## Printed against consistent, side by side",
        "",
        "Benchmark, printed model (docs/benchmark.md):",
        "",
        (printed_benchmark / "compare.md").read_text().strip(),
        "",
        "Benchmark, consistent model:",
        "",
        (root / "benchmark" / "compare.md").read_text().strip(),
        "",
        *_summary_table(json.loads((printed_pareto / "pareto_summary.json").read_text()), facts["summary"]),
        "",
    ]
    return "\n".join(lines)


def write_consistent_page(root: Path, printed_benchmark: Path, printed_pareto: Path) -> list[Claim]:
    claims, facts = consistent_claims(root)
    root.with_suffix(".md").write_text(page(claims, facts, root, printed_benchmark, printed_pareto))
    (root / "targets.json").write_text(json.dumps([c.as_dict() for c in claims], indent=2))
    return claims
