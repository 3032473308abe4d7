import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from agents.config import ALGORITHMS, ConfigError, load_config

ROOT = Path(__file__).parents[1]
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_shipped_configs_are_valid(path):
    config = load_config(path)
    assert config.algo in ("ppo", "sac")
    assert len(config.seeds) >= 3


TASK_CONFIGS = sorted((ROOT / "configs" / "tasks").glob("*.yaml")) + sorted(
    (ROOT / "configs" / "observation").glob("*.yaml")
)


@pytest.mark.parametrize("path", TASK_CONFIGS, ids=[f"{p.parent.name}/{p.stem}" for p in TASK_CONFIGS])
def test_task_and_observation_configs_are_valid(path):
    """Every task config loads: a DAgger config (its PPO network's config too), or an experiment of a task id."""
    if path.stem.endswith("_dagger"):
        from agents.distill import DistillConfig

        path = ROOT / DistillConfig.load(path).network
    config = load_config(path)
    assert config.env.id.startswith("SizeChangingSwimmer") and config.algo in ALGORITHMS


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
    "wrong type": (
        lambda r: r["hyperparams"].update(n_steps="many"),
        "hyperparams.n_steps: got str 'many'; allowed: int",
    ),
    "fractional count": (
        lambda r: r["hyperparams"].update(n_steps=100.5),
        "hyperparams.n_steps: got float 100.5; allowed: int",
    ),
    "discount above 1": (
        lambda r: r["hyperparams"].update(gamma=1.5),
        "hyperparams.gamma: 1.5 is out of range; allowed: a value in (0, 1]",
    ),
    "lambda at 0": (lambda r: r["hyperparams"].update(gae_lambda=0.0), "hyperparams.gae_lambda: 0.0 is out of range"),
    "negative learning rate": (
        lambda r: r["hyperparams"].update(learning_rate=-1e-3),
        "hyperparams.learning_rate: -0.001 is out of range",
    ),
    "bad schedule": (
        lambda r: r["hyperparams"].update(learning_rate="lin_x"),
        "hyperparams.learning_rate: got str 'lin_x'",
    ),
    "negative clip range": (
        lambda r: r["hyperparams"].update(clip_range=-0.2),
        "hyperparams.clip_range: -0.2 is out of range",
    ),
    "target_kl as a string": (
        lambda r: r["hyperparams"].update(target_kl="small"),
        "hyperparams.target_kl: got str 'small'",
    ),
    "normalize gamma": (lambda r: r["normalize"].update(gamma=2.0), "normalize.gamma: 2.0 is out of range"),
    "unknown algorithm": (
        lambda r: r.update(algo="dqn"),
        "algo: got str 'dqn'; allowed: ppo, sac, ppo_lstm, tqc, crossq",
    ),
    "recurrent algorithm, MLP policy": (
        lambda r: r.update(algo="ppo_lstm", policy="MlpPolicy"),
        "policy: ppo_lstm takes MlpLstmPolicy, got 'MlpPolicy'",
    ),
    "unknown env kwarg": (lambda r: r["env"]["kwargs"].update(nozzle=0.1), "env.kwargs.nozzle: unknown key"),
    "bad env value": (lambda r: r["env"]["kwargs"].update(exit_area=2.0), "SwimmerParams.exit_area"),
    "bad reward": (lambda r: r["env"]["kwargs"].update(reward="fast"), "env.kwargs.reward"),
    "bool as number": (lambda r: r.update(n_envs=True), "n_envs: got bool True; allowed: int"),
    "negative timesteps": (
        lambda r: r.update(n_timesteps=0),
        "n_timesteps: 0 is out of range; allowed: a value in [1, inf]",
    ),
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
    assert message.startswith(f"{path}: ") and expected in message, message
    assert "\n" not in message


def test_overrides_are_applied_and_typed(tmp_path):
    config = load_config(
        ROOT / "configs" / "ppo_speed.yaml", ["hyperparams.learning_rate=1e-4", "env.kwargs.hull=false", "n_envs=2"]
    )
    assert config.hyperparams["learning_rate"] == 1e-4
    assert config.env.kwargs["hull"] is False
    assert config.n_envs == 2
    with pytest.raises(ConfigError, match=r"hyperparams\.bogus"):
        load_config(ROOT / "configs" / "ppo_speed.yaml", ["hyperparams.bogus=1"])


def test_invalid_yaml_and_missing_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("algo: ppo\n  env: [\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        load_config(path)
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "absent.yaml")


@pytest.mark.slow
def test_train_cli_bad_config_is_one_line_without_traceback(tmp_path):
    path = _write(tmp_path, lambda r: r["hyperparams"].update(lerning_rate=1e-3))
    result = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--config", str(path)], capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert (
        len(lines) == 1 and str(path) in lines[0] and "hyperparams.lerning_rate" in lines[0]
        and "did you mean 'learning_rate'?" in lines[0]
    )  # fmt: skip


def test_sb3_shapes_are_accepted(tmp_path):
    raw = yaml.safe_load((ROOT / "configs" / "sac_speed.yaml").read_text())
    raw["hyperparams"].update(train_freq=[1, "episode"])
    path = tmp_path / "sac.yaml"
    path.write_text(yaml.safe_dump(raw))
    assert load_config(path).hyperparams["train_freq"] == [1, "episode"]
    raw["hyperparams"]["train_freq"] = [1, "fortnight"]
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(
        ConfigError, match=r"train_freq: got \[1, 'fortnight'\]; allowed: \[n >= 1, one of \['step', 'episode'\]\]"
    ):
        load_config(path)
    for value in ("auto", "auto_0.1", 0.05):
        raw["hyperparams"]["train_freq"], raw["hyperparams"]["ent_coef"] = 1, value
        path.write_text(yaml.safe_dump(raw))
        assert load_config(path).hyperparams["ent_coef"] == value


NOT_A_VALUE = "zzz-not-a-value"
WRONG = [NOT_A_VALUE, [1], {"a": 1}, None, True, -1, 0, 0.5, 1.5, 100.5, float("nan"), float("inf"), -(10**9)]


def _leaves(node, prefix=()):
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _leaves(value, (*prefix, key))
    else:
        yield prefix


def _mutations():
    for path in CONFIGS:
        raw = yaml.safe_load(path.read_text())
        for leaf in _leaves(raw):
            for value in WRONG:
                yield path, raw, leaf, value


def _mutated(raw, leaf, value):
    import copy

    raw = copy.deepcopy(raw)
    node = raw
    for key in leaf[:-1]:
        node = node[key]
    node[leaf[-1]] = value
    return raw


def test_fuzz_every_key_of_every_config():
    """Every key of every committed config, set to wrong types and out-of-range values: validation
    accepts it or ends in one line naming the file and the key, never another exception; a value that
    is no value at all is always rejected."""
    from agents.config import validate

    checked = rejected = 0
    for path, raw, leaf, value in _mutations():
        try:
            validate(_mutated(raw, leaf, value), str(path))
        except ConfigError as error:
            message = str(error)
            assert message.startswith(f"{path}: ") and "\n" not in message and "allowed" in message, message
            rejected += 1
        else:
            assert value != NOT_A_VALUE, f"{path}: {'.'.join(leaf)} accepted {value!r}"
        checked += 1
    assert checked > 400 and rejected > 0.8 * checked


@pytest.mark.slow
def test_fuzzed_configs_that_validate_also_build():
    """What validation accepts, SB3 accepts: the env, VecNormalize and the model are built."""
    from agents.config import validate
    from agents.runs import make_vec_env_from_config
    from agents.training import build_model

    built = 0
    for path, raw, leaf, value in _mutations():
        if value in (None, True, -1, 0, 0.5, 1.5) and leaf[0] not in ("n_timesteps", "checkpoint_freq", "seeds"):
            try:
                config = validate(_mutated(raw, leaf, value), str(path))
            except ConfigError:
                continue
            config.n_envs = min(config.n_envs, 2)
            venv = make_vec_env_from_config(config, config.n_envs, 0)
            build_model(config, venv, 0, None)
            built += 1
    assert built > 20
