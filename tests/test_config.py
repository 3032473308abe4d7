import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from agents.config import ConfigError, load_config

ROOT = Path(__file__).parents[1]
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_shipped_configs_are_valid(path):
    config = load_config(path)
    assert config["algo"] in ("ppo", "sac")
    assert len(config["seeds"]) >= 3


def test_the_four_benchmark_configs_exist():
    names = {p.stem for p in CONFIGS}
    assert {"ppo_speed", "ppo_efficiency", "sac_speed", "sac_efficiency"} <= names


def _write(tmp_path, mutate) -> Path:
    raw = yaml.safe_load((ROOT / "configs" / "ppo_speed.yaml").read_text())
    mutate(raw)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


BAD = {
    "unknown top-level key": (lambda r: r.update(learning_rate=1e-3), "learning_rate: unknown key"),
    "unknown hyperparameter": (
        lambda r: r["hyperparams"].update(lerning_rate=1e-3),
        "hyperparams.lerning_rate: unknown key",
    ),
    "wrong type": (lambda r: r["hyperparams"].update(n_steps="many"), "hyperparams.n_steps: expected"),
    "unknown algorithm": (lambda r: r.update(algo="dqn"), "algo: unknown algorithm 'dqn'; allowed: ppo, sac"),
    "unknown env kwarg": (lambda r: r["env"]["kwargs"].update(nozzle=0.1), "env.kwargs.nozzle: unknown key"),
    "bad env value": (lambda r: r["env"]["kwargs"].update(exit_area=2.0), "SwimmerParams.exit_area"),
    "bad reward": (lambda r: r["env"]["kwargs"].update(reward="fast"), "env.kwargs.reward"),
    "bool as number": (lambda r: r.update(n_envs=True), "n_envs: expected int"),
    "negative timesteps": (lambda r: r.update(n_timesteps=0), "n_timesteps: must be >= 1"),
    "bad seeds": (lambda r: r.update(seeds=[-1]), "seeds"),
    "unknown policy kwarg": (lambda r: r["policy_kwargs"].update(layers=[3]), "policy_kwargs.layers: unknown key"),
    "bad activation": (lambda r: r["policy_kwargs"].update(activation_fn="sigmoid"), "policy_kwargs.activation_fn"),
    "missing algo": (lambda r: r.pop("algo"), "algo: missing"),
}


@pytest.mark.parametrize("case", BAD, ids=list(BAD))
def test_bad_configs_name_the_file_and_key(tmp_path, case):
    mutate, expected = BAD[case]
    path = _write(tmp_path, mutate)
    with pytest.raises(ConfigError) as info:
        load_config(path)
    message = str(info.value)
    assert str(path) in message and expected in message
    assert "\n" not in message


def test_overrides_are_applied_and_typed(tmp_path):
    config = load_config(
        ROOT / "configs" / "ppo_speed.yaml", ["hyperparams.learning_rate=1e-4", "env.kwargs.hull=false", "n_envs=2"]
    )
    assert config["hyperparams"]["learning_rate"] == 1e-4
    assert config["env"]["kwargs"]["hull"] is False
    assert config["n_envs"] == 2
    with pytest.raises(ConfigError, match=r"hyperparams\.bogus"):
        load_config(ROOT / "configs" / "ppo_speed.yaml", ["hyperparams.bogus=1"])


def test_invalid_yaml_and_missing_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("algo: ppo\n  env: [\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        load_config(path)
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "absent.yaml")


def test_train_cli_bad_config_is_one_line_without_traceback(tmp_path):
    path = _write(tmp_path, lambda r: r["hyperparams"].update(lerning_rate=1e-3))
    result = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--config", str(path)], capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert (
        len(lines) == 1 and str(path) in lines[0] and "hyperparams.lerning_rate" in lines[0] and "allowed" in lines[0]
    )
