"""Deprecated: the vehicle-parameter table is ``swimmer_env.parameter_table`` (renamed so that it reads apart
from ``swimmer_env.params``, the SwimmerParams dataclass). This alias goes in the next version."""

import warnings

from .parameter_table import *  # noqa: F403
from .parameter_table import __all__  # noqa: F401

warnings.warn(
    "swimmer_env.parameters is renamed swimmer_env.parameter_table; the alias goes in the next version",
    DeprecationWarning,
    stacklevel=2,
)
