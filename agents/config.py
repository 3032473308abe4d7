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
    eval: {freq: 10000, episodes: 5}                           # every `freq` total env steps
    checkpoint_freq: 50000
    vec_env: native                # native (SwimmerVecEnv, the default) | dummy (DummyVecEnv over single envs)
"""

from __future__ import annotations

import copy
import inspect
import math
from pathlib import Path
from typing import Any

import yaml

from swimmer_env.env import REWARDS, SizeChangingSwimmerEnv
from swimmer_env.params import PARAM_NAMES

ALGORITHMS = ("ppo", "sac")
VEC_ENVS = ("dummy", "native")
ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")
TOP_LEVEL = {
    "algo": str,
    "env": dict,
    "n_envs": int,
    "n_timesteps": int,
    "seeds": list,
    "normalize": (bool, dict),
    "policy": str,
    "policy_kwargs": dict,
    "hyperparams": dict,
    "eval": dict,
    "checkpoint_freq": int,
    "vec_env": str,
}
REQUIRED = ("algo", "env", "n_timesteps")
DEFAULTS: dict[str, Any] = {
    "n_envs": 1,
    "seeds": [0],
    "normalize": False,
    "policy": "MlpPolicy",
    "policy_kwargs": {},
    "hyperparams": {},
    "eval": {"freq": 10000, "episodes": 5},
    "checkpoint_freq": 50000,
    "vec_env": "native",
}
NORMALIZE_KEYS = {"norm_obs": bool, "norm_reward": bool, "gamma": float, "clip_obs": float, "clip_reward": float}
EVAL_KEYS = {"freq": int, "episodes": int}
POLICY_KWARGS = {
    "net_arch": (list, dict),
    "activation_fn": str,
    "log_std_init": float,
    "ortho_init": bool,
    "squash_output": bool,
    "use_sde": bool,
}
ENV_KWARG_TYPES: dict[str, Any] = {
    "reward": str,
    "energy_cost_weight": float,
    "steps_per_period": int,
    "substeps": int,
    "b0": float,
    "exit_area": float,
    "drag_coefficient": float,
    "friction_factor": float,
    "stiffness": float,
    "psi_max": float,
    "hull": bool,
    "body_length": float,
    "natural_frequency_rad_s": float,
    "max_episode_steps": int,
}


class ConfigError(ValueError):
    """A bad config: the message is one line naming the file, the key and what is allowed."""

    def __init__(self, source: str, key: str, problem: str) -> None:
        super().__init__(f"{source}: {key}: {problem}")


def _type_name(expected: Any) -> str:
    if isinstance(expected, tuple):
        return " or ".join(t.__name__ for t in expected)
    return expected.__name__


def _check_type(source: str, key: str, value: Any, expected: Any) -> Any:
    """Check (and for float/int widen) a value; bool is not accepted as a number."""
    types = expected if isinstance(expected, tuple) else (expected,)
    if float in types and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    ok = any(isinstance(value, t) and not (t in (int, float) and isinstance(value, bool)) for t in types)
    if not ok:
        raise ConfigError(source, key, f"expected {_type_name(expected)}, got {type(value).__name__} {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(source, key, f"must be finite, got {value!r}")
    return value


def _check_keys(source: str, prefix: str, mapping: dict, allowed: Any) -> None:
    unknown = sorted(set(mapping) - set(allowed))
    if unknown:
        raise ConfigError(source, f"{prefix}{unknown[0]}", f"unknown key; allowed: {', '.join(sorted(allowed))}")


def algorithm_class(name: str):
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[name]


def _hyperparam_types(algo: str) -> dict[str, Any]:
    """Keyword -> expected type, from the SB3 class signature's defaults."""
    cls = algorithm_class(algo)
    skip = {"policy", "env", "policy_kwargs", "tensorboard_log", "verbose", "seed", "device", "_init_setup_model"}
    types: dict[str, Any] = {}
    for name, parameter in inspect.signature(cls.__init__).parameters.items():
        if name in skip or name == "self":
            continue
        default = parameter.default
        if isinstance(default, bool):
            types[name] = bool
        elif isinstance(default, (int, float)) or name in ("learning_rate", "clip_range", "clip_range_vf"):
            types[name] = (float, str) if name in ("learning_rate", "clip_range", "ent_coef") else (int, float)
        elif name in ("train_freq",):
            types[name] = (int, list)
        elif name in ("target_kl", "clip_range_vf", "target_entropy", "max_grad_norm"):
            types[name] = (float, str)
        else:
            types[name] = object
    types["ent_coef"] = (float, str)
    return types


def parse_schedule(value: Any) -> Any:
    """'lin_3e-4' -> a linear schedule from 3e-4 to 0 (rl-zoo's notation); numbers pass through."""
    if isinstance(value, str) and value.startswith("lin_"):
        start = float(value[4:])

        def schedule(progress_remaining: float) -> float:
            return progress_remaining * start

        return schedule
    return value


def validate(raw: Any, source: str) -> dict[str, Any]:
    """Return a complete, validated config (defaults filled in) or raise ConfigError."""
    if not isinstance(raw, dict):
        raise ConfigError(source, "<top>", f"expected a mapping of keys, got {type(raw).__name__}")
    _check_keys(source, "", raw, TOP_LEVEL)
    for key in REQUIRED:
        if key not in raw:
            raise ConfigError(source, key, "missing (required keys: " + ", ".join(REQUIRED) + ")")
    config = copy.deepcopy(DEFAULTS)
    config.update(copy.deepcopy(raw))
    for key, expected in TOP_LEVEL.items():
        config[key] = _check_type(source, key, config[key], expected)
    if config["algo"] not in ALGORITHMS:
        raise ConfigError(source, "algo", f"unknown algorithm {config['algo']!r}; allowed: {', '.join(ALGORITHMS)}")
    if config["vec_env"] not in VEC_ENVS:
        raise ConfigError(source, "vec_env", f"{config['vec_env']!r} not allowed; allowed: {', '.join(VEC_ENVS)}")
    for key in ("n_envs", "n_timesteps", "checkpoint_freq"):
        if config[key] < 1:
            raise ConfigError(source, key, f"must be >= 1, got {config[key]}")
    seeds = config["seeds"]
    if not seeds or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
        raise ConfigError(source, "seeds", f"expected a non-empty list of integers >= 0, got {seeds!r}")

    env = config["env"]
    _check_keys(source, "env.", env, {"id", "kwargs"})
    env.setdefault("id", "SizeChangingSwimmer-v0")
    env.setdefault("kwargs", {})
    _check_type(source, "env.id", env["id"], str)
    if env["id"] not in ("SizeChangingSwimmer-v0", "swimmer_env:SizeChangingSwimmer-v0"):
        raise ConfigError(source, "env.id", f"unknown env {env['id']!r}; allowed: SizeChangingSwimmer-v0")
    kwargs = _check_type(source, "env.kwargs", env["kwargs"], dict)
    allowed_env = set(inspect.signature(SizeChangingSwimmerEnv.__init__).parameters) - {
        "self",
        "param_overrides",
        "params",
        "render_mode",
    }
    allowed_env |= set(PARAM_NAMES) | {"max_episode_steps"}
    _check_keys(source, "env.kwargs.", kwargs, allowed_env)
    for name, value in list(kwargs.items()):
        kwargs[name] = _check_type(source, f"env.kwargs.{name}", value, ENV_KWARG_TYPES[name])
    if "reward" in kwargs and kwargs["reward"] not in REWARDS:
        raise ConfigError(
            source, "env.kwargs.reward", f"{kwargs['reward']!r} not allowed; allowed: {', '.join(REWARDS)}"
        )
    try:  # the env's own validation (parameter ranges etc.), as one line
        SizeChangingSwimmerEnv(**{k: v for k, v in kwargs.items() if k != "max_episode_steps"})
    except (ValueError, TypeError) as error:
        raise ConfigError(source, "env.kwargs", str(error)) from None

    normalize = config["normalize"]
    if isinstance(normalize, dict):
        _check_keys(source, "normalize.", normalize, NORMALIZE_KEYS)
        for name, value in normalize.items():
            normalize[name] = _check_type(source, f"normalize.{name}", value, NORMALIZE_KEYS[name])
    elif normalize:
        config["normalize"] = {"norm_obs": True, "norm_reward": True}

    _check_keys(source, "eval.", config["eval"], EVAL_KEYS)
    config["eval"] = {**DEFAULTS["eval"], **config["eval"]}
    for name, value in config["eval"].items():
        _check_type(source, f"eval.{name}", value, int)
        if value < 1:
            raise ConfigError(source, f"eval.{name}", f"must be >= 1, got {value}")

    _check_keys(source, "policy_kwargs.", config["policy_kwargs"], POLICY_KWARGS)
    for name, value in config["policy_kwargs"].items():
        _check_type(source, f"policy_kwargs.{name}", value, POLICY_KWARGS[name])
    if config["policy_kwargs"].get("activation_fn", "tanh") not in ACTIVATIONS:
        raise ConfigError(
            source,
            "policy_kwargs.activation_fn",
            f"{config['policy_kwargs']['activation_fn']!r}; allowed: {', '.join(ACTIVATIONS)}",
        )
    if config["policy"] != "MlpPolicy":
        raise ConfigError(source, "policy", f"{config['policy']!r} not allowed; allowed: MlpPolicy")

    types = _hyperparam_types(config["algo"])
    _check_keys(source, "hyperparams.", config["hyperparams"], types)
    for name, value in config["hyperparams"].items():
        expected = types[name]
        if expected is not object:
            _check_type(source, f"hyperparams.{name}", value, expected)
        if isinstance(value, str) and name in ("learning_rate", "clip_range"):
            try:
                parse_schedule(value)(1.0) if value.startswith("lin_") else float("x")
            except ValueError:
                raise ConfigError(
                    source, f"hyperparams.{name}", f"{value!r}: expected a number or 'lin_<number>'"
                ) from None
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
