"""Experiment configs: YAML files loaded with ``yaml.safe_load``, validated before anything runs.

Shape (one file per experiment; hyperparameters as Stable-Baselines3 takes them, like rl-zoo's files)::

    algo: ppo                      # ppo | sac | ppo_lstm (sb3-contrib's RecurrentPPO, policy MlpLstmPolicy) | tqc | crossq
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
    planning_reward_weight: 0.1    # training only: reward + 0.1 x the task's planning reward (agents.rewards)
"""

from __future__ import annotations

import copy
import functools
import typing
from dataclasses import MISSING, asdict, dataclass, field, fields, is_dataclass, replace
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import yaml

from swimmer_env import ENV_ID
from swimmer_env import env_ids as registered_env_ids
from swimmer_env.core import REWARDS
from swimmer_env.env import SizeChangingSwimmerEnv
from swimmer_env.params import SwimmerParams
from swimmer_env.suggest import did_you_mean
from swimmer_env.wrappers import WRAPPERS

from .schema import RANGES, Field, SchemaError, check, field_schema

# the project's own ranges, beside SB3's documented ones
RANGES.update(
    {
        "n_envs": (1, None, False, False),
        "n_timesteps": (1, None, False, False),
        "checkpoint_freq": (1, None, False, False),
        "checkpoint_keep": (1, None, False, False),
        "freq": (1, None, False, False),
        "episodes": (1, None, False, False),
        "stop_every": (1, None, False, False),
        "max_episode_steps": (1, None, False, False),
        "energy_cost_weight": (0.0, None, False, False),
        "steps_per_period": (2, None, False, False),
        "substeps": (1, None, False, False),
    }
)
# policy_kwargs.activation_fn: each name's torch.nn class
ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU", "gelu": "GELU", "silu": "SiLU"}


def every_env_id() -> tuple[str, ...]:
    """Every env id ``import swimmer_env`` registers: the models' and their tasks' (swimmer_env.env_ids)."""
    return tuple(registered_env_ids())


@dataclass
class EnvConfig:
    """``env``: a registered id (v0 printed, v1 consistent; a task's id, e.g. SizeChangingSwimmerStation-v1,
    brings its task and start) and its keywords as
    written in the file (``max_episode_steps`` included)."""

    id: str = ENV_ID
    kwargs: dict = field(default_factory=dict)

    @property
    def registered_kwargs(self) -> dict[str, Any]:
        return dict(gym.spec(self.id).kwargs)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The SizeChangingSwimmerEnv keywords: the id's registered ones, then the file's (no time limit)."""
        merged = {**self.registered_kwargs, **self.kwargs}
        merged.pop("max_episode_steps", None)
        return merged

    @property
    def max_episode_steps(self) -> int:
        return int(self.kwargs.get("max_episode_steps", gym.spec(self.id).max_episode_steps))

    @property
    def reward(self) -> str:
        return self.env_kwargs.get("reward", "speed")


@dataclass
class EvalSchedule:
    """``eval``: evaluate every ``freq`` total env steps on ``episodes`` episodes (run side by side);
    ``train.py --stop-at`` checks its target every ``stop_every`` env steps (default: ``freq``)."""

    freq: int = 10000
    episodes: int = 5
    stop_every: int | None = None

    @property
    def stop_interval(self) -> int:
        return self.stop_every or self.freq


@dataclass
class Experiment:
    """The top level of a config file (its keys and their types are this dataclass's fields)."""

    algo: Literal["ppo", "sac", "ppo_lstm", "tqc", "crossq"]
    env: EnvConfig
    n_timesteps: int
    n_envs: int = 1
    seeds: list = field(default_factory=lambda: [0])
    normalize: bool | dict = False  # validated: False, or VecNormalize's keywords
    policy: Literal["MlpPolicy", "MlpLstmPolicy"] = "MlpPolicy"  # the algorithm's (ALGORITHMS)
    policy_kwargs: dict = field(default_factory=dict)
    hyperparams: dict = field(default_factory=dict)
    eval: EvalSchedule = field(default_factory=EvalSchedule)
    checkpoint_freq: int = 50000
    checkpoint_keep: int = 2  # checkpoints kept (each with its statistics and replay buffer)
    vec_env: Literal["native", "dummy"] = "native"
    wrappers: list = field(default_factory=list)  # [{ObservationNoise: {std: 0.05}}, ActionDelay, ...]
    # the training reward adds this times the task's planning reward (agents.rewards; station: -|error|)
    planning_reward_weight: float = 0.0

    def as_dict(self) -> dict[str, Any]:
        """The config as YAML writes it (what ``validate`` reads back)."""
        return asdict(self)

    def with_seed(self, seed: int, total_timesteps: int) -> Experiment:
        """The resolved config of one run: its seed first, its total steps."""
        return replace(self, seeds=[seed] + [s for s in self.seeds if s != seed], n_timesteps=total_timesteps)


REQUIRED = tuple(f.name for f in fields(Experiment) if f.default is MISSING and f.default_factory is MISSING)
# the plain defaults (a resolved config written before a key existed holds its default)
EXPERIMENT_DEFAULTS = {f.name: f.default for f in fields(Experiment) if f.default is not MISSING}


class ConfigError(ValueError):
    """A bad config: the message is one line ``FILE: KEY: what was wrong; what is allowed``."""

    def __init__(self, source: str, key: str, problem: str, allowed: str | None = None) -> None:
        super().__init__(f"{source}: {key}: {problem}" + (f"; allowed: {allowed}" if allowed else ""))


# each algorithm a config names: its module and class, and the policy it takes (rl-zoo's names: ppo_lstm is
# sb3-contrib's RecurrentPPO, an LSTM between the observation and PPO's networks)
ALGORITHMS: dict[str, tuple[str, str, str]] = {
    "ppo": ("stable_baselines3", "PPO", "MlpPolicy"),
    "sac": ("stable_baselines3", "SAC", "MlpPolicy"),
    "ppo_lstm": ("sb3_contrib", "RecurrentPPO", "MlpLstmPolicy"),
    "tqc": ("sb3_contrib", "TQC", "MlpPolicy"),  # SAC with a distributional critic, its top quantiles dropped
    "crossq": ("sb3_contrib", "CrossQ", "MlpPolicy"),  # SAC without target networks, batch-renormalised critics
}


def algorithm_class(name: str):
    import importlib

    module, cls, _ = ALGORITHMS[name]
    return getattr(importlib.import_module(module), cls)


def parse_schedule(value: Any) -> Any:
    """'lin_3e-4' -> a linear schedule from 3e-4 to 0 (rl-zoo's notation); numbers pass through."""
    if isinstance(value, str) and value.startswith("lin_"):
        start = float(value[4:])

        def schedule(progress_remaining: float) -> float:
            return progress_remaining * start

        return schedule
    return value


# --- schemas, each read from the code the section feeds ---------------------------------------------
@functools.cache
def _type_hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _dataclass_schema(cls: type) -> dict[str, Field]:
    """One Field per dataclass field; a nested dataclass is a mapping checked by its own schema."""
    hints = _type_hints(cls)
    return {f.name: Field(dict if is_dataclass(hints[f.name]) else hints[f.name], f.name) for f in fields(cls)}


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
    policy = algorithm_class(algo).policy_aliases[ALGORITHMS[algo][2]]
    schema = field_schema(policy.__init__, skip={"observation_space", "action_space", "lr_schedule", "use_sde"})
    schema["activation_fn"] = Field(Literal[tuple(ACTIVATIONS)], "activation_fn")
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
        near = did_you_mean(unknown[0], schema)
        if near:
            raise ConfigError(source, f"{prefix}{unknown[0]}", f"unknown key;{near} (every key: docs/training.md)")
        raise ConfigError(source, f"{prefix}{unknown[0]}", "unknown key", ", ".join(sorted(schema)))
    out = {}
    for key, value in mapping.items():
        try:
            out[key] = check(f"{prefix}{key}", value, schema[key])
        except SchemaError as error:
            raise ConfigError(source, error.key, error.problem, error.allowed) from None
    return out


def _env(source: str, env: Any) -> EnvConfig:
    ids = (*every_env_id(), *(f"swimmer_env:{i}" for i in every_env_id()))  # the task ids too
    env = _section(source, "env.", env, {"id": Field(Literal[ids], "id"), "kwargs": Field(dict, "kwargs")})
    config = EnvConfig(env.get("id", ENV_ID), _section(source, "env.kwargs.", env.get("kwargs", {}), env_schema()))
    try:  # the env's own validation (parameter ranges and their relations), as one line
        SizeChangingSwimmerEnv(**config.env_kwargs)
    except (ValueError, TypeError) as error:
        message = str(error)
        allowed = None if "allowed" in message else "the values in the env's Arguments table (docs/env.md)"
        raise ConfigError(source, "env.kwargs", message, allowed) from None
    return config


def _wrappers(source: str, items: list, env_config: EnvConfig) -> list[dict[str, dict]]:
    """``wrappers:``: names of ``swimmer_env.sensing.SENSORS`` or {name: keywords}, applied in order to each
    env (the Gymnasium wrappers with ``vec_env: dummy``, the same stages inside the native VecEnv); each is
    checked by building its wrapper (the constructor's own validation)."""
    resolved = []
    allowed = f"a list of {sorted(WRAPPERS)} names or {{name: {{keyword: value}}}} mappings"
    env = SizeChangingSwimmerEnv(**env_config.env_kwargs)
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
                source, f"wrappers[{i}].{name}", str(error).split("\n")[0], "the wrapper's keywords (docs/env.md)"
            ) from None
        resolved.append({name: dict(kwargs)})
    return resolved


def _seeds(source: str, seeds: list) -> list[int]:
    if not seeds or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
        raise ConfigError(source, "seeds", f"got {seeds!r}", "a non-empty list of integers >= 0")
    return seeds


def _hyperparams(source: str, raw: dict[str, Any], algo: str, n_envs: int) -> dict[str, Any]:
    hyper = _section(source, "hyperparams.", raw, hyperparam_schema(algo))
    unit = hyper.get("train_freq")
    if isinstance(unit, tuple):
        from stable_baselines3.common.type_aliases import TrainFrequencyUnit

        units = [u.value for u in TrainFrequencyUnit]
        if unit[1] not in units or unit[0] < 1:
            raise ConfigError(source, "hyperparams.train_freq", f"got {list(unit)!r}", f"[n >= 1, one of {units}]")
        hyper["train_freq"] = list(unit)  # YAML-friendly; training turns it into SB3's tuple
    if algo in ("ppo", "ppo_lstm") and hyper.get("n_steps", 2048) * n_envs < 2:
        raise ConfigError(
            source, "hyperparams.n_steps", "n_steps x n_envs = 1", "n_steps x n_envs > 1 (PPO normalizes advantages)"
        )
    return hyper


def _normalize(source: str, normalize: bool | dict) -> bool | dict:
    if isinstance(normalize, dict):
        return _section(source, "normalize.", normalize, normalize_schema())
    return {"norm_obs": True, "norm_reward": True} if normalize else False


def _check_planning_reward_weight(source: str, top: dict[str, Any]) -> None:
    weight = top.get("planning_reward_weight", 0.0)
    if not (0.0 <= weight < float("inf")):
        raise ConfigError(source, "planning_reward_weight", f"got {weight!r}", "a finite number >= 0")
    if weight and top.get("vec_env", "native") != "native":
        raise ConfigError(source, "planning_reward_weight", "needs the native VecEnv", "vec_env: native with it")


# the keys validate checks on their own (their schema comes from the code each feeds)
NESTED = {"env", "eval", "seeds", "normalize", "policy_kwargs", "hyperparams", "wrappers"}


def validate(raw: Any, source: str) -> Experiment:
    """A complete, validated Experiment (defaults filled in), or ConfigError naming the file and key."""
    if not isinstance(raw, dict):
        raise ConfigError(
            source,
            "<top>",
            f"expected a mapping of keys, got {type(raw).__name__}",
            ", ".join(f.name for f in fields(Experiment)),
        )
    top = _section(source, "", copy.deepcopy(raw), _dataclass_schema(Experiment))  # an unknown key first
    for key in REQUIRED:
        if key not in raw:
            raise ConfigError(source, key, "missing", "required keys: " + ", ".join(REQUIRED))
    seeds = _seeds(source, top.get("seeds", [0]))
    env = _env(source, top["env"])
    algo, n_envs = top["algo"], top.get("n_envs", 1)
    policy = ALGORITHMS[algo][2]
    if top.get("policy", policy) != policy:
        raise ConfigError(source, "policy", f"{algo} takes {policy}, got {top['policy']!r}", policy)
    top.setdefault("policy", policy)
    _check_planning_reward_weight(source, top)
    return Experiment(
        **{key: value for key, value in top.items() if key not in NESTED},
        env=env,
        seeds=seeds,
        eval=EvalSchedule(**_section(source, "eval.", top.get("eval", {}), _dataclass_schema(EvalSchedule))),
        normalize=_normalize(source, top.get("normalize", False)),
        policy_kwargs=_section(source, "policy_kwargs.", top.get("policy_kwargs", {}), policy_schema(algo)),
        hyperparams=_hyperparams(source, top.get("hyperparams", {}), algo, n_envs),
        wrappers=_wrappers(source, top.get("wrappers", []), env),
    )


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


def load_config(path: str | Path, overrides: list[str] | None = None) -> Experiment:
    """Read, override and validate a config file. Raises ConfigError with a one-line message."""
    return validate(load_raw(path, overrides), str(path))


def load_raw(path: str | Path, overrides: list[str] | None = None) -> dict[str, Any]:
    """A config file's mapping with the overrides applied, not yet validated (what a study samples on top
    of). Raises ConfigError with a one-line message for an unreadable file or invalid YAML."""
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
    return raw
