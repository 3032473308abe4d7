"""Recorded episodes that pin the printed model's trajectories bit for bit.

``record()`` runs a fixed set of episodes through the public API (``gymnasium.make``, ``reset``,
``step``, ``info``) and returns flat arrays. ``tests/data/golden_v0.npz`` holds what it returned before
the one-engine refactor (issue 10); ``tests/test_golden.py`` checks that nothing has moved since.
Regenerate only for an intended change of the physics: ``python -m tests.golden``.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np

import swimmer_env  # noqa: F401  (registers the environment)

GOLDEN = Path(__file__).parent / "data" / "golden_v0.npz"
INFO_KEYS = (
    "t",
    "x",
    "psi",
    "power_in",
    "power_in_positive",
    "power_tow",
    "thrust_jet",
    "force_added_mass",
    "force_drag",
    "hull_contact",
    "reward_forward",
    "reward_energy",
)
# the kernel's means columns when the recording was made (later columns are new quantities)
V0_MEANS = (
    "mean_speed",
    "power_in",
    "power_in_positive",
    "power_tow",
    "thrust_jet",
    "force_added_mass",
    "force_drag",
    "elapsed",
)
CASES = {
    "hull_on_rest": ({}, None),
    "hull_off_inflated": ({"hull": False}, {"start": "inflated"}),
    "efficiency_nozzle": ({"reward": "efficiency", "exit_area": 0.03}, None),
    "fine_control": ({"steps_per_period": 32, "substeps": 4}, {"noise": 0.005}),
}
STEPS = 300


def _episode(kwargs: dict, options: dict | None, seed: int) -> dict[str, np.ndarray]:
    env = gym.make("SizeChangingSwimmer-v0", max_episode_steps=STEPS, **kwargs)
    obs, _ = env.reset(seed=seed, options=options)
    rng = np.random.default_rng(seed)
    rows = {"obs": [obs], "reward": [], "terminated": []}
    rows.update({k: [] for k in INFO_KEYS})
    for _ in range(STEPS):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1.2, 1.2, size=1).astype(np.float32))
        rows["obs"].append(obs)
        rows["reward"].append(reward)
        rows["terminated"].append(terminated)
        for key in INFO_KEYS:
            rows[key].append(info[key])
        if terminated or truncated:
            break
    return {key: np.asarray(values) for key, values in rows.items()}


def _continuous_cosine() -> dict[str, np.ndarray]:
    """The kernel's continuous excitation psi(t) (the reproduction's path), hull on and off, sampled
    every 0.25 time units with 2 sub-steps, from the exact inflated start (start sample first)."""
    from agents.baselines import CosinePolicy
    from swimmer_env import SwimmerParams
    from swimmer_env.runner import run_gait

    params = [SwimmerParams(), SwimmerParams(hull=False)]
    start = np.array([[0.0, 0.0, p.inflated_minor_axis, 0.0] for p in params])
    gait = CosinePolicy(frequency_ratio=1.1, continuous=True)
    run = run_gait(gait, params, 0, 160, control_interval=0.25, substeps=2, initial_state=start, record="all")
    out = {}
    for name, column in (("x", 0), ("u", 1), ("b", 2), ("bdot", 3)):
        out[name] = np.concatenate([start[:, column][:, None], run[name].T], axis=1)
    out["on_hull"] = np.concatenate([np.zeros((2, 1), bool), run["on_hull"].T], axis=1)
    out["means"] = np.stack([run[name].T for name in V0_MEANS], axis=2)
    return out


def record() -> dict[str, np.ndarray]:
    """Every case's episode as flat arrays named CASE/FIELD."""
    out = {}
    for name, (kwargs, options) in CASES.items():
        for field, values in _episode(kwargs, options, seed=3).items():
            out[f"{name}/{field}"] = values
    for field, values in _continuous_cosine().items():
        out[f"continuous_cosine/{field}"] = values
    return out


if __name__ == "__main__":
    GOLDEN.parent.mkdir(exist_ok=True)
    np.savez_compressed(GOLDEN, **record())
    print(f"wrote {GOLDEN}")
