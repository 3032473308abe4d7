"""``evaluate.py codesign``: choose the vehicle and its gait together.

Decision variables: the nozzle area exit_area and the resting size b0 within stated bounds, and an
open-loop Fourier gait (``agents.baselines.FourierGait``: the frequency ratio and 2K + 1 coefficients).
The stiffness follows the design (k_s = m_b, omega_n = 1) and so does the excitation bound, psi_max =
0.025 k_s: a vehicle with a larger deformation inertia has a proportionally stronger actuator, as in the
paper's scaling (eq. 16).

The optimiser is an Optuna study with its CMA-ES sampler on the project's study storage (SQLite by default,
any SQLAlchemy URL such as PostgreSQL for many machines: every worker started with the same command joins
the study). Each round asks a population of trials, runs them as one batch of swimmers (each with its own
vehicle) through the batched runner and tells the results. A design outside the model's range of validity,
or a gait that is not steady, scores a penalty.

Objectives: ``speed`` (maximise the steady mean speed) or ``cot`` (minimise the cost of transport of gaits
at least as fast as ``speed_floor``). The same search with the design fixed at the paper's vehicle (the
same budget, its own study) is the reference: the paper's vehicle with its own best gait.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from agents.baselines import FourierGait
from evaluation.optimize.compute import COEFFICIENT_BOUND, RATIO_BOUNDS
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.metrics import measure
from swimmer_env.parameter_table import DESIGN_BOUNDS as DESIGN_SPACE
from swimmer_env.params import SwimmerParams

OBJECTIVES = {"speed": "maximize", "cot": "minimize"}
PENALTY = {"speed": -1.0, "cot": 1.0}  # worse than any swimming gait
DESIGN_BOUNDS = {name: DESIGN_SPACE[name] for name in ("exit_area", "b0")}  # the parameter table's


@dataclass(frozen=True)
class Problem:
    objective: str
    model: str
    harmonics: int
    periods: int
    speed_floor: float
    bounds: dict[str, tuple[float, float]]  # the design fields searched ({} : the paper's vehicle)

    def suggest(self, trial) -> tuple[dict[str, float], np.ndarray]:
        design = {name: trial.suggest_float(name, low, high) for name, (low, high) in self.bounds.items()}
        z = [trial.suggest_float("ratio", *RATIO_BOUNDS)]
        z += [
            trial.suggest_float(f"c{k}", -COEFFICIENT_BOUND, COEFFICIENT_BOUND) for k in range(2 * self.harmonics + 1)
        ]
        return design, np.array(z)

    def params(self, design: dict[str, float]) -> SwimmerParams | None:
        """The SwimmerParams of a design (its fields on the model's defaults), or None where invalid."""
        try:
            return SwimmerParams(model=self.model, **design)
        except ValueError:
            return None

    @property
    def worst(self) -> float:
        """The value of an invalid vehicle or an unsteady gait: worse than any steady gait's."""
        return PENALTY["speed"] if self.objective == "speed" else PENALTY["cot"] + self.speed_floor + 1.0

    def score(self, designs: list[dict[str, float]], gaits: np.ndarray) -> tuple[np.ndarray, list[dict[str, Any]]]:
        """Objective values of a population (one batch) and each member's measured metrics."""
        params = [self.params(d) for d in designs]
        valid = [i for i, v in enumerate(params) if v is not None]
        values = np.full(len(designs), self.worst)
        details: list[dict[str, Any]] = [{"valid": False} for _ in designs]
        if not valid:
            return values, details
        metrics = measure(
            FourierGait(gaits[valid]),
            [params[i] for i in valid],
            [0] * len(valid),
            self.periods * DEFAULT_STEPS_PER_PERIOD,
        )
        for j, i in enumerate(valid):
            row = metrics.row(j)
            details[i] = {
                "valid": True,
                **{k: row[k] for k in ("mean_speed", "cost_of_transport", "efficiency_eta", "steady")},
            }
            values[i] = self._value(row)
        return values, details

    def _value(self, row: dict[str, Any]) -> float:
        if not row["steady"] or not math.isfinite(row["mean_speed"]):
            return self.worst
        if self.objective == "speed":
            return float(row["mean_speed"])
        cot = row["cost_of_transport"]
        if row["mean_speed"] < self.speed_floor or not math.isfinite(cot):
            return PENALTY["cot"] + max(0.0, self.speed_floor - row["mean_speed"])  # infeasible: nearer is better
        return float(cot)


def open_study(storage, name: str, problem: Problem, popsize: int, seed: int):
    """The co-design study (created, or joined when another worker made it), CMA-ES from the cosine at
    omega_n on the middle of the design bounds."""
    import optuna

    x0 = {name: 0.5 * (low + high) for name, (low, high) in problem.bounds.items()}
    x0 |= {"ratio": 1.0, **{f"c{k}": 0.0 for k in range(2 * problem.harmonics + 1)}, "c1": 1.0}
    # the first population is asked before any trial is told, so it is sampled independently (uniformly)
    sampler = optuna.samplers.CmaEsSampler(
        x0=x0, seed=seed, popsize=popsize, n_startup_trials=0, warn_independent_sampling=False
    )
    study = optuna.create_study(
        storage=storage, study_name=name, direction=OBJECTIVES[problem.objective], sampler=sampler, load_if_exists=True
    )
    study.set_user_attr("problem", {**problem.__dict__, "bounds": {k: list(v) for k, v in problem.bounds.items()}})
    return study


def run_rounds(study, problem: Problem, trials: int, popsize: int) -> dict[str, Any]:
    """Ask a population, run it as one batch, tell; until the study holds ``trials`` finished trials."""
    from optuna.trial import TrialState

    start, rounds = time.perf_counter(), 0
    while len(study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))) < trials:
        asked = [study.ask() for _ in range(popsize)]
        suggested = [problem.suggest(t) for t in asked]
        values, details = problem.score([d for d, _ in suggested], np.stack([z for _, z in suggested]))
        for trial, value, detail in zip(asked, values, details, strict=True):
            for key, item in detail.items():
                trial.set_user_attr(key, item if not isinstance(item, float) or math.isfinite(item) else None)
            study.tell(trial, float(value))
        rounds += 1
    return {"rounds": rounds, "wall_clock_s": time.perf_counter() - start}


def best_result(study, problem: Problem, seeds: int = 3) -> dict[str, Any]:
    """The study's best trial, measured again over ``seeds`` evaluation seeds."""
    best = study.best_trial
    design = {name: best.params[name] for name in problem.bounds}
    z = np.array([best.params["ratio"]] + [best.params[f"c{k}"] for k in range(2 * problem.harmonics + 1)])
    params = problem.params(design)
    metrics = measure(
        FourierGait(z), params, list(range(1000, 1000 + seeds)), problem.periods * DEFAULT_STEPS_PER_PERIOD
    )
    return {
        "trial": best.number,
        "value": best.value,
        "design": {
            "exit_area": params.exit_area,
            "b0": params.b0,
            "stiffness": params.stiffness,
            "psi_max": params.psi_max,
            "deformation_inertia": params.deformation_inertia,
        },
        "gait": z.tolist(),
        "mean_speed": float(np.mean(metrics.mean_speed)),
        "cost_of_transport": float(np.mean(metrics.cost_of_transport)),
        "efficiency_eta": float(np.mean(metrics.efficiency_eta)),
        "steady": bool(np.all(metrics.steady)),
    }
