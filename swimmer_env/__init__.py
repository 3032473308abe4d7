"""swimmer-env: a Gymnasium environment of the analytic size-changing swimmer of Weymouth &
Giorgio-Serchi, with Stable-Baselines3 training and evaluation on top.

``import swimmer_env`` registers one env id per physics model of ``swimmer_env.models``:
``SizeChangingSwimmer-v0`` (the printed model, to reproduce the paper) and ``SizeChangingSwimmer-v1``
(the energy-consistent model with its own defaults, for energy and efficiency work);
``gymnasium.make("swimmer_env:SizeChangingSwimmer-v1")`` works without a prior import.
"""

from __future__ import annotations

import warnings

from gymnasium.envs.registration import register, registry

from .env import DEFAULT_ENERGY_COST_WEIGHT, DEFAULT_MAX_EPISODE_STEPS, SizeChangingSwimmerEnv
from .models import PhysicsModel, get_model, models
from .params import SwimmerParams

__all__ = [
    "DEFAULT_ENERGY_COST_WEIGHT",
    "DEFAULT_MAX_EPISODE_STEPS",
    "ENV_ID",
    "SizeChangingSwimmerEnv",
    "SwimmerParams",
    "env_spec_kwargs",
    "register_envs",
]
__version__ = "0.1.0"

ENV_ID = get_model("printed").env_id  # SizeChangingSwimmer-v0


def env_spec_kwargs(model: PhysicsModel) -> dict[str, object]:
    """The keywords an env id registers: its model (the energy-cost weight follows from it); v0 none."""
    return {} if model.name == "printed" else {"model": model.name}


def register_envs() -> None:
    """Register the env id of every registered model that has one and is not registered yet."""
    for model in models():
        if model.env_id is None or model.env_id in registry:
            continue
        register(
            id=model.env_id,
            entry_point="swimmer_env.env:SizeChangingSwimmerEnv",
            vector_entry_point="swimmer_env.vector:SwimmerVectorEnv",
            max_episode_steps=model.max_episode_steps,
            kwargs=env_spec_kwargs(model),
        )


register_envs()
# Gymnasium reads a higher version as a newer release of the same env and warns that v0 is "out of date";
# here the versions are different physics (v0 reproduces the paper, v1 is energy-consistent), both current.
warnings.filterwarnings(
    "ignore", message=r".*The environment SizeChangingSwimmer-v0 is out of date", category=DeprecationWarning
)
