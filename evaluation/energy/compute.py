"""``evaluate.py energy``: the energy audit of the printed and the energy-consistent model, where the
printed model's surplus comes from, and which of the paper's claims hold under consistent physics.
Writes ``<out>/energy.json``, ``<out>/power_channels.png`` and the page ``<out>.md`` (docs/energy.md)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from agents.baselines import CosinePolicy
from evaluation.energy.page import page
from evaluation.plots import plt, save
from evaluation.reproduce.compute import DEFAULT_RATIOS, PULSED_PERIODS, reproduce_model
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.dynamics import volume_rate
from swimmer_env.models import models
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import Run, run_gait

CHANNELS = ("power_in", "power_drag", "power_friction", "power_jet", "power_refill", "power_inflow")
FINE = 256  # samples per natural period for the per-term decomposition
PERIODS = 32


def _cosine_run(params: SwimmerParams, steps_per_period: int, substeps: int | None) -> Run:
    return run_gait(
        CosinePolicy(dt=2 * math.pi / steps_per_period),
        params,
        [0],
        PERIODS * steps_per_period,
        steps_per_period=steps_per_period,
        substeps=substeps,
        record="all",
        info_level="audit",
    )


def _last_period(run: Run) -> slice:
    return slice(run.steps - run.period_steps, run.steps)


def cycle_budget(params: SwimmerParams) -> dict[str, float]:
    """Each channel's energy over the last natural period of the resonant cosine (env control rate),
    the change of E, the hull's losses and the residual (all in rho L^5 omega_n^2)."""
    run = _cosine_run(params, DEFAULT_STEPS_PER_PERIOD, None)
    last = _last_period(run)
    budget = {name: float(run[name][last, 0].sum() * run.dt) for name in CHANNELS}
    budget["energy_hull"] = float(run["energy_hull"][last, 0].sum())
    budget["energy_change"] = float(run["energy"][last.stop - 1, 0] - run["energy"][last.start - 1, 0])
    budget["energy_residual"] = float(run["energy_residual"][last, 0].sum())
    return budget


def printed_surplus(params: SwimmerParams) -> dict[str, float]:
    """The printed model's created energy over its last natural period, term by term, from a finely
    sampled run: the jet's kinetic energy (1/2) abs(mdot) u_j^2 the deformation never pays, the
    added-mass thrust's work -pi b^2 bdot u^2 it never pays, and the refill water's kinetic energy
    (1/2) mdot u^2 it gets for free (the audit's inflow). The first two sum to the audit's residual."""
    run = _cosine_run(params, FINE, 1)
    last = _last_period(run)
    u, b, bdot = (run[name][last, 0] for name in ("u", "b", "bdot"))
    mdot = volume_rate(b, bdot)
    jet = np.where(bdot < 0, 0.5 * np.abs(mdot) * (mdot / params.exit_area) ** 2, 0.0)
    added_mass = -np.pi * b**2 * bdot * u**2
    inflow = np.where(bdot > 0, 0.5 * mdot * u**2, 0.0)
    return {
        "jet_kinetic_energy": float(jet.sum() * run.dt),
        "added_mass_work": float(added_mass.sum() * run.dt),
        "refill_kinetic_energy": float(inflow.sum() * run.dt),
        "audit_residual": float(run["energy_residual"][last, 0].sum()),
        "input_work": float(run["power_in"][last, 0].sum() * run.dt),
    }


def audit_closure() -> list[dict[str, Any]]:
    """The residual of 32 periods of the resonant cosine against int abs(psi bdot), at several
    sub-step counts, for both models (the consistent one's is integration error)."""
    rows = []
    for model in models():
        name = model.name
        for substeps in (8, 16, 32):
            run = _cosine_run(SwimmerParams(model=name), DEFAULT_STEPS_PER_PERIOD, substeps)
            work = float(np.abs(run["power_in"][:, 0]).sum() * run.dt)
            residual = float(run["energy_residual"][:, 0].sum())
            rows.append(
                {"model": name, "substeps": substeps, "residual": residual, "relative_to_input": residual / work}
            )
    return rows


def plot_channels(path: Path) -> None:
    fig, axes = plt.subplots(1, len(models()), figsize=(6 * len(models()), 4.2), sharex=True)
    for ax, model in zip(axes, models(), strict=True):
        name = model.name
        run = _cosine_run(SwimmerParams(model=name), FINE, 1)
        last = _last_period(run)
        t = (run["t"][last, 0] - run["t"][last, 0][0]) / (2 * np.pi)
        for channel in (*CHANNELS, "energy_residual"):
            values = run[channel][last, 0] / (run.dt if channel == "energy_residual" else 1.0)
            ax.plot(t, values, label=channel.replace("energy_residual", "residual (energy created) / dt"))
        ax.set(
            xlabel="time [natural periods]",
            ylabel="power [rho L^5 omega_n^3]",
            title=f"{name}: one period of the cosine at omega_n",
        )
        ax.axhline(0.0, color="k", lw=0.6)
    axes[0].legend(fontsize=7)
    save(fig, path)


def run_energy(out: Path, ratios=DEFAULT_RATIOS, periods: int = PULSED_PERIODS) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    claims = {m.name: reproduce_model({"model": m.name}, ratios, periods)[1] for m in models()}
    result = {
        "cycle_budget": {m.name: cycle_budget(SwimmerParams(model=m.name)) for m in models()},
        "printed_surplus": printed_surplus(SwimmerParams()),
        "audit_closure": audit_closure(),
        "claims": {name: [c.as_dict() for c in rows] for name, rows in claims.items()},
    }
    (out / "energy.json").write_text(json.dumps(result, indent=2))
    plot_channels(out / "power_channels.png")
    out.with_suffix(".md").write_text(page(result, claims, out.name))
    return result
