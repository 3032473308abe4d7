"""Reproduction of the paper's results with the continuous psi(t) of its eq. 16 (no control-rate hold),
through the batched runner and the one metrics function: the escape manoeuvre (Fig. 3) with and
without the hull, and the pulsed-swimming sweep (Fig. 4). Each claim is a record with a computed
verdict (``evaluation.claims``)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import CosinePolicy, ZeroPolicy
from evaluation.reproduce.page import markdown, plot_escape, plot_pulsed
from evaluation.reproduce.records import paper_claims
from swimmer_env.batch import STATE_FIELDS
from swimmer_env.metrics import steady_metrics
from swimmer_env.models import ENERGY_TERMS, PRINTED, models
from swimmer_env.params import SwimmerParams
from swimmer_env.reference import emptying_time
from swimmer_env.runner import Run, run_gait

ESCAPE_SECONDS = (
    8.0 / PRINTED.natural_frequency_rad_s
)  # the escape's duration, 5.09 s: 8 time units of the printed model's calibration
ESCAPE_SAMPLE = 0.005  # time units per recorded step (2 RK4 sub-steps each)
DEFAULT_RATIOS = tuple(np.round(np.arange(0.5, 2.0001, 0.1), 2))
COARSE_RATIOS = (0.5, 1.0, 1.5, 2.0)
PULSED_PERIODS = 40  # natural periods simulated; the mean is over whole excitation cycles of the last half
SAMPLES_PER_CYCLE = 64


def _start_state(params: SwimmerParams, start: str = "inflated") -> np.ndarray:
    """(1, 4) the exact start (STATE_FIELDS): at rest, at b0 or inflated."""
    b = params.inflated_minor_axis if start == "inflated" else params.b0
    return np.array([[{"b": b}.get(name, 0.0) for name in STATE_FIELDS]])


def _escape_duration(params: SwimmerParams) -> float:
    """The same duration in seconds for every model (each model's own time unit)."""
    return ESCAPE_SECONDS * params.natural_frequency_rad_s


def _escape_run(params: SwimmerParams) -> Run:
    steps = round(_escape_duration(params) / ESCAPE_SAMPLE)
    return run_gait(
        ZeroPolicy(),
        params,
        0,
        steps,
        control_interval=ESCAPE_SAMPLE,
        substeps=2,
        initial_state=_start_state(params),
        record="all",
    )


def escape(params: SwimmerParams) -> tuple[dict[str, Any], Run]:
    """psi = 0 from the inflated start: peak speed, emptying time, force impulses, added-mass share."""
    run = _escape_run(params)
    left = math.isfinite(run.stopped_at[0])
    t, u, b = (run.with_start(name) for name in ("t", "u", "b"))
    n_valid = int(np.searchsorted(t, run.stopped_at[0] if left else _escape_duration(params), side="right"))
    jet, added, drag = (run[name][: n_valid - 1, 0] for name in ("thrust_jet", "force_added_mass", "force_drag"))
    jetting = jet > 1e-3 * jet.max()
    ratio = added[jetting] / jet[jetting]
    i_peak = int(np.argmax(u[:n_valid]))
    contacts = np.flatnonzero(run["on_hull"][: n_valid - 1, 0])
    first_return = float(emptying_time(params)) if params.hull else _first_crossing(t[:n_valid], b[:n_valid], params.b0)
    result = {
        "hull": params.hull,
        "peak_speed": float(u[i_peak]),
        "peak_speed_body_lengths_per_s": params.speed_to_body_lengths_per_second(float(u[i_peak])),
        "peak_time": float(t[i_peak]),
        "peak_time_s": params.time_to_seconds(float(t[i_peak])),
        "emptying_time": first_return if math.isfinite(first_return) else None,
        "emptying_time_s": params.time_to_seconds(first_return) if math.isfinite(first_return) else None,
        "impulse_jet": float(np.sum(jet) * ESCAPE_SAMPLE),
        "impulse_added_mass": float(np.sum(added) * ESCAPE_SAMPLE),
        "impulse_drag": float(np.sum(drag) * ESCAPE_SAMPLE),
        "peak_added_mass_to_jet_force_ratio": float(ratio.max()) if ratio.size else float("nan"),
        "added_mass_to_jet_impulse_ratio": float(np.sum(added[jetting]) / np.sum(jet[jetting])),
        "first_hull_contact": float(t[contacts[0] + 1]) if contacts.size else None,
        "left_valid_range_at": float(run.stopped_at[0]) if left else None,
        "left_valid_range_at_s": params.time_to_seconds(float(run.stopped_at[0])) if left else None,
        "termination_reason": run.termination_reason(0) if left else None,
        "min_b": float(b[:n_valid].min()),
        "peak_kinetic_energy_fraction": _peak_kinetic_fraction(params, u[:n_valid], b[:n_valid]),
        "natural_frequency_rad_s": params.natural_frequency_rad_s,
    }
    return result, run


def _peak_kinetic_fraction(params: SwimmerParams, u: np.ndarray, b: np.ndarray) -> float:
    """Peak (1/2) m_u u^2 (body, internal water and added mass) over the elastic energy stored at the
    inflated start, (1/2) k_s (b - b0)^2: a physical model gives less than 1."""
    kinetic = 0.5 * (2.0 / 3.0) * np.pi * b**2 * (2.0 + b) * u**2
    stored = 0.5 * params.stiffness * (params.inflated_minor_axis - params.b0) ** 2
    return float(kinetic.max() / stored)


def _first_crossing(t: np.ndarray, b: np.ndarray, level: float) -> float:
    below = np.flatnonzero(b <= level)
    if not below.size:
        return float("nan")
    k = below[0]
    return float(t[k - 1] + (t[k] - t[k - 1]) * (b[k - 1] - level) / (b[k - 1] - b[k]))


def pulsed_run(params: SwimmerParams, ratio: float, periods: int, start: str) -> Run:
    """psi = psi_max cos(ratio omega_n t), continuous, for whole excitation cycles covering ``periods``
    natural periods, 64 samples a cycle; the steady window is whole cycles of the second half."""
    cycle = 2 * math.pi / (ratio * params.natural_frequency)
    n_cycles = math.ceil(periods * ratio)
    initial = _start_state(params, start)
    return run_gait(
        CosinePolicy(ratio, continuous=True),
        params,
        0,
        n_cycles * SAMPLES_PER_CYCLE,
        control_interval=cycle / SAMPLES_PER_CYCLE,
        period_steps=SAMPLES_PER_CYCLE,
        substeps=2,
        initial_state=initial,
        record="all",
    )


def _pulsed_row(params: SwimmerParams, ratio: float, run: Run) -> dict[str, Any]:
    m = steady_metrics(run).row(0)
    valid = bool(m["valid"])

    def clean(value: float) -> float | None:
        return float(value) if valid and math.isfinite(value) else None

    tow, power_in = m["mean_power_tow"], m["mean_power_in"]
    return {
        "frequency_ratio": float(ratio),
        "valid": valid,
        "steady": bool(m["steady"]),
        "termination_reason": None if valid else run.termination_reason(0),
        "left_valid_range_at_s": None if valid else params.time_to_seconds(float(run.stopped_at[0])),
        "steady_cycles": int(m["steady_periods"]),
        "mean_speed": clean(m["mean_speed"]),
        "mean_speed_body_lengths_per_s": clean(m["mean_speed_body_lengths_per_s"]),
        "efficiency_eta": clean(m["efficiency_eta"]),
        "efficiency_eta_paper_ratio": clean(power_in / tow) if tow > 0 else None,
        "cost_of_transport": clean(m["cost_of_transport"]),
        "deformation_amplitude": clean(m["deformation_amplitude"]),
    }


def pulsed(
    params: SwimmerParams, ratios, periods: int = PULSED_PERIODS, start: str = "inflated"
) -> tuple[list[dict[str, Any]], dict[float, Run]]:
    """psi = psi_max cos(omega t) from the inflated (or rest) start, for omega / omega_n in ``ratios``."""
    runs = {float(r): pulsed_run(params, float(r), periods, start) for r in ratios}
    return [_pulsed_row(params, r, run) for r, run in runs.items()], runs


def terms_alone_variants() -> dict[str, dict[str, Any]]:
    """The printed model, each energy term of ``swimmer_env.models`` alone, and each model with terms."""
    variants: dict[str, dict[str, Any]] = {PRINTED.name: {}}
    for term in ENERGY_TERMS:
        variants[f"{term.label} alone"] = {term.name: term.on}
    for model in models():
        if model.terms:
            which = "all three" if model.energy_consistent else ", ".join(t.replace("_", " ") for t in model.terms)
            variants[f"{model.name} ({which})"] = {"model": model.name}
    return variants


def _model_record(params: SwimmerParams) -> dict[str, Any]:
    keys = (
        "model",
        "jet_back_pressure",
        "added_mass_suction",
        "refill_momentum",
        "b0",
        "exit_area",
        "drag_coefficient",
        "friction_factor",
        "stiffness",
        "psi_max",
        "exit_location",
        "deformation_inertia",
        "natural_frequency_rad_s",
    )
    record = {key: getattr(params, key) for key in keys}
    record["body_length_m"] = params.body_length
    return record


def reproduce_model(overrides: dict[str, Any], ratios, periods: int) -> tuple[dict[str, Any], list, dict[str, Any]]:
    """One model's escape (hull on and off) and pulsed sweeps, with its claims; also its runs."""
    params, free = SwimmerParams(**overrides), SwimmerParams(hull=False, **overrides)
    escape_hull, run_hull = escape(params)
    escape_free, run_free = escape(free)
    sweep_hull, runs_hull = pulsed(params, ratios, periods)
    # hull off from the inflated start the printed model leaves the valid range within a period (the free
    # swing below b_min); from rest it shows where forcing stays bounded and where resonance runs away
    sweep_free, _ = pulsed(free, ratios, periods, start="rest")
    claims = paper_claims(escape_hull, escape_free, sweep_hull, params.energy_consistent)
    record = {
        "model": _model_record(params),
        "escape": {"hull_on": escape_hull, "hull_off": escape_free},
        "pulsed": {"hull_on": sweep_hull, "hull_off": sweep_free},
        "claims": [c.as_dict() for c in claims],
    }
    runs = {"params": params, "escape_hull": run_hull, "escape_free": run_free, "pulsed": runs_hull}
    return record, claims, runs


def terms_alone(ratios, periods: int) -> list[dict[str, Any]]:
    """Each energy term alone, in a compact table: the escape and the pulsed sweep (hull on)."""
    rows = []
    for name, overrides in terms_alone_variants().items():
        params = SwimmerParams(**overrides)
        esc, _ = escape(params)
        sweep, _ = pulsed(params, ratios, periods)
        steady = [r for r in sweep if r["valid"] and r["mean_speed"] is not None]
        at_one = next(r for r in sweep if r["frequency_ratio"] == 1.0)
        fastest = max(steady, key=lambda r: r["mean_speed"], default=None)
        etas = [r["efficiency_eta"] for r in steady if r["efficiency_eta"] is not None]
        left = [r["termination_reason"] for r in sweep if not r["valid"]]
        rows.append(
            {
                "variant": name,
                "natural_frequency_rad_s": params.natural_frequency_rad_s,
                "escape_peak_speed_body_lengths_per_s": esc["peak_speed_body_lengths_per_s"],
                "escape_peak_kinetic_energy_fraction": esc["peak_kinetic_energy_fraction"],
                "pulsed_speed_at_omega_n_body_lengths_per_s": at_one["mean_speed_body_lengths_per_s"],
                "pulsed_eta_at_omega_n": at_one["efficiency_eta"],
                "fastest_frequency_ratio": fastest["frequency_ratio"] if fastest else None,
                "highest_eta": max(etas, default=None),
                "left_valid_range": f"{len(left)} of {len(sweep)} ratios: {left[0].split(':')[0]}" if left else None,
            }
        )
    return rows


def run_reproduction(
    out: Path, ratios=DEFAULT_RATIOS, periods: int = PULSED_PERIODS, plots: bool = True
) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    records, claims, runs = {}, {}, {}
    for model in models():
        records[model.name], claims[model.name], runs[model.name] = reproduce_model(
            {"model": model.name}, ratios, periods
        )
    result = {"models": records, "terms_alone": terms_alone(ratios, periods)}
    (out / "reproduction.json").write_text(json.dumps(result, indent=2, allow_nan=False, default=lambda v: None))
    (out / "reproduction.md").write_text(markdown(result, claims))
    if plots:
        plot_escape(out / "escape.png", runs, records)
        plot_pulsed(out, runs, records)
    return result
