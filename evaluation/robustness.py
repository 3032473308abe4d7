"""``evaluate.py robustness RUN_DIR ...``: learned gaits and the baselines under the sensing a real vehicle
has: sensor noise (a fraction of each observation's typical range), actuator delay (control steps) and a
size sensor only (``swimmer_env.sensing.SensedGait``), each policy on its own vehicle through the batched
runner and the one metrics function.
"""

from __future__ import annotations

import json
from collections import OrderedDict
from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import GAITS
from evaluation.designs.compute import group_runs
from evaluation.pages import cell
from evaluation.plots import plt, save
from swimmer_env.sensing import COMPONENTS, SensedGait
from swimmer_env.vehicle import Vehicle

NOISE_LEVELS = (0.0, 0.025, 0.05, 0.1)
DELAYS = (0, 1, 2, 3)


def conditions() -> list[dict[str, Any]]:
    every = list(COMPONENTS)
    rows = [{"kind": "noise", "noise": n, "delay": 0, "observed": every} for n in NOISE_LEVELS]
    rows += [{"kind": "delay", "noise": 0.0, "delay": d, "observed": every} for d in DELAYS[1:]]
    rows.append({"kind": "b only", "noise": 0.0, "delay": 0, "observed": ["b"]})
    return rows


def _sensed(gait, condition: dict[str, Any], unknown_speed: float, seed: int) -> SensedGait:
    return SensedGait(gait, condition["noise"], condition["delay"], tuple(condition["observed"]), unknown_speed, seed)


def _measure(gait, vehicle: Vehicle, seeds: list[int], condition: dict[str, Any], unknown_speed: float) -> dict:
    metrics, _ = vehicle.measure(_sensed(gait, condition, unknown_speed, seeds[0]), seeds, record="window")
    speed = np.where(metrics.steady, metrics.mean_speed, np.nan)
    return {
        "mean_speed": float(np.mean(metrics.mean_speed)),
        "steady_fraction": float(np.mean(metrics.steady)),
        "cost_of_transport": float(np.mean(metrics.cost_of_transport)) if np.all(np.isfinite(speed)) else float("nan"),
    }


def policies(run_dirs: list[Path]) -> OrderedDict[str, tuple[list, list[Vehicle], list[float]]]:
    """name -> (gaits, the vehicle of each, the unknown-speed value of each) for the baselines and every
    group of runs."""
    default = Vehicle.from_env_kwargs({})
    out: OrderedDict[str, tuple[list, list[Vehicle], list[float]]] = OrderedDict()
    for name in ("cosine", "bangbang"):
        out[GAITS[name].label] = ([GAITS[name].make()], [default], [0.0])
    for name, runs in group_runs(run_dirs).items():
        vehicles = [Vehicle.from_env_kwargs(r.env_kwargs) for r in runs]
        unknown = [float(r.obs_mean[0]) if r.obs_mean is not None else 0.0 for r in runs]
        out[f"{name} ({runs[0].config.algo.upper()})"] = (runs, vehicles, unknown)
    return out


def run_robustness(run_dirs: list[Path], seeds: list[int]) -> dict[str, Any]:
    results: dict[str, list[dict[str, Any]]] = {}
    for name, (gaits, vehicles, unknown) in policies(run_dirs).items():
        rows = []
        for condition in conditions():
            per_run = [_measure(g, v, seeds, condition, u) for g, v, u in zip(gaits, vehicles, unknown, strict=True)]
            rows.append(
                {
                    **condition,
                    "mean_speed": float(np.mean([r["mean_speed"] for r in per_run])),
                    "mean_speed_per_run": [r["mean_speed"] for r in per_run],
                    "cost_of_transport": float(np.mean([r["cost_of_transport"] for r in per_run])),
                    "steady_fraction": float(np.mean([r["steady_fraction"] for r in per_run])),
                }
            )
        nominal = rows[0]["mean_speed"]
        for row in rows:
            row["speed_over_nominal"] = row["mean_speed"] / nominal if nominal else float("nan")
        results[name] = rows
    return {"seeds": seeds, "policies": results}


def markdown(report: dict[str, Any]) -> str:
    names = list(report["policies"])
    head = "| condition | " + " | ".join(names) + " |"
    lines = [
        "Mean steady speed U / (L omega_n) (in brackets: over the same policy with perfect sensing) and cost of transport:",
        "",
        head,
        "|" + "---|" * (len(names) + 1),
    ]
    for i, condition in enumerate(conditions()):
        label = {
            "noise": f"sensor noise {100 * condition['noise']:g} %",
            "delay": f"delay {condition['delay']} step(s)",
        }.get(condition["kind"], "size sensor only (bdot by difference, u unknown)")
        cells = []
        for name in names:
            row = report["policies"][name][i]
            cells.append(
                f"{cell(row['mean_speed'])} ({cell(row['speed_over_nominal'])}), COT {cell(row['cost_of_transport'])}"
            )
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(path: Path, report: dict[str, Any]) -> None:
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for name, rows in report["policies"].items():
        noise = [r for r in rows if r["kind"] == "noise"]
        delay = [rows[0]] + [r for r in rows if r["kind"] == "delay"]
        for col, (subset, key, scale) in enumerate(((noise, "noise", 100.0), (delay, "delay", 1.0))):
            x = [scale * r[key] for r in subset]
            axes[0, col].plot(x, [r["mean_speed"] for r in subset], "o-", label=name)
            axes[1, col].plot(x, [r["cost_of_transport"] for r in subset], "o-", label=name)
    for row, ylabel in enumerate(("mean speed U / (L omega_n)", "cost of transport")):
        axes[row, 0].set(xlabel="sensor noise [% of each observation's typical range]", ylabel=ylabel)
        axes[row, 1].set(xlabel="actuator delay [control steps]", ylabel=ylabel)
    axes[0, 0].set_title("Sensor noise")
    axes[0, 1].set_title("Actuator delay")
    axes[0, 1].legend(fontsize=7)
    fig.suptitle("Steady speed and cost of transport under imperfect sensing and actuation")
    save(fig, path)


def write_report(out: Path, report: dict[str, Any], command: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    report = {**report, "command": command, "conditions": conditions()}
    (out / "robustness.json").write_text(json.dumps(report, indent=2) + "\n")
    plot(out / "robustness.png", report)
    (out / "robustness.md").write_text(f"Generated by `{command}`.\n\n" + markdown(report))


def _row(rows: list[dict[str, Any]], kind: str, **match) -> dict[str, Any]:
    return next(r for r in rows if r["kind"] == kind and all(r[k] == v for k, v in match.items()))


def takeaways(report: dict[str, Any]) -> list[str]:
    """What the table says, one computed line per policy: the share of its own nominal speed it keeps."""
    lines = []
    for name, rows in report["policies"].items():
        noise, delay, size = _row(rows, "noise", noise=0.1), _row(rows, "delay", delay=3), _row(rows, "b only")
        lines.append(
            f"- {name}: keeps {noise['speed_over_nominal']:.3f} of its speed at 10 % sensor noise, "
            f"{delay['speed_over_nominal']:.3f} with 3 steps of delay, {size['speed_over_nominal']:.3f} with a size "
            f"sensor only (mean u {rows[0]['mean_speed']:.3f} with perfect sensing)."
        )
    return lines


def write_page(out: Path, page: Path) -> None:
    """docs/robustness.md from the report in ``out``."""
    report = json.loads((out / "robustness.json").read_text())
    rows = report["policies"]
    noisy = [n for n in rows if "noisy" in n]
    lines = [
        "# Robustness: the sensing and actuation a real vehicle has",
        "",
        f"Generated by `python evaluate.py pages robustness` from `{report['command']}` "
        f"({len(report['seeds'])} evaluation seeds per policy and condition, steady second half of 32-period runs).",
        "Sensor noise is Gaussian, a fraction of each observation's typical range (u: 3 L omega_n; b: the stroke",
        "2 psi_max / k_s the excitation bound allows; bdot: that stroke per natural time unit); delay holds each",
        "command for whole control steps; 'size sensor only' measures b, takes bdot as its backward difference",
        "and gives a trained policy its normalisation mean for u. A dash: a seed was not steady (no COT).",
        "",
        markdown(report),
        "![robustness](robustness/robustness.png)",
        "",
        "## What it means for a vehicle designer",
        "",
        *takeaways(report),
    ]
    for name in noisy:
        delay1 = _row(rows[name], "delay", delay=1)["mean_speed"]
        lines.append(
            f"- {name} was trained with 5 % noise and 1 step of delay: at 1 step of delay it swims {delay1:.3f}, against "
            + ", ".join(
                f"{other} {_row(rows[other], 'delay', delay=1)['mean_speed']:.3f}" for other in rows if other != name
            )
            + "."
        )
    page.write_text("\n".join(lines) + "\n")
