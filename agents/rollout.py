"""Run a policy (an SB3 model or a baseline) on copies of SizeChangingSwimmer-v0 and record trajectories."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

import swimmer_env  # noqa: F401  (registers the environment)

from .metrics import Trajectory

ObsTransform = Callable[[np.ndarray], np.ndarray]


def rollout_episodes(
    policy: Any,
    seeds: Sequence[int],
    env_kwargs: dict[str, Any] | None = None,
    env_id: str = "SizeChangingSwimmer-v0",
    max_episode_steps: int | None = None,
    obs_transform: ObsTransform | None = None,
    reset_options: dict[str, Any] | None = None,
    deterministic: bool = True,
) -> list[Trajectory]:
    """One episode per seed, all run side by side (the policy sees a batch of observations).

    ``obs_transform`` maps raw observations to what the policy was trained on (for example frozen
    VecNormalize statistics); the trajectories always hold the raw values.
    """
    make_kwargs = dict(env_kwargs or {})
    if max_episode_steps is not None:
        make_kwargs["max_episode_steps"] = max_episode_steps
    envs = [gym.make(env_id, **make_kwargs) for _ in seeds]
    n = len(envs)
    obs = np.stack([env.reset(seed=int(s), options=reset_options)[0] for env, s in zip(envs, seeds, strict=True)])
    records: list[dict[str, list]] = [
        {k: [] for k in Trajectory.__dataclass_fields__ if k != "terminated"} for _ in envs
    ]
    done = np.zeros(n, dtype=bool)
    terminated = np.zeros(n, dtype=bool)
    state = None
    episode_start = np.ones(n, dtype=bool)
    while not done.all():
        policy_obs = obs_transform(obs) if obs_transform is not None else obs
        actions, state = policy.predict(
            policy_obs, state=state, episode_start=episode_start, deterministic=deterministic
        )
        episode_start = np.zeros(n, dtype=bool)
        actions = np.asarray(actions, dtype=np.float32).reshape(n, 1)
        for i, env in enumerate(envs):
            if done[i]:
                continue
            o, _, term, trunc, info = env.step(actions[i])
            obs[i] = o
            rec = records[i]
            rec["t"].append(info["t"])
            rec["x"].append(info["x"])
            rec["u"].append(float(o[0]))
            rec["b"].append(float(o[1]))
            rec["bdot"].append(float(o[2]))
            rec["psi"].append(info["psi"])
            rec["mean_speed"].append(info["reward_forward"])
            rec["power_in"].append(info["power_in"])
            rec["power_in_positive"].append(info["power_in_positive"])
            rec["power_tow"].append(info["power_tow"])
            if term or trunc:
                done[i] = True
                terminated[i] = term
    for env in envs:
        env.close()
    return [
        Trajectory(**{k: np.asarray(v) for k, v in rec.items()}, terminated=bool(term))
        for rec, term in zip(records, terminated, strict=True)
    ]
