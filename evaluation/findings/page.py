"""The page and the summary lines of ``evaluate.py findings`` from its records (``records``): docs/findings.md,
docs/findings.json, the README's Findings lines and the glossary.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

from agents.gaits import GAITS
from agents.task_policies import BASELINES as TASK_BASELINES
from evaluation.claims import beside
from evaluation.findings.records import (
    COMPARE,
    DOCS,
    MET,
    MISSED,
    TASKS_SOURCE,
    Finding,
    findings,
)
from swimmer_env.models import models
from swimmer_env.tasks import TASKS

FAMILY_TERMS = {
    "MPPI": "MPPI",
    "PPO": "PPO, SAC",
    "SAC": "PPO, SAC",
    "DAgger": "DAgger",
}  # the task table's columns, their entries


def _threshold(comparison: str) -> float | None:
    """The number a finding's comparison judges by (">= 1.3" -> 1.3), if it has one."""
    found = re.search(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?", comparison)
    return float(found.group()) if found else None


def _cell(f: Finding) -> str:
    """The value with the digits to fall on its side of the threshold it is judged by, and the verdict."""
    bound = _threshold(f.comparison) if f.verdict else None
    value = (f"{f.value:.4g}" if bound is None else beside(f.value, bound)) if math.isfinite(f.value) else "-"
    return f"{value} {f.unit}" + (f" ({f.comparison}: {f.verdict})" if f.verdict else "")


def summary_lines(records: list[Finding]) -> list[str]:
    """The answer in plain words, per model: a paragraph, a table of the gaits against the cosine, the tasks
    in a sentence (the README's Findings section; the missed targets are listed on the findings page)."""
    by_id = {f.id: f for f in records}
    lines = []
    for m in models():
        if m.name not in COMPARE:
            continue
        lines += [_paragraph(by_id, records, m), "", *gait_table(m.name, by_id), ""]
        tasks = task_table(records, m.name)
        lines += [*tasks, ""] if tasks else []
    return lines[:-1]


def _paragraph(by_id: dict[str, Finding], records: list[Finding], m) -> str:
    name = m.name
    fastest, beaten = by_id[f"{name}_fastest"], by_id[f"{name}_cosine_is_beaten"]
    frequency = by_id.get(f"{name}_fastest_frequency")
    at = f" at {frequency.value:.2f} times that frequency" if frequency else ""
    optimum, over_cosine = by_id[f"{name}_learned_over_optimum"].value, by_id[f"{name}_learned_over_cosine"].value
    over_bangbang = by_id[f"{name}_learned_over_bangbang"].value
    cot = by_id[f"{name}_efficient_cot"].value
    verdict = "is not" if beaten.verdict == MET else "is"
    short = "so they do not beat the open-loop optimum" if optimum < 1 else "beyond the open-loop optimum"
    slower = (
        f"; and the slowest one's worst seed is slower than plain bang-bang ({over_bangbang:.3g} x)"
        if over_bangbang < 1
        else ""
    )
    missed = sum(f.verdict == MISSED for f in records if f.model == name and f.source != TASKS_SOURCE)
    held = by_id.get(f"{name}_held_over_cosine")
    nothing = (
        f" A held step of psi {'already ' if held.value > 0.5 else ''}swims {held.value:.2g} of the cosine's speed"
        + (f": the step {term_link('rings the shell', 'gait', 'held')}." if held.value > 0.5 else ".")
        if held is not None
        else ""
    )
    return (
        f"**{m.label}** (`{m.env_id}`): the paper's gait, the cosine push at the shell's natural frequency "
        f"omega_n, {verdict} the fastest. A fixed open-loop pattern the {term_link('direct optimizer', 'term', 'direct optimum, best direct speed')} found "
        f"({fastest.statement.split(': ')[1]}{at}) swims {beaten.value:.3g} x as fast. Learned speed agents swim "
        f"{over_cosine:.3g} x as fast as the cosine on their {term_link('worst seed', 'term', 'worst seed')}, {optimum:.3g} of that optimum, {short}"
        f"{slower}.{nothing} Learned efficiency agents spend at most {cot:.2g} of the cosine's energy per body length "
        "(their costliest seed, the table's row). "
        + (f"{missed} of the benchmark's targets are missed" if missed else "Every benchmark target is met")
        + " ([docs/findings.md](docs/findings.md))."
    )


def gait_table(model: str, by_id: dict[str, Finding]) -> list[str]:
    """Speed and cost of transport of the gaits that answer the question, against the cosine at omega_n:
    the baselines, the direct optimum (its speed), the slowest speed agent's and the costliest efficiency
    agent's worst seeds (docs/.../compare.json)."""
    policies = json.loads((DOCS.parent / COMPARE[model]).read_text())["policies"]
    named = {p["name"]: p for p in policies}
    cosine = named[GAITS["cosine"].label]
    rows = [(term_link(GAITS[k].label, "gait", k), named[GAITS[k].label]["mean_speed"], named[GAITS[k].label]["cost_of_transport"])
            for k in ("cosine", "bangbang", "held") if GAITS[k].label in named]  # fmt: skip
    rows.append((f"the direct optimum ({by_id[f'{model}_fastest'].statement.split(': ')[1]})",
                 by_id[f"{model}_fastest"].value, float("nan")))  # fmt: skip
    for kind, pick in (("speed", min), ("efficiency", max)):
        seeds = [(s, c, p["name"]) for p in policies if p["kind"] == "learned" and kind in p["name"]
                 for s, c in zip(p["mean_speed_per_seed"], p["cost_of_transport_per_seed"], strict=True)]  # fmt: skip
        chosen = pick(seeds, key=lambda t: t[0] if kind == "speed" else t[1])
        worst = "slowest" if kind == "speed" else "costliest"
        rows.append((f"learned {kind} agent, its {worst} seed ({chosen[2]})", chosen[0], chosen[1]))
    lines = [
        f"| gait | speed ({term_link('L omega_n', 'term', 'L omega_n')}) | x the cosine | "
        f"{term_link('cost of transport', 'term', 'COT')} | x the cosine's |",
        "|---|---|---|---|---|",
    ]
    for label, speed, cot in rows:
        cot_cells = f"{cot:.3g} | {cot / cosine['cost_of_transport']:.3g}" if math.isfinite(cot) else "- | -"
        lines.append(f"| {label} | {speed:.4g} | {speed / cosine['mean_speed']:.3g} | {cot_cells} |")
    return lines


def task_table(records: list[Finding], model: str) -> list[str]:
    """The feedback tasks as a small table: per task id MPPI's and each learned family's normalised score (its
    worst run; 0 the best fixed cosine, 1 the best known), and how many task targets are met."""
    tasks = [f for f in records if f.model == model and f.source == TASKS_SOURCE]
    targets = [f for f in tasks if f.verdict]
    scores: dict[str, dict[str, float]] = {}
    for f in tasks:
        if f.id.endswith("_normalized"):
            task, who = f.statement.removesuffix(" normalised score").split(": ")
            scores.setdefault(task, {})[who] = f.value
    if not scores:
        return []
    who = list(dict.fromkeys(w for row in scores.values() for w in row))
    met = sum(f.verdict == MET for f in targets)
    return [
        f"Feedback tasks ([docs/tasks.md](docs/tasks.md); {term_link('normalised', 'term', 'normalised score')}: 0 "
        f"{term_link('the best fixed cosine', 'baseline', 'fixed_cosine')}, 1 "
        f"{term_link('the best known', 'term', 'best known')}; a family's {term_link('worst run', 'term', 'worst seed')}"
        f"), {met} of {len(targets)} targets met:",
        "",
        "| task | " + " | ".join(term_link(w, "term", FAMILY_TERMS[w]) if w in FAMILY_TERMS else w for w in who) + " |",
        "|---|" + "---|" * len(who),
        *(f"| {task} | " + " | ".join(f"{row[w]:.2f}" if w in row else "-" for w in who) + " |"
          for task, row in scores.items()),
    ]  # fmt: skip


def _missed(records: list[Finding], model: str) -> str:
    missed = [f for f in records if f.model == model and f.verdict == MISSED and f.source != TASKS_SOURCE]
    if not missed:
        return " Every target of the benchmark is met."
    return " Missed: " + "; ".join(f"{f.statement} is {f.value:.3g} ({f.comparison})" for f in missed) + "."


# the terms the pages use that no registry holds, defined once (the gaits, the task baselines, the tasks and
# the models define theirs in their registries)
TERMS = {
    "omega_n": "the natural frequency of the body's deformation mode, sqrt(k_s / m_b): the wall's spring against "
    "its mass. Each model's time unit is 1 / omega_n",
    "L omega_n": "the unit of speed: body lengths per time unit (times the model's omega_n in rad/s: body lengths "
    "per second)",
    "f / f_n": "a gait's frequency over the natural frequency of the deformation mode, omega_n / 2 pi",
    "stroke": "(amplitude of b) half the swing of b over the steady window, in L",
    "eta": "P_tow / P_in, where P_tow = (1/2) C_D pi b0^2 abs(u) u^2 is the drag power at the resting size b0 (the "
    "inertial part of towing averages to zero over a cycle) and P_in the mean input power psi bdot. Under the "
    "printed model eta can exceed 1 (the printed equations create energy, docs/energy.md)",
    "COT": "(cost of transport) the mean positive input power (psi bdot)^+ over the mean speed: energy per body length",
    "direct optimum, best direct speed": "the fastest open-loop gait the direct optimizer found for a vehicle "
    "(`docs/direct_optima.json`, `python evaluate.py direct_optima`), over the Fourier, piecewise-constant and phased "
    "bang-bang families",
    "DAgger": "dataset aggregation (Ross, Gordon and Bagnell 2011): MPPI's actions taught to a network of PPO's "
    "size, MPPI labelling every state the network visits as it takes over (agents/distill.py, `train.py distill`); "
    "it acts at the network's cost, not the planner's",
    "PPO, SAC": "the two reinforcement-learning algorithms trained here (Stable-Baselines3): Proximal Policy "
    "Optimization and Soft Actor-Critic",
    "speed agent, efficiency agent": 'a policy trained on the cruise task with `reward="speed"` (swim fast) or '
    '`reward="efficiency"` (fast at a low energy cost)',
    "worst seed": "the project's targets are judged on the worst of a group's training seeds",
    "IQM": "the interquartile mean (rliable's): the mean of the middle half of the scores over seeds x episodes",
    "front, covers": "a Pareto front of speed against COT; the learned front covers the cosine's when every cosine "
    "point is matched or beaten in both by some learned point",
    "design generalist": "one policy trained over randomised vehicles (`design_ranges`) and measured across them",
    "MPPI": "model-predictive path integral control: at every control step it runs sampled action sequences on the "
    "model over a horizon and averages them, weighted by exp(return / temperature); it knows the model and the "
    "vehicle's state but not what is to come (the command ahead, the current, which it estimates from the last "
    "step); its horizon, temperature and noise are tuned on tuning episodes",
    "best known": "the best score anything has reached on an evaluation episode (the benchmark's references, "
    "`swimmer_env/benchmark/data`): the best of a search with preview (MPPI knowing the episode's future; for the "
    "sprint the open-loop optimizer), the baselines, MPPI and every committed learned run, refined; an estimate, not "
    "a bound",
    "normalised score": "a task score mapped per episode so that 0 is the best fixed-amplitude cosine at omega_n (no "
    "feedback) and 1 the best known on that episode (D4RL's normalisation, with per-episode references)",
    "compute per step": "the wall time one vehicle's controller takes per control step: a learned policy's "
    "normalisation and forward pass, MPPI's planning",
    "stroke start": "the sprint's start: from rest, the cosine at omega_n of a random amplitude for 1 to 3 natural "
    "periods, then the distance counted from 0 (`from rest`: the old single start, b = b0)",
    "success rate, arrival": "station keeping: the share of episodes inside the band at every step of the last 8 "
    "periods; the arrival is the first step inside the band",
}


def anchor(kind: str, key: str) -> str:
    """The glossary entry's HTML anchor (``term-mppi``, ``gait-bangbang``): links land on the entry itself."""
    return f"{kind}-" + re.sub(r"[^a-z0-9]+", "-", key.lower()).strip("-")


def term_link(text: str, kind: str, key: str) -> str:
    """``text`` linked to its glossary entry, from the repository root (page() rewrites the links for docs/)."""
    return f"[{text}](docs/findings.md#{anchor(kind, key)})"


def _entry(kind: str, key: str, text: str) -> str:
    return f'- <a id="{anchor(kind, key)}"></a>{text}'


def glossary_lines() -> list[str]:
    """The terms the pages use, defined once, each with its anchor: the gaits, the task baselines and the tasks
    from their registries, the time units from the models, the rest from TERMS."""
    printed, consistent = (m for m in models() if m.name in COMPARE)
    shorter = consistent.natural_frequency_rad_s / printed.natural_frequency_rad_s
    return [
        "## Glossary",
        "",
        *(_entry("gait", k, f"**{g.label}** (`{k}`, a gait): {g.description}.") for k, g in GAITS.items()),
        *(
            _entry("baseline", k, f"**{b.label}** (`{k}`, a task baseline): {b.description}.")
            for k, b in TASK_BASELINES.items()
        ),
        *(
            _entry(
                "task",
                k,
                f'**{t.label}** (`task="{k}"`): {t.description}; scored by its **{t.score_name}** '
                f"({'higher' if t.higher_is_better else 'lower'} is better; docs/tasks.md).",
            )
            for k, t in TASKS.items()
            if t.baselines
        ),
        *(_entry("term", term, f"**{term}**: {meaning}.") for term, meaning in TERMS.items()),
        *(
            _entry(
                "model",
                m.name,
                f"**{m.label}** (`{m.name}`, `{m.env_id}`): a physics model; its time unit is "
                f"1/{m.natural_frequency_rad_s:g} s (its emptying time is 1 s); speeds in L omega_n times "
                f"{m.natural_frequency_rad_s:g} are body lengths per second.",
            )
            for m in (printed, consistent)
        ),
        f"- The consistent calibration's time unit is {shorter:.2f} x shorter than the printed one: for the same "
        "emptying time the energy-consistent vehicle is a stiffer one, so its L/s figures are not the printed "
        "model's.",
    ]


def page(records: list[Finding]) -> str:
    lines = [
        "# Findings",
        "",
        "Generated by `python evaluate.py findings` from the committed results (each row names its file); the",
        "project's targets are judged on the worst seed. Speeds are in L omega_n of each model's own time unit",
        "(" + ", ".join(f"{m.name}: 1/{m.natural_frequency_rad_s:g} s" for m in models() if m.name in COMPARE) + ").",
        "",
        *(line.replace("](docs/", "](") for line in summary_lines(records)),  # links from docs/, not the root
        "",
        "| model | finding | value | source |",
        "|---|---|---|---|",
        *(f"| {f.model or '-'} | {f.statement} | {_cell(f)} | {f.source} |" for f in records),
        "",
        *glossary_lines(),
        "",
    ]
    return "\n".join(lines)


def write_findings(docs: Path = DOCS) -> list[Finding]:
    records = findings()
    (docs / "findings.json").write_text(json.dumps([f.as_dict() for f in records], indent=2) + "\n")
    (docs / "findings.md").write_text(page(records))
    return records


def regenerate(docs: Path | None = None) -> None:
    """docs/findings.md and findings.json from the committed results (``evaluate.py pages`` runs it)."""
    write_findings(docs or DOCS)
