"""Run directories: building the training env from a config, and loading a trained run back.

A run directory holds ``model.zip`` (SB3), ``vecnormalize.pkl`` (when the config normalizes),
``config.yaml`` (the resolved config), ``eval/evaluations.npz`` and ``monitor/*.monitor.csv``.
SB3 model and VecNormalize files are pickles: load only files you trust.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml

import swimmer_env  # noqa: F401  (registers the env ids)
from swimmer_env.core import DEFAULT_STEPS_PER_PERIOD
from swimmer_env.design import DesignSpace
from swimmer_env.params import PARAM_NAMES, SwimmerParams
from swimmer_env.sensing import Sensing, new_episodes
from swimmer_env.vector import SwimmerVecEnv
from swimmer_env.wrappers import WRAPPERS

from .checkpoints import MODEL_FILE, VECNORMALIZE_FILE, checkpoint_at, model_timesteps, write_text
from .config import Experiment, algorithm_class, validate

CONFIG_FILE = "config.yaml"


def make_vec_env_from_config(config: Experiment, n_envs: int, seed: int, monitor_dir: str | None = None):
    """The (unnormalized) VecEnv a config asks for, with Monitor/VecMonitor episode statistics. The native
    VecEnv gives the infos SB3 uses (``terminal_observation``, ``TimeLimit.truncated``,
    ``termination_reason``), not the per-step physics table: building 20-key dicts for every env at every
    step took a tenth of a fast PPO run's time."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor

    wrappers = config.wrappers
    if config.vec_env == "native":
        venv = SwimmerVecEnv(
            n_envs,
            info_mode="minimal",
            sensing=wrappers,
            max_episode_steps=config.env.max_episode_steps,
            **config.env.env_kwargs,
        )
        venv.seed(seed)
        filename = str(Path(monitor_dir) / "vec") if monitor_dir else None
        return VecMonitor(venv, filename=filename)
    return make_vec_env(
        config.env.id,
        n_envs=n_envs,
        seed=seed,
        env_kwargs=config.env.kwargs,
        monitor_dir=monitor_dir,
        vec_env_cls=DummyVecEnv,
        wrapper_class=_wrap(wrappers) if wrappers else None,
    )


def _wrap(wrappers: list[dict[str, dict]]):
    """make_vec_env's wrapper_class: the config's ``wrappers`` in order (around Monitor)."""

    def wrap(env):
        for item in wrappers:
            ((name, kwargs),) = item.items()
            env = WRAPPERS[name](env, **kwargs)
        return env

    return wrap


def save_config(config: Experiment, path: Path) -> None:
    write_text(path, yaml.safe_dump(config.as_dict(), sort_keys=False))


@dataclass
class TrainedRun:
    """A loaded run: the SB3 model, the frozen observation normalizer (or None) and the config."""

    path: Path
    model: Any
    config: Experiment
    obs_mean: np.ndarray | None
    obs_var: np.ndarray | None
    clip_obs: float
    epsilon: float
    _recurrent: tuple = field(default=(np.zeros(0), None), init=False, repr=False)  # a recurrent policy's memory
    _predict_steps: np.ndarray = field(default_factory=lambda: np.zeros(0), init=False, repr=False)  # per row

    @property
    def name(self) -> str:
        return f"{self.config.algo}:{self.path.name}"

    def normalize_obs(self, obs: np.ndarray) -> np.ndarray:
        """The frozen VecNormalize transform the model was trained with (identity without it)."""
        if self.obs_mean is None:
            return obs
        normalized = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
        return np.clip(normalized, -self.clip_obs, self.clip_obs).astype(np.float32)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The env keywords the run was trained with (its env id's and its config's; no time limit)."""
        return self.config.env.env_kwargs

    def actions(self, swimmers) -> np.ndarray:
        """The deterministic policy as a batched gait of ``swimmer_env.runner`` (with ``observe_design``,
        each swimmer's vehicle is appended to its observation as the env does)."""
        observations = swimmers.observations
        design = self.observed_design
        if design is not None:
            features = np.stack([design.observation(p) for p in swimmers.params])
            observations = np.concatenate([observations, features], axis=1)
        observations = self.normalize_obs(self.sensing.policy_observe(observations, swimmers.time))
        if self.config.algo == "ppo_lstm":
            actions = self.sensing.policy_act(self.recurrent_actions(observations, swimmers.time))
        else:
            actions = self.sensing.policy_act(self.deterministic_actions(observations))
        return np.asarray(actions, dtype=np.float64).reshape(-1)

    def deterministic_actions(self, observations: np.ndarray) -> np.ndarray:
        """SB3's ``predict(observations, deterministic=True)`` on a batch of normalized observations without
        its per-call checks (152 -> 92 us a call): the policy's own ``_predict`` under no_grad, then the clip
        (or, for a squashed policy, the unscaling) that ``predict`` applies. The same numbers (a test checks)."""
        import torch  # only where a trained policy acts

        policy = self.model.policy
        policy.set_training_mode(False)
        with torch.no_grad():
            actions = policy._predict(torch.as_tensor(observations), deterministic=True).numpy()
        actions = actions.reshape((-1, *self.model.action_space.shape))
        if policy.squash_output:
            return policy.unscale_action(actions)
        return np.clip(actions, self.model.action_space.low, self.model.action_space.high)

    def recurrent_actions(self, observations: np.ndarray, time: np.ndarray) -> np.ndarray:
        """A recurrent policy's deterministic actions on a batch of normalised observations, its LSTM state
        carried from the call before; a swimmer's episode starts anew where its clock has not advanced since
        (``episode_start``), or where the batch changes size."""
        time = np.asarray(time, dtype=np.float64)
        last, state = self._recurrent
        if len(last) != len(time):
            last, state = np.full(len(time), np.nan), None
        starts = new_episodes(time, last)
        actions, state = self.model.predict(observations, state=state, episode_start=starts, deterministic=True)
        self._recurrent = (time.copy(), state)
        return actions

    @property
    def episode_periods(self) -> int:
        """Natural periods of its env id's registered episode (32 for v0, 64 for v1), what the analyses
        measure it over by default; a shorter training time limit set in the config does not change it."""
        return gym.spec(self.config.env.id).max_episode_steps // DEFAULT_STEPS_PER_PERIOD

    @cached_property
    def sensing(self) -> Sensing:
        """The sensing the run was trained with (its config's ``wrappers:``). The analyses apply its
        observation layout (``Sensing.select``: which sensors exist) and measure with perfect sensors and no
        delay; ``evaluate.py robustness`` applies noise and delay on purpose."""
        return Sensing(self.config.wrappers)

    @cached_property
    def observed_design(self):
        """The run's ``swimmer_env.design.DesignSpace`` when its policy observes the design, else None."""
        kwargs = self.env_kwargs
        if not kwargs.get("observe_design"):
            return None
        base = SwimmerParams(**{k: v for k, v in kwargs.items() if k in PARAM_NAMES})
        return DesignSpace(base, kwargs["design_ranges"])

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3 ``predict`` on the plain env's observations (``gymnasium.make(id)``, without the run's wrappers), as
        the analyses give them: its chain's layout and the stages that are part of the policy (an
        ``ObservationHistory``, which starts anew where ``episode_start`` is true, as a recurrent policy's state
        does), then the frozen normalisation, and its actions through the policy's stages (an ``ActionGain``)."""
        if self.sensing:
            observation = self._sensed_for_predict(np.asarray(observation, dtype=np.float32), episode_start)
        actions, state = self.model.predict(
            self.normalize_obs(observation), state=state, episode_start=episode_start, deterministic=deterministic
        )
        return self.sensing.policy_act(actions), state

    def _sensed_for_predict(self, observation: np.ndarray, episode_start) -> np.ndarray:
        """``observation`` (one or a batch) through ``Sensing.policy_observe``, each row's clock its steps since
        its episode started (every call continues the episodes without ``episode_start``)."""
        batch = observation.reshape(-1, observation.shape[-1])
        steps = self._predict_steps if len(self._predict_steps) == len(batch) else np.full(len(batch), -1.0)
        starts = np.zeros(len(batch), bool) if episode_start is None else np.asarray(episode_start, bool).reshape(-1)
        self._predict_steps = np.where(starts, 0.0, steps + 1.0)
        return self.sensing.policy_observe(batch, self._predict_steps).reshape(*observation.shape[:-1], -1)


def training_compute(path: str | Path) -> dict[str, float]:
    """What training a run cost, from its train_time.txt: {"wall_clock_s", "timesteps"} (empty without it)."""
    file = Path(path) / "train_time.txt"
    if not file.is_file():
        return {}
    pairs = (line.split(":", 1) for line in file.read_text().splitlines() if ":" in line)
    return {key.strip(): float(value) for key, value in pairs}


def load_run(path: str | Path, model_file: str = MODEL_FILE, vecnormalize_file: str = VECNORMALIZE_FILE) -> TrainedRun:
    """Load model, VecNormalize statistics (frozen) and resolved config from a run directory (file names
    relative to it: a checkpoint's are ``checkpoints/model_N_steps.zip`` and its statistics)."""
    import pickle

    path = Path(path)
    config_path = path / CONFIG_FILE
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such run directory")
    if not config_path.is_file():
        raise FileNotFoundError(f"{path}: not a run directory (no {CONFIG_FILE})")
    config = validate(yaml.safe_load(config_path.read_text()), str(config_path))
    model_timesteps(path / model_file)  # a one-line error for a truncated or foreign model file
    model = algorithm_class(config.algo).load(path / model_file, device="cpu")
    mean = var = None
    clip_obs, epsilon = 10.0, 1e-8
    vecnorm_path = path / vecnormalize_file
    if vecnorm_path.is_file():
        with vecnorm_path.open("rb") as f:
            vecnorm = pickle.load(f)  # trusted file only (see the README)
        if vecnorm.norm_obs:
            mean = np.asarray(vecnorm.obs_rms.mean, dtype=np.float64)
            var = np.asarray(vecnorm.obs_rms.var, dtype=np.float64)
        clip_obs, epsilon = float(vecnorm.clip_obs), float(vecnorm.epsilon)
    return TrainedRun(path, model, config, mean, var, clip_obs, epsilon)


def load_policy(spec: str | Path) -> Any:
    """A policy for ``swimmer_env.benchmark.score`` from the command line's words: ``module:function`` (an
    importable callable, observations -> actions), a run directory, or a model.zip inside one (its
    config.yaml and statistics beside it) or a checkpoint's ``RUN/checkpoints/model_N_steps.zip`` (its own
    statistics, the run's config). One-line errors for a path or a name that is not there."""
    import importlib

    text = str(spec)
    path = Path(text)
    if path.suffix == ".zip":
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such model file")
        checkpoint = checkpoint_at(path)
        if checkpoint is not None:
            run_dir, names = checkpoint
            return load_run(run_dir, model_file=names["model"], vecnormalize_file=names["vecnormalize"])
        return load_run(path.parent, model_file=path.name)
    if path.is_dir():
        return load_run(path)
    if ":" in text and not path.exists():
        module_name, _, attribute = text.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as error:
            raise ValueError(f"policy {text!r}: cannot import module {module_name!r} ({error})") from None
        if not hasattr(module, attribute):
            raise ValueError(f"policy {text!r}: module {module_name!r} has no {attribute!r}")
        return getattr(module, attribute)
    raise FileNotFoundError(f"policy {text!r}: no such run directory or model.zip, and not module:function")
