"""The client matrix: the env built and stepped through each RL library's own entry point, unmodified, for
both env ids and a feedback task. The clients are the ``clients`` extra (``scripts/setup.sh`` installs it);
one that is not installed skips with how to install it, unless ``SWIMMER_REQUIRE_CLIENTS=1`` (``.ci/run``),
where it fails. The versions the suite runs are the extra's pins (docs/env.md lists them)."""

from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env

import swimmer_env
from swimmer_env.models import models
from tests.helpers import warnings_as_errors

ROOT = Path(__file__).resolve().parent.parent
ENV_IDS = [m.env_id for m in models() if m.env_id is not None]
# (env id, constructor keywords): both models' default task and one feedback task
CASES = [(env_id, {}) for env_id in ENV_IDS] + [("SizeChangingSwimmer-v1", {"task": "track"})]
CASE_IDS = ["v0", "v1", "v1-track"]


def client(module: str) -> None:
    """Skip (fail where ``SWIMMER_REQUIRE_CLIENTS=1``) saying how to install a client that is not installed.
    Found, not imported: importing rl_zoo3 patches Gymnasium's TimeLimit for the whole process."""
    if importlib.util.find_spec(module) is None:
        message = f"{module} is not installed; pip install -e '.[clients]' (scripts/setup.sh does)"
        if os.environ.get("SWIMMER_REQUIRE_CLIENTS") == "1":
            pytest.fail(message)
        pytest.skip(message)


def test_the_installed_clients_are_the_pinned_versions():
    """docs/env.md names the pins of the ``clients`` extra as the versions the suite ran: it must be so."""
    from evaluation.sections.page import client_pins

    for distribution, version in client_pins().items():
        try:
            installed = importlib.metadata.version(distribution)
        except importlib.metadata.PackageNotFoundError:
            client(distribution.replace("-", "_"))  # skips or fails with how to install it
        assert installed == version, f"{distribution} {installed} is installed; the clients extra pins {version}"


def test_an_unknown_argument_reads_as_pythons_own():
    """TorchRL passes ``frameskip`` to every Gymnasium env and drops it on Python's own wording; the
    message then points to the reference of what the constructor takes (and names the nearest where one is near)."""
    from swimmer_env.vector import SwimmerVecEnv
    from swimmer_env.wrappers import ObservationNoise

    for make, owner in (
        (lambda: gym.make("SizeChangingSwimmer-v0", frameskip=4), "SizeChangingSwimmerEnv"),
        (lambda: gym.make_vec("SizeChangingSwimmer-v0", num_envs=2, frameskip=4), "SwimmerVectorEnv"),
        (lambda: SwimmerVecEnv(2, frameskip=4), "SwimmerVecEnv"),
        (lambda: ObservationNoise(gym.make("SizeChangingSwimmer-v0"), frameskip=4), "ObservationNoise"),
    ):
        with pytest.raises(TypeError, match=rf"{owner}.__init__\(\) got an unexpected keyword argument 'frameskip'"):
            make()
    with pytest.raises(TypeError, match=r"'frameskip'; every argument and model parameter: docs/env.md$"):
        SwimmerVecEnv(2, frameskip=4)


@pytest.mark.parametrize(("env_id", "kwargs"), CASES, ids=CASE_IDS)
def test_gymnasium_checker(env_id, kwargs):
    with warnings_as_errors():
        env = gym.make(env_id, render_mode="rgb_array", **kwargs)
        gym_check_env(env.unwrapped)
        env.close()


@pytest.mark.parametrize(("env_id", "kwargs"), CASES, ids=CASE_IDS)
def test_sb3_checker_and_a_few_learn_steps(env_id, kwargs):
    client("stable_baselines3")
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_checker import check_env

    with warnings_as_errors():
        check_env(gym.make(env_id, **kwargs), warn=True)
    model = PPO("MlpPolicy", gym.make(env_id, **kwargs), n_steps=64, batch_size=32, n_epochs=1, seed=0, device="cpu")
    model.learn(128)
    assert model.num_timesteps == 128


@pytest.mark.slow
@pytest.mark.parametrize(("env_id", "kwargs"), CASES, ids=CASE_IDS)
def test_torchrl_gym_env(env_id, kwargs):
    client("torchrl")
    from torchrl.envs import GymEnv
    from torchrl.envs.utils import check_env_specs

    env = GymEnv(env_id, **kwargs)
    check_env_specs(env)
    rollout = env.rollout(16)
    assert rollout["next", "observation"].shape == (16, env.observation_spec["observation"].shape[-1])
    assert bool(rollout["next", "reward"].isfinite().all())


@pytest.mark.slow
@pytest.mark.parametrize(("env_id", "kwargs"), CASES, ids=CASE_IDS)
def test_skrl_wrap_env_single_and_vector(env_id, kwargs):
    client("skrl")
    import torch
    from skrl.envs.wrappers.torch import wrap_env

    for env, n in ((gym.make(env_id, **kwargs), 1), (gym.make_vec(env_id, num_envs=4, **kwargs), 4)):
        wrapped = wrap_env(env)
        assert wrapped.num_envs == n
        observation, _ = wrapped.reset()
        for _ in range(8):
            actions = torch.rand((n, 1)) * 2 - 1
            observation, reward, _terminated, _truncated, _ = wrapped.step(actions)
        assert observation.shape == (n, *wrapped.observation_space.shape)
        assert reward.shape == (n, 1) and bool(torch.isfinite(reward).all())
        wrapped.close()


def test_the_zoo_hyperparameter_file_is_current():
    from agents.zoo import ZOO_FILE, zoo_text

    assert ZOO_FILE.read_text() == zoo_text(), "configs/zoo/ppo.yml is stale: python evaluate.py sections"


@pytest.mark.slow
@pytest.mark.parametrize("env_id", ["SizeChangingSwimmer-v1", "SizeChangingSwimmerStation-v0"])
def test_rl_zoo3_trains_by_id(tmp_path, env_id):
    """``python -m rl_zoo3.train`` by env id, with the shipped hyperparameter file (in its own process:
    rl_zoo3 patches Gymnasium's TimeLimit when imported); a task is an id of its own."""
    client("rl_zoo3")
    command = [
        sys.executable, "-m", "rl_zoo3.train", "--algo", "ppo", "--env", env_id,
        "--gym-packages", "swimmer_env", "--conf-file", str(ROOT / "configs" / "zoo" / "ppo.yml"),
        "-n", "256", "--hyperparams", "n_envs:2", "n_steps:64", "batch_size:64",
        "--log-folder", str(tmp_path), "--seed", "0", "--eval-freq", "-1", "--device", "cpu",
    ]  # fmt: skip
    done = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    assert list(tmp_path.glob(f"ppo/{env_id}_1/{env_id}.zip")), done.stdout[-2000:]


@pytest.mark.parametrize(("env_id", "kwargs"), CASES, ids=CASE_IDS)
def test_cleanrl_style_loop(env_id, kwargs):
    """CleanRL's continuous-action PPO builds its envs as ``make_vec`` with these wrappers and steps them
    with numpy actions from its policy (here random ones)."""
    from gymnasium.wrappers import vector as vector_wrappers

    envs = gym.make_vec(env_id, num_envs=4, vectorization_mode="sync", **kwargs)
    envs = vector_wrappers.RecordEpisodeStatistics(envs)
    envs = vector_wrappers.ClipAction(envs)
    envs = vector_wrappers.NormalizeObservation(envs)
    envs = vector_wrappers.TransformObservation(envs, lambda obs: np.clip(obs, -10, 10))
    envs = vector_wrappers.NormalizeReward(envs, gamma=0.99)
    envs = vector_wrappers.TransformReward(envs, lambda reward: np.clip(reward, -10, 10))
    assert isinstance(envs.single_action_space, gym.spaces.Box)
    observation, _ = envs.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(16):
        observation, reward, _terminated, _truncated, _ = envs.step(rng.uniform(-1.5, 1.5, (4, 1)).astype(np.float32))
    assert observation.shape == (4, *envs.single_observation_space.shape)
    assert np.isfinite(observation).all() and np.isfinite(reward).all()
    assert swimmer_env.ENV_ID in gym.registry
