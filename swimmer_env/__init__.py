"""swimmer-env: a Gymnasium environment of the analytic size-changing swimmer of Weymouth &
Giorgio-Serchi, with Stable-Baselines3 training and evaluation on top.

``import swimmer_env`` registers one env id per physics model of ``swimmer_env.models``:
``SizeChangingSwimmer-v0`` (the printed model, to reproduce the paper) and ``SizeChangingSwimmer-v1``
(the energy-consistent model with its own defaults, for energy and efficiency work), and one per (model,
task) of ``swimmer_env.tasks`` beyond cruise, generated from the two registries
(``SizeChangingSwimmerTrack-v0``, ``SizeChangingSwimmerStation-v1``, ...), so that scripts that take only
an env id run every task; ``gymnasium.make("swimmer_env:SizeChangingSwimmer-v1")`` works without a prior
import.
"""

from __future__ import annotations

import warnings

from gymnasium.envs.registration import register, registry

from .env import DEFAULT_ENERGY_COST_WEIGHT, DEFAULT_MAX_EPISODE_STEPS, SizeChangingSwimmerEnv
from .models import PhysicsModel, get_model, models
from .params import SwimmerParams
from .tasks import DEFAULT_TASK, get_task, task_env_id, task_names, task_steps

__all__ = [
    "DEFAULT_ENERGY_COST_WEIGHT",
    "DEFAULT_MAX_EPISODE_STEPS",
    "ENV_ID",
    "SizeChangingSwimmerEnv",
    "SwimmerParams",
    "env_ids",
    "env_spec_kwargs",
    "register_envs",
]
__version__ = "0.1.0"

ENV_ID = get_model("printed").env_id  # SizeChangingSwimmer-v0


def env_spec_kwargs(model: PhysicsModel) -> dict[str, object]:
    """The keywords an env id registers: its model (the energy-cost weight follows from it); v0 none."""
    return {} if model.name == "printed" else {"model": model.name}


def env_ids() -> dict[str, tuple[PhysicsModel, str]]:
    """Every env id the registries give: (its model, its task), the cruise ids first."""
    ids = {}
    for task in task_names():
        for model in models():
            if model.env_id is not None:
                ids[model.env_id if task == DEFAULT_TASK else task_env_id(task, model.env_id)] = (model, task)
    return ids


def register_envs() -> None:
    """Register every env id of the registered models and tasks that is not registered yet."""
    for env_id, (model, task) in env_ids().items():
        if env_id in registry:
            continue
        kwargs = env_spec_kwargs(model) | ({} if task == DEFAULT_TASK else {"task": task})
        if get_task(task).starts[0] != "rest":  # the sprint's ids start mid-stroke
            kwargs["start"] = get_task(task).starts[0]
        register(
            id=env_id,
            entry_point="swimmer_env.env:SizeChangingSwimmerEnv",
            vector_entry_point="swimmer_env.vector:SwimmerVectorEnv",
            max_episode_steps=task_steps(task, model.max_episode_steps),
            kwargs=kwargs,
        )


register_envs()
# Gymnasium reads a higher version as a newer release of the same env and warns that v0 is "out of date";
# here the versions are different physics (v0 reproduces the paper, v1 is energy-consistent), both current.
warnings.filterwarnings(
    "ignore", message=r".*The environment SizeChangingSwimmer\w*-v0 is out of date", category=DeprecationWarning
)
