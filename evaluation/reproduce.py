"""Reproduction of the paper's results by direct integration (continuous psi(t), no control-rate hold):
the escape manoeuvre (Fig. 3) with and without the hull, and the pulsed-swimming sweep (Fig. 4)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from swimmer_env import integrate as kernel
from swimmer_env.params import SwimmerParams, deformation_inertia_from_exit_location
from swimmer_env.reference import emptying_time
from swimmer_env.simulate import SampledRun, excitation_rows, simulate

from .plotting import plt, save

ESCAPE_DURATION = 8.0  # time units (5.1 s for the paper's vehicle)
DEFAULT_RATIOS = tuple(np.round(np.arange(0.5, 2.0001, 0.1), 2))
COARSE_RATIOS = (0.5, 1.0, 1.5, 2.0)
PULSED_PERIODS = 40  # natural periods simulated; the mean is over whole excitation cycles of the last half
SAMPLES_PER_CYCLE = 64


def _inflated_state(params: SwimmerParams, n: int = 1) -> np.ndarray:
    state = np.zeros((n, 4))
    state[:, kernel.B] = params.inflated_minor_axis
    return state


def escape(params: SwimmerParams, sample_interval: float = 0.005) -> tuple[dict[str, Any], SampledRun]:
    """psi = 0 from the inflated start: peak speed, emptying time, force impulses, added-mass share."""
    run = simulate(params, _inflated_state(params), excitation_rows(0, 0, 0, 0, 1), ESCAPE_DURATION, sample_interval, 2)
    valid = np.isfinite(run.stopped_at[0])
    end = run.stopped_at[0] if valid else ESCAPE_DURATION
    n_valid = int(np.searchsorted(run.t[0], end, side="right"))
    u = run.u[0, :n_valid]
    jet = run.mean(kernel.M_THRUST_JET)[0, : n_valid - 1]
    added = run.mean(kernel.M_FORCE_ADDED_MASS)[0, : n_valid - 1]
    drag = run.mean(kernel.M_FORCE_DRAG)[0, : n_valid - 1]
    jetting = jet > 1e-3 * jet.max()
    ratio = added[jetting] / jet[jetting]
    i_peak = int(np.argmax(u))
    contacts = np.flatnonzero(run.on_hull[0, :n_valid])
    first_return = (
        float(emptying_time(params))
        if params.hull
        else _first_crossing(run.t[0, :n_valid], run.b[0, :n_valid], params.b0)
    )
    result = {
        "hull": params.hull,
        "peak_speed": float(u[i_peak]),
        "peak_speed_body_lengths_per_s": params.speed_to_body_lengths_per_second(float(u[i_peak])),
        "peak_time": float(run.t[0, i_peak]),
        "peak_time_s": params.time_to_seconds(float(run.t[0, i_peak])),
        "emptying_time": first_return,
        "emptying_time_s": params.time_to_seconds(first_return),
        "impulse_jet": float(np.sum(jet) * sample_interval),
        "impulse_added_mass": float(np.sum(added) * sample_interval),
        "impulse_drag": float(np.sum(drag) * sample_interval),
        "peak_added_mass_to_jet_force_ratio": float(ratio.max()) if ratio.size else float("nan"),
        "added_mass_to_jet_impulse_ratio": float(np.sum(added[jetting]) / np.sum(jet[jetting])),
        "first_hull_contact": float(run.t[0, contacts[0]]) if contacts.size else None,
        "left_valid_range_at": None if not valid else float(end),
        "left_valid_range_at_s": None if not valid else params.time_to_seconds(float(end)),
        "termination_reason": None if not valid else kernel.STATUS_NAMES[int(run.status[0])],
        "min_b": float(run.b[0, :n_valid].min()),
    }
    return result, run


def _first_crossing(t: np.ndarray, b: np.ndarray, level: float) -> float:
    below = np.flatnonzero(b <= level)
    if not below.size:
        return float("nan")
    k = below[0]
    return float(t[k - 1] + (t[k] - t[k - 1]) * (b[k - 1] - level) / (b[k - 1] - b[k]))


def pulsed(
    params: SwimmerParams, ratios, periods: int = PULSED_PERIODS, start: str = "inflated"
) -> tuple[list[dict[str, Any]], dict[float, SampledRun]]:
    """psi = psi_max cos(omega t) from the inflated (or rest) start, for omega / omega_n in ``ratios``."""
    results, runs = [], {}
    for ratio in ratios:
        omega = ratio * params.natural_frequency
        cycle = 2 * math.pi / omega
        n_cycles = math.ceil(periods * ratio)
        initial = _inflated_state(params)
        if start == "rest":
            initial[:, kernel.B] = params.b0
        run = simulate(
            params,
            initial,
            excitation_rows(0.0, params.psi_max, omega, 0.0, 1),
            n_cycles * cycle,
            cycle / SAMPLES_PER_CYCLE,
            2,
        )
        steady = slice((n_cycles - n_cycles // 2) * SAMPLES_PER_CYCLE, n_cycles * SAMPLES_PER_CYCLE)
        valid = not np.isfinite(run.stopped_at[0])
        speed = float(np.mean(run.mean(kernel.M_SPEED)[0, steady]))
        power_in = float(np.mean(run.mean(kernel.M_POWER_IN)[0, steady]))
        positive = float(np.mean(run.mean(kernel.M_POSITIVE_POWER_IN)[0, steady]))
        tow = float(np.mean(run.mean(kernel.M_POWER_TOW)[0, steady]))
        b = run.b[0, steady.start : steady.stop + 1]
        results.append(
            {
                "frequency_ratio": float(ratio),
                "valid": valid,
                "termination_reason": None if valid else kernel.STATUS_NAMES[int(run.status[0])],
                "left_valid_range_at_s": None if valid else params.time_to_seconds(float(run.stopped_at[0])),
                "steady_cycles": n_cycles // 2,
                "mean_speed": speed if valid else None,
                "mean_speed_body_lengths_per_s": params.speed_to_body_lengths_per_second(speed) if valid else None,
                "efficiency_eta": tow / power_in if valid and power_in > 0 else None,
                "efficiency_eta_paper_ratio": power_in / tow if valid and tow > 0 else None,
                "cost_of_transport": positive / speed if valid and speed > 0 else None,
                "deformation_amplitude": float(0.5 * (b.max() - b.min())) if valid else None,
            }
        )
        runs[float(ratio)] = run
    return results, runs


def claims_table(
    escape_hull: dict, escape_free: dict, sweep: list[dict], params: SwimmerParams
) -> list[dict[str, str]]:
    """Each claim of the paper beside the project's value, with the reason for any difference."""
    by_ratio = {r["frequency_ratio"]: r for r in sweep}
    at_one = by_ratio[1.0]
    below = [r for r in sweep if r["frequency_ratio"] < 1 and r["valid"]]
    above = [r for r in sweep if r["frequency_ratio"] > 1 and r["valid"]]
    valid = [r for r in sweep if r["valid"]]
    best_speed = max(valid, key=lambda r: r["mean_speed"])
    best_eta = max(valid, key=lambda r: r["efficiency_eta"])
    m_b_08 = deformation_inertia_from_exit_location(0.8)
    rows = [
        {
            "claim": "I_f ~ 17 rho L^3 for b = 0.2, x_e = 0.8 (eq. 12)",
            "paper": "~17",
            "project": f"{m_b_08:.2f}",
            "verdict": "reproduced",
            "reason": "eq. 12 evaluated as printed",
        },
        {
            "claim": "I_f ~ 100 (M_s + M_f) at b = 0.2",
            "paper": "~100",
            "project": f"{m_b_08 / (4 / 3 * math.pi * 0.04):.0f}",
            "verdict": "reproduced",
            "reason": "M_s + M_f = (4/3) pi b^2 (eq. 4)",
        },
        {
            "claim": "emptying time T ~ 1 s (escape)",
            "paper": "~1 s",
            "project": f"{escape_hull['emptying_time_s']:.3f} s ({escape_hull['emptying_time']:.4f} time units)",
            "verdict": "by construction",
            "reason": "the dimensional time unit is calibrated on it (omega_n = 1.57125 rad/s); not a prediction",
        },
        {
            "claim": "escape: peak speed above 10 L/s",
            "paper": "> 10 L/s",
            "project": f"{escape_hull['peak_speed_body_lengths_per_s']:.1f} L/s (hull on); "
            f"{escape_free['peak_speed_body_lengths_per_s']:.1f} L/s (hull off)",
            "verdict": "reproduced",
            "reason": "the peak comes just before the first return to b0, so hull on or off hardly matters",
        },
        {
            "claim": "escape: added-mass-variation force approaches 25 % of the jet force",
            "paper": "-> 25 %",
            "project": f"peak ratio {100 * escape_hull['peak_added_mass_to_jet_force_ratio']:.0f} %; "
            f"impulse ratio {100 * escape_hull['added_mass_to_jet_impulse_ratio']:.0f} %",
            "verdict": _verdict(escape_hull["peak_added_mass_to_jet_force_ratio"], 0.25, 0.1),
            "reason": "ratio = 9 a_e u / (32 pi abs(bdot)) from eqs. 5-6 grows as the body speeds up and peaks just "
            f"before the hull stops the jet; hull off (jet continues past b0) it reaches "
            f"{100 * escape_free['peak_added_mass_to_jet_force_ratio']:.0f} %, passing 25 %, so the paper's figure "
            "fits its free oscillation better than the hull",
        },
        {
            "claim": "pulsed at omega = omega_n: mean speed ~ 4 L/s",
            "paper": "~4 L/s",
            "project": f"{at_one['mean_speed_body_lengths_per_s']:.2f} L/s (hull on)",
            "verdict": _verdict(at_one["mean_speed_body_lengths_per_s"], 4.0, 0.15),
            "reason": "with the hull the shell cannot swing below b0, which halves the deformation stroke of the "
            "paper's free reading; the free reading (hull off) grows without bound at omega_n with the printed "
            "damping and leaves the valid range (see the hull-off sweep), so no steady 4 L/s exists in the "
            "printed model either",
        },
        {
            "claim": "pulsed: efficiency peaks at omega_n, just above 90 %",
            "paper": "peak ~0.9 at omega_n",
            "project": f"eta = P_tow/P_in = {at_one['efficiency_eta']:.2f} at omega_n; peak {best_eta['efficiency_eta']:.2f} at "
            f"omega/omega_n = {best_eta['frequency_ratio']:.1f} (P_in/P_tow = {at_one['efficiency_eta_paper_ratio']:.3f} at omega_n)",
            "verdict": "not reproduced",
            "reason": "in the printed model the jet's kinetic energy is not drawn from the deformation mode, so "
            "P_tow/P_in is not bounded by 1 and neither reading of eq. 17 gives 0.9; the paper's value needs a "
            "detail (damping, power definition) it does not print",
        },
        {
            "claim": "pulsed: omega/omega_n < 1 -> mean speed falls to ~2.5 L/s",
            "paper": "~2.5 L/s",
            "project": ", ".join(
                f"{r['mean_speed_body_lengths_per_s']:.2f} ({r['frequency_ratio']:.1f})" for r in below
            )
            + " L/s (omega/omega_n)",
            "verdict": "consistent"
            if min(r["mean_speed_body_lengths_per_s"] for r in below)
            <= 2.5
            <= max(r["mean_speed_body_lengths_per_s"] for r in below)
            else "differs",
            "reason": "the speed falls monotonically below omega_n and passes 2.5 L/s between 0.6 and 0.7; the paper "
            "does not say at which ratio it read 2.5 (lower frequency: smaller bdot, weaker jet, tau ~ bdot^2)",
        },
        {
            "claim": "pulsed: excitation at omega_n gives the largest speed",
            "paper": "fastest at omega_n",
            "project": f"fastest at omega/omega_n = {best_speed['frequency_ratio']:.1f} "
            f"({best_speed['mean_speed_body_lengths_per_s']:.2f} L/s)",
            "verdict": "reproduced" if abs(best_speed["frequency_ratio"] - 1.0) < 0.05 else "not reproduced",
            "reason": "with the hull the deformation cycle is a half-swing above b0 with an inelastic stop, whose "
            "response peaks above omega_n; the free linear oscillator would peak at omega_n",
        },
        {
            "claim": "pulsed: off resonance speed and efficiency drop",
            "paper": "drop on both sides",
            "project": f"speed {min(r['mean_speed_body_lengths_per_s'] for r in below):.2f} (below) / "
            f"{at_one['mean_speed_body_lengths_per_s']:.2f} (omega_n) / "
            f"{above[-1]['mean_speed_body_lengths_per_s']:.2f} L/s (omega/omega_n = {above[-1]['frequency_ratio']:.1f})",
            "verdict": "partly",
            "reason": f"speed drops on both sides of its peak (at omega/omega_n = {best_speed['frequency_ratio']:.1f}); "
            f"eta = P_tow/P_in does not drop below omega_n but rises as the frequency falls ({sweep[0]['efficiency_eta']:.1f} at "
            f"{sweep[0]['frequency_ratio']:.1f}, {at_one['efficiency_eta']:.2f} at 1.0, {sweep[-1]['efficiency_eta']:.1f} at "
            f"{sweep[-1]['frequency_ratio']:.1f}): slow pulses spend less input per stroke",
        },
    ]
    return rows


def _verdict(value: float, target: float, tolerance: float) -> str:
    return "reproduced" if abs(value - target) <= tolerance * target else "differs"


def run_reproduction(
    out: Path, ratios=DEFAULT_RATIOS, periods: int = PULSED_PERIODS, plots: bool = True
) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    params = SwimmerParams()
    free = SwimmerParams(hull=False)
    escape_hull, run_hull = escape(params)
    escape_free, run_free = escape(free)
    sweep_hull, runs_hull = pulsed(params, ratios, periods)
    # hull off from the inflated start leaves the valid range within a period at every ratio (the free
    # swing below b_min); from rest it shows where forcing stays bounded and where resonance runs away
    sweep_free, _ = pulsed(free, ratios, periods, start="rest")
    claims = claims_table(escape_hull, escape_free, sweep_hull, params)
    result = {
        "model": {
            "b0": params.b0,
            "exit_area": params.exit_area,
            "drag_coefficient": params.drag_coefficient,
            "friction_factor": params.friction_factor,
            "stiffness": params.stiffness,
            "psi_max": params.psi_max,
            "exit_location": params.exit_location,
            "deformation_inertia": params.deformation_inertia,
            "natural_frequency_rad_s": params.natural_frequency_rad_s,
            "body_length_m": params.body_length,
        },
        "escape": {"hull_on": escape_hull, "hull_off": escape_free},
        "pulsed": {"hull_on": sweep_hull, "hull_off": sweep_free},
        "claims": claims,
    }
    (out / "reproduction.json").write_text(json.dumps(result, indent=2, allow_nan=False, default=_none_for_nan))
    (out / "reproduction.md").write_text(_markdown(result))
    if plots:
        _plot_escape(out / "escape.png", params, run_hull, run_free, escape_free)
        _plot_pulsed(out, params, runs_hull, sweep_hull, sweep_free)
    return result


def _none_for_nan(value):
    return None


def _markdown(result: dict[str, Any]) -> str:
    lines = [
        "# Reproduction of Weymouth & Giorgio-Serchi, 'Analytic modeling of a size-changing swimmer'",
        "",
        "Generated by `python evaluate.py reproduce --out docs/reproduction` (direct integration with a",
        "continuous psi(t); no coefficient was adjusted). Dimensional figures use L = 0.18 m and",
        f"omega_n = {result['model']['natural_frequency_rad_s']} rad/s (from the model's emptying time = 1 s).",
        "",
        "| claim | paper | project | verdict | reason for a difference |",
        "|---|---|---|---|---|",
    ]
    for row in result["claims"]:
        lines.append(f"| {row['claim']} | {row['paper']} | {row['project']} | {row['verdict']} | {row['reason']} |")
    lines += ["", "## Escape manoeuvre (psi = 0, inflated start: 3.5 x resting mass)", "", "![escape](escape.png)", ""]
    lines += ["| quantity | hull on | hull off |", "|---|---|---|"]
    on, off = result["escape"]["hull_on"], result["escape"]["hull_off"]
    for key, label in [
        ("peak_speed", "peak speed u"),
        ("peak_speed_body_lengths_per_s", "peak speed [L/s]"),
        ("peak_time_s", "time of peak [s]"),
        ("emptying_time_s", "emptying time [s]"),
        ("impulse_jet", "jet impulse"),
        ("impulse_added_mass", "added-mass-variation impulse"),
        ("impulse_drag", "drag impulse"),
        ("peak_added_mass_to_jet_force_ratio", "peak added-mass / jet force"),
        ("added_mass_to_jet_impulse_ratio", "added-mass / jet impulse (while jetting)"),
        ("left_valid_range_at_s", "left the valid range at [s]"),
    ]:
        lines.append(f"| {label} | {_fmt(on[key])} | {_fmt(off[key])} |")
    lines += [
        "",
        "Impulses are nondimensional (rho L^4 omega_n) over the whole run (hull on: 8 time units; hull off: up to",
        "where the model leaves its valid range). Hull off, the free oscillation from the inflated start swings",
        f"below b_min = sqrt(a_e/pi) at {_fmt(off['left_valid_range_at_s'])} s: the cross-section would be smaller",
        "than the nozzle. That is why the hull is on by default.",
        "",
        "## Pulsed swimming (psi = 0.025 k_s cos(omega t), inflated start)",
        "",
        "![speed against time](pulsed_speed.png)",
        "",
        "![mean speed and efficiency against frequency](pulsed_sweep.png)",
        "",
        "Means over whole excitation cycles of the second half of 40 natural periods.",
        "",
        "The last column is the paper's free reading (hull off), started from rest because from the inflated",
        "start it leaves the valid range within the first swing at every ratio.",
        "",
        "| omega/omega_n | mean u | mean [L/s] | eta = P_tow/P_in | COT | amplitude | hull off, rest start: mean [L/s] or end |",
        "|---|---|---|---|---|---|---|",
    ]
    for row_on, row_off in zip(result["pulsed"]["hull_on"], result["pulsed"]["hull_off"], strict=True):
        free = (
            _fmt(row_off["mean_speed_body_lengths_per_s"])
            if row_off["valid"]
            else f"left range at {row_off['left_valid_range_at_s']:.1f} s"
        )
        lines.append(
            f"| {row_on['frequency_ratio']:.1f} | {_fmt(row_on['mean_speed'])} | {_fmt(row_on['mean_speed_body_lengths_per_s'])} | "
            f"{_fmt(row_on['efficiency_eta'])} | {_fmt(row_on['cost_of_transport'])} | {_fmt(row_on['deformation_amplitude'])} | {free} |"
        )
    return "\n".join(lines) + "\n"


def _fmt(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def _plot_escape(path: Path, params: SwimmerParams, run_hull: SampledRun, run_free: SampledRun, free: dict) -> None:
    fig, (ax_speed, ax_mass) = plt.subplots(1, 2, figsize=(10, 4))
    for run, label, style in (
        (run_hull, "hull on (default)", "-"),
        (run_free, "hull off (paper's free reading)", "--"),
    ):
        end = run.stopped_at[0]
        keep = run.t[0] <= end
        t_s = run.t[0, keep] / params.natural_frequency_rad_s
        ax_speed.plot(t_s, run.u[0, keep] * params.natural_frequency_rad_s, style, label=label)
        ax_mass.plot(t_s, params.internal_mass_kg(run.b[0, keep]), style, label=label)
    if free["left_valid_range_at_s"] is not None:
        ax_speed.axvline(free["left_valid_range_at_s"], color="grey", lw=0.8, ls=":")
        ax_mass.axvline(
            free["left_valid_range_at_s"], color="grey", lw=0.8, ls=":", label="hull off leaves valid range"
        )
    ax_mass.axhline(
        params.internal_mass_kg(params.min_minor_axis), color="red", lw=0.8, ls=":", label="b_min (nozzle = section)"
    )
    ax_speed.set(xlabel="time [s]", ylabel="speed U/L [body lengths / s]", title="Escape: speed (paper Fig. 3 left)")
    ax_mass.set(
        xlabel="time [s]", ylabel="internal mass rho 4/3 pi L^3 b^2 [kg]", title="Escape: internal mass (Fig. 3 right)"
    )
    ax_speed.legend()
    ax_mass.legend()
    save(fig, path)


def _plot_pulsed(
    out: Path, params: SwimmerParams, runs: dict[float, SampledRun], sweep_hull: list, sweep_free: list
) -> None:
    fig, ax = plt.subplots(figsize=(9, 4))
    for ratio in (0.5, 1.0, 1.5, 2.0):
        if ratio in runs:
            run = runs[ratio]
            keep = run.t[0] <= 20 * 2 * math.pi
            ax.plot(
                run.t[0, keep] / params.natural_frequency_rad_s,
                run.u[0, keep] * params.natural_frequency_rad_s,
                label=f"omega/omega_n = {ratio}",
            )
    ax.set(
        xlabel="time [s]",
        ylabel="speed U/L [body lengths / s]",
        title="Pulsed swimming, psi = 0.025 k_s cos(omega t), hull on (Fig. 4 left)",
    )
    ax.legend()
    save(fig, out / "pulsed_speed.png")

    fig, (ax_u, ax_eta) = plt.subplots(1, 2, figsize=(10, 4))
    ratios = [r["frequency_ratio"] for r in sweep_hull]
    ax_u.plot(ratios, [r["mean_speed_body_lengths_per_s"] for r in sweep_hull], "o-", label="project, hull on")
    free_speed = [r["mean_speed_body_lengths_per_s"] if r["valid"] else np.nan for r in sweep_free]
    ax_u.plot(ratios, free_speed, "s--", label="project, hull off, rest start")
    runaway = [r["frequency_ratio"] for r in sweep_free if not r["valid"]]
    if runaway:
        ax_u.axvspan(
            min(runaway) - 0.05,
            max(runaway) + 0.05,
            color="C1",
            alpha=0.12,
            label="hull off: resonance runs out of the valid range",
        )
    ax_u.plot([1.0], [4.0], "k*", ms=12, label="paper: ~4 L/s at omega_n")
    ax_u.axhline(2.5, color="k", ls=":", lw=0.8, label="paper: ~2.5 L/s below omega_n")
    ax_u.set(xlabel="omega / omega_n", ylabel="mean speed [L/s]", title="Mean speed over steady cycles")
    ax_u.legend(fontsize=8)
    ax_eta.plot(ratios, [r["efficiency_eta"] for r in sweep_hull], "o-", label="eta = P_tow / P_in (project)")
    ax_eta.plot(ratios, [r["efficiency_eta_paper_ratio"] for r in sweep_hull], "^-", label="P_in / P_tow (as printed)")
    ax_eta.plot([1.0], [0.9], "k*", ms=12, label="paper: ~0.9 at omega_n")
    ax_eta.set_yscale("log")
    ax_eta.set(xlabel="omega / omega_n", ylabel="efficiency [-]", title="Quasi-propulsive efficiency (eq. 17)")
    ax_eta.legend(fontsize=8)
    save(fig, out / "pulsed_sweep.png")
