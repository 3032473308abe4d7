"""SizeChangingSwimmer-v0 and -v1: the Gymnasium environment, a thin shell over ``swimmer_env.core`` (N = 1)."""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .core import (
    DEFAULT_ENERGY_COST_WEIGHT,
    DEFAULT_MAX_EPISODE_STEPS,
    DEFAULT_STEPS_PER_PERIOD,
    DEFAULT_SUBSTEPS,
    REWARDS,
    SwimmerCore,
    check_actions,
    check_keywords,
)
from .params import SwimmerParams
from .quantities import DEFAULT_INFO_LEVEL
from .tasks import DEFAULT_TASK

__all__ = [
    "DEFAULT_ENERGY_COST_WEIGHT",
    "DEFAULT_MAX_EPISODE_STEPS",
    "DEFAULT_STEPS_PER_PERIOD",
    "DEFAULT_SUBSTEPS",
    "REWARDS",
    "SizeChangingSwimmerEnv",
]


class SizeChangingSwimmerEnv(gym.Env[np.ndarray, np.ndarray]):
    r"""
    ## Description

    A soft, size-changing, jet-propelled swimmer (think squid or octopus): an elastic ellipsoidal shell of
    fixed major semi-axis L and variable minor semi-axis B, filled with water. Shrinking jets water out of
    a nozzle of area A_e and pushes the body forward (jet thrust plus the force of its shrinking added
    mass); growing refills it through an opening at the centre of mass, without thrust. The model is the
    analytic two-degree-of-freedom model of Weymouth & Giorgio-Serchi, "Analytic modeling of a
    size-changing swimmer": translation speed u and minor semi-axis b, coupled through the jet thrust and
    the added-mass variation, with the deformation driven by an excitation force psi (the action).
    A rigid hull at the resting size b0 (on by default) stops deflation, as in the experimental vehicle.
    `model="consistent"` adds the three terms the printed equations leave out (the jet's back-pressure
    and the added-mass suction on the wall, the momentum given to refill water), so that every joule is
    accounted for; `info` carries the energy audit (loss channels, E, hull losses, residual) either way.

    All quantities are nondimensional: lengths in L, masses in rho L^3, time in 1/omega_n (the natural
    frequency of the deformation mode in water, 1 by default, so a natural period is 2 pi). For the
    paper's vehicle (L = 0.18 m) one time unit is 1/1.57125 s and u = 1 is 1.57125 body lengths per second.

    ## Action Space

    The action is a `ndarray` with shape `(1,)`: the excitation as a fraction of its bound, held constant
    over the control step (zero-order hold). Values outside [-1, 1] are clipped; a non-finite or wrongly
    shaped action raises `ValueError`.

    | Num | Action                         | Min  | Max |
    |-----|--------------------------------|------|-----|
    | 0   | psi / psi_max (psi > 0 inflates)| -1.0 | 1.0 |

    ## Observation Space

    The observation is a `ndarray` with shape `(3,)`, dtype `float32`:

    | Num | Observation                        | Min                         | Max              |
    |-----|------------------------------------|-----------------------------|------------------|
    | 0   | u, forward speed U / (L omega_n)   | -u_max                      | u_max            |
    | 1   | b, minor semi-axis B / L           | b0 (hull on) or b_min (off) | 1                |
    | 2   | bdot, rate of b                    | -bdot_max                   | bdot_max         |

    b_min = sqrt(a_e / pi) (below it the cross-section is smaller than the nozzle); b = 1 is a sphere,
    where the slender-body model ends; bdot_max = 2 omega_n (1 - b_min); u_max is twice the speed at
    which drag balances the largest jet thrust at bdot_max (467 with the defaults). An episode that
    would leave this box ends as terminated instead.

    ## Rewards

    * `reward="speed"` (default): the mean forward speed over the control step, displacement / dt.
    * `reward="efficiency"`: the same minus `energy_cost_weight` times the mean positive input power
      (psi bdot)^+ over the step. The default weight is the physics model's, 0.5 / COT of its resonant
      cosine gait (printed: 270, COT = 1.85e-3; consistent: 71): for that gait the energy term is half the
      forward term.

    With `task="track"`, `"sprint"` or `"station"` (`swimmer_env.tasks`) the task's term replaces the forward
    speed (track: -|u_step - u_cmd|; sprint: the speed over a 2-period horizon; station: 1 inside a band
    around the mark, decaying outside)
    and the observation gains the task's components (track: u_cmd; sprint: time_left;
    station: position_error, error_rate, error_mean); sprint and station truncate at their own horizon (32
    and 512 steps).

    Both terms are in `info` (`reward_forward`, `reward_energy`) whichever reward is used. `info` holds
    what `info_level` asks for and the kernel integrates only that: `"minimal"` (t, x, psi, the input,
    positive input and towing powers, hull_contact, the reward terms), `"forces"` (the default: + the jet,
    added-mass and drag forces) or `"audit"` (+ the energy audit: loss channels, inflow, hull losses, E,
    the residual).

    ## Starting State

    `options={"start": "rest"}` (default): b = b0, u = bdot = 0; `"inflated"`: b = b0 sqrt(3.5), the
    paper's 3.5 times the resting internal mass; `"stroke"`: mid-stroke, from rest the cosine psi = A psi_max
    cos(omega_n t) with A ~ U(0, 1) for U(1, 3) natural periods (whole steps), then x = t = 0 (the sprint
    ids' default); `"either"`: rest or inflated, drawn at the reset with equal
    odds (one uniform draw before the noise); `"stroke_or_rest"`: mid-stroke or rest, drawn so (for training
    a sprint policy on both of the sprint's starts). The `start` argument sets the start where the options name
    none (default `"rest"`; the sprint ids `"stroke"`). Seeded noise is added: b += noise U(0, 1),
    u and bdot += noise U(-1, 1), with `options={"noise": ...}` (default 1e-3, at most 0.01). With
    `design_ranges` the vehicle is drawn first (or set by `options={"params": {...}}`); `info["design"]`
    holds it.

    ## Episode End

    * Truncation: set by `max_episode_steps` in the registration: v0 after 512 steps (32 natural periods
      at the default 16 steps per period), v1 after 1024 (64 periods: the consistent model's transient is
      slower). Pass `max_episode_steps=` to `gymnasium.make`; change it with `steps_per_period` to keep
      the periods.
    * Termination: the state would leave the model's valid range (only reachable with the hull off, or
      with extreme parameters): b <= b_min, b >= 1, |bdot| > bdot_max or |u| > u_max. The last valid
      state is returned and `info["termination_reason"]` says which bound.

    ## Arguments

    | Argument             | Default          | Meaning                                                        |
    |----------------------|------------------|----------------------------------------------------------------|
    | `reward`             | `"speed"`        | `"speed"` or `"efficiency"`                                   |
    | `energy_cost_weight` | `None`           | weight of the mean positive input power (None: the model's, 270 / 71) |
    | `steps_per_period`   | 16               | control steps per natural period; dt = 2 pi / omega_n / this   |
    | `substeps`           | `None`           | RK4 sub-steps per control step (None: 8, more where the wall is stiff; an int: exactly that many) |
    | `params`             | `None`           | a `SwimmerParams`; or pass its fields as keywords:             |
    | `b0`                 | 0.2              | resting minor semi-axis B0 / L                                 |
    | `exit_area`          | 0.05             | nozzle area A_e / L^2, < pi b0^2                               |
    | `drag_coefficient`   | 0.05             | C_D                                                            |
    | `friction_factor`    | 0.25             | C_F (Darcy friction factor of the internal flow)              |
    | `stiffness`          | m_b (16.13)      | k_s; the default makes omega_n = 1                             |
    | `psi_max`            | 0.025 k_s        | excitation bound (the paper's amplitude)                      |
    | `hull`               | `True`           | rigid hull at b = b0                                           |
    | `body_length`        | 0.18             | L in metres (reporting only)                                  |
    | `natural_frequency_rad_s` | `None`      | the time unit in rad/s (reporting only; the model's calibration) |
    | `model`              | `"printed"`      | a physics model of `swimmer_env.models`: `"printed"` or `"consistent"` (v1's) |
    | `jet_back_pressure`  | `None`           | the jet's pressure on the wall (None: as the model)            |
    | `added_mass_suction` | `None`           | (1/2) dm_a/db u^2 on the wall (None: as the model)             |
    | `refill_momentum`    | `None`           | kappa in [0, 1], refill water brought to speed (None: the model's) |
    | `design_ranges`      | `None`           | randomise these fields at every reset (`swimmer_env.design`)   |
    | `observe_design`     | `False`          | append the randomised fields, scaled to [-1, 1], to the obs    |
    | `task`               | `"cruise"`       | a task of `swimmer_env.tasks`: `"cruise"`, `"track"`, `"sprint"`, `"station"` |
    | `start`              | `"rest"`         | the start state where reset options name none: `"rest"`, `"inflated"`, `"either"`, `"stroke"` |
    | `info_level`         | `"forces"`       | what the kernel integrates and `info` holds: `"minimal"` (rewards, powers), `"forces"` (+ forces), `"audit"` (+ the energy audit) |
    | `render_mode`        | `None`           | `"rgb_array"`                                                  |

    ## Version History

    * v0: the printed model, to reproduce the paper. Initial version; ``model="consistent"`` and the energy
      audit's info keys added (the printed model's trajectories unchanged bit for bit); ``design_ranges``,
      ``observe_design`` and the ``params`` reset option (defaults unchanged); ``task`` (the default,
      ``"cruise"``, unchanged); ``energy_cost_weight``
      defaults to the model's (unchanged for the printed model). The continuous excitations of the batched
      runner (the cosine gaits, not this env's held actions) evaluate psi(t) with the kernel's polynomial
      cosine, within 2.3e-16 of libm's: their trajectories move at round-off.
    * v1: the energy-consistent model (``model="consistent"``) with its own defaults: energy-cost weight 71,
      64-period episodes (1024 steps). Use it for energy and efficiency work (eta <= 1). Its default sub-steps
      were 16 per control step; they now follow the wall's stiffness (8, 13 at the inflated start), which moves
      its trajectories within the integrator's tolerance (one control step within 1e-6 of solve_ivp); a jet
      from a standstill (|u| < 0.05 with the wall beyond 1.1 b0) takes at least 16, so that step stays within
      1e-5 of solve_ivp in u as well.
      Gymnasium warns that v0 is "out of date" when v1 is registered; here they are two physics models,
      and ``import swimmer_env`` silences that warning.
    * Both: ``task="station"`` (station keeping in a current) added, ``task="stop"`` retired (no policy can
      come to rest in still water; it raises ``ValueError``). Station's current then slowed to the vehicle's
      pace (sinusoids of 16, 27 and 44 periods, 0.02 x the cosine speed each; they were 8, 13 and 21 and
      0.05, faster than the vehicle's speed can follow).
    * Both: the ``start`` argument and the ``"either"`` start added (the default, ``"rest"``, unchanged).
    * Both: the ``"stroke_or_rest"`` start added (no default changed).
    * Both: station's reward decays outside the band as dm_control's reciprocal sigmoid (0.1 a margin out, then
      as 1 / distance) in place of a Gaussian (below 1e-8 three margins out, where 2 of 5 PPO seeds learned
      nothing); its scores (position error, success, arrival) are unchanged.
    * Both: an unknown constructor keyword raises ``TypeError`` in Python's own words ("got an unexpected
      keyword argument"), which TorchRL's ``GymEnv`` relies on to drop ``frameskip``.
    * Task revisions (``Task.revision``; ``swimmer_env.benchmark`` refuses references of another revision).
      Sprint revision 2: the ``"stroke"`` start added (a cosine of random amplitude run from rest for 1 to 3
      periods, then x and t set to 0) and made the sprint ids' default, so that each episode starts from its
      own state (from rest all evaluation episodes had one answer); ``options={"start": "rest"}`` reproduces
      revision 1's episodes. Station revision 2: its score, the mean position error, counts every step of the
      episode (revision 1 counted from the first step inside the band, which hid a slow arrival); its reward
      is unchanged.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": DEFAULT_STEPS_PER_PERIOD}

    def __init__(
        self,
        render_mode: str | None = None,
        reward: str = "speed",
        energy_cost_weight: float | None = None,
        steps_per_period: int = DEFAULT_STEPS_PER_PERIOD,
        substeps: int | None = None,
        params: SwimmerParams | None = None,
        design_ranges: dict[str, Any] | None = None,
        observe_design: bool = False,
        info_level: str = DEFAULT_INFO_LEVEL,
        task: str = DEFAULT_TASK,
        start: str = "rest",
        **param_overrides: Any,
    ) -> None:
        check_keywords(type(self).__name__, param_overrides, type(self).__init__)
        if params is not None and not isinstance(params, SwimmerParams):
            raise TypeError(f"params must be a SwimmerParams, got {type(params).__name__}")
        self._core = SwimmerCore(
            1,
            reward,
            energy_cost_weight,
            steps_per_period,
            substeps,
            params,
            design_ranges=design_ranges,
            observe_design=observe_design,
            info_level=info_level,
            task=task,
            start=start,
            **param_overrides,
        )
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.params = self._core.params[0]
        self.reward = reward
        self.task = task
        self.energy_cost_weight = self._core.energy_cost_weight
        self.steps_per_period = self._core.steps_per_period
        self.dt = self._core.dt
        self.substeps, self.stiffness_limit = self._core.batch.substeps, self._core.batch.stiffness_limit
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": self.steps_per_period}  # one natural period per second
        self.observation_space = spaces.Box(*self._core.observation_bounds, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self._last_psi = 0.0
        self._renderer = None

    @property
    def state(self) -> np.ndarray:
        """[x, u, b, bdot] in float64 (a copy)."""
        return self._core.batch.state[0].copy()

    @property
    def time(self) -> float:
        return float(self._core.batch.time[0])

    @property
    def on_hull(self) -> bool:
        return bool(self._core.batch.on_hull[0])

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self._core.reset(slice(None), self.np_random, options)
        self.params = self._core.params[0]  # this episode's vehicle (drawn with design_ranges)
        self._last_psi = 0.0
        if self._renderer is not None and self._renderer.params is not self.params:
            self._renderer.close()
            self._renderer = None
        return self._core.observations()[0], self._core.reset_info(0)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        reward, terminated, info = self._core.step_single(float(check_actions(action, (1,))[0]))
        self._last_psi = info.get("psi", 0.0)
        truncated = not (terminated or self._core._cruise) and bool(self._core.task_truncated()[0])
        return self._core.observation(0), reward, terminated, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn(
                "You are calling render method without specifying any render mode. "
                'Set render_mode="rgb_array" at initialisation, e.g. gymnasium.make("SizeChangingSwimmer-v0", render_mode="rgb_array")'
            )
            return None
        from .render import SwimmerRenderer  # Pillow: imported only when rendering

        if self._renderer is None:
            self._renderer = SwimmerRenderer(self.params, self.steps_per_period)
        return self._renderer.draw(self.state, self.time, self._last_psi, self.on_hull)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
