"""Derive the default energy_cost_weight of the efficiency reward.

The weight is 0.5 / COT of the resonant cosine gait (psi = psi_max cos(omega_n t) through the env at the
default control rate, steady second half of a 32-period episode): for that gait the energy term is half
the forward term, and the reward u - w mean (psi bdot)^+ = u (1 - w COT) values a gait by its speed
discounted by its cost of transport in units of twice the cosine's. (0.75 / COT was tried first: PPO then
settled on a slow gait at 0.56 of the cosine's speed, close to the benchmark's floor of 0.5; see
docs/benchmark.md.)

    python benchmarks/reward_weight.py [--model consistent]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.baselines import CosinePolicy
from swimmer_env import SwimmerParams
from swimmer_env.core import DEFAULT_MAX_EPISODE_STEPS
from swimmer_env.metrics import measure
from swimmer_env.models import get_model, model_names

WEIGHT_FRACTION = 0.5


def cosine_cost_of_transport(seeds=(0, 1, 2), model: str = "printed") -> float:
    """The resonant cosine's cost of transport, averaged over env-seeded episodes (the batched runner);
    every model's weight was derived over the same 32-period episode."""
    metrics = measure(CosinePolicy(), SwimmerParams(model=model), list(seeds), DEFAULT_MAX_EPISODE_STEPS)
    return float(metrics.cost_of_transport.mean())


def derived_weight(model: str = "printed") -> float:
    return WEIGHT_FRACTION / cosine_cost_of_transport(model=model)


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", choices=model_names(), default="printed")
    model = parser.parse_args().model
    cot = cosine_cost_of_transport(model=model)
    report = {"model": model, "cosine_cost_of_transport": cot, "derived_weight": WEIGHT_FRACTION / cot}
    report["registered_weight"] = get_model(model).energy_cost_weight  # swimmer_env.models
    print(json.dumps(report))
