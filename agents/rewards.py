"""The training reward, where it is not the task's: a VecEnv wrapper that adds ``weight`` times the task's
planning reward (``swimmer_env.tasks.Task.planning_reward``: the dense aim MPPI plans on) to each step's
reward. For station keeping that is -|position_error|, the score's own per-step term, where the task's
reward is flat inside the band; for the other tasks it is the reward itself.

It wraps the training VecEnv above its ``VecMonitor`` (whose episode returns stay the task's) and below
``VecNormalize``; the evaluation env, every score and every page keep the task's reward. It reads the
native VecEnv's last step (``SwimmerVecEnv.core.last``), so it needs ``vec_env: native``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnvWrapper


class PlanningRewardBonus(VecEnvWrapper):
    """reward + ``weight`` x the task's planning reward of the same step (``Experiment.planning_reward_weight``)."""

    def __init__(self, venv: Any, weight: float) -> None:
        super().__init__(venv)
        core = getattr(venv.unwrapped, "core", None)
        if core is None or not hasattr(core, "last"):
            raise TypeError("PlanningRewardBonus needs the native SwimmerVecEnv (vec_env: native)")
        self.core, self.weight = core, float(weight)

    def reset(self) -> np.ndarray:
        return self.venv.reset()

    def step_wait(self):
        obs, reward, dones, infos = self.venv.step_wait()
        out = self.core.last  # the step just taken, its task info taken before any reset
        bonus = self.core.task.planning_reward(out.reward, out.task_info)
        return obs, (reward + self.weight * bonus).astype(np.float32), dones, infos
