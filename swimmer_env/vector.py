"""Native vector environments: N swimmers advanced by one kernel call, no Python loop over environments
for the physics.

* :class:`SwimmerVecEnv` is a Stable-Baselines3 ``VecEnv`` with SB3's auto-reset semantics: a finished
  environment is reset inside ``step_wait``, its last observation is in ``infos[i]["terminal_observation"]``
  and ``infos[i]["TimeLimit.truncated"]`` says whether it was cut by the time limit. Works under
  ``VecMonitor`` and ``VecNormalize``.
* :class:`SwimmerVectorEnv` is a Gymnasium ``VectorEnv`` (``gymnasium.make_vec("SizeChangingSwimmer-v0",
  num_envs=N, vectorization_mode="vector_entry_point")``) with Gymnasium's default ``NEXT_STEP``
  autoreset: the step after an episode ends resets that environment (its action is ignored, reward 0)
  and infos are dicts of arrays with ``_key`` masks, exactly as ``SyncVectorEnv`` gives them.

Both equal the single environment step for step (same seeds, same actions): environment i seeded with
s behaves as ``gymnasium.make("SizeChangingSwimmer-v0").reset(seed=s)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding

from .core import (
    DEFAULT_MAX_EPISODE_STEPS,
    StepOutput,
    SwimmerCore,
    check_keywords,
)
from .env import SizeChangingSwimmerEnv
from .params import SwimmerParams
from .quantities import DEFAULT_INFO_LEVEL
from .sensing import Sensing, SensingContext


class VectorCore(SwimmerCore):
    """``SwimmerCore`` plus what a vector env adds: one seeded generator per swimmer and the time limit."""

    def __init__(self, num_envs: int, max_episode_steps: int | None = DEFAULT_MAX_EPISODE_STEPS, **kwargs: Any) -> None:
        if not (isinstance(num_envs, (int, np.integer)) and not isinstance(num_envs, bool) and num_envs >= 1):
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        if max_episode_steps is not None and not (
            isinstance(max_episode_steps, (int, np.integer)) and max_episode_steps >= 1
        ):
            raise ValueError(f"max_episode_steps must be an integer >= 1 or None, got {max_episode_steps!r}")
        super().__init__(int(num_envs), **kwargs)
        self.num_envs = self.num_swimmers
        self.max_episode_steps = None if max_episode_steps is None else int(max_episode_steps)
        low, high = self.observation_bounds
        if self.design_box is None:  # one box over every swimmer's own parameters
            low[:3], high[:3] = self.batch.observation_low.min(axis=0), self.batch.observation_high.max(axis=0)
        self.single_observation_space = spaces.Box(low, high, dtype=np.float32)
        self.single_action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.rngs = [seeding.np_random(None)[0] for _ in range(self.num_envs)]
        self.elapsed_steps = np.zeros(self.num_envs, dtype=np.int64)
        self.last: StepOutput | None = None

    @property
    def env_params(self) -> SwimmerParams | list[SwimmerParams]:
        """The parameters as passed: one SwimmerParams shared by all, or the list."""
        first = self.params[0]
        return first if all(p is first for p in self.params) else list(self.params)

    def seed_envs(self, seeds: Sequence[int | None]) -> None:
        for i, seed in enumerate(seeds):
            if seed is not None:
                self.rngs[i] = seeding.np_random(int(seed))[0]

    def reset_envs(self, indices: np.ndarray, options: dict[str, Any] | None = None) -> None:
        self.reset(indices, self.rngs, options)
        self.elapsed_steps[indices] = 0

    def step_envs(self, actions: Any, skip: np.ndarray | None = None) -> tuple[StepOutput, np.ndarray]:
        """One step of every environment not skipped; returns (output, truncated)."""
        out = self.step(actions, skip)
        if skip is None:
            self.elapsed_steps += 1
        else:
            self.elapsed_steps[~skip] += 1
        if self.max_episode_steps is None:
            truncated = np.zeros(self.num_envs, dtype=bool)
        else:
            truncated = self.elapsed_steps >= self.max_episode_steps
        if self.task.horizon is not None:  # the task's own horizon (sprint, station)
            truncated |= self.task_truncated()
        if skip is not None:
            truncated &= ~skip
        self.last = out
        return out, truncated


# --------------------------------------------------------------------------------------------------
# Stable-Baselines3: defined on first use (``swimmer_env.vector.SwimmerVecEnv``), so that the Gymnasium
# vector env does not import SB3 and torch (2 s): its methods here, the class over SB3's VecEnv made by
# _sb3_vec_env_class
class _SB3VecEnvMethods:
    """SB3 VecEnv of ``num_envs`` swimmers (keywords as ``SizeChangingSwimmer-v0``, plus
    ``max_episode_steps``; ``params`` may be a list with one SwimmerParams per environment).

    ``info_mode="full"`` (default) gives each environment the single env's info dict;
    ``"minimal"`` gives only what SB3 needs (``terminal_observation``, ``TimeLimit.truncated``,
    ``termination_reason``): faster for thousands of environments, with the per-step physics in
    ``self.step_quantities`` (arrays) instead.

    ``sensing``: a config's ``wrappers:`` list (``swimmer_env.sensing``), applied as the Gymnasium
    wrappers of the same names would be to each single env, drawing from each environment's own
    generator in the same order: equal to ``DummyVecEnv`` over wrapped single envs step for step.
    """

    def __init__(
        self,
        num_envs: int,
        info_mode: str = "full",
        sensing: Sequence = (),
        info_level: str | None = None,
        **kwargs: Any,
    ) -> None:
        """``info_level`` (``quantities.INFO_LEVELS``): by default ``"minimal"`` with
        ``info_mode="minimal"`` (the kernel integrates only what training reads), else ``"forces"``."""
        check_keywords(type(self).__name__, kwargs, type(self).__init__, VectorCore.__init__, SwimmerCore.__init__)
        if info_mode not in ("full", "minimal"):
            raise ValueError(f"info_mode must be 'full' or 'minimal', got {info_mode!r}")
        if info_level is None:
            info_level = "minimal" if info_mode == "minimal" else DEFAULT_INFO_LEVEL
        self.core = VectorCore(num_envs, info_level=info_level, **kwargs)
        self.info_mode = info_mode
        self.render_mode = None
        self.sensing = Sensing(sensing)
        raw = self.core.single_observation_space
        self._low, self._high = raw.low.astype(np.float64), raw.high.astype(np.float64)
        columns = self.sensing.observation_columns(raw.shape[0])
        observation_space = spaces.Box(raw.low[columns], raw.high[columns], dtype=np.float32)
        super().__init__(self.core.num_envs, observation_space, self.core.single_action_space)
        self.metadata = SizeChangingSwimmerEnv.metadata
        self._actions: np.ndarray | None = None
        self._needs_reset = True

    @property
    def dt(self) -> float:
        return self.core.dt

    @property
    def step_quantities(self):
        """The kernel's outputs of the last step (``batch.StepQuantities``: arrays of shape (N,))."""
        return None if self.core.last is None else self.core.last.quantities

    def reset(self):
        self.core.seed_envs(self._seeds)
        options = [o or None for o in self._options]
        if all(o == options[0] for o in options):
            self.core.reset_envs(np.arange(self.num_envs), options[0])
        else:  # per-environment options (set_options with a list)
            for i, o in enumerate(options):
                self.core.reset_envs(np.array([i]), o)
        self._reset_seeds()
        self._reset_options()
        self.reset_infos = [self.core.reset_info(i) for i in range(self.num_envs)]
        self._needs_reset = False
        self.sensing.start(np.zeros((self.num_envs, 1), np.float32))
        return self._sensed(np.arange(self.num_envs))

    def _sensed(self, indices: np.ndarray) -> np.ndarray:
        """The observations of those environments through the sensing chain (all of them when none)."""
        observations = self.core.observations()[indices]
        if not self.sensing:
            return observations
        params = [self.core.params[i] for i in indices]
        rngs = [self.core.rngs[i] for i in indices]
        time = self.core.batch.time[indices]
        context = SensingContext(indices, params, rngs, time, self._low, self._high)
        return self.sensing.observe(observations, context).astype(np.float32)

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        if self._needs_reset:
            raise RuntimeError("call reset() before step()")
        actions = self._actions
        if self.sensing:
            actions = self.sensing.act(np.asarray(actions, dtype=np.float32).reshape(self.num_envs, 1))
        out, truncated = self.core.step_envs(actions)
        obs = self._sensed(np.arange(self.num_envs)) if self.sensing else self.core.observations()
        terminated = out.terminated
        dones = terminated | truncated
        infos = self._infos(out)
        done_idx = np.flatnonzero(dones)
        for i in done_idx:
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            infos[i]["terminal_observation"] = obs[i].copy()
        if done_idx.size:
            self.core.reset_envs(done_idx)
            for i in done_idx:
                self.reset_infos[i] = self.core.reset_info(i)
            self.sensing.reset(done_idx)  # before their first observation: a stage may difference it
            obs[done_idx] = self._sensed(done_idx)
        return obs, out.reward.astype(np.float32), dones, infos

    def _infos(self, out: StepOutput) -> list[dict[str, Any]]:
        if self.info_mode == "full":
            infos = out.infos()
            for info in infos:
                info["TimeLimit.truncated"] = False
            return infos
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(out.terminated):
            infos[i]["termination_reason"] = out.termination_reason(i)
        return infos

    def close(self) -> None:
        pass

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        indices = self._get_indices(indices)
        if attr_name == "params":
            return [self.core.params[i] for i in indices]
        value = getattr(self.core, attr_name) if hasattr(self.core, attr_name) else getattr(self, attr_name)
        return [value for _ in indices]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        raise AttributeError(f"SwimmerVecEnv does not support setting {attr_name!r} per environment")

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        raise AttributeError(f"SwimmerVecEnv has no per-environment method {method_name!r}")

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def get_images(self):
        return [None for _ in range(self.num_envs)]


def _sb3_vec_env_class() -> type:
    try:
        from stable_baselines3.common.vec_env.base_vec_env import VecEnv
    except ImportError:  # the environment works without SB3; only SwimmerVecEnv needs it
        raise ImportError("SwimmerVecEnv needs stable-baselines3: pip install 'swimmer-env[train]'") from None

    class SwimmerVecEnv(_SB3VecEnvMethods, VecEnv):
        __doc__ = _SB3VecEnvMethods.__doc__

    SwimmerVecEnv.__qualname__ = "SwimmerVecEnv"  # pickled by reference, through this module's __getattr__
    return SwimmerVecEnv


def __getattr__(name: str) -> Any:
    if name == "SwimmerVecEnv":
        cls = globals()["SwimmerVecEnv"] = _sb3_vec_env_class()
        return cls
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# --------------------------------------------------------------------------------------------------
# Gymnasium
class SwimmerVectorEnv(gym.vector.VectorEnv):
    """Gymnasium VectorEnv of ``num_envs`` swimmers, NEXT_STEP autoreset (Gymnasium's default)."""

    metadata = {  # noqa: RUF012
        "render_modes": [],
        "autoreset_mode": gym.vector.AutoresetMode.NEXT_STEP,
    }

    def __init__(self, num_envs: int, render_mode: str | None = None, **kwargs: Any) -> None:
        if render_mode is not None:
            raise ValueError("SwimmerVectorEnv does not render; use the single environment for videos")
        check_keywords(type(self).__name__, kwargs, type(self).__init__, VectorCore.__init__, SwimmerCore.__init__)
        self.core = VectorCore(num_envs, **kwargs)
        self.num_envs = self.core.num_envs
        self.single_observation_space = self.core.single_observation_space
        self.single_action_space = self.core.single_action_space
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    @property
    def dt(self) -> float:
        return self.core.dt

    def reset(self, *, seed: int | Sequence[int | None] | None = None, options: dict[str, Any] | None = None):
        if seed is None:
            seeds: list[int | None] = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"got {len(seeds)} seeds for {self.num_envs} environments")
        if seed is not None:
            self._np_random, self._np_random_seed = seeding.np_random(seeds[0])
        self.core.seed_envs(seeds)
        self.core.reset_envs(np.arange(self.num_envs), options)
        self._autoreset[:] = False
        info = self._infos_from(
            [self.core.reset_info(i) for i in range(self.num_envs)], np.ones(self.num_envs, dtype=bool)
        )
        return self.core.observations(), info

    def step(self, actions):
        # the environments that ended last step are reset now: their actions are ignored, reward 0
        resetting = self._autoreset
        any_resetting = bool(resetting.any())
        actions = np.where(resetting[:, None], 0.0, actions) if any_resetting else actions
        out, truncated = self.core.step_envs(actions, skip=resetting if any_resetting else None)
        stepped = ~resetting
        if any_resetting:
            self.core.reset_envs(np.flatnonzero(resetting))
            terminated, reward = out.terminated & stepped, np.where(stepped, out.reward, 0.0)
        else:
            terminated, reward = out.terminated.copy(), out.reward
        self._autoreset = terminated | truncated
        infos = out.info_arrays(stepped)
        if self.core.design.fields:  # the reset swimmers' vehicles, merged as SyncVectorEnv merges dicts
            for i in np.flatnonzero(resetting):
                self._add_info(infos, {"design": self.core.reset_info(i)["design"]}, i)
        return self.core.observations(), reward.astype(np.float64), terminated, truncated, infos

    def _infos_from(self, infos_list: list[dict[str, Any]], mask: np.ndarray) -> dict[str, Any]:
        infos: dict[str, Any] = {}
        for i in np.flatnonzero(mask):
            self._add_info(infos, infos_list[i], i)
        return infos
