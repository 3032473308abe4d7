"""The figures of ``evaluate.py compare``: speed against time, the gait, the phase portrait, the summary
bars. Each policy's example is swimmer 0 (the first evaluation seed) of its recorded run."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from evaluation.plots import plt, save
from swimmer_env.params import SwimmerParams


def _colors() -> list[str]:
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]


def _trace(result: Any, name: str) -> np.ndarray:
    return result.example[name][:, 0]


def plot_speed(out: Path, params: SwimmerParams, results: list) -> None:
    omega = params.natural_frequency_rad_s
    colors = _colors()
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for i, r in enumerate(results):
        ax.plot(_trace(r, "t") / omega, _trace(r, "u") * omega, color=colors[i % len(colors)], label=r.name, lw=1.2)
    ax.set(xlabel="time [s]", ylabel="speed U/L [body lengths / s]", title="Speed against time (first evaluation seed)")
    ax.legend(fontsize=8, ncol=2)
    save(fig, out / "speed_vs_time.png")


def plot_gait(out: Path, params: SwimmerParams, results: list, period_steps: int) -> None:
    colors = _colors()
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for i, r in enumerate(results):
        if r.name == "zero":
            continue
        t, psi, b = _trace(r, "t"), _trace(r, "psi"), _trace(r, "b")
        last = slice(len(t) - 2 * period_steps, len(t))
        periods = (t[last] - t[last][0]) / params.natural_period
        color = colors[i % len(colors)]
        axes[0].step(periods, psi[last] / params.psi_max, where="post", color=color, label=r.name)
        axes[1].plot(periods, b[last], color=color, label=r.name)
    axes[0].set(ylabel="psi / psi_max")
    fig.suptitle("The gait over the last two natural periods (first evaluation seed)", fontsize=11)
    axes[1].axhline(params.b0, color="k", lw=0.8, ls=":", label="hull (b0)")
    axes[1].set(xlabel="time [natural periods]", ylabel="b = B / L")
    axes[0].legend(fontsize=8, ncol=3, loc="lower center", bbox_to_anchor=(0.5, 1.08))
    save(fig, out / "gait.png")


def plot_phase_portrait(out: Path, params: SwimmerParams, results: list) -> None:
    colors = _colors()
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for i, r in enumerate(results):
        if r.name == "zero":
            continue
        b, bdot = _trace(r, "b"), _trace(r, "bdot")
        steady = slice(len(b) // 2, None)
        ax.plot(b[steady], bdot[steady], ".-", ms=2, lw=0.8, color=colors[i % len(colors)], label=r.name)
    ax.axvline(params.b0, color="k", lw=0.8, ls=":")
    ax.set(
        xlabel="b = B / L",
        ylabel="db/dt [per 1/omega_n]",
        title="Phase portrait (steady half, sampled at the control rate)",
    )
    ax.legend(fontsize=8)
    save(fig, out / "phase_portrait.png")


def plot_summary(out: Path, summaries: list[dict[str, Any]]) -> None:
    colors = _colors()
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    names = [s["name"] for s in summaries]
    x = np.arange(len(names))
    panels = (
        ("mean_speed_body_lengths_per_s", "mean speed [L/s]", "U / L [body lengths / s]"),
        ("cost_of_transport", "cost of transport (positive energy per L)", "mean (psi bdot)^+ / mean u"),
        ("efficiency_eta", "eta = P_tow / P_in", "eta [-]"),
    )
    for ax, (key, title, ylabel) in zip(axes, panels, strict=True):
        values = np.array([s[key] if np.isfinite(s[key]) else 0.0 for s in summaries])
        spread = np.array([s[f"{key}_std_across_seeds"] for s in summaries])
        ax.bar(x, values, yerr=spread, capsize=3, color=[colors[i % len(colors)] for i in range(len(names))])
        for i, s in enumerate(summaries):
            if s["n_models"] > 1:
                ax.plot(np.full(s["n_models"], i), s[f"{key}_per_seed"], "k.", ms=4)
        ax.set_xticks(x, names, rotation=35, ha="right", fontsize=8)
        ax.set(title=title, ylabel=ylabel)
    fig.suptitle(
        "Steady-state gait metrics (bars: mean over seeds, dots: each seed, whiskers: std across seeds)", fontsize=10
    )
    save(fig, out / "summary.png")


def plot_compare(out: Path, params: SwimmerParams, results: list, summaries: list[dict[str, Any]]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    period_steps = results[0].example.period_steps
    plot_speed(out, params, results)
    plot_gait(out, params, results, period_steps)
    plot_phase_portrait(out, params, results)
    plot_summary(out, summaries)
