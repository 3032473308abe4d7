"""Config validation from the code a config feeds: each key's type comes from the annotation of the
parameter it becomes (an SB3 constructor's, ``VecNormalize``'s, the policy's, the env's, a
``SwimmerParams`` field's), its range from the ranges the SB3 documentation gives (``RANGES``).

``field_schema(callable)`` reads a signature; ``check(key, value, field)`` returns the value (widened
int -> float, YAML list -> tuple) or raises ``SchemaError(key, problem, allowed)``.
"""

from __future__ import annotations

import collections.abc
import functools
import inspect
import math
import types
import typing
from dataclasses import dataclass
from typing import Any

SCHEDULE_PREFIX = "lin_"  # rl-zoo's notation for a linear schedule: 'lin_3e-4'

# Ranges from the Stable-Baselines3 documentation of each keyword (None: no bound on that side).
# (low, high, low_open, high_open): gamma in (0, 1], learning rates > 0, counts >= 1 ...
RANGES: dict[str, tuple[float | None, float | None, bool, bool]] = {
    "gamma": (0.0, 1.0, True, False),
    "gae_lambda": (0.0, 1.0, True, False),
    "tau": (0.0, 1.0, True, False),
    "learning_rate": (0.0, None, True, False),
    "clip_range": (0.0, None, True, False),
    "clip_range_vf": (0.0, None, True, False),
    "target_kl": (0.0, None, True, False),
    "max_grad_norm": (0.0, None, True, False),
    "ent_coef": (0.0, None, False, False),
    "vf_coef": (0.0, None, False, False),
    "n_steps": (1, None, False, False),
    "batch_size": (2, None, False, False),  # PPO normalizes advantages over a mini-batch: > 1
    "n_epochs": (1, None, False, False),
    "buffer_size": (1, None, False, False),
    "learning_starts": (0, None, False, False),
    "train_freq": (1, None, False, False),
    "target_update_interval": (1, None, False, False),
    "stats_window_size": (1, None, False, False),
    "sde_sample_freq": (-1, None, False, False),
    "n_critics": (1, None, False, False),
    "clip_mean": (0.0, None, True, False),
    "clip_obs": (0.0, None, True, False),
    "clip_reward": (0.0, None, True, False),
    "epsilon": (0.0, None, True, False),
}
SPECIAL_VALUES = {"gradient_steps": (-1,)}  # -1: as many gradient steps as environment steps
AUTO_STRINGS = ("ent_coef", "target_entropy")  # 'auto' or 'auto_<number>' (SAC)


class SchemaError(ValueError):
    def __init__(self, key: str, problem: str, allowed: str) -> None:
        super().__init__(f"{key}: {problem}; allowed: {allowed}")
        self.key, self.problem, self.allowed = key, problem, allowed


@dataclass(frozen=True)
class Field:
    annotation: Any
    name: str


def field_schema(function: Any, skip: set[str] = frozenset()) -> dict[str, Field]:
    """name -> Field for the keyword parameters of a callable (its annotations resolved), a new dict each
    call; each callable's is worked out once (resolving SB3's annotations costs ~10 ms a config)."""
    return dict(_field_schema(function, frozenset(skip)))


@functools.cache
def _field_schema(function: Any, skip: frozenset[str]) -> dict[str, Field]:
    try:
        hints = typing.get_type_hints(function)
    except (NameError, TypeError):  # a forward reference that cannot be resolved: use the raw objects
        hints = {}
    out = {}
    for name, parameter in inspect.signature(function).parameters.items():
        if name in skip or name == "self" or parameter.kind in (parameter.VAR_KEYWORD, parameter.VAR_POSITIONAL):
            continue
        out[name] = Field(hints.get(name, parameter.annotation), name)
    return out


def _members(annotation: Any) -> tuple[Any, ...]:
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        return typing.get_args(annotation)
    return (annotation,)


def _describe(annotation: Any) -> str:
    names = []
    for member in _members(annotation):
        origin = typing.get_origin(member)
        if member is type(None):
            names.append("null")
        elif origin is collections.abc.Callable:
            names.append(f"'{SCHEDULE_PREFIX}<number>' (a linear schedule)")
        elif origin is tuple:
            names.append("[" + ", ".join(getattr(a, "__name__", str(a)) for a in typing.get_args(member)) + "]")
        elif origin is typing.Literal:
            names.append(", ".join(str(a) for a in typing.get_args(member)))
        elif origin in (list, dict):
            names.append(origin.__name__)
        else:
            names.append(getattr(member, "__name__", str(member)))
    return " or ".join(names)


def _number(value: Any, member: Any) -> Any:
    if isinstance(value, bool):
        return None
    if member is int:
        return value if isinstance(value, int) else None
    if isinstance(value, (int, float)) and math.isfinite(value):
        return float(value)
    return None


def _match(key: str, value: Any, member: Any) -> tuple[bool, Any]:
    origin = typing.get_origin(member)
    if member is Any:
        return True, value
    if origin is typing.Literal:
        return value in typing.get_args(member), value
    if member is type(None):
        return value is None, value
    if member in (int, float):
        converted = _number(value, member)
        return converted is not None, converted
    if member is bool or member is str:
        return isinstance(value, member) and not (member is str and key in AUTO_STRINGS and not _auto(value)), value
    if origin is collections.abc.Callable:
        return _schedule(value), value
    if origin is tuple:
        return _tuple(value, typing.get_args(member))
    if origin is list or member is list:
        return isinstance(value, list), value
    if origin is dict or member is dict:
        return isinstance(value, dict), value
    return False, value  # classes, noise objects ...: not configurable from YAML


def _auto(value: str) -> bool:
    if value == "auto":
        return True
    try:
        return value.startswith("auto_") and float(value[5:]) > 0
    except ValueError:
        return False


def _schedule(value: Any) -> bool:
    if not (isinstance(value, str) and value.startswith(SCHEDULE_PREFIX)):
        return False
    try:
        start = float(value[len(SCHEDULE_PREFIX) :])
    except ValueError:
        return False
    return math.isfinite(start) and start > 0


def _tuple(value: Any, args: tuple[Any, ...]) -> tuple[bool, Any]:
    if not isinstance(value, (list, tuple)) or len(value) != len(args):
        return False, value
    items = []
    for item, arg in zip(value, args, strict=True):
        ok, converted = _match("", item, arg)
        if not ok:
            return False, value
        items.append(converted)
    return True, tuple(items)


def _check_range(key: str, value: Any) -> None:
    name = key.rsplit(".", 1)[-1]
    if not isinstance(value, (int, float)) or isinstance(value, bool) or name not in RANGES:
        return
    if value in SPECIAL_VALUES.get(name, ()):
        return
    low, high, low_open, high_open = RANGES[name]
    too_low = low is not None and (value <= low if low_open else value < low)
    too_high = high is not None and (value >= high if high_open else value > high)
    if too_low or too_high:
        left = "(" if low_open else "["
        right = ")" if high_open else "]"
        low_text = "-inf" if low is None else f"{low:g}"
        high_text = "inf" if high is None else f"{high:g}"
        span = f"{left}{low_text}, {high_text}{right}"
        raise SchemaError(key, f"{value!r} is out of range", f"a value in {span}")


def check(key: str, value: Any, field: Field) -> Any:
    """The value, converted, if it fits the field's annotation and range; SchemaError otherwise."""
    if field.annotation is inspect.Parameter.empty:
        return value
    for member in _members(field.annotation):
        ok, converted = _match(key.rsplit(".", 1)[-1], value, member)
        if ok:
            _check_range(key, converted)
            return converted
    raise SchemaError(key, f"got {type(value).__name__} {value!r}", _describe(field.annotation))
