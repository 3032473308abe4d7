"""swimmer-env: a Gymnasium environment of the analytic size-changing swimmer of Weymouth &
Giorgio-Serchi, with Stable-Baselines3 training and evaluation on top.

``import swimmer_env`` registers ``SizeChangingSwimmer-v0``;
``gymnasium.make("swimmer_env:SizeChangingSwimmer-v0")`` works without a prior import.
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

from .env import DEFAULT_ENERGY_COST_WEIGHT, DEFAULT_MAX_EPISODE_STEPS, SizeChangingSwimmerEnv
from .params import SwimmerParams

__all__ = ["DEFAULT_ENERGY_COST_WEIGHT", "ENV_ID", "SizeChangingSwimmerEnv", "SwimmerParams"]
__version__ = "0.1.0"

ENV_ID = "SizeChangingSwimmer-v0"

if ENV_ID not in registry:
    register(
        id=ENV_ID,
        entry_point="swimmer_env.env:SizeChangingSwimmerEnv",
        vector_entry_point="swimmer_env.vector:SwimmerVectorEnv",
        max_episode_steps=DEFAULT_MAX_EPISODE_STEPS,
    )
