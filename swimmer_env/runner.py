"""The one batched runner: N swimmers driven by a gait at the control rate, over ``SwimmerCore``.

Every analysis (compare, pareto, sweep, optimize, reproduce, the reward-weight derivation, the
benchmarks) runs its swimmers through :func:`run_gait`, and measures them with
``swimmer_env.metrics.steady_metrics``. A gait is any object with

* ``actions(swimmers) -> (N,)`` psi / psi_max, held over the step (clipped to [-1, 1]); or, when its
  attribute ``continuous`` is true,
* ``excitation(swimmers) -> (N, 4)`` rows (offset, amplitude, frequency, phase) of a psi(t) in psi units
  that the kernel evaluates continuously (the paper's cosine, no hold).

``swimmers`` is a :class:`Swimmers`: what a gait may look at, at the start of the step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium.utils import seeding

from .batch import DEFAULT_RESET_NOISE, BatchSnapshot, is_valid, status_name
from .core import DEFAULT_STEPS_PER_PERIOD, StepOutput, SwimmerCore
from .params import SwimmerParams
from .quantities import DEFAULT_INFO_LEVEL, INFO_KEYS, INFO_QUANTITIES, info_quantities

INFO_BY_NAME = {q.name: q for q in INFO_QUANTITIES}


@dataclass
class Swimmers:
    """What a gait sees of N swimmers at the start of a control step (arrays of shape (N,))."""

    observations: np.ndarray  # (N, 3) float32 [u, b, bdot], as the env returns them
    b: np.ndarray  # minor semi-axis (float64 state, or the observation)
    bdot: np.ndarray
    time: np.ndarray  # time since the swimmer's reset
    b0: np.ndarray
    natural_frequency: np.ndarray
    psi_max: np.ndarray
    params: Sequence[SwimmerParams] | None = None  # each swimmer's vehicle (None: from observations alone)

    @classmethod
    def from_observations(
        cls, observations: np.ndarray, time: np.ndarray, b0: float, natural_frequency: float, psi_max: float = 1.0
    ) -> Swimmers:
        """From raw observations alone (SB3's ``predict``): b and bdot are the observed values."""
        obs = np.asarray(observations)
        n = len(obs)
        b, bdot = obs[:, 1].astype(np.float64), obs[:, 2].astype(np.float64)
        full = (np.full(n, b0, float), np.full(n, natural_frequency, float), np.full(n, psi_max, float))
        return cls(obs, b, bdot, np.asarray(time, float), *full)


def recorded_fields(info_level: str = DEFAULT_INFO_LEVEL) -> tuple[str, ...]:
    """What a whole run records at each step: the state at the end of the step, then every quantity of the
    info level."""
    return ("u", "b", "bdot", "on_hull", *(q.name for q in info_quantities(info_level)), "mean_speed", "elapsed")


BOOLEAN = ("on_hull", "hull_contact")
# what a whole run of a task other than cruise records besides: the reward, its task term, the task's keys
TASK_RECORDS = ("reward", "reward_task")  # and the task's own info keys (``Task.info``)
# what ``record="window"`` keeps: the fields swimmer_env.metrics reads (a sweep of 10,000 swimmers
# would otherwise hold every quantity of the table for every step of its window)
WINDOW_FIELDS = ("b", "x", "mean_speed", "power_in", "power_in_positive", "power_tow")


def steady_window(steps: int, period_steps: int) -> slice:
    """The steady window, one rule for every report: the last whole periods (of ``period_steps``
    steps) that fit in the second half of the run."""
    periods = (steps // 2) // period_steps
    if periods < 1:
        raise ValueError(f"a run of {steps} steps has no whole period of {period_steps} steps in its second half")
    return slice(steps - periods * period_steps, steps)


@dataclass
class Run:
    """What :func:`run_gait` recorded: ``records[name]`` of shape (recorded steps, N) for the steps from
    ``first_step`` on (the whole run, or only the steady window): the state u, b, bdot and the contact
    flag ``on_hull`` at the end of each step, and every quantity of the table of step quantities."""

    records: dict[str, np.ndarray]
    first_step: int
    steps: int
    period_steps: int
    dt: float
    params: list[SwimmerParams]
    start: BatchSnapshot  # the swimmers at the start
    status: np.ndarray  # (N,) final integrate.STATUS_*
    stopped_at: np.ndarray  # (N,) time at which the swimmer left the valid range (inf if it did not)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.records[name]
        except KeyError:
            raise KeyError(
                f"the run did not record {name!r}; it recorded {sorted(self.records)} (record='all' and "
                "info_level='audit' record every field)"
            ) from None

    @property
    def valid(self) -> np.ndarray:
        return is_valid(self.status)

    def termination_reason(self, swimmer: int = 0) -> str:
        return status_name(self.status[swimmer])

    def with_start(self, name: str, swimmer: int = 0) -> np.ndarray:
        """One swimmer's record of t, x, u or b with its start value first (time 0); a whole run only."""
        first = 0.0 if name == "t" else self.start.field(name)[swimmer]
        return np.concatenate([[first], self.records[name][:, swimmer]])

    @property
    def window(self) -> slice:
        """The steady window as a slice of the recorded rows."""
        window = steady_window(self.steps, self.period_steps)
        return slice(window.start - self.first_step, window.stop - self.first_step)


def _swimmers(core: SwimmerCore, natural_frequency: np.ndarray, b0: np.ndarray) -> Swimmers:
    batch = core.batch
    return Swimmers(
        core.observations(),  # [u, b, bdot], then the task's components (swimmer_env.tasks)
        batch.b,
        batch.bdot,
        batch.time,
        b0,
        natural_frequency,
        batch.psi_max,
        core.params,
    )


def _step(core: SwimmerCore, gait: Any, swimmers: Swimmers) -> StepOutput:
    if getattr(gait, "continuous", False):
        return core.step_excitation(np.asarray(gait.excitation(swimmers), dtype=np.float64))
    actions = np.asarray(gait.actions(swimmers), dtype=np.float64).reshape(core.num_swimmers)
    return core.step_clipped(np.clip(actions, -1.0, 1.0))


def _record(records: dict[str, np.ndarray], row: int, core: SwimmerCore, out: StepOutput) -> None:
    batch = core.batch
    sources = {"u": batch.u, "b": batch.b, "bdot": batch.bdot, "on_hull": batch.on_hull}
    for name, values in records.items():
        if name in sources:
            values[row] = sources[name]
        elif name in INFO_KEYS:
            values[row] = out.values(INFO_BY_NAME[name])
        elif name in TASK_RECORDS or name in out.task_info:
            values[row] = out.reward if name == "reward" else out.task_info[name]
        else:  # the kernel's bookkeeping columns (mean_speed, elapsed)
            values[row] = getattr(out.quantities, name)


def _seed_list(params, seeds, num_swimmers: int | None) -> list[int]:
    """One seed per swimmer; N from num_swimmers, the params list or the seeds."""
    n = num_swimmers or (len(params) if isinstance(params, (list, tuple)) else None)
    n = n or (1 if isinstance(seeds, (int, np.integer)) else len(seeds))
    seed_list = [int(seeds)] * n if isinstance(seeds, (int, np.integer)) else [int(s) for s in seeds]
    if len(seed_list) != n:
        raise ValueError(f"{len(seed_list)} seeds for {n} swimmers")
    return seed_list


def _started_core(
    params, seeds, num_swimmers, steps_per_period, control_interval, substeps, info_level, start, noise, task="cruise"
) -> SwimmerCore:
    """N swimmers, reset as the env would be with those seeds and start options."""
    seed_list = _seed_list(params, seeds, num_swimmers)
    core = SwimmerCore(
        len(seed_list),
        steps_per_period=steps_per_period,
        substeps=substeps,
        params=params,
        control_interval=control_interval,
        info_level=info_level,
        task=task,
    )
    core.reset(slice(None), [seeding.np_random(s)[0] for s in seed_list], {"start": start, "noise": noise})
    return core


def _empty_records(core: SwimmerCore, record: str, info_level: str, task: str, rows: int) -> dict[str, np.ndarray]:
    """The arrays a run fills: the window's fields, or every field of the level (and a task's records)."""
    names = recorded_fields(info_level) if record == "all" else WINDOW_FIELDS
    if record == "all" and task != "cruise":
        names = (*names, "reward", "reward_task", *core.task.info(core.batch.x))
    n = core.num_swimmers
    return {name: np.zeros((rows, n), dtype=bool if name in BOOLEAN else float) for name in names}


def run_gait(
    gait: Any,
    params: SwimmerParams | Sequence[SwimmerParams],
    seeds: int | Sequence[int],
    steps: int,
    *,
    num_swimmers: int | None = None,
    steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
    control_interval: float | None = None,
    period_steps: int | None = None,
    substeps: int | None = None,
    start: str = "rest",
    noise: float = DEFAULT_RESET_NOISE,
    initial_state: np.ndarray | None = None,
    record: str = "window",
    info_level: str | None = None,
    task: str = "cruise",
) -> Run:
    """Drive N swimmers with ``gait`` for ``steps`` control steps from the env's seeded start.

    N is ``num_swimmers``, or the length of ``params`` or of ``seeds`` (one seed for all, or one per
    swimmer: swimmer i starts as ``gymnasium.make(...).reset(seed=seeds[i], options={"start": start,
    "noise": noise})`` would). ``initial_state`` (N, 4) replaces that start exactly. The control interval
    is 2 pi / omega_n / steps_per_period unless ``control_interval`` is given; the steady window counts
    periods of ``period_steps`` steps (default ``steps_per_period``). ``record="window"`` keeps only the
    steady window's rows of WINDOW_FIELDS, ``"all"`` every step's row of every field of ``info_level``
    (``quantities.INFO_LEVELS``; by default ``"minimal"`` for the window, what the metrics read, and
    ``"forces"`` for a whole run; ``"audit"`` adds the energy audit). ``task`` (``swimmer_env.tasks``): the
    gait sees the task's observation components after [u, b, bdot] and a whole run also records the
    reward, its task term and the task's keys (TASK_RECORDS); the swimmers start as the env's reset draws
    them (a command profile, a target)."""
    info_level = info_level or ("minimal" if record == "window" else DEFAULT_INFO_LEVEL)
    core = _started_core(
        params, seeds, num_swimmers, steps_per_period, control_interval, substeps, info_level, start, noise, task
    )
    n = core.num_swimmers
    if initial_state is not None:
        core.batch.set_state(initial_state)
    period_steps = period_steps or steps_per_period
    first = 0 if record == "all" else steady_window(steps, period_steps).start
    records = _empty_records(core, record, info_level, task, steps - first)
    start = core.batch.snapshot()
    stopped_at = np.full(n, math.inf)
    natural_frequency = np.array([p.natural_frequency for p in core.params])
    b0 = core.batch.b0
    for k in range(steps):
        was_valid = core.batch.valid
        out = _step(core, gait, _swimmers(core, natural_frequency, b0))
        newly = was_valid & out.terminated
        stopped_at[newly] = core.batch.time[newly]
        if k >= first:
            _record(records, k - first, core, out)
    status = core.batch.status.copy()
    return Run(records, first, steps, period_steps, core.dt, list(core.params), start, status, stopped_at)
