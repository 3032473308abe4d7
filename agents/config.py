"""Experiment configs: YAML files loaded with ``yaml.safe_load``, validated before anything runs.

Shape (one file per experiment; hyperparameters as Stable-Baselines3 takes them, like rl-zoo's files)::

    algo: ppo                      # ppo | sac
    env:
      id: SizeChangingSwimmer-v0
      kwargs: {reward: speed}      # any SizeChangingSwimmer-v0 keyword
    n_envs: 8
    n_timesteps: 200000
    seeds: [0, 1, 2]               # the benchmark's seeds; train.py --seed picks one (default: the first)
    normalize: {norm_obs: true, norm_reward: true}   # VecNormalize keywords, or false
    policy: MlpPolicy
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh}
    hyperparams: {learning_rate: 3.0e-4, n_steps: 512, ...}   # keywords of PPO(...) / SAC(...)
    eval: {freq: 10000, episodes: 5, stop_every: 40960}        # every `freq` total env steps
    checkpoint_freq: 50000
    vec_env: native                # native (SwimmerVecEnv, the default) | dummy (DummyVecEnv over single envs)
"""

from __future__ import annotations

import copy
import typing
from dataclasses import MISSING, dataclass, field, fields
from pathlib import Path
from typing import Any, Literal

import yaml

from swimmer_env.core import REWARDS
from swimmer_env.env import SizeChangingSwimmerEnv
from swimmer_env.params import SwimmerParams

from .schema import RANGES, Field, SchemaError, check, field_schema

# the project's own ranges, beside SB3's documented ones
RANGES.update(
    {
        "n_envs": (1, None, False, False),
        "n_timesteps": (1, None, False, False),
        "checkpoint_freq": (1, None, False, False),
        "freq": (1, None, False, False),
        "episodes": (1, None, False, False),
        "stop_every": (1, None, False, False),
        "max_episode_steps": (1, None, False, False),
        "energy_cost_weight": (0.0, None, False, False),
        "steps_per_period": (2, None, False, False),
        "substeps": (1, None, False, False),
    }
)
ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu", "gelu", "silu")
ENV_IDS = (
    "SizeChangingSwimmer-v0",
    "swimmer_env:SizeChangingSwimmer-v0",
)  # policy_kwargs.activation_fn: torch.nn names


@dataclass
class EvalSchedule:
    """``eval``: evaluate every ``freq`` total env steps on ``episodes`` episodes (run side by side);
    ``train.py --stop-at`` checks its target every ``stop_every`` env steps (default: ``freq``)."""

    freq: int = 10000
    episodes: int = 5
    stop_every: int | None = None


@dataclass
class Experiment:
    """The top level of a config file (its keys and their types are this dataclass's fields)."""

    algo: Literal["ppo", "sac"]
    env: dict
    n_timesteps: int
    n_envs: int = 1
    seeds: list = field(default_factory=lambda: [0])
    normalize: bool | dict = False
    policy: Literal["MlpPolicy"] = "MlpPolicy"
    policy_kwargs: dict = field(default_factory=dict)
    hyperparams: dict = field(default_factory=dict)
    eval: dict = field(default_factory=dict)
    checkpoint_freq: int = 50000
    vec_env: Literal["native", "dummy"] = "native"
    wrappers: list = field(default_factory=list)  # [{ObservationNoise: {std: 0.05}}, ActionDelay, ...]


REQUIRED = tuple(f.name for f in fields(Experiment) if f.default is MISSING and f.default_factory is MISSING)


class ConfigError(ValueError):
    """A bad config: the message is one line ``FILE: KEY: what was wrong; what is allowed``."""

    def __init__(self, source: str, key: str, problem: str, allowed: str | None = None) -> None:
        super().__init__(f"{source}: {key}: {problem}" + (f"; allowed: {allowed}" if allowed else ""))


def algorithm_class(name: str):
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[name]


def parse_schedule(value: Any) -> Any:
    """'lin_3e-4' -> a linear schedule from 3e-4 to 0 (rl-zoo's notation); numbers pass through."""
    if isinstance(value, str) and value.startswith("lin_"):
        start = float(value[4:])

        def schedule(progress_remaining: float) -> float:
            return progress_remaining * start

        return schedule
    return value


# --- schemas, each read from the code the section feeds ---------------------------------------------
def _dataclass_schema(cls: type) -> dict[str, Field]:
    hints = typing.get_type_hints(cls)
    return {f.name: Field(hints[f.name], f.name) for f in fields(cls)}


def env_schema() -> dict[str, Field]:
    schema = field_schema(SizeChangingSwimmerEnv.__init__, skip={"render_mode", "params"})
    schema.update(_dataclass_schema(SwimmerParams))
    schema["max_episode_steps"] = Field(int, "max_episode_steps")
    schema["reward"] = Field(Literal[REWARDS], "reward")
    return schema


def hyperparam_schema(algo: str) -> dict[str, Field]:
    skip = {"policy", "env", "policy_kwargs", "tensorboard_log", "verbose", "seed", "device", "_init_setup_model"}
    return field_schema(algorithm_class(algo).__init__, skip=skip)


def policy_schema(algo: str) -> dict[str, Field]:
    policy = algorithm_class(algo).policy_aliases["MlpPolicy"]
    schema = field_schema(policy.__init__, skip={"observation_space", "action_space", "lr_schedule", "use_sde"})
    schema["activation_fn"] = Field(Literal[ACTIVATIONS], "activation_fn")
    return schema


def normalize_schema() -> dict[str, Field]:
    from stable_baselines3.common.vec_env import VecNormalize

    return field_schema(VecNormalize.__init__, skip={"venv", "training", "norm_obs_keys"})


def _section(source: str, prefix: str, mapping: Any, schema: dict[str, Field]) -> dict[str, Any]:
    """Check every key of one mapping against its schema; returns the converted values."""
    if not isinstance(mapping, dict):
        raise ConfigError(
            source,
            prefix.rstrip(".") or "<top>",
            f"expected a mapping, got {type(mapping).__name__} {mapping!r}",
            "a mapping of keys",
        )
    unknown = sorted(set(mapping) - set(schema))
    if unknown:
        raise ConfigError(source, f"{prefix}{unknown[0]}", "unknown key", ", ".join(sorted(schema)))
    out = {}
    for key, value in mapping.items():
        try:
            out[key] = check(f"{prefix}{key}", value, schema[key])
        except SchemaError as error:
            raise ConfigError(source, error.key, error.problem, error.allowed) from None
    return out


def _env(source: str, env: Any) -> dict[str, Any]:
    env = _section(source, "env.", env, {"id": Field(Literal[ENV_IDS], "id"), "kwargs": Field(dict, "kwargs")})
    env.setdefault("id", ENV_IDS[0])
    env["kwargs"] = _section(source, "env.kwargs.", env.get("kwargs", {}), env_schema())
    try:  # the env's own validation (parameter ranges and their relations), as one line
        SizeChangingSwimmerEnv(**{k: v for k, v in env["kwargs"].items() if k != "max_episode_steps"})
    except (ValueError, TypeError) as error:
        message = str(error)
        allowed = None if "allowed" in message else "the values in the env's Arguments table (README)"
        raise ConfigError(source, "env.kwargs", message, allowed) from None
    return env


def _wrappers(source: str, config: dict[str, Any]) -> list[dict[str, dict]]:
    """``wrappers:``: names of ``swimmer_env.wrappers`` or {name: keywords}, applied in order to each single
    env; each is checked by building it (its constructor's own validation)."""
    from swimmer_env.wrappers import WRAPPERS

    items, resolved = config["wrappers"], []
    allowed = f"a list of {sorted(WRAPPERS)} names or {{name: {{keyword: value}}}} mappings"
    env = SizeChangingSwimmerEnv(**{k: v for k, v in config["env"]["kwargs"].items() if k != "max_episode_steps"})
    for i, item in enumerate(items):
        name, kwargs = (
            (item, {})
            if isinstance(item, str)
            else (next(iter(item.items())) if isinstance(item, dict) and len(item) == 1 else (None, None))
        )
        if name not in WRAPPERS or not isinstance(kwargs, dict):
            raise ConfigError(source, f"wrappers[{i}]", f"got {item!r}", allowed)
        try:
            env = WRAPPERS[name](env, **kwargs)
        except (TypeError, ValueError) as error:
            raise ConfigError(
                source, f"wrappers[{i}].{name}", str(error).split("\n")[0], "the wrapper's keywords (README)"
            ) from None
        resolved.append({name: dict(kwargs)})
    if resolved and config["vec_env"] == "native":
        raise ConfigError(
            source, "wrappers", "the native VecEnv has no single envs to wrap", "vec_env: dummy with wrappers"
        )
    return resolved


def _seeds(source: str, seeds: list) -> list[int]:
    if not seeds or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
        raise ConfigError(source, "seeds", f"got {seeds!r}", "a non-empty list of integers >= 0")
    return seeds


def _hyperparams(source: str, config: dict[str, Any]) -> dict[str, Any]:
    hyper = _section(source, "hyperparams.", config["hyperparams"], hyperparam_schema(config["algo"]))
    unit = hyper.get("train_freq")
    if isinstance(unit, tuple):
        from stable_baselines3.common.type_aliases import TrainFrequencyUnit

        units = [u.value for u in TrainFrequencyUnit]
        if unit[1] not in units or unit[0] < 1:
            raise ConfigError(source, "hyperparams.train_freq", f"got {list(unit)!r}", f"[n >= 1, one of {units}]")
        hyper["train_freq"] = list(unit)  # YAML-friendly; training turns it into SB3's tuple
    if config["algo"] == "ppo" and hyper.get("n_steps", 2048) * config["n_envs"] < 2:
        raise ConfigError(
            source, "hyperparams.n_steps", "n_steps x n_envs = 1", "n_steps x n_envs > 1 (PPO normalizes advantages)"
        )
    return hyper


def validate(raw: Any, source: str) -> dict[str, Any]:
    """A complete, validated config (defaults filled in), or ConfigError naming the file and key."""
    if not isinstance(raw, dict):
        raise ConfigError(
            source,
            "<top>",
            f"expected a mapping of keys, got {type(raw).__name__}",
            ", ".join(f.name for f in fields(Experiment)),
        )
    for key in REQUIRED:
        if key not in raw:
            raise ConfigError(source, key, "missing", "required keys: " + ", ".join(REQUIRED))
    config = _section(source, "", copy.deepcopy(raw), _dataclass_schema(Experiment))
    defaults = {
        f.name: f.default if f.default is not MISSING else f.default_factory()
        for f in fields(Experiment)
        if f.name not in REQUIRED
    }
    config = {**defaults, **config}
    config["seeds"] = _seeds(source, config["seeds"])
    config["env"] = _env(source, config["env"])
    config["wrappers"] = _wrappers(source, config)
    normalize = config["normalize"]
    if isinstance(normalize, dict):
        config["normalize"] = _section(source, "normalize.", normalize, normalize_schema())
    elif normalize:
        config["normalize"] = {"norm_obs": True, "norm_reward": True}
    config["eval"] = {
        **vars(EvalSchedule()),
        **_section(source, "eval.", config["eval"], _dataclass_schema(EvalSchedule)),
    }
    config["policy_kwargs"] = _section(source, "policy_kwargs.", config["policy_kwargs"], policy_schema(config["algo"]))
    config["hyperparams"] = _hyperparams(source, config)
    return config


def parse_override(text: str) -> tuple[list[str], Any]:
    """'hyperparams.learning_rate=1e-4' -> (['hyperparams', 'learning_rate'], 0.0001)."""
    if "=" not in text:
        raise ConfigError("--set", text, "expected KEY.PATH=VALUE")
    key, raw_value = text.split("=", 1)
    value = yaml.safe_load(raw_value) if raw_value else ""
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    return key.strip().split("."), value


def set_path(raw: dict[str, Any], path: list[str], value: Any, source: str = "--set", key: str = "") -> None:
    """raw[path[0]][path[1]]... = value, creating mappings on the way (in place)."""
    node = raw
    for part in path[:-1]:
        node = node.setdefault(part, {})
        if not isinstance(node, dict):
            raise ConfigError(source, key or ".".join(path), f"{part} is not a mapping")
    node[path[-1]] = value


def apply_overrides(raw: dict[str, Any], overrides: list[str]) -> dict[str, Any]:
    raw = copy.deepcopy(raw)
    for text in overrides:
        path, value = parse_override(text)
        set_path(raw, path, value, "--set", text)
    return raw


def load_config(path: str | Path, overrides: list[str] | None = None) -> dict[str, Any]:
    """Read, override and validate a config file. Raises ConfigError with a one-line message."""
    source = str(path)
    try:
        text = Path(path).read_text()
    except OSError as error:
        raise ConfigError(source, "<file>", f"cannot read: {error.strerror}") from None
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "<yaml>"
        raise ConfigError(source, where, f"invalid YAML: {getattr(error, 'problem', error)}") from None
    if raw is None:
        raw = {}
    if overrides:
        if not isinstance(raw, dict):
            raise ConfigError(source, "<top>", "expected a mapping of keys")
        raw = apply_overrides(raw, overrides)
    return validate(raw, source)
