"""The single env's public face in words, one entry per name: its constructor arguments (the vehicle's fields
are ``swimmer_env.parameter_table``'s), its public attributes, the reset options and the
``termination_reason`` values. docs/env.md's tables are generated from these and from the code (the
signature's defaults, ``RESET_OPTIONS``, the kernel's status names); a test checks that every name the code
has is here and nothing else."""

from __future__ import annotations

import inspect

from .batch import START_CHOICES, termination_reasons
from .tasks import TASKS

_START_NAMES = ", ".join(f'`"{name}"`' for name in START_CHOICES[:-1]) + f' or `"{START_CHOICES[-1]}"`'

ARGUMENTS = {
    "render_mode": '`"rgb_array"` (Pillow): the body at its current size over its resting outline and hull, the '
    "jet plume while deflating, inflow arrows while refilling, distance markers, time, speed and a strip chart "
    'of psi and b; `metadata["render_fps"]` is the control rate (one natural period per second)',
    "reward": '`"speed"` or `"efficiency"` (a task may take only some: `swimmer_env.tasks`)',
    "energy_cost_weight": "weight of the mean positive input power in the efficiency reward (None: the model's, 270 "
    "printed, 71 consistent)",
    "steps_per_period": "control steps per natural period (dt = 2 pi / omega_n / steps_per_period)",
    "substeps": "RK4 sub-steps per control step (None: 8, more where the wall is stiff, at least the model's "
    "`start_substeps` for a jet from a standstill; an int: exactly that many)",
    "params": "a `swimmer_env.SwimmerParams`, or its fields as keywords (the table below)",
    "design_ranges": 'randomise the vehicle at every reset: `{"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)}` '
    "(Design randomisation, below)",
    "observe_design": "append the randomised fields, scaled to [-1, 1] over their ranges, to the observation",
    "info_level": 'what the kernel integrates and `info` holds: `"minimal"`, `"forces"` or `"audit"` (Rewards, above)',
    "task": "a task of `swimmer_env.tasks`: " + ", ".join(f'`"{name}"`' for name in TASKS) + " (Tasks, above)",
    "start": f"the start state where reset options name none: {_START_NAMES} (Starting State)",
}

ATTRIBUTES = {
    "params": "this episode's vehicle, a `SwimmerParams` (drawn at each reset with `design_ranges`)",
    "dt": "the control interval in time units, 2 pi / omega_n / `steps_per_period`",
    "steps_per_period": "control steps per natural period",
    "substeps": "the base sub-steps per control step: 8 with the stiffness rule (more where the wall is stiff), or "
    "the fixed count passed",
    "stiffness_limit": "h lambda, the stiffness rule's bound on a sub-step (0 with fixed sub-steps)",
    "reward": "the reward's name",
    "task": "the task's name",
    "energy_cost_weight": "the efficiency reward's weight in use",
    "state": "[x, u, b, bdot] now, float64 (a copy)",
    "time": "the time since the reset, in time units",
    "on_hull": "whether the wall rests on the hull now",
    "render_mode": "as passed",
    "metadata": "Gymnasium's: `render_modes` and `render_fps` (= `steps_per_period`)",
    "observation_space": "Box of [u, b, bdot] (then the observed design and the task's components)",
    "action_space": "Box(-1, 1, (1,)): psi / psi_max",
    "spec": "Gymnasium's registration (set by `gymnasium.make`)",
}

RESET_OPTION_DOCS = {
    "start": f"{_START_NAMES} (default: the `start` argument)",
    "noise": "the start state's noise, in [0, 0.01] (default 1e-3)",
    "params": "exact values for fields of `design_ranges` this episode, inside their ranges",
}


def _default(value) -> str:
    return "`None`" if value is None else f"`{value!r}`".replace("'", '"')


def arguments_markdown(env_class) -> str:
    """The Arguments table: every constructor argument with its default from the signature."""
    signature = inspect.signature(env_class.__init__)
    lines = ["| Argument | Default | Meaning |", "|---|---|---|"]
    for name, meaning in ARGUMENTS.items():
        lines.append(f"| `{name}` | {_default(signature.parameters[name].default)} | {meaning} |")
    return "\n".join(lines)


def attributes_markdown() -> str:
    return "\n".join(["| Attribute | Meaning |", "|---|---|", *(f"| `{k}` | {v} |" for k, v in ATTRIBUTES.items())])


def reset_options_markdown() -> str:
    return "\n".join(["| Option | Meaning |", "|---|---|", *(f"| `{k}` | {v} |" for k, v in RESET_OPTION_DOCS.items())])


def termination_reasons_markdown() -> str:
    """The values of `info["termination_reason"]` (the kernel's status names but "valid"): each starts with
    its name, then says what left the valid range."""
    rows = [name.split(": ", 1) for name in termination_reasons()]
    lines = ["| `termination_reason` starts with | Meaning |", "|---|---|"]
    return "\n".join([*lines, *(f"| `{r[0]}` | {r[1].replace('|', chr(92) + '|')} |" for r in rows)])
