"""``evaluate.py compare``: learned policies against the baselines, on the same seeds and episode length."""

from __future__ import annotations

import json
import re
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import BangBangPolicy, CosinePolicy, ZeroPolicy
from agents.metrics import GaitMetrics, Trajectory, gait_metrics
from agents.rollout import rollout_episodes
from swimmer_env.core import DEFAULT_MAX_EPISODE_STEPS, DEFAULT_STEPS_PER_PERIOD, control_interval
from swimmer_env.params import SwimmerParams

from .plotting import plt, save

SWEEP_RATIOS = tuple(np.round(np.arange(0.5, 2.0001, 0.1), 2))
METRIC_LABELS = OrderedDict(
    [
        ("mean_speed", "mean u"),
        ("mean_speed_body_lengths_per_s", "mean speed [L/s]"),
        ("efficiency_eta", "eta"),
        ("cost_of_transport", "COT"),
        ("mean_power_in", "mean P_in"),
        ("distance", "distance [L]"),
        ("deformation_amplitude", "amplitude of b"),
        ("dominant_frequency_ratio", "f / f_n"),
    ]
)


@dataclass
class PolicyResult:
    name: str
    kind: str  # "baseline" or "learned"
    per_model: list[list[GaitMetrics]]  # [model][episode]
    example: Trajectory
    details: dict[str, Any] = field(default_factory=dict)

    def model_means(self, key: str) -> np.ndarray:
        values = [[getattr(m, key) for m in episodes] for episodes in self.per_model]
        return np.array([np.mean(v) if np.all(np.isfinite(v)) else float("nan") for v in values])

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "kind": self.kind, "n_models": len(self.per_model), **self.details}
        for key in METRIC_LABELS:
            values = self.model_means(key)
            out[key] = float(np.mean(values))
            out[f"{key}_std_across_seeds"] = float(np.std(values)) if len(values) > 1 else 0.0
            out[f"{key}_per_seed"] = [float(v) for v in values]
        return out


def _group_name(path: Path) -> str:
    return path.parent.name if re.fullmatch(r"seed\d+", path.name) else path.name


def best_cosine_ratio(seed: int, max_steps: int) -> tuple[float, list[dict[str, float]]]:
    """The frequency ratio of the fastest full-amplitude cosine through the env (one seed)."""
    params = SwimmerParams()
    dt = control_interval(params, DEFAULT_STEPS_PER_PERIOD)
    rows = []
    for ratio in SWEEP_RATIOS:
        traj = rollout_episodes(CosinePolicy(ratio, dt=dt), [seed], max_episode_steps=max_steps)[0]
        metrics = gait_metrics(traj, params, dt, DEFAULT_STEPS_PER_PERIOD)
        rows.append(
            {
                "frequency_ratio": float(ratio),
                "mean_speed": metrics.mean_speed,
                "cost_of_transport": metrics.cost_of_transport,
            }
        )
    best = max(rows, key=lambda r: r["mean_speed"])
    return best["frequency_ratio"], rows


def evaluate_policy_on_seeds(policy, seeds, env_kwargs=None, obs_transform=None, max_steps=DEFAULT_MAX_EPISODE_STEPS):
    params = SwimmerParams(**{k: v for k, v in (env_kwargs or {}).items() if k in SwimmerParams.__dataclass_fields__})
    steps_per_period = (env_kwargs or {}).get("steps_per_period", DEFAULT_STEPS_PER_PERIOD)
    dt = control_interval(params, steps_per_period)
    kwargs = {k: v for k, v in (env_kwargs or {}).items() if k != "max_episode_steps"}
    trajs = rollout_episodes(policy, seeds, env_kwargs=kwargs, max_episode_steps=max_steps, obs_transform=obs_transform)
    return [gait_metrics(t, params, dt, steps_per_period) for t in trajs], trajs


def run_compare(
    run_dirs: list[Path], episodes: int, out: Path, first_seed: int = 1000, model_file: str = "model.zip"
) -> int:
    from agents.runs import load_run

    out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(first_seed, first_seed + episodes))
    max_steps = DEFAULT_MAX_EPISODE_STEPS
    dt = control_interval(SwimmerParams(), DEFAULT_STEPS_PER_PERIOD)
    results: list[PolicyResult] = []

    ratio, sweep = best_cosine_ratio(first_seed, max_steps)
    baselines = [
        ("cosine at omega_n", CosinePolicy(1.0, dt=dt), {"frequency_ratio": 1.0}),
        (f"best cosine (ratio {ratio:.1f})", CosinePolicy(ratio, dt=dt), {"frequency_ratio": ratio}),
        ("bang-bang", BangBangPolicy(), {}),
        ("zero", ZeroPolicy(), {}),
    ]
    for name, policy, details in baselines:
        metrics, trajs = evaluate_policy_on_seeds(policy, seeds, max_steps=max_steps)
        results.append(PolicyResult(name, "baseline", [metrics], trajs[0], details))

    groups: OrderedDict[str, list] = OrderedDict()
    for path in run_dirs:
        groups.setdefault(_group_name(Path(path)), []).append(load_run(path, model_file))
    for name, runs in groups.items():
        per_model, example = [], None
        for run in runs:
            env_kwargs = dict(run.config["env"]["kwargs"])
            # evaluate on the same episode length as the baselines whatever the training length was
            metrics, trajs = evaluate_policy_on_seeds(run, seeds, env_kwargs, max_steps=max_steps)
            per_model.append(metrics)
            example = example or trajs[0]
        results.append(
            PolicyResult(
                name,
                "learned",
                per_model,
                example,
                {
                    "algo": runs[0].config["algo"],
                    "reward": runs[0].config["env"]["kwargs"].get("reward", "speed"),
                    "runs": [str(r.path) for r in runs],
                },
            )
        )

    summaries = [r.summary() for r in results]
    cosine_speed = summaries[0]["mean_speed"]
    cosine_cot = summaries[0]["cost_of_transport"]
    for s in summaries:
        s["speed_over_cosine"] = s["mean_speed"] / cosine_speed
        s["cot_over_cosine"] = s["cost_of_transport"] / cosine_cot if np.isfinite(s["cost_of_transport"]) else None
    report = {
        "seeds": seeds,
        "episode_steps": max_steps,
        "steady_window": "whole natural periods of the second half of each episode",
        "cosine_sweep": sweep,
        "policies": summaries,
    }
    (out / "compare.json").write_text(json.dumps(report, indent=2, default=_json_default))
    table = markdown_table(summaries)
    (out / "compare.md").write_text(table + "\n")
    print(table)
    _plots(out, results, summaries)
    print(f"wrote {out}/compare.md, compare.json and plots")
    return 0


def _json_default(value):
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return str(value)


def markdown_table(summaries: list[dict[str, Any]]) -> str:
    header = ["policy", "seeds", *METRIC_LABELS.values(), "speed / cosine", "COT / cosine"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for s in summaries:
        cells = [s["name"], str(s["n_models"])]
        for key in METRIC_LABELS:
            value, spread = s[key], s[f"{key}_std_across_seeds"]
            if not np.isfinite(value):
                cells.append("-")
            elif s["n_models"] > 1:
                cells.append(f"{value:.4g} ± {spread:.2g}")
            else:
                cells.append(f"{value:.4g}")
        cells.append(f"{s['speed_over_cosine']:.3f}")
        cells.append(
            "-"
            if s["cot_over_cosine"] is None or not np.isfinite(s["cot_over_cosine"])
            else f"{s['cot_over_cosine']:.3f}"
        )
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _plots(out: Path, results: list[PolicyResult], summaries: list[dict[str, Any]]) -> None:
    params = SwimmerParams()
    omega = params.natural_frequency_rad_s
    period_steps = DEFAULT_STEPS_PER_PERIOD
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    fig, ax = plt.subplots(figsize=(10, 4.5))
    for i, r in enumerate(results):
        ax.plot(r.example.t / omega, r.example.u * omega, color=colors[i % len(colors)], label=r.name, lw=1.2)
    ax.set(xlabel="time [s]", ylabel="speed U/L [body lengths / s]", title="Speed against time (first evaluation seed)")
    ax.legend(fontsize=8, ncol=2)
    save(fig, out / "speed_vs_time.png")

    moving = [r for r in results if r.name != "zero"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for r in moving:
        last = slice(len(r.example.t) - 2 * period_steps, len(r.example.t))
        t = (r.example.t[last] - r.example.t[last][0]) / (2 * np.pi / params.natural_frequency)
        color = colors[results.index(r) % len(colors)]
        axes[0].step(t, r.example.psi[last] / params.psi_max, where="post", color=color, label=r.name)
        axes[1].plot(t, r.example.b[last], color=color, label=r.name)
    axes[0].set(ylabel="psi / psi_max")
    fig.suptitle("The gait over the last two natural periods (first evaluation seed)", fontsize=11)
    axes[1].axhline(params.b0, color="k", lw=0.8, ls=":", label="hull (b0)")
    axes[1].set(xlabel="time [natural periods]", ylabel="b = B / L")
    axes[0].legend(fontsize=8, ncol=3, loc="lower center", bbox_to_anchor=(0.5, 1.08))
    save(fig, out / "gait.png")

    fig, ax = plt.subplots(figsize=(6.5, 5))
    for r in moving:
        steady = slice(len(r.example.t) // 2, None)
        ax.plot(
            r.example.b[steady],
            r.example.bdot[steady],
            ".-",
            ms=2,
            lw=0.8,
            color=colors[results.index(r) % len(colors)],
            label=r.name,
        )
    ax.axvline(params.b0, color="k", lw=0.8, ls=":")
    ax.set(
        xlabel="b = B / L",
        ylabel="db/dt [per 1/omega_n]",
        title="Phase portrait (steady half, sampled at the control rate)",
    )
    ax.legend(fontsize=8)
    save(fig, out / "phase_portrait.png")

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    names = [s["name"] for s in summaries]
    x = np.arange(len(names))
    for ax, key, label in (
        (axes[0], "mean_speed_body_lengths_per_s", "mean speed [L/s]"),
        (axes[1], "cost_of_transport", "cost of transport (positive energy per L)"),
        (axes[2], "efficiency_eta", "eta = P_tow / P_in"),
    ):
        values = np.array([s[key] if np.isfinite(s[key]) else 0.0 for s in summaries])
        spread = np.array([s[f"{key}_std_across_seeds"] for s in summaries])
        ax.bar(x, values, yerr=spread, capsize=3, color=[colors[i % len(colors)] for i in range(len(names))])
        for i, s in enumerate(summaries):
            if s["n_models"] > 1:
                ax.plot(np.full(s["n_models"], i), s[f"{key}_per_seed"], "k.", ms=4)
        ax.set_xticks(x, names, rotation=35, ha="right", fontsize=8)
        ax.set_title(label)
    axes[0].set_ylabel("U / L [body lengths / s]")
    axes[1].set_ylabel("mean (psi bdot)^+ / mean u")
    axes[2].set_ylabel("eta [-]")
    fig.suptitle(
        "Steady-state gait metrics (bars: mean over seeds, dots: each seed, whiskers: std across seeds)", fontsize=10
    )
    save(fig, out / "summary.png")
