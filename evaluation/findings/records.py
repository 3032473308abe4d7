"""``evaluate.py findings``: the project's answer, computed from the committed results, for every physics
model side by side: the fastest gait and what it looks like, where the resonant cosine's speed peaks and
where its cost of transport is lowest, learned gaits against the cosine, bang-bang and the direct optimum
(on the worst seed), then the design generalist, robustness and time to solve.

Every number is a ``Finding``: its value, the file it was read from, and, where it answers a question, a
verdict the code computes (the project's targets: met / missed, judged on the worst seed). Writes
docs/findings.md and docs/findings.json; a test regenerates both and fails when they are stale. The
README's Findings section is generated from the same records (``evaluation.sections.page``).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from typing import Any

from agents.gaits import GAITS
from agents.optima import ROOT, load_optima
from evaluation.claims import REPRODUCED
from swimmer_env.models import models
from swimmer_env.tasks import get_task

DOCS = ROOT / "docs"
MET, MISSED = "met", "missed"
# where each model's committed results are (the benchmark compare and the pulsed sweep of the reproduction)
COMPARE = {"printed": "docs/benchmark/compare.json", "consistent": "docs/consistent/benchmark/compare.json"}
REPRODUCTION = "docs/reproduction/reproduction.json"
PARETO = {
    "printed": "docs/optimality/pareto/pareto_summary.json",
    "consistent": "docs/consistent/pareto/pareto_summary.json",
}
SPEED_OVER_COSINE, MIN_EFFICIENT_SPEED_FRACTION = 1.3, 0.5  # the benchmark's targets (docs/benchmark.md)

FAMILY_LABELS = {"learned_dagger": "DAgger"}  # a family label that is not its name in capitals


@dataclass(frozen=True)
class Finding:
    id: str
    model: str  # a key of swimmer_env.models, or "" for a model-free finding
    statement: str
    value: float
    unit: str
    source: str  # the committed file it was read from
    comparison: str = ""  # what the verdict judges, made from the numbers it compares
    verdict: str = ""  # met / missed where the finding is a target; "" for a plain measurement

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def _load(path: str) -> dict[str, Any]:
    return json.loads((ROOT / path).read_text())


def _target(ok: bool) -> str:
    return MET if ok else MISSED


def _fastest_gait(model: str) -> list[Finding]:
    """The direct optimum of the model's default vehicle: its speed, family, frequency and stroke."""
    vehicle_optimum = next(o for v, o in load_optima() if v.params.model == model and v.steps_per_period == 16)
    section = _load(vehicle_optimum.source)[GAITS[vehicle_optimum.family].optimize_key]
    best = section.get("best", section)
    src = vehicle_optimum.source
    label = GAITS[vehicle_optimum.family].label
    found = [
        Finding(f"{model}_fastest", model, f"the fastest gait found: {label}", vehicle_optimum.speed, "L omega_n", src),
        Finding(
            f"{model}_fastest_stroke",
            model,
            "its stroke (half the swing of b)",
            best["deformation_amplitude"],
            "L",
            src,
        ),
    ]
    if "frequency_ratio" in best:
        found.append(
            Finding(f"{model}_fastest_frequency", model, "its frequency", best["frequency_ratio"], "f / f_n", src)
        )
    return found


def _cosine_sweep(model: str) -> list[Finding]:
    """Where the continuous cosine's speed peaks and its cost of transport is lowest (hull on, pulsed)."""
    rows = [r for r in _load(REPRODUCTION)["models"][model]["pulsed"]["hull_on"] if r["valid"] and r["steady"]]
    fastest = max(rows, key=lambda r: r["mean_speed"])
    costs = [r for r in rows if r["cost_of_transport"] is not None]
    cheapest = min(costs, key=lambda r: r["cost_of_transport"])
    return [
        Finding(
            f"{model}_cosine_peak",
            model,
            "the cosine's speed peaks at (the reproduction's 0.1 grid of f / f_n, continuous psi, inflated start)",
            fastest["frequency_ratio"],
            "f / f_n",
            REPRODUCTION,
        ),
        Finding(
            f"{model}_cosine_cheapest",
            model,
            "its cost of transport is lowest at (the same grid)",
            cheapest["frequency_ratio"],
            "f / f_n",
            REPRODUCTION,
        ),
    ]


def _policies(model: str) -> tuple[dict[str, dict], list[dict], list[dict]]:
    policies = _load(COMPARE[model])["policies"]
    baselines = {p["name"]: p for p in policies if p["kind"] == "baseline"}
    learned = [p for p in policies if p["kind"] == "learned"]
    speed = [p for p in learned if "speed" in p["name"]]
    efficiency = [p for p in learned if "efficiency" in p["name"]]
    return baselines, speed, efficiency


def _learned(model: str, optimum: float) -> list[Finding]:
    """The learned agents on the worst seed against the cosine at omega_n, bang-bang and the optimum."""
    baselines, speed, efficiency = _policies(model)
    src = COMPARE[model]
    cosine, bangbang = baselines[GAITS["cosine"].label], baselines[GAITS["bangbang"].label]
    worst_speed = min(min(p["mean_speed_per_seed"]) for p in speed)
    worst_cot = max(max(p["cost_of_transport_per_seed"]) for p in efficiency)
    slowest_efficient = min(min(p["mean_speed_per_seed"]) for p in efficiency)
    ratio = worst_speed / cosine["mean_speed"]
    return [
        Finding(f"{model}_cosine_speed", model, "the cosine at omega_n swims", cosine["mean_speed"], "L omega_n", src),
        Finding(
            f"{model}_learned_over_cosine",
            model,
            "the slowest speed agent's worst seed over the cosine",
            ratio,
            "x",
            src,
            f">= {SPEED_OVER_COSINE:g}",
            _target(ratio >= SPEED_OVER_COSINE),
        ),
        Finding(
            f"{model}_learned_over_bangbang",
            model,
            "the slowest speed agent's worst seed over bang-bang",
            worst_speed / bangbang["mean_speed"],
            "x",
            src,
            ">= 1",
            _target(worst_speed >= bangbang["mean_speed"]),
        ),
        Finding(
            f"{model}_learned_over_optimum",
            model,
            "the slowest speed agent's worst seed over the direct optimum",
            worst_speed / optimum,
            "x",
            src,
        ),
        Finding(
            f"{model}_efficient_cot",
            model,
            "the costliest efficiency agent's worst seed: cost of transport over the cosine's",
            worst_cot / cosine["cost_of_transport"],
            "x",
            src,
            "< 1",
            _target(worst_cot < cosine["cost_of_transport"]),
        ),
        Finding(
            f"{model}_efficient_speed",
            model,
            "the slowest efficiency agent's worst seed over the cosine's speed",
            slowest_efficient / cosine["mean_speed"],
            "x",
            src,
            f">= {MIN_EFFICIENT_SPEED_FRACTION:g}",
            _target(slowest_efficient >= MIN_EFFICIENT_SPEED_FRACTION * cosine["mean_speed"]),
        ),
    ]


def _front(model: str) -> list[Finding]:
    """The efficiency front: does the learned agents' speed-COT front cover every point of the cosine's?"""
    summary = _load(PARETO[model])
    missing = len(summary["cosine_front_points_not_covered"])
    return [
        Finding(
            f"{model}_front",
            model,
            "cosine front points the learned front does not cover",
            missing,
            "points",
            PARETO[model],
            "= 0: the learned front covers the cosine's",
            _target(missing == 0),
        )
    ]


def _held(model: str) -> list[Finding]:
    """The held step (psi = +psi_max from the first step on) against the cosine at omega_n: what doing almost
    nothing swims (compare's baselines)."""
    baselines, _, _ = _policies(model)
    held, cosine = baselines.get(GAITS["held"].label), baselines[GAITS["cosine"].label]
    if held is None:
        return []
    ratio = held["mean_speed"] / cosine["mean_speed"]
    return [Finding(f"{model}_held_over_cosine", model, "the held step over the cosine at omega_n", ratio, "x",
                    COMPARE[model])]  # fmt: skip


def _model_findings(model: str) -> list[Finding]:
    fastest = _fastest_gait(model)
    found = [*fastest, *_cosine_sweep(model), *_learned(model, fastest[0].value), *_front(model), *_held(model)]
    cosine = next(f for f in found if f.id == f"{model}_cosine_speed").value
    beaten = fastest[0].value > cosine
    found.append(
        Finding(
            f"{model}_cosine_is_beaten",
            model,
            "the fastest gait over the cosine at omega_n",
            fastest[0].value / cosine,
            "x",
            fastest[0].source,
            "> 1: the resonant cosine is not the fastest gait",
            _target(beaten),
        )
    )
    return found


def _other_findings() -> list[Finding]:
    designs_src, robustness_src, solve_src = (
        "docs/design/designs/designs.json",
        "docs/robustness/robustness.json",
        "docs/time_to_solve/time_to_solve.json",
    )
    designs = _load(designs_src)
    grid = designs["summaries"][designs["generalist"]]["grid"]
    robustness = _load(robustness_src)["policies"]
    delay = {
        name: next(r for r in rows if r["kind"] == "delay" and r["delay"] == 1) for name, rows in robustness.items()
    }
    solve = {c["config"]: c for c in _load(solve_src)["configs"]}
    fast = solve["configs/ppo_speed_fast.yaml"]
    return [
        Finding(
            "generalist_worst",
            "printed",
            "the design generalist's worst grid design over its direct optimum",
            grid["worst"],
            "x",
            designs_src,
        ),
        *(
            Finding(
                f"delay_{name}",
                "printed",
                f"{name} at one step of delay, over its perfect sensing",
                row["speed_over_nominal"],
                "x",
                robustness_src,
            )
            for name, row in delay.items()
        ),
        Finding(
            "time_to_solve_ppo_fast",
            "printed",
            "PPO (fast config) to 0.98 of the optimum, slowest seed",
            fast["max_s"],
            "s",
            solve_src,
        ),
    ]


TASKS_SOURCE = "docs/tasks.json"


def _task_findings() -> list[Finding]:
    """The feedback tasks' targets (evaluate.py tasks), each judged on the worst learned seed."""
    if not (ROOT / TASKS_SOURCE).exists():
        return []
    return [
        Finding(
            f"task_{t['id']}",
            t["model"],
            t["statement"].removeprefix(f"{t['model']}, "),
            t["ratio"],
            "x",
            TASKS_SOURCE,
            t["comparison"],
            _target(t["verdict"] == REPRODUCED),
        )
        for t in _load(TASKS_SOURCE)["targets"]
    ] + _normalized_findings()


def _normalized_findings() -> list[Finding]:
    """Every learned run's and MPPI's normalised score (0: the task's trivial reference, 1: its bound)."""
    found = []
    for n in _load(TASKS_SOURCE).get("normalized", []):
        if n["kind"] not in ("learned", "planner"):
            continue
        start = "" if n["start"] == get_task(n["task"]).starts[0] else f"_{n['start']}"
        label = get_task(n["task"]).label + ("" if not start else f", from {n['start']}")
        who = FAMILY_LABELS.get(n["policy"], n["policy"].removeprefix("learned_").upper())
        found.append(
            Finding(
                f"task_{n['model']}_{n['task']}{start}_{n['policy']}_normalized",
                n["model"],
                f"{label}: {who} normalised score",
                n["normalized"],
                "",
                TASKS_SOURCE,
            )
        )
    return found


def findings() -> list[Finding]:
    model_findings = [f for m in models() if m.name in COMPARE for f in _model_findings(m.name)]
    return model_findings + _other_findings() + _task_findings()
