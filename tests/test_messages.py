"""Bad input is answered in one line that names what was meant: a misspelt keyword, config key or task, a path
that does not exist."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import pytest

import swimmer_env  # noqa: F401
from agents.config import ConfigError, validate
from agents.runs import load_run
from swimmer_env.suggest import nearest

ROOT = Path(__file__).resolve().parents[1]


def _one_line(error: BaseException, limit: int = 200) -> str:
    text = str(error)
    assert "\n" not in text and len(text) < limit, text
    return text


def test_nearest_prefers_the_same_name_in_another_case_then_the_closest_spelling():
    assert nearest("Station", ["cruise", "station"]) == "station"
    assert nearest("rewrad", ["reward", "render_mode"]) == "reward"
    assert nearest("zzz", ["reward"]) is None


def test_an_unknown_env_keyword_names_the_nearest_argument():
    from swimmer_env.env import SizeChangingSwimmerEnv

    with pytest.raises(TypeError, match=r"unexpected keyword argument 'rewrad'; did you mean 'reward'\?") as caught:
        SizeChangingSwimmerEnv(rewrad="speed")
    assert "docs/env.md" in _one_line(caught.value)
    with pytest.raises(TypeError, match="did you mean 'reward'"):
        gym.make("SizeChangingSwimmer-v0", rewrad="speed")


def test_a_task_in_another_case_is_answered_with_its_name():
    with pytest.raises(ValueError, match="did you mean 'station'") as caught:
        gym.make("SizeChangingSwimmer-v0", task="Station")
    _one_line(caught.value)


def test_an_unknown_config_key_is_named_unknown_with_its_nearest_match():
    raw = {"algo": "ppo", "env": {"id": "SizeChangingSwimmer-v0"}, "n_timestep": 1000}
    with pytest.raises(ConfigError, match=r"n_timestep: unknown key; did you mean 'n_timesteps'\?") as caught:
        validate(raw, "bad.yaml")
    _one_line(caught.value)
    raw = {
        "algo": "ppo",
        "env": {"id": "SizeChangingSwimmer-v0"},
        "n_timesteps": 10,
        "hyperparams": {"learnin_rate": 1},
    }
    with pytest.raises(ConfigError, match="did you mean 'learning_rate'"):
        validate(raw, "bad.yaml")


def test_a_path_that_does_not_exist_says_so(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such run directory") as caught:
        load_run(tmp_path / "does_not_exist")
    _one_line(caught.value)
    with pytest.raises(FileNotFoundError, match=r"not a run directory \(no config.yaml\)"):
        load_run(tmp_path)  # it exists, but holds no run
