"""The training reward's planning bonus (agents.rewards): reward + weight x the task's planning reward,
the monitor's returns the task's, only the training env shaped."""

from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from stable_baselines3.common.vec_env import VecMonitor

from agents.config import ConfigError, validate
from agents.rewards import PlanningRewardBonus
from swimmer_env.vector import SwimmerVecEnv

STEPS = 40


def _rollout(venv, seed: int = 3) -> list:
    venv.seed(seed)
    venv.reset()
    rng = np.random.default_rng(0)
    return [venv.step(rng.uniform(-1, 1, (venv.num_envs, 1)).astype(np.float32)) for _ in range(STEPS)]


def test_station_bonus_is_minus_the_position_error_times_the_weight():
    plain = _rollout(SwimmerVecEnv(3, task="station", max_episode_steps=16))  # full infos: position_error
    shaped = _rollout(PlanningRewardBonus(VecMonitor(SwimmerVecEnv(3, task="station", max_episode_steps=16)), 0.3))
    resets = 0
    for (_, reward, dones, infos), (_, shaped_reward, shaped_dones, _) in zip(plain, shaped, strict=True):
        error = np.array([info["position_error"] for info in infos])  # at the step's end, before any reset
        np.testing.assert_array_equal(dones, shaped_dones)
        np.testing.assert_allclose(shaped_reward, reward - 0.3 * np.abs(error), rtol=1e-6, atol=1e-6)
        resets += int(dones.sum())
    assert resets == 3 * (STEPS // 16)  # the check covers steps that end an episode


def test_the_monitor_below_the_bonus_records_the_task_reward():
    plain = _rollout(SwimmerVecEnv(2, task="station", max_episode_steps=16))
    shaped = _rollout(PlanningRewardBonus(VecMonitor(SwimmerVecEnv(2, task="station", max_episode_steps=16)), 0.5))
    task_return = sum(step[1] for step in plain[:16])
    episodes = [info["episode"]["r"] for info in shaped[15][3]]
    np.testing.assert_allclose(episodes, task_return, rtol=1e-5)


def test_on_a_task_without_a_dense_aim_the_bonus_scales_the_reward():
    plain = _rollout(SwimmerVecEnv(2, task="track"))
    shaped = _rollout(PlanningRewardBonus(SwimmerVecEnv(2, task="track"), 0.25))
    for a, b in zip(plain, shaped, strict=True):
        np.testing.assert_allclose(b[1], 1.25 * a[1], rtol=1e-6)


def test_the_config_key_is_checked():
    raw = yaml.safe_load((Path(__file__).parents[1] / "configs/tasks/printed_station_ppo.yaml").read_text())
    assert validate({**raw, "planning_reward_weight": 0.1}, "c.yaml").planning_reward_weight == 0.1
    with pytest.raises(ConfigError, match="planning_reward_weight: got -1"):
        validate({**raw, "planning_reward_weight": -1}, "c.yaml")
    with pytest.raises(ConfigError, match="needs the native VecEnv"):
        validate({**raw, "planning_reward_weight": 0.1, "vec_env": "dummy"}, "c.yaml")


def test_a_run_with_the_bonus_evaluates_periodically_on_the_task_reward(tmp_path):
    from agents.config import load_config
    from agents.training import train

    config = load_config(
        Path(__file__).parents[1] / "configs/tasks/printed_station_sac.yaml",
        ["n_timesteps=64", "eval.freq=32", "eval.episodes=1", "hyperparams.learning_starts=16",
         "planning_reward_weight=100", "env.kwargs.max_episode_steps=16"],
    )  # fmt: skip
    train(config, tmp_path / "run", 0, 64)
    evaluations = np.load(tmp_path / "run" / "eval" / "evaluations.npz")
    # SB3's periodic evaluation walks the training and evaluation chains side by side (it failed on the extra
    # layer before the evaluation env had one too); its returns are its monitor's, the task's reward: in
    # (0, 1] a step, so in (0, 16] for 16 steps, where the bonus (-100 |error| a step) would be far below 0
    assert len(evaluations["results"]) == 2 and ((evaluations["results"] > 0) & (evaluations["results"] <= 16)).all()
