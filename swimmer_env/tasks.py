"""The task registry: what a swimmer is asked to do, each task one entry here.

A task adds observation components after [u, b, bdot] (and the observed design), turns the step's
quantities into its reward, draws what it needs at reset from the swimmer's own generator, and may end an
episode at its own horizon (truncation). Everything is batched over N swimmers and knows nothing of
Gymnasium, so the single env, both vector envs, the batched runner and the model-predictive baseline run
every task with the same code.

* ``cruise`` (default): swim fast (``reward="speed"``) or fast at a low energy cost (``"efficiency"``).
  Solved by open-loop periodic gaits.
* ``track``: follow a commanded speed u_cmd(t), piecewise constant, observed as an extra component.
* ``sprint``: the largest distance in a short horizon (2 natural periods), from rest or from the paper's
  inflated start (``options={"start": "inflated"}``).
* ``station``: reach a mark drawn at reset and hold it against a current the vehicle does not observe
  (observed: its position error against the mark). ``stop`` (stop at a mark in still water) is retired:
  nothing comes to rest without a brake.

Speeds and distances are scaled by the physics model's ``cosine_speed`` (the steady speed of the resonant
cosine at full amplitude, ``swimmer_env.models``), so every drawn command is one the vehicle can reach.
A new task is one ``Task`` subclass and its ``TASKS`` entry.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from .batch import uniform_draws
from .models import DEFAULT_STEPS_PER_PERIOD, get_model
from .suggest import did_you_mean

DEFAULT_TASK = "cruise"


@dataclass(frozen=True)
class TaskTarget:
    """A target ``evaluate.py tasks`` judges a learned policy by (on its worst seed): its score over the score
    of the policy named ``reference`` (``kind="ratio"``; ``"best_known"``: the references' best known), or its
    score detail named ``reference`` (``kind="detail"``, the worst of its runs' values), at least (``above``) or
    at most ``threshold``."""

    key: str  # the claim id's suffix
    statement: str
    reference: str
    threshold: float
    above: bool
    kind: str = "ratio"
    note_above_one: str = ""  # said where the ratio exceeds 1


@dataclass(frozen=True)
class TaskPlot:
    """The run ``evaluate.py tasks`` plots for the task: the recorded ``quantity`` against time, with the
    recorded ``reference`` (a command) dashed and a ``band`` of +-band about 0 where the task has one."""

    quantity: str
    ylabel: str
    caption: str
    reference: str | None = None
    band: float | None = None
    ylim: tuple[float, float] | None = None


class Task:
    """One task over N swimmers: its per-swimmer state, extra observations, reward and horizon."""

    name: ClassVar[str]
    label: ClassVar[str]  # for tables and plots, never a key
    description: ClassVar[str]
    observation_doc: ClassVar[str]  # the extra observation components, in Gymnasium's words
    reward_doc: ClassVar[str]
    episode_end_doc: ClassVar[str]
    observation_names: ClassVar[tuple[str, ...]] = ()
    rewards: ClassVar[tuple[str, ...]] = ("speed",)  # the ``reward=`` values it accepts
    horizon_periods: ClassVar[float | None] = None  # its own truncation, in natural periods
    # how an episode is scored (evaluation/tasks): the name of the score, its direction, the look-ahead of the
    # model-predictive baseline (control steps) and the baselines (agents.task_policies.BASELINES) it has, the
    # first of them the trivial reference of the normalised score (0: it, 1: the bound)
    score_name: ClassVar[str] = "distance (L)"
    higher_is_better: ClassVar[bool] = True
    planning_horizon: ClassVar[int] = 16
    baselines: ClassVar[tuple[str, ...]] = ()
    score_detail_names: ClassVar[tuple[str, ...]] = ()  # the keys of score_details
    # each one's words where two runs are compared ({a} the one's value, {b} the other's), as the pages print them
    score_detail_words: ClassVar[dict[str, str]] = {}
    previews: ClassVar[bool] = False  # an episode holds something to know in advance (the hindsight bound's)
    starts: ClassVar[tuple[str, ...]] = ("rest",)  # the starts it is measured from, the first its ids' default
    # the task's revision: raised with every change to its dynamics, reward or score, so that a benchmark
    # reference measured under another revision is refused (swimmer_env.benchmark); its env ids' Version History
    # says what each revision changed
    revision: ClassVar[int] = 1
    targets: ClassVar[tuple[TaskTarget, ...]] = ()  # besides every task's: MPPI's score, 1/20 of its compute
    plot: ClassVar[TaskPlot | None] = None
    page_note: ClassVar[str] = ""  # what docs/tasks.md says of it below the tables
    # the hindsight bound's search (MPPI with preview: samples, look-ahead in planning horizons) and the larger
    # search it is checked against on the first episodes (evaluation/tasks)
    bound_search: ClassVar[dict[str, int]] = {"samples": 256, "horizon_factor": 2}
    bound_check: ClassVar[dict[str, int]] = {"samples": 512, "horizon_factor": 3}

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        self.num_swimmers = num_swimmers
        self.cosine_speed = get_model(model).cosine_speed
        if self.cosine_speed is None and self.name != DEFAULT_TASK:
            raise ValueError(f"task {self.name!r} needs the physics model's cosine_speed; model {model!r} has none")
        self.steps_per_period = steps_per_period
        self.dt = dt
        self.steps = np.zeros(num_swimmers, dtype=np.int64)  # control steps since the reset
        self.horizon = None if self.horizon_periods is None else round(self.horizon_periods * steps_per_period)

    # --- reset and step ---------------------------------------------------------------------------
    def reset(self, idx: np.ndarray, rng: Any) -> None:
        self.steps[idx] = 0

    def observe(self, x: np.ndarray) -> np.ndarray:
        """(N, k) float32 extra observations at positions ``x``."""
        return np.zeros((self.num_swimmers, 0), dtype=np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        k = len(self.observation_names)
        return np.zeros(k, np.float32), np.zeros(k, np.float32)

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The task's term of the reward for the step just taken (before ``advance``)."""
        return mean_speed

    def advance(self, skip: np.ndarray | None, x: np.ndarray | None = None) -> None:
        """The clock of every swimmer not skipped this step moves on (``x``: the positions after the step)."""
        if skip is None:
            self.steps += 1
        else:
            self.steps[~skip] += 1

    def truncated(self) -> np.ndarray:
        """(N,) bool: the swimmers at the task's horizon."""
        if self.horizon is None:
            return np.zeros(self.num_swimmers, dtype=bool)
        return self.steps >= self.horizon

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """The task's info keys, (N,) arrays (after the step)."""
        return {}

    # --- scoring ------------------------------------------------------------------------------------
    @classmethod
    def score(cls, records: dict[str, np.ndarray]) -> np.ndarray:
        """(episodes,) the score of each episode from a run's records (rows: steps; ``record="all"``)."""
        return records["x"][-1]

    @classmethod
    def score_details(cls, records: dict[str, np.ndarray]) -> dict[str, float]:
        """Further measures of the episodes (means over them), beside the score."""
        return {}

    # --- planning -----------------------------------------------------------------------------------
    def planning_reward(self, reward: np.ndarray, info: dict[str, np.ndarray]) -> np.ndarray:
        """What a model-predictive planner maximises over its horizon: the reward, unless the task's reward
        is flat far from its goal (then a dense version of the same aim)."""
        return reward

    def terminal_reward(self, info: dict[str, np.ndarray]) -> np.ndarray | float:
        """What a planner adds at the end of its horizon for what lies beyond it (0: nothing)."""
        return 0.0

    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray, preview: bool = False) -> None:
        """Give swimmers ``dst`` the task state of ``other``'s swimmers ``src`` as a planner knows it: what the
        vehicle observes, or with ``preview`` everything to come as well (the bound's hindsight)."""
        self.steps[dst] = other.steps[src]


class CruiseTask(Task):
    name = "cruise"
    label = "cruise"
    description = "swim fast, or fast at a low energy cost (open-loop gaits solve it)"
    observation_doc = "none beyond [u, b, bdot]"
    reward_doc = "the mean forward speed over the step; `efficiency`: minus the energy term"
    episode_end_doc = "the registration's time limit (32 periods for v0, 64 for v1)"
    rewards = ("speed", "efficiency")


class TrackTask(Task):
    """u_cmd(t) piecewise constant: levels uniform in LEVELS x cosine_speed, each held for a number of
    natural periods uniform in SEGMENT_PERIODS, drawn at reset (levels first, then durations)."""

    name = "track"
    label = "speed tracking"
    description = "follow a commanded speed, piecewise constant, drawn at reset"
    observation_names = ("u_cmd",)
    observation_doc = "u_cmd, the commanded speed now (L omega_n)"
    reward_doc = "minus the absolute error of the step's mean speed, -abs(u_step - u_cmd); `efficiency`: minus the energy term too"
    episode_end_doc = "the registration's time limit; the command changes every 4 to 12 natural periods"
    rewards = ("speed", "efficiency")
    score_name = "tracking error (L omega_n)"
    higher_is_better = False
    planning_horizon = 16  # a period
    baselines = ("fixed_cosine", "pi_cosine", "pi_bang_bang")
    previews = True  # the command profile
    targets = (TaskTarget("vs_pi", "learned tracking error / the PI cosine's", "pi_cosine", 0.7, above=False),)
    plot = TaskPlot("u", "speed u (L omega_n)", "a tracked speed profile", reference="u_cmd")
    LEVELS = (0.2, 0.8)  # of the model's cosine speed
    SEGMENT_PERIODS = (4.0, 12.0)
    # a segment's first periods, where the error is the answer to a switch (the start's acceleration included);
    # after them the error is holding a speed (the shortest segment keeps 2 periods of it)
    SWITCH_PERIODS = 2.0
    score_detail_names = ("error_after_switch", "error_holding")
    score_detail_words: ClassVar[dict[str, str]] = {
        "error_after_switch": f"speed error in a segment's first {SWITCH_PERIODS:g} periods (answering a switch) "
        "{a:.3f} against {b:.3f}",
        "error_holding": "after them (holding the speed) {a:.3f} against {b:.3f}",
    }
    MAX_SEGMENTS = 32  # enough for 128 periods at the shortest segments

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        super().__init__(num_swimmers, model, steps_per_period, dt)
        self.levels = np.zeros((num_swimmers, self.MAX_SEGMENTS))
        self.switch_steps = np.zeros((num_swimmers, self.MAX_SEGMENTS), dtype=np.int64)  # segment ends
        self.command = np.zeros(num_swimmers)  # u_cmd over the next step
        self._rows = np.arange(num_swimmers)

    def reset(self, idx: np.ndarray, rng: Any) -> None:
        super().reset(idx, rng)
        draws = uniform_draws(rng, idx, 2 * self.MAX_SEGMENTS)
        low, high = (f * self.cosine_speed for f in self.LEVELS)
        self.levels[idx] = low + (high - low) * draws[:, : self.MAX_SEGMENTS]
        a, b = self.SEGMENT_PERIODS
        lengths = np.round((a + (b - a) * draws[:, self.MAX_SEGMENTS :]) * self.steps_per_period).astype(np.int64)
        self.switch_steps[idx] = np.cumsum(lengths, axis=1)
        self._update(idx)

    def _update(self, idx: np.ndarray) -> None:
        segment = (self.switch_steps[idx] <= self.steps[idx, None]).sum(axis=1)
        self.command[idx] = self.levels[idx, np.minimum(segment, self.MAX_SEGMENTS - 1)]

    def observe(self, x: np.ndarray) -> np.ndarray:
        return self.command[:, None].astype(np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        low, high = (f * self.cosine_speed for f in self.LEVELS)
        return np.array([low], np.float32), np.array([high], np.float32)

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        return -np.abs(mean_speed - self.command)

    def advance(self, skip: np.ndarray | None, x: np.ndarray | None = None) -> None:
        super().advance(skip, x)
        self._update(self._rows)

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        return {"u_cmd": self.command}

    @classmethod
    def score(cls, records: dict[str, np.ndarray]) -> np.ndarray:
        """The tracking error: the mean of |u_step - u_cmd| over the episode."""
        return -records["reward_task"].mean(axis=0)

    @classmethod
    def score_details(cls, records: dict[str, np.ndarray]) -> dict[str, float]:
        """The tracking error split by a segment's clock, each the mean of |u_step - u_cmd| over those steps of
        every episode: in a segment's first SWITCH_PERIODS (answering a switch) and after them (holding)."""
        error = -records["reward_task"]
        command = np.concatenate([records["u_cmd"][:1], records["u_cmd"][:-1]])  # the info's u_cmd is the next step's
        steps = np.arange(len(command))[:, None]
        switched = np.vstack([np.ones_like(command[:1], bool), command[1:] != command[:-1]])
        since = steps - np.maximum.accumulate(np.where(switched, steps, 0), axis=0)
        answering = since < round(cls.SWITCH_PERIODS * DEFAULT_STEPS_PER_PERIOD)
        return {"error_after_switch": float(error[answering].mean()), "error_holding": float(error[~answering].mean())}

    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray, preview: bool = False) -> None:
        """The planner knows the command now, not when it will change: it plans for it held; with
        ``preview`` it knows the whole profile."""
        super().copy_from(other, src, dst, preview)
        self.command[dst] = other.command[src]
        if preview:
            self.levels[dst], self.switch_steps[dst] = other.levels[src], other.switch_steps[src]
        else:
            self.levels[dst] = other.command[src, None]


class SprintTask(Task):
    name = "sprint"
    label = "sprint"
    description = "the largest distance in 2 natural periods from a mid-stroke state drawn at reset"
    observation_names = ("time_left",)
    observation_doc = "time_left, the fraction of the horizon still to go (1 at the reset, 0 at its end)"
    reward_doc = "the mean forward speed over the step (the return is the distance over dt)"
    episode_end_doc = "truncated after 2 natural periods (32 steps at 16 per period)"
    horizon_periods = 2.0
    planning_horizon = 32  # the whole sprint
    baselines = ("fixed_cosine", "escape", "cosine", "open_loop_bound")
    # revision 2: its ids start mid-stroke ("stroke", drawn at reset; swimmer_env.core.STROKE_START), so that
    # each episode is its own problem; from rest (revision 1's only start) all 16 evaluation episodes had one answer
    starts = ("stroke", "rest")
    revision = 2
    targets = (TaskTarget("vs_best", "learned distance / the best known", "best_known", 0.98, above=True),)
    plot = TaskPlot("x", "distance x (L)", "a sprint from a mid-stroke start")

    def observe(self, x: np.ndarray) -> np.ndarray:
        return (1.0 - self.steps / self.horizon)[:, None].astype(np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros(1, np.float32), np.ones(1, np.float32)


class StationTask(Task):
    """Reach a mark drawn at reset and hold it against a current the vehicle does not observe.

    The current flows against the heading at U_c(t) = mean + sum_k a_k sin(w_k t + phi_k): its mean uniform in
    CURRENT_MEAN x cosine_speed, three sinusoids of amplitude CURRENT_RIPPLE x cosine_speed each, periods
    CURRENT_PERIODS natural periods, phases uniform; so U_c stays in [0.14, 0.46] x cosine_speed, which the
    cosine at omega_n beats (it swims 1.0). The body is neutrally buoyant, so in the water's frame its
    equations are those of still water (docs/env.md): the kernel integrates x in the water, and the ground
    position is x_ground = x - D(t), D(t) = int_0^t U_c, exact for the sinusoids. The mark is uniform in
    MARK (L) ahead of the start. Drawn at reset in the order mark, mean, three phases."""

    name = "station"
    label = "station keeping in a current"
    description = "reach a mark drawn at reset and hold it against an unobserved current"
    observation_names = ("position_error", "error_rate", "error_mean")
    observation_doc = (
        "position_error = x_ground - mark (L), the vehicle's position against the mark, not the current; from its "
        "history, what a PID law uses: error_rate, its change over the last control step / dt (0 at the reset), "
        "and error_mean, its exponential moving average over MEMORY_PERIODS natural periods; the committed agents "
        "act on these alone (memory, the last observations side by side or an LSTM, measured against them: "
        "docs/tasks.md, What the station policy needs to see)"
    )
    reward_doc = (
        "dm_control's tolerance: 1 while |position_error| <= BAND (L), decaying outside it as its reciprocal "
        "sigmoid, to 0.1 at MARGIN beyond and as 1 / distance further out (a Gaussian's tail left a vehicle a few "
        "L away without a gradient to learn from); passing through the mark scores little"
    )
    episode_end_doc = "truncated after 32 natural periods (512 steps at 16 per period)"
    horizon_periods = 32.0
    score_name = "mean position error (L)"
    higher_is_better = False
    # revision 2: the score counts every step (revision 1 counted from the first step inside the band, so a
    # policy that arrived late was scored on what was left)
    revision = 2
    planning_horizon = 32  # two periods: enough to see the coast to the mark
    baselines = ("fixed_cosine", "station_pi")
    previews = True  # the current
    targets = (
        TaskTarget("vs_pi", "learned mean position error / the PID cosine's", "station_pi", 0.5, above=False),
        TaskTarget("success", "learned success rate (worst seed)", "success_rate", 0.9, above=True, kind="detail"),
    )
    score_detail_names = ("success_rate", "arrival_periods")
    score_detail_words: ClassVar[dict[str, str]] = {
        "success_rate": "success {a:.2f} against {b:.2f}",
        "arrival_periods": "arrival after {a:.1f} periods against {b:.1f}",
    }
    MARK = (0.0, 3.0)  # L ahead of the start
    CURRENT_MEAN = (0.2, 0.4)  # of the model's cosine speed
    CURRENT_RIPPLE = 0.02  # of the cosine speed, per sinusoid
    # natural periods of the three sinusoids: the fastest 2.2 x the vehicle's speed response across the currents'
    # range (7.3 periods under v0, 7.2 under v1, for 1 - 1/e of the step in the cosine's amplitude between the
    # weakest and the strongest current; benchmarks/station_band.py), which no controller outpaces. At 8, 13
    # and 21 periods and a ripple of 0.05 the hindsight bound (MPPI with preview, 256 samples, 64 steps, no
    # terminal cost) held the band over the last 8 periods in 1 of the first 6 evaluation episodes under v0
    # and 4 of 6 under v1; at 0.02 and these periods in 6 of 6 and 5 of 6
    CURRENT_PERIODS = (16.0, 27.0, 44.0)
    # the band, +-BAND L, holds the position ripple (peak to peak) of the cosine holding the strongest current,
    # 0.091 L under v0 and 0.057 L under v1, with its own size to spare on either side (2 BAND >= 3 x ripple;
    # benchmarks/station_band.py), so a held station scores 1 at every step
    BAND = 0.25
    MARGIN = 1.0
    VALUE_AT_MARGIN = 0.1
    SUCCESS_PERIODS = 8.0  # success: inside the band at every step of the episode's last 8 periods
    DISTANCE_BOUND = 1.0e4  # |position_error| stays below the strongest current times the horizon: a finite box
    RATE_BOUND = 1.0e3  # |error_rate| <= the model's max_speed (467 at the defaults) plus the current
    MEMORY_PERIODS = 4.0  # error_mean's time constant
    TERMINAL_PERIODS = 2.0  # the drift a planner's terminal cost looks ahead to
    # at 256 samples and 64 steps the check (512, 96) improved the first 2 episodes by 36-37 % and learned
    # policies beat the bound on 6 (v0) and 36 (v1) of their episodes
    bound_search: ClassVar[dict[str, int]] = {"samples": 512, "horizon_factor": 3}
    bound_check: ClassVar[dict[str, int]] = {"samples": 1024, "horizon_factor": 4}
    plot = TaskPlot("position_error", "position error (L)", "station keeping against a current", band=BAND,
                    ylim=(-4.0, 2.0))  # fmt: skip
    page_note = (
        "Station keeping replaced the stop at a mark: in still water the vehicle has no brake but drag, and "
        "quadratic drag slows a coast only as 1 / t, so no policy could come to rest there. Against a current the "
        "current is the brake. The vehicle observes its position error against the mark, not the current; the "
        f"band is +-{BAND:g} L (it holds the position ripple of the cosine holding the strongest current with the "
        "ripple's own size to spare on either side), success means inside it at every step of the last "
        f"{SUCCESS_PERIODS:g} periods. The current changes no faster than the vehicle's speed can follow (its "
        f"fastest sinusoid's period is {CURRENT_PERIODS[0]:g} natural periods; benchmarks/station_band.py)."
    )

    def __init__(self, num_swimmers: int, model: str, steps_per_period: int, dt: float) -> None:
        super().__init__(num_swimmers, model, steps_per_period, dt)
        self.mark = np.zeros(num_swimmers)
        self.mean = np.zeros(num_swimmers)
        self.phases = np.zeros((num_swimmers, len(self.CURRENT_PERIODS)))
        period = steps_per_period * dt  # a natural period, in time units
        self.omegas = 2 * np.pi / (period * np.asarray(self.CURRENT_PERIODS))
        self.amplitude = np.full(num_swimmers, self.CURRENT_RIPPLE * self.cosine_speed)

        self.offset = np.zeros(num_swimmers)  # a displacement already taken (a planner's copy of a vehicle)
        self.error_rate = np.zeros(num_swimmers)  # the history the observation carries (after the last step)
        self.error_mean = np.zeros(num_swimmers)
        self.last_error = np.zeros(num_swimmers)
        self.smoothing = min(1.0, dt / (self.MEMORY_PERIODS * period))

    def reset(self, idx: np.ndarray, rng: Any) -> None:
        super().reset(idx, rng)
        draws = uniform_draws(rng, idx, 2 + len(self.CURRENT_PERIODS))
        self.mark[idx] = self.MARK[0] + (self.MARK[1] - self.MARK[0]) * draws[:, 0]
        low, high = (f * self.cosine_speed for f in self.CURRENT_MEAN)
        self.mean[idx] = low + (high - low) * draws[:, 1]
        self.phases[idx] = 2 * np.pi * draws[:, 2:]
        self.amplitude[idx], self.offset[idx] = self.CURRENT_RIPPLE * self.cosine_speed, 0.0
        self.error_rate[idx], self.error_mean[idx], self.last_error[idx] = 0.0, -self.mark[idx], -self.mark[idx]

    def _time(self) -> np.ndarray:
        return self.steps * self.dt

    def current(self, t: np.ndarray | None = None) -> np.ndarray:
        """(N,) U_c at time t (default: now), L omega_n against the heading."""
        t = self._time() if t is None else t
        waves = np.sin(self.omegas * np.asarray(t)[:, None] + self.phases)
        return self.mean + self.amplitude * waves.sum(axis=1)

    def displacement(self, t: np.ndarray | None = None) -> np.ndarray:
        """(N,) D(t) = int_0^t U_c: how far the water has carried the vehicle back."""
        t = np.asarray(self._time() if t is None else t)[:, None]
        waves = (np.cos(self.phases) - np.cos(self.omegas * t + self.phases)) / self.omegas
        return self.offset + self.mean * t[:, 0] + self.amplitude * waves.sum(axis=1)

    def position_error(self, x: np.ndarray) -> np.ndarray:
        return x - self.displacement() - self.mark

    def observe(self, x: np.ndarray) -> np.ndarray:
        return np.column_stack([self.position_error(x), self.error_rate, self.error_mean]).astype(np.float32)

    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        bound = np.array([self.DISTANCE_BOUND, self.RATE_BOUND, self.DISTANCE_BOUND], np.float32)
        return -bound, bound

    def advance(self, skip: np.ndarray | None, x: np.ndarray | None = None) -> None:
        """The clock moves on, then the error's history takes the step's end (the swimmers not skipped)."""
        super().advance(skip, x)
        if x is None:
            return
        moved = np.ones(self.num_swimmers, dtype=bool) if skip is None else ~skip
        error = self.position_error(x)
        self.error_rate[moved] = (error[moved] - self.last_error[moved]) / self.dt
        self.error_mean[moved] += self.smoothing * (error[moved] - self.error_mean[moved])
        self.last_error[moved] = error[moved]

    def task_reward(self, mean_speed: np.ndarray, x: np.ndarray) -> np.ndarray:
        """After the step: the clock is still at its start, so the error is taken at the step's end."""
        t_end = (self.steps + 1) * self.dt
        error = x - self.displacement(t_end) - self.mark
        outside = np.maximum(np.abs(error) - self.BAND, 0.0) / self.MARGIN
        return 1.0 / (outside * (1.0 / self.VALUE_AT_MARGIN - 1.0) + 1.0)  # dm_control's "reciprocal" sigmoid

    def info(self, x: np.ndarray) -> dict[str, np.ndarray]:
        return {"position_error": self.position_error(x), "current": self.current()}

    @classmethod
    def _arrival(cls, error: np.ndarray) -> np.ndarray:
        """(episodes,) the first step inside the band (the number of steps where none is)."""
        inside = np.abs(error) <= cls.BAND
        return np.where(inside.any(axis=0), inside.argmax(axis=0), len(error))

    @classmethod
    def score(cls, records: dict[str, np.ndarray]) -> np.ndarray:
        """The mean |position_error| over every step of the episode: a slow arrival costs what it costs."""
        return np.abs(records["position_error"]).mean(axis=0)

    @classmethod
    def score_details(cls, records: dict[str, np.ndarray]) -> dict[str, float]:
        """The success rate (inside the band at every step of the last SUCCESS_PERIODS) and the mean time to
        arrive (natural periods; the episode's length where it never does)."""
        error = records["position_error"]
        last = round(cls.SUCCESS_PERIODS * DEFAULT_STEPS_PER_PERIOD)
        success = (np.abs(error[-last:]) <= cls.BAND).all(axis=0)
        arrival = cls._arrival(error) / DEFAULT_STEPS_PER_PERIOD
        return {"success_rate": float(success.mean()), "arrival_periods": float(arrival.mean())}

    def planning_reward(self, reward: np.ndarray, info: dict[str, np.ndarray]) -> np.ndarray:
        """Minus the distance to the mark: the tolerance reward is flat beyond a few margins."""
        return -np.abs(info["position_error"])

    def terminal_reward(self, info: dict[str, np.ndarray]) -> np.ndarray:
        """The planning reward of the next TERMINAL_PERIODS were the vehicle to go on drifting as it does over
        its last step: K steps of -|e + k dt r|, k = 1..K, taken as K |e + (K + 1) dt r / 2| (r: error_rate).
        Without it a horizon shorter than the vehicle's response (about 4 periods) cannot see the overshoot
        a fast approach ends in."""
        steps = round(self.TERMINAL_PERIODS * self.steps_per_period)
        drift = info["position_error"] + 0.5 * (steps + 1) * self.dt * self.error_rate
        return -steps * np.abs(drift)

    def copy_from(self, other: Task, src: np.ndarray, dst: np.ndarray, preview: bool = False) -> None:
        """The planner knows the mark, the model and the vehicle's state, not the current: it estimates the
        current as its mean over the last control step (the model's displacement through the water minus the
        ground's, i.e. D(t) - D(t - dt) over dt; 0 at the reset) and holds that estimate over its horizon.
        With ``preview`` it knows the current, past and to come."""
        super().copy_from(other, src, dst, preview)
        self.mark[dst] = other.mark[src]
        self.error_rate[dst], self.error_mean[dst] = other.error_rate[src], other.error_mean[src]
        self.last_error[dst] = other.last_error[src]
        if preview:
            self.mean[dst], self.amplitude[dst], self.phases[dst] = (
                other.mean[src],
                other.amplitude[src],
                other.phases[src],
            )
            self.offset[dst] = other.offset[src]
        else:
            now = other._time()
            taken, before = other.displacement(), other.displacement(np.maximum(now - other.dt, 0.0))
            estimate = np.where(now > 0.0, (taken - before) / other.dt, 0.0)[src]
            self.mean[dst], self.amplitude[dst], self.phases[dst] = estimate, 0.0, 0.0
            self.offset[dst] = taken[src] - estimate * now[src]  # D continues from where it is at the estimate


RETIRED_TASKS = {
    "stop": "stop was retired: with no brake and quadratic drag nothing comes to rest in still water; use "
    "task='station' (a mark held against a current)"
}


TASKS: dict[str, type[Task]] = {t.name: t for t in (CruiseTask, TrackTask, SprintTask, StationTask)}


def task_env_id(task: str, env_id: str) -> str:
    """The env id of a task on a model's id: SizeChangingSwimmer-v1 -> SizeChangingSwimmerTrack-v1."""
    name, version = env_id.rsplit("-", 1)
    return f"{name}{task.capitalize()}-{version}"


def task_steps(task: str, model_steps: int) -> int:
    """An episode's control steps: the task's horizon (at 16 steps per period), else the model's episode."""
    horizon = TASKS[task].horizon_periods
    return model_steps if horizon is None else round(horizon * DEFAULT_STEPS_PER_PERIOD)


def task_names() -> tuple[str, ...]:
    return tuple(TASKS)


def get_task(name: str) -> type[Task]:
    if name in RETIRED_TASKS:
        raise ValueError(RETIRED_TASKS[name])
    if name not in TASKS:
        raise ValueError(f"task must be one of {task_names()}, got {name!r};{did_you_mean(name, TASKS)}".rstrip(";"))
    return TASKS[name]


def make_task(
    name: str, num_swimmers: int, model: str, reward: str, steps_per_period: int = DEFAULT_STEPS_PER_PERIOD, dt=1.0
) -> Task:
    """The task ``name`` over N swimmers, with a one-line error for a reward it does not define."""
    cls = get_task(name)
    if reward not in cls.rewards:
        raise ValueError(f"task {name!r} takes reward in {cls.rewards}, got {reward!r}")
    return cls(num_swimmers, model, steps_per_period, dt)
