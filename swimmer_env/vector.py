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

from . import integrate as kernel
from .batch import SwimmerBatch
from .env import (
    DEFAULT_ENERGY_COST_WEIGHT,
    DEFAULT_MAX_EPISODE_STEPS,
    DEFAULT_STEPS_PER_PERIOD,
    DEFAULT_SUBSTEPS,
    SizeChangingSwimmerEnv,
    check_actions,
    check_reward_settings,
    control_interval,
    parse_reset_options,
    reset_info,
    resolve_params,
    rewards,
    step_info,
)
from .params import SwimmerParams


class SwimmerVectorCore:
    """State, seeding, time limit and rewards of N swimmers; the two vector envs wrap it."""

    def __init__(
        self,
        num_envs: int,
        reward: str = "speed",
        energy_cost_weight: float = DEFAULT_ENERGY_COST_WEIGHT,
        steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
        substeps: int = DEFAULT_SUBSTEPS,
        max_episode_steps: int | None = DEFAULT_MAX_EPISODE_STEPS,
        params: SwimmerParams | Sequence[SwimmerParams] | None = None,
        **param_overrides: Any,
    ) -> None:
        if not (isinstance(num_envs, (int, np.integer)) and not isinstance(num_envs, bool) and num_envs >= 1):
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        if isinstance(params, (list, tuple)):
            if param_overrides:
                raise ValueError("pass either a list of params or parameter keywords, not both")
            param_list = [resolve_params(p, {}) for p in params]
        else:
            param_list = [resolve_params(params, param_overrides)]
        check_reward_settings(reward, energy_cost_weight)
        if max_episode_steps is not None and not (
            isinstance(max_episode_steps, (int, np.integer)) and max_episode_steps >= 1
        ):
            raise ValueError(f"max_episode_steps must be an integer >= 1 or None, got {max_episode_steps!r}")
        intervals = {control_interval(p, steps_per_period) for p in param_list}
        if len(intervals) != 1:
            raise ValueError(
                "all swimmers of a vector env must share omega_n (the control interval); vary other parameters"
            )
        self.num_envs = int(num_envs)
        self.params = param_list[0] if len(param_list) == 1 else param_list
        self.reward = reward
        self.energy_cost_weight = float(energy_cost_weight)
        self.steps_per_period = int(steps_per_period)
        self.dt = intervals.pop()
        self.max_episode_steps = None if max_episode_steps is None else int(max_episode_steps)
        self.batch = SwimmerBatch(
            self.params if len(param_list) > 1 else param_list[0], self.num_envs, self.dt, substeps
        )
        self.single_observation_space = spaces.Box(
            self.batch.observation_low.min(axis=0), self.batch.observation_high.max(axis=0), dtype=np.float32
        )
        self.single_action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.rngs = [seeding.np_random(None)[0] for _ in range(self.num_envs)]
        self.elapsed_steps = np.zeros(self.num_envs, dtype=np.int64)
        self.last_quantities = None

    def seed_envs(self, seeds: Sequence[int | None]) -> None:
        for i, seed in enumerate(seeds):
            if seed is not None:
                self.rngs[i] = seeding.np_random(int(seed))[0]

    def reset_envs(self, indices: np.ndarray, options: dict[str, Any] | None = None) -> None:
        start, noise = parse_reset_options(options)
        self.batch.reset(indices, self.rngs, start=start, noise=noise)
        self.elapsed_steps[indices] = 0

    def step(self, actions: Any):
        """Advance every swimmer; returns (clipped actions, rewards, reward terms, terminated, truncated)."""
        clipped = check_actions(actions, (self.num_envs, 1))[:, 0]
        quantities = self.batch.step(clipped)
        total, forward, energy = rewards(quantities, self.reward, self.energy_cost_weight)
        self.elapsed_steps += 1
        terminated = quantities.status != kernel.STATUS_VALID
        if self.max_episode_steps is None:
            truncated = np.zeros(self.num_envs, dtype=bool)
        else:
            truncated = self.elapsed_steps >= self.max_episode_steps
        self.last_quantities = quantities
        return clipped, total, forward, energy, terminated, truncated

    def info(self, i: int, clipped: np.ndarray, forward: np.ndarray, energy: np.ndarray) -> dict[str, Any]:
        return step_info(self.batch, self.last_quantities, forward, energy, clipped * self.batch.psi_max, i)


# --------------------------------------------------------------------------------------------------
# Stable-Baselines3
try:
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv as _SB3VecEnv
except ImportError:  # the environment works without SB3; only SwimmerVecEnv needs it
    _SB3VecEnv = None


if _SB3VecEnv is not None:

    class SwimmerVecEnv(_SB3VecEnv):
        """SB3 VecEnv of ``num_envs`` swimmers (keywords as ``SizeChangingSwimmer-v0``, plus
        ``max_episode_steps``; ``params`` may be a list with one SwimmerParams per environment).

        ``info_mode="full"`` (default) gives each environment the single env's info dict;
        ``"minimal"`` gives only what SB3 needs (``terminal_observation``, ``TimeLimit.truncated``,
        ``termination_reason``): faster for thousands of environments, with the per-step physics in
        ``self.step_quantities`` (arrays) instead.
        """

        def __init__(self, num_envs: int, info_mode: str = "full", **kwargs: Any) -> None:
            if info_mode not in ("full", "minimal"):
                raise ValueError(f"info_mode must be 'full' or 'minimal', got {info_mode!r}")
            self.core = SwimmerVectorCore(num_envs, **kwargs)
            self.info_mode = info_mode
            self.render_mode = None
            super().__init__(self.core.num_envs, self.core.single_observation_space, self.core.single_action_space)
            self.metadata = SizeChangingSwimmerEnv.metadata
            self._actions: np.ndarray | None = None
            self._needs_reset = True

        @property
        def dt(self) -> float:
            return self.core.dt

        @property
        def step_quantities(self):
            return self.core.last_quantities

        def reset(self):
            self.core.seed_envs(self._seeds)
            everyone = np.arange(self.num_envs)
            options = [o or None for o in self._options]
            if all(o == options[0] for o in options):
                self.core.reset_envs(everyone, options[0])
            else:
                for i, o in enumerate(options):
                    self.core.reset_envs(np.array([i]), o)
            self._reset_seeds()
            self._reset_options()
            self.reset_infos = [reset_info() for _ in range(self.num_envs)]
            self._needs_reset = False
            return self.core.batch.observations()

        def step_async(self, actions: np.ndarray) -> None:
            self._actions = actions

        def step_wait(self):
            if self._needs_reset:
                raise RuntimeError("call reset() before step()")
            clipped, total, forward, energy, terminated, truncated = self.core.step(self._actions)
            obs = self.core.batch.observations()
            dones = terminated | truncated
            if self.info_mode == "full":
                infos = [self.core.info(i, clipped, forward, energy) for i in range(self.num_envs)]
            else:
                infos = [{} for _ in range(self.num_envs)]
                for i in np.flatnonzero(terminated):
                    infos[i]["termination_reason"] = kernel.STATUS_NAMES[int(self.core.batch.status[i])]
            done_idx = np.flatnonzero(dones)
            if done_idx.size:
                for i in done_idx:
                    infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
                    infos[i]["terminal_observation"] = obs[i].copy()
                self.core.reset_envs(done_idx)
                for i in done_idx:
                    self.reset_infos[i] = reset_info()
                obs[done_idx] = self.core.batch.observations()[done_idx]
            if self.info_mode == "full":
                not_done = ~dones
                for i in np.flatnonzero(not_done):
                    infos[i]["TimeLimit.truncated"] = False
            return obs, total.astype(np.float32), dones, infos

        def close(self) -> None:
            pass

        def get_attr(self, attr_name: str, indices=None) -> list[Any]:
            indices = self._get_indices(indices)
            if attr_name == "params":
                params = self.core.params
                return [params[i] if isinstance(params, list) else params for i in indices]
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

else:  # pragma: no cover

    class SwimmerVecEnv:  # type: ignore[no-redef]
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            raise ImportError("SwimmerVecEnv needs stable-baselines3: pip install 'swimmer-env[train]'")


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
        self.core = SwimmerVectorCore(num_envs, **kwargs)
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
        info = self._infos_from([reset_info()] * self.num_envs, np.ones(self.num_envs, dtype=bool))
        return self.core.batch.observations(), info

    def step(self, actions):
        actions = np.asarray(actions)
        resetting = self._autoreset.copy()
        # the environments that ended last step are reset now (their actions are ignored)
        safe_actions = np.where(resetting[:, None], 0.0, actions) if resetting.any() else actions
        if resetting.any():
            # keep them out of the physics this call (the kernel skips swimmers with a status); reset below
            self.core.batch.status[resetting] = kernel.STATUS_NON_FINITE
        clipped, total, forward, energy, terminated, truncated = self.core.step(safe_actions)
        if resetting.any():
            self.core.reset_envs(np.flatnonzero(resetting))
            total = np.where(resetting, 0.0, total)
            terminated = terminated & ~resetting
            truncated = truncated & ~resetting
        infos = self._step_infos(~resetting, terminated, clipped, forward, energy)
        self._autoreset = terminated | truncated
        return self.core.batch.observations(), total.astype(np.float64), terminated, truncated, infos

    def _step_infos(self, stepped, terminated, clipped, forward, energy) -> dict[str, Any]:
        """The dict of arrays with ``_key`` masks that SyncVectorEnv would build from the single envs'
        infos (reset infos for the environments reset this step), built without a loop over them."""
        q = self.core.last_quantities
        batch = self.core.batch
        everyone = np.ones(self.num_envs, dtype=bool)
        infos: dict[str, Any] = {}

        def put(key: str, values: np.ndarray, mask: np.ndarray) -> None:
            infos[key] = values
            infos[f"_{key}"] = mask.copy()

        put("t", batch.time.copy(), everyone)
        put("x", batch.state[:, kernel.X].copy(), everyone)
        put("psi", np.where(stepped, clipped * batch.psi_max, 0.0), everyone)
        put("hull_contact", np.where(stepped, q.hull_contact, False), everyone)
        if stepped.any():
            columns = {
                "power_in": kernel.M_POWER_IN,
                "power_in_positive": kernel.M_POSITIVE_POWER_IN,
                "power_tow": kernel.M_POWER_TOW,
                "thrust_jet": kernel.M_THRUST_JET,
                "force_added_mass": kernel.M_FORCE_ADDED_MASS,
                "force_drag": kernel.M_FORCE_DRAG,
            }
            for key, column in columns.items():
                put(key, np.where(stepped, q.means[:, column], 0.0), stepped)
            put("reward_forward", np.where(stepped, forward, 0.0), stepped)
            put("reward_energy", np.where(stepped, energy, 0.0), stepped)
        if terminated.any():
            reasons = np.full(self.num_envs, None, dtype=object)
            for i in np.flatnonzero(terminated):
                reasons[i] = kernel.STATUS_NAMES[int(batch.status[i])]
            put("termination_reason", reasons, terminated)
        return infos

    def _infos_from(self, infos_list: list[dict[str, Any]], mask: np.ndarray) -> dict[str, Any]:
        infos: dict[str, Any] = {}
        for i in np.flatnonzero(mask):
            self._add_info(infos, infos_list[i], i)
        return infos
