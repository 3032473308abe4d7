"""The step pipeline shared by the single and the vector environments: parameter, action, reward and
reset-option checks, rewards, and every ``info`` format, all made from the one table of step quantities
(``swimmer_env.quantities``). Knows nothing of Gymnasium: one swimmer or thousands with the same code."""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .batch import (
    DEFAULT_RESET_NOISE,
    MIXED_STARTS,
    START_CHOICES,
    StepQuantities,
    SwimmerBatch,
    observation_bounds,
    params_table,
    status_name,
    uniform_draws,
)
from .design import DesignSpace
from .models import BASE_SUBSTEPS, DEFAULT_STEPS_PER_PERIOD, PRINTED, STIFFNESS_LIMIT, get_model
from .params import PARAM_NAMES, SwimmerParams
from .quantities import DEFAULT_INFO_LEVEL, INFO_LEVELS, MEAN_COLUMN, StepQuantity, info_level_index, info_quantities
from .suggest import did_you_mean
from .tasks import DEFAULT_TASK, make_task

REWARDS = ("speed", "efficiency")
# Weight of the mean positive input power in the efficiency reward: 0.5 / COT of the resonant gait
# psi = psi_max cos(omega_n t) at the default control rate, each model's own (``swimmer_env.models``;
# printed: COT = 1.850e-3 in steady state, so 270; `python benchmarks/reward_weight.py`, and a test
# recomputes it). For that gait the energy term is half the forward term, so the reward u (1 - w COT)
# values a gait by its speed, discounted by its cost of transport in units of twice the cosine's.
DEFAULT_ENERGY_COST_WEIGHT = PRINTED.energy_cost_weight
DEFAULT_SUBSTEPS = BASE_SUBSTEPS
DEFAULT_EPISODE_PERIODS = PRINTED.episode_periods
M_SPEED, M_POWER_IN_POSITIVE = MEAN_COLUMN["mean_speed"], MEAN_COLUMN["power_in_positive"]
DEFAULT_MAX_EPISODE_STEPS = PRINTED.max_episode_steps  # 32 natural periods


def efficiency_reward(mean_speed, power_in_positive, energy_cost_weight: float):
    """The efficiency reward, u - w (psi bdot)^+: a step's means in the env, a steady window's in the
    direct optimizer (scalars or arrays)."""
    return mean_speed - energy_cost_weight * power_in_positive


def default_energy_cost_weight(params: SwimmerParams) -> float:
    """The efficiency reward's weight when none is given: the vehicle's physics model's."""
    return get_model(params.model).energy_cost_weight


RESET_OPTIONS = ("start", "noise", "params")
# the "stroke" start: from rest (with its noise), the paper's cosine at omega_n, psi = A psi_max cos(omega_n t)
# with A uniform in AMPLITUDE, for a time uniform in PERIODS natural periods (whole control steps), then x and t
# set to 0: a state some gait reaches, different at every reset (the sprint's, so that no one pulse is its answer)
STROKE_START = {"amplitude": (0.0, 1.0), "periods": (1.0, 3.0)}


# --- checks -------------------------------------------------------------------------------------
def constructor_arguments(*constructors: Callable) -> tuple[str, ...]:
    """The keyword arguments the given ``__init__`` functions name, in order (without ``self``)."""
    names: dict[str, None] = {}
    for constructor in constructors:
        for name, parameter in inspect.signature(constructor).parameters.items():
            keyword = parameter.kind in (parameter.POSITIONAL_OR_KEYWORD, parameter.KEYWORD_ONLY)
            if keyword and name not in ("self", "num_swimmers"):  # num_swimmers: the vector envs' num_envs
                names[name] = None
    return tuple(names)


def check_keywords(owner: str, keywords: dict[str, Any], *constructors: Callable) -> None:
    """A keyword that is neither an argument of ``constructors`` nor a model parameter raises Python's own
    ``TypeError`` wording (clients such as TorchRL match it to drop an argument they pass every env, like
    ``frameskip``), followed by what ``owner`` takes."""
    arguments = constructor_arguments(*constructors)
    unknown = [name for name in keywords if name not in PARAM_NAMES and name not in arguments]
    if unknown:
        also = f" (and {unknown[1:]})" if len(unknown) > 1 else ""
        hint = did_you_mean(unknown[0], (*arguments, *PARAM_NAMES))
        raise TypeError(
            f"{owner}.__init__() got an unexpected keyword argument {unknown[0]!r}{also};{hint} every argument and "
            "model parameter: docs/env.md"
        )


def resolve_params(params: SwimmerParams | None, overrides: dict[str, Any]) -> SwimmerParams:
    """``params`` or the defaults, with keyword overrides named as the SwimmerParams fields."""
    check_keywords("SwimmerCore", overrides, SwimmerCore.__init__)
    if params is not None:
        if not isinstance(params, SwimmerParams):
            raise TypeError(f"params must be a SwimmerParams, got {type(params).__name__}")
        if overrides:
            raise ValueError(
                f"pass either params=SwimmerParams(...) or parameter keywords, not both ({sorted(overrides)})"
            )
        return params
    return SwimmerParams(**overrides)


def resolve_param_list(
    params: SwimmerParams | Sequence[SwimmerParams] | None, overrides: dict[str, Any]
) -> list[SwimmerParams]:
    """One parameter set (``params`` or keywords), or a list of them, one per swimmer."""
    if isinstance(params, (list, tuple)):
        if overrides:
            raise ValueError("pass either a list of params or parameter keywords, not both")
        if not params:
            raise ValueError("params: an empty list; pass one SwimmerParams, or one per swimmer")
        return [resolve_params(p, {}) for p in params]
    return [resolve_params(params, overrides)]


def check_reward_settings(reward: str, energy_cost_weight: float) -> None:
    if reward not in REWARDS:
        raise ValueError(f"reward must be one of {REWARDS}, got {reward!r}")
    if not (
        isinstance(energy_cost_weight, (int, float))
        and not isinstance(energy_cost_weight, bool)
        and math.isfinite(energy_cost_weight)
        and energy_cost_weight >= 0
    ):
        raise ValueError(f"energy_cost_weight must be a finite number >= 0, got {energy_cost_weight!r}")


def control_interval(params: SwimmerParams, steps_per_period: int) -> float:
    if not (
        isinstance(steps_per_period, (int, np.integer))
        and not isinstance(steps_per_period, bool)
        and steps_per_period >= 2
    ):
        raise ValueError(f"steps_per_period must be an integer >= 2, got {steps_per_period!r}")
    return params.natural_period / int(steps_per_period)


def shared_control_interval(params: Sequence[SwimmerParams], steps_per_period: int) -> float:
    """The control interval of a batch: every swimmer must share omega_n."""
    intervals = {control_interval(p, steps_per_period) for p in params}
    if len(intervals) != 1:
        raise ValueError(
            "all swimmers of a vector env must share omega_n (the control interval); vary other parameters"
        )
    return intervals.pop()


def check_actions(actions: Any, shape: tuple[int, ...]) -> np.ndarray:
    """Validate and clip actions: right shape, finite; values outside [-1, 1] are clipped."""
    if type(actions) is np.ndarray and actions.shape == shape:  # the common case, without the wrappers' cost
        if shape == (1,):  # the single env
            value = float(actions[0])
            if math.isfinite(value):
                return np.array([min(1.0, max(-1.0, value))])
        elif actions.dtype.kind == "f":
            array = actions.astype(np.float64)
            if np.isfinite(array).all():  # clipped as np.clip does, in place
                return np.minimum(np.maximum(array, -1.0, out=array), 1.0, out=array)
    try:
        array = np.asarray(actions, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"action must be a numeric array of shape {shape}, got {actions!r}") from error
    if array.shape != shape:
        raise ValueError(f"action must have shape {shape} (psi / psi_max in [-1, 1]), got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"action must be finite (psi / psi_max in [-1, 1]), got {actions!r}")
    return np.clip(array, -1.0, 1.0)


def parse_reset_options(options: dict[str, Any] | None, start: str = "rest") -> tuple[str, float, dict[str, Any]]:
    """(start, noise, exact design values) from reset options (``start`` where they name none), with a clear
    error for anything else."""
    if options is not None and not isinstance(options, dict):
        raise ValueError(f"reset options must be a dict with keys {list(RESET_OPTIONS)}, got {options!r}")
    options = dict(options or {})
    unknown = sorted(set(options) - set(RESET_OPTIONS))
    if unknown:
        raise ValueError(f"unknown reset option(s) {unknown}; allowed: {list(RESET_OPTIONS)}")
    start = options.get("start", start)
    if start not in START_CHOICES:
        raise ValueError(f"options['start'] must be one of {START_CHOICES}, got {start!r}")
    return start, options.get("noise", DEFAULT_RESET_NOISE), options.get("params", {})


class InfoLayout:
    """What one info level puts in ``info``, worked out once: its quantities, the kernel columns among
    them as (key, column) pairs, the others (end values, the excitation, flags, reward terms)."""

    def __init__(self, level: str) -> None:
        self.level = level
        self.index = info_level_index(level)
        self.quantities = info_quantities(level)
        self.means = tuple((q.name, MEAN_COLUMN[q.name]) for q in self.quantities if q.name in MEAN_COLUMN)
        self.others = tuple(q for q in self.quantities if q.name not in MEAN_COLUMN)
        self.other_names = tuple(q.name for q in self.others)
        self.reset = {q.name: False if q.source == "flag" else 0.0 for q in self.quantities if q.at_reset}
        # Gymnasium's dict of arrays, for a step in which some swimmers stepped (True) or all were reset (False):
        # (each quantity's keys, the kernel columns' names and columns among them, the other quantities' names)
        self.array_parts = {any_stepped: self._array_part(any_stepped) for any_stepped in (True, False)}

    def _array_part(self, any_stepped: bool) -> tuple:
        quantities = tuple(q for q in self.quantities if q.at_reset or any_stepped)
        kernel_columns = [q for q in quantities if q.name in MEAN_COLUMN]
        columns = np.array([MEAN_COLUMN[q.name] for q in kernel_columns], dtype=np.intp)
        others = tuple(q.name for q in quantities if q.name not in MEAN_COLUMN)
        # per quantity: its key, its mask's key, whether its mask is every swimmer's, a reset swimmer's value
        keys = tuple((q.name, f"_{q.name}", q.at_reset, False if q.source == "flag" else 0.0) for q in quantities)
        return keys, tuple(q.name for q in kernel_columns), columns, others


INFO_LAYOUTS = {level: InfoLayout(level) for level in INFO_LEVELS}


# --- one step -----------------------------------------------------------------------------------
class StepOutput:
    """One control step of N swimmers: rewards, terminations and every quantity of the table, as arrays
    (``values``), as the single env's ``info`` (``info(i)``) or as Gymnasium's dict of arrays."""

    def __init__(
        self,
        batch: SwimmerBatch,
        quantities: StepQuantities,
        psi: np.ndarray,
        reward_kind: str,
        weight: float,
        layout: InfoLayout = INFO_LAYOUTS[DEFAULT_INFO_LEVEL],
    ) -> None:
        self.batch = batch
        self.layout = layout
        self.quantities = quantities
        self.psi = psi
        self.reward_forward = quantities.means[:, MEAN_COLUMN["mean_speed"]]
        positive = quantities.means[:, MEAN_COLUMN["power_in_positive"]]
        self.reward_energy = weight * positive
        efficient = reward_kind == "efficiency"
        self.reward = efficiency_reward(self.reward_forward, positive, weight) if efficient else self.reward_forward
        self.terminated = ~quantities.valid
        # every quantity of the table that is not a kernel column, by its source
        self._others = {q.name: self._source(q) for q in layout.others}
        self.task_info: dict[str, np.ndarray] = {}  # the task's own info keys (``swimmer_env.tasks``)

    def apply_task(self, task_reward: np.ndarray, efficient: bool, task_info: dict[str, np.ndarray]) -> None:
        """A task other than cruise: its term replaces the forward reward (the energy term is still taken
        off with ``efficiency``); ``reward_task`` and the task's keys join the info."""
        self.reward_task = np.array(task_reward, dtype=float)
        self.reward = self.reward_task - self.reward_energy if efficient else self.reward_task
        self.task_info = {"reward_task": self.reward_task, **{k: np.array(v) for k, v in task_info.items()}}

    def _source(self, q: StepQuantity) -> np.ndarray:
        if q.source == "end":
            return self.batch.time if q.name == "t" else self.batch.x
        if q.source == "applied":
            return self.psi
        if q.source == "flag":
            return self.quantities.hull_contact
        return getattr(self, q.name)  # reward terms

    def values(self, q: StepQuantity) -> np.ndarray:
        """The (N,) values of one quantity of the table (views: copy what you keep)."""
        if q.name in MEAN_COLUMN:
            return self.quantities.means[:, MEAN_COLUMN[q.name]]
        return self._others[q.name]

    def termination_reason(self, i: int) -> str:
        return status_name(self.quantities.status[i])

    def info(self, i: int) -> dict[str, Any]:
        """The documented ``info`` of swimmer i (Python scalars; the single env's hot path)."""
        means = self.quantities.means[i].tolist()
        info: dict[str, Any] = {name: means[column] for name, column in self.layout.means}
        for name, values in self._others.items():
            info[name] = values[i].item()
        for name, values in self.task_info.items():
            info[name] = values[i].item()
        if self.terminated[i]:
            info["termination_reason"] = self.termination_reason(i)
        return info

    def infos(self) -> list[dict[str, Any]]:
        """Every swimmer's ``info`` at once, equal to ``[info(i) for i in range(N)]``: each key's column
        converted to Python values in one call, then zipped per swimmer."""
        means = self.quantities.means
        keys = [name for name, _ in self.layout.means] + list(self.layout.other_names) + list(self.task_info)
        columns = [means[:, column].tolist() for _, column in self.layout.means]
        columns += [self._others[name].tolist() for name in self.layout.other_names]
        columns += [values.tolist() for values in self.task_info.values()]
        infos = [dict(zip(keys, row, strict=True)) for row in zip(*columns, strict=True)]
        for i in np.flatnonzero(self.terminated):
            infos[i]["termination_reason"] = self.termination_reason(i)
        return infos

    def info_arrays(self, stepped: np.ndarray) -> dict[str, Any]:
        """Gymnasium's dict of arrays with ``_key`` masks, as ``SyncVectorEnv`` builds it from the single
        envs' infos; the swimmers not ``stepped`` were reset this step and carry the reset info. The
        values are copies made in two array operations (the kernel's columns, then the others); the
        ``_key`` masks are one array per kind (every swimmer, the stepped ones) shared by the keys."""
        any_stepped = bool(stepped.any())
        all_stepped = any_stepped and bool(stepped.all())
        everyone = np.ones(len(stepped), dtype=bool)
        stepped_mask = everyone if all_stepped else stepped.copy()
        keys, kernel_names, columns, others = self.layout.array_parts[any_stepped]
        values = dict(zip(kernel_names, self.quantities.means[:, columns].T, strict=True))
        for name in others:
            values[name] = np.array(self._others[name])
        infos: dict[str, Any] = {}
        for name, mask_name, at_reset, resting in keys:
            # the reset swimmers carry their reset info
            infos[name] = values[name] if all_stepped else np.where(stepped, values[name], resting)
            infos[mask_name] = everyone if at_reset else stepped_mask
        if any_stepped:
            for name, values in self.task_info.items():
                infos[name] = values if all_stepped else np.where(stepped, values, 0.0)
                infos[f"_{name}"] = stepped_mask
        ended = self.terminated & stepped
        if ended.any():
            reasons = np.full(len(stepped), None, dtype=object)
            for i in np.flatnonzero(ended):
                reasons[i] = self.termination_reason(i)
            infos["termination_reason"], infos["_termination_reason"] = reasons, ended.copy()
        return infos


class SwimmerCore:
    """N swimmers with their rewards: what the single env (N = 1) and the vector envs step."""

    def __init__(
        self,
        num_swimmers: int,
        reward: str = "speed",
        energy_cost_weight: float | None = None,
        steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
        substeps: int | None = None,
        params: SwimmerParams | Sequence[SwimmerParams] | None = None,
        control_interval: float | None = None,
        design_ranges: dict[str, Any] | None = None,
        observe_design: bool = False,
        info_level: str = DEFAULT_INFO_LEVEL,
        task: str = DEFAULT_TASK,
        start: str = "rest",
        **param_overrides: Any,
    ) -> None:
        """``start``: the start state where reset options name none (``START_CHOICES``); ``control_interval``
        (for analyses, not the env) replaces 2 pi / omega_n / steps_per_period; ``design_ranges`` and
        ``observe_design``: ``swimmer_env.design``; ``info_level``: what the kernel
        integrates and ``info`` gives (``quantities.INFO_LEVELS``); ``task``: a key of
        ``swimmer_env.tasks.TASKS``."""
        info_level_index(info_level)  # a one-line error for an unknown level
        self.info_layout = INFO_LAYOUTS[info_level]
        param_list = resolve_param_list(params, param_overrides)
        if energy_cost_weight is None:
            energy_cost_weight = default_energy_cost_weight(param_list[0])
        check_reward_settings(reward, energy_cost_weight)
        if not isinstance(task, str):
            raise ValueError(f"task must be a task name (swimmer_env.tasks), got {task!r}")
        if start not in START_CHOICES:
            raise ValueError(f"start must be one of {START_CHOICES}, got {start!r}")
        self.start = start
        self.reward = reward
        self._efficient = reward == "efficiency"
        self.energy_cost_weight = float(energy_cost_weight)
        if control_interval is None:
            self.dt = shared_control_interval(param_list, steps_per_period)
        else:  # an analysis's own time step (swimmers may then differ in omega_n)
            shared_control_interval(param_list[:1], steps_per_period)  # validates steps_per_period
            self.dt = float(control_interval)
        self.steps_per_period = int(steps_per_period)
        self.batch = SwimmerBatch(
            param_list if len(param_list) > 1 else param_list[0],
            num_swimmers,
            self.dt,
            BASE_SUBSTEPS if substeps is None else substeps,
            self.info_layout.index,
            STIFFNESS_LIMIT if substeps is None else 0.0,  # given sub-steps are exact
        )
        self.params = self.batch.params  # one SwimmerParams per swimmer
        self.num_swimmers = self.batch.num_swimmers
        self.task = make_task(task, self.num_swimmers, param_list[0].model, reward, self.steps_per_period, self.dt)
        self._cruise = task == DEFAULT_TASK
        self._set_up_design(param_list, design_ranges, observe_design)

    def _set_up_design(self, param_list: list[SwimmerParams], ranges: dict | None, observe: bool) -> None:
        if not isinstance(observe, bool):
            raise ValueError(f"observe_design must be True or False, got {observe!r}")
        if ranges and len(param_list) > 1:
            raise ValueError("design_ranges randomise one base vehicle: pass one SwimmerParams (or keywords)")
        self.design = DesignSpace(param_list[0], ranges)
        if observe and not self.design.fields:
            raise ValueError("observe_design=True needs design_ranges (the randomised fields are what it observes)")
        self.observe_design = observe
        self.design_box = None
        if self.design.fields:  # the observation space covers every design of the ranges
            low, high = observation_bounds(params_table(self.design.grid()))
            self.design_box = (low.min(axis=0), high.max(axis=0))
            self.batch.set_params(np.arange(self.num_swimmers), [param_list[0]] * self.num_swimmers, self.design_box)
        self.design_observations = np.zeros((self.num_swimmers, len(self.design.fields)), dtype=np.float32)

    @property
    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) of one swimmer's observation: every design's range (``design_box``), then the
        observed design fields in [-1, 1]."""
        low, high = (
            self.design_box
            if self.design_box is not None
            else (self.batch.observation_low[0], self.batch.observation_high[0])
        )
        k = len(self.design.fields) if self.observe_design else 0
        task_low, task_high = self.task.observation_bounds()
        return (
            np.concatenate([low, -np.ones(k, np.float32), task_low]).astype(np.float32),
            np.concatenate([high, np.ones(k, np.float32), task_high]).astype(np.float32),
        )

    def reset(self, indices: np.ndarray | slice, rng, options: dict[str, Any] | None = None) -> None:
        start, noise, exact = parse_reset_options(options, self.start)
        idx = np.arange(self.num_swimmers)[indices]
        if self.design.fields or exact:
            self._draw_designs(idx, rng, exact)
        if start in MIXED_STARTS:  # one more draw first, only here: the other starts draw as they always did
            below_half = uniform_draws(rng, idx, 1)[:, 0] < 0.5
            for name, side in MIXED_STARTS[start]:
                self._reset_start(idx[below_half == side], rng, name, noise)
        else:
            self._reset_start(idx, rng, start, noise)
        self.task.reset(idx, rng)  # after the start: its draws come next

    def _reset_start(self, idx: np.ndarray, rng, start: str, noise: float) -> None:
        """One start that is not a mixture (rest, inflated or stroke) for the swimmers ``idx``."""
        if start == "stroke":
            self._stroke_start(idx, rng, noise)
        else:
            self.batch.reset(idx, rng, start=start, noise=noise)

    def _stroke_start(self, idx: np.ndarray, rng, noise: float) -> None:
        """The "stroke" start (STROKE_START): two draws (amplitude, duration) first, then the rest start's; the
        other swimmers of the batch are left as they are."""
        draws = uniform_draws(rng, idx, 2)
        (a_low, a_high), (p_low, p_high) = STROKE_START["amplitude"], STROKE_START["periods"]
        amplitude = a_low + (a_high - a_low) * draws[:, 0]
        steps = np.floor((p_low + (p_high - p_low) * draws[:, 1]) * self.steps_per_period).astype(np.int64)
        self.batch.reset(idx, rng, start="rest", noise=noise)
        omega = np.array([self.params[i].natural_frequency for i in idx])
        excitation = np.zeros((self.num_swimmers, 4))
        excitation[idx, 1], excitation[idx, 2] = amplitude * self.batch.psi_max[idx], omega
        for k in range(int(steps.max(initial=0))):
            skip = np.ones(self.num_swimmers, dtype=bool)
            skip[idx[steps > k]] = False
            self.batch.step_excitation(excitation, skip)
        self.batch.x[idx] = 0.0  # the sprint's distance counts from here
        self.batch.time[idx] = 0.0

    def _draw_designs(self, idx: np.ndarray, rng, exact: Any) -> None:
        """Each swimmer's vehicle: ``exact`` fields as given, the other randomised ones drawn from its
        generator (``rng[i]``, or one generator for all in index order)."""
        if exact and not self.design.fields:
            raise ValueError(
                "options['params'] needs design_ranges naming those fields (the observation space covers them)"
            )
        exact = self.design.check_exact(exact)
        vehicles = [self.design.draw(rng if isinstance(rng, np.random.Generator) else rng[i], exact) for i in idx]
        self.batch.set_params(idx, vehicles, self.design_box)
        if len(idx):
            self.design_observations[idx] = np.stack([self.design.observation(v) for v in vehicles])

    def reset_info(self, i: int) -> dict[str, Any]:
        """The ``info`` of a reset: the table's reset quantities and, with design ranges, the vehicle."""
        info = dict(self.info_layout.reset)
        if self.design.fields:
            info["design"] = self.design.values(self.params[i])
        return info

    def step(self, actions: Any, skip: np.ndarray | None = None) -> StepOutput:
        """Check and clip the (N, 1) actions, hold them over one control step; ``skip`` (bool, N) leaves
        those swimmers out of this step."""
        return self.step_clipped(check_actions(actions, (self.num_swimmers, 1))[:, 0], skip)

    def step_clipped(self, clipped: np.ndarray, skip: np.ndarray | None = None) -> StepOutput:
        """One control step with actions already checked and clipped, shape (N,)."""
        quantities = self.batch.step(clipped, skip)
        psi = clipped * self.batch.psi_max
        out = StepOutput(self.batch, quantities, psi, self.reward, self.energy_cost_weight, self.info_layout)
        return self._task_step(out, skip)

    def _task_step(self, out: StepOutput, skip: np.ndarray | None) -> StepOutput:
        """The task's reward and info for the step just taken, then its clock moves on."""
        x = self.batch.x
        if not self._cruise:
            out.apply_task(self.task.task_reward(out.reward_forward, x), self._efficient, {})
        self.task.advance(skip, x)
        if not self._cruise:
            out.task_info.update({k: np.array(v) for k, v in self.task.info(x).items()})
        return out

    def task_truncated(self) -> np.ndarray:
        """(N,) bool: the swimmers at their task's horizon (sprint, station)."""
        return self.task.truncated()

    def step_excitation(self, excitation: np.ndarray, skip: np.ndarray | None = None) -> StepOutput:
        """One control step under the continuous psi(t) of the (N, 4) ``excitation`` rows (offset,
        amplitude, frequency, phase in psi units); ``psi`` reports its value at the start of the step."""
        t = self.batch.time
        psi = excitation[:, 0] + excitation[:, 1] * np.cos(excitation[:, 2] * t + excitation[:, 3])
        quantities = self.batch.step_excitation(excitation, skip)
        out = StepOutput(self.batch, quantities, psi, self.reward, self.energy_cost_weight, self.info_layout)
        return self._task_step(out, skip)

    def step_single(self, action: float) -> tuple[float, bool, dict[str, Any]]:
        """N = 1, the single env's lean path: one control step under psi = action psi_max (action already
        checked and clipped) and its (reward, terminated, info), read from the kernel's one row as Python
        scalars; equal to ``step_clipped(...).info(0)`` (a test checks it). Tasks other than cruise take
        the general path."""
        if not self._cruise:
            out = self.step_clipped(np.array([action]))
            return float(out.reward[0]), bool(out.terminated[0]), out.info(0)
        batch = self.batch
        self.task.steps[0] += 1
        psi = action * float(batch.psi_max[0])
        quantities = batch.step_single(psi)
        row = quantities.means[0].tolist()
        forward, positive = row[M_SPEED], row[M_POWER_IN_POSITIVE]
        energy = self.energy_cost_weight * positive
        reward = efficiency_reward(forward, positive, self.energy_cost_weight) if self._efficient else forward
        scalars = {
            "t": float(batch.time[0]),
            "x": float(batch.x[0]),
            "psi": psi,
            "hull_contact": bool(quantities.hull_contact[0]),
            "reward_forward": forward,
            "reward_energy": energy,
        }
        info: dict[str, Any] = {name: row[column] for name, column in self.info_layout.means}
        for name in self.info_layout.other_names:
            info[name] = scalars[name]
        reason = quantities.termination_reason(0)
        if reason is not None:
            info["termination_reason"] = reason
        return reward, reason is not None, info

    def observation(self, i: int) -> np.ndarray:
        """Swimmer i's observation (float32 [u, b, bdot], then its observed design, then the task's)."""
        if self.observe_design or not self._cruise:
            return self.observations()[i]
        return self.batch.state[i, 1:4].astype(np.float32)

    def observations(self) -> np.ndarray:
        parts = [self.batch.observations()]
        if self.observe_design:
            parts.append(self.design_observations)
        if not self._cruise:
            parts.append(self.task.observe(self.batch.x))
        return np.concatenate(parts, axis=1) if len(parts) > 1 else parts[0]
