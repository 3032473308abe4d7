"""Training one run directory from a validated config with Stable-Baselines3 (used by train.py and by the
Optuna studies)."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stable_baselines3.common.callbacks import BaseCallback

from swimmer_env.benchmark.protocol import training_seed

from .checkpoints import (
    FINAL_NAMES,
    Checkpoints,
    ResumeState,
    clear_checkpoints,
    newest_state,
    save_model,
    write_state,
    write_text,
)
from .config import ACTIVATIONS, Experiment, algorithm_class, parse_schedule
from .rewards import PlanningRewardBonus
from .runs import MODEL_FILE, make_vec_env_from_config, save_config
from .solve import STOP_FILE, describe, stop_callback


@dataclass
class TrainResult:
    status: int  # 0 finished, 130 interrupted (Ctrl-C), the model saved either way
    num_timesteps: int
    last_mean_reward: float  # the last periodic evaluation's mean return (nan before the first)
    wall_clock_s: float
    stop: Any = None  # with a stop target: its agents.solve.StopRecord (every check, whether reached)


class CriticWarmup(BaseCallback):
    """The actor (``policy_net``, ``action_net``, ``log_std``) frozen for the first ``steps`` env steps of a
    learn call, so that an on-policy fine-tune of a policy trained elsewhere (DAgger's) first fits its new
    critic and only then moves the policy by that critic's advantages."""

    def __init__(self, steps: int):
        super().__init__()
        self.steps, self.until = steps, 0

    def _actor(self) -> list[Any]:
        policy = self.model.policy
        return [*policy.mlp_extractor.policy_net.parameters(), *policy.action_net.parameters(), policy.log_std]

    def _on_training_start(self) -> None:
        self.until = self.num_timesteps + self.steps
        for parameter in self._actor():
            parameter.requires_grad_(False)

    def _on_rollout_start(self) -> None:
        if self.num_timesteps >= self.until:
            for parameter in self._actor():
                parameter.requires_grad_(True)

    def _on_training_end(self) -> None:
        for parameter in self._actor():
            parameter.requires_grad_(True)

    def _on_step(self) -> bool:
        return True


def _policy_kwargs(config: Experiment) -> dict[str, Any]:
    import torch.nn as nn

    kwargs = dict(config.policy_kwargs)
    if "activation_fn" in kwargs:
        kwargs["activation_fn"] = getattr(nn, ACTIVATIONS[kwargs["activation_fn"]])
    return kwargs


def _hyperparams(config: Experiment) -> dict[str, Any]:
    params = dict(config.hyperparams)
    for key in ("learning_rate", "clip_range"):
        if key in params:
            params[key] = parse_schedule(params[key])
    if isinstance(params.get("train_freq"), list):
        params["train_freq"] = tuple(params["train_freq"])
    return params


def build_model(config: Experiment, venv, seed: int, tensorboard_log: str | None, verbose: int = 0):
    """The SB3 model a validated config asks for, on ``venv``."""
    return algorithm_class(config.algo)(
        config.policy,
        venv,
        seed=seed,
        device="cpu",
        verbose=verbose,
        tensorboard_log=tensorboard_log,
        policy_kwargs=_policy_kwargs(config),
        **_hyperparams(config),
    )


def _environments(config: Experiment, run_dir: Path, seed: int, state: ResumeState | None):
    """The training VecEnv (its reward with the planning bonus where the config asks, normalized as the
    config says, statistics restored from the state resumed) and the evaluation VecEnv (frozen
    normalization, the task's reward)."""
    from stable_baselines3.common.vec_env import VecNormalize

    venv = make_vec_env_from_config(config, config.n_envs, training_seed(seed, config.n_envs), str(run_dir / "monitor"))
    if config.planning_reward_weight:  # above the monitor, whose returns stay the task's
        venv = PlanningRewardBonus(venv, config.planning_reward_weight)
    eval_seed = training_seed(seed + 10_000, config.eval.episodes)  # its episodes side by side
    eval_env = make_vec_env_from_config(config, config.eval.episodes, eval_seed)
    if config.planning_reward_weight:  # weight 0: the task's reward, in a chain as deep as the training env's,
        eval_env = PlanningRewardBonus(eval_env, 0.0)  # which SB3's sync_envs_normalization walks side by side
    normalize = config.normalize
    if normalize:
        if state is not None and state.vecnormalize is not None:
            venv = VecNormalize.load(str(state.vecnormalize), venv)
        else:
            venv = VecNormalize(venv, **normalize)
        eval_env = VecNormalize(eval_env, training=False, norm_obs=normalize.get("norm_obs", True), norm_reward=False)
    return venv, eval_env


def _load_for_resume(config: Experiment, run_dir: Path, venv, state: ResumeState):
    model = algorithm_class(config.algo).load(state.model, env=venv, device="cpu", tensorboard_log=str(run_dir / "tb"))
    if hasattr(model, "load_replay_buffer") and state.replay_buffer is not None:
        model.load_replay_buffer(state.replay_buffer)
    return model


def _keep_history(eval_callback, run_dir: Path) -> None:
    """On resume, the evaluation history so far stays in eval/evaluations.npz (EvalCallback rewrites it)."""
    import numpy as np

    path = run_dir / "eval" / "evaluations.npz"
    if path.is_file():
        with np.load(path) as history:
            eval_callback.evaluations_timesteps = list(history["timesteps"])
            eval_callback.evaluations_results = [list(r) for r in history["results"]]
            eval_callback.evaluations_length = [list(r) for r in history["ep_lengths"]]


def _callbacks(config: Experiment, run_dir: Path, eval_env, after_eval: Any, stop: Any, verbose: int = 0,
               critic_warmup: int = 0):  # fmt: skip
    from stable_baselines3.common.callbacks import CallbackList, EvalCallback

    n_envs = config.n_envs
    eval_callback = EvalCallback(
        eval_env,
        n_eval_episodes=config.eval.episodes,
        eval_freq=max(config.eval.freq // n_envs, 1),
        best_model_save_path=str(run_dir),
        log_path=str(run_dir / "eval"),
        deterministic=True,
        verbose=verbose,
        callback_after_eval=after_eval,
    )
    checkpoints = Checkpoints(run_dir, config.checkpoint_freq, config.checkpoint_keep, config.n_timesteps)
    callbacks = [eval_callback, checkpoints] + ([CriticWarmup(critic_warmup)] if critic_warmup else [])
    stopper = None
    if stop is not None:
        stopper = stop_callback(stop, config, run_dir)
        callbacks.append(stopper)
    return eval_callback, stopper, CallbackList(callbacks)


def _save(model, venv, config: Experiment, run_dir: Path) -> None:
    """The final model, statistics and (off-policy) replay buffer, each written atomically; the replay
    buffer is for --resume and not part of trained/."""
    save_model(model, venv if config.normalize else None, run_dir, FINAL_NAMES)


def _start(config: Experiment, run_dir: Path, seed: int, total_timesteps: int, resume: bool, verbose: int):
    """The run's config, environments and model: new, or from its newest complete state on resume."""
    state = newest_state(run_dir) if resume else None
    if state is not None:
        print(state.describe())
    else:
        config = config.with_seed(seed, total_timesteps)
        clear_checkpoints(run_dir)  # a fresh run: an earlier run's checkpoints must not outrank its own
    save_config(config, run_dir / "config.yaml")
    # a resumed run's environments draw on from another point of the seed stream
    env_seed = seed if state is None else seed + state.timesteps
    venv, eval_env = _environments(config, run_dir, env_seed, state)
    model = (
        _load_for_resume(config, run_dir, venv, state)
        if state is not None
        else build_model(config, venv, seed, str(run_dir / "tb"), verbose)
    )
    return config, state, venv, eval_env, model


def _finish(model, venv, config: Experiment, run_dir: Path, stopper: Any, elapsed_s: float, finished: bool) -> None:
    """Everything a stop leaves behind, each file written atomically, and the run's state."""
    _save(model, venv, config, run_dir)
    if stopper is not None:
        stopper.record.write(run_dir / STOP_FILE)
    write_text(run_dir / "train_time.txt", f"wall_clock_s: {elapsed_s:.1f}\ntimesteps: {model.num_timesteps}\n")
    write_state(run_dir, "finished" if finished else "interrupted", model.num_timesteps, config.n_timesteps)


def train(
    config: Experiment,
    run_dir: Path,
    seed: int,
    total_timesteps: int,
    progress: bool = False,
    verbose: int = 0,
    resume: bool = False,
    after_eval: Any = None,
    stop: Any = None,
    critic_warmup: int = 0,
) -> TrainResult:
    """Train (or with ``resume`` continue) the run in ``run_dir``; ``after_eval`` is an SB3 callback
    run after every periodic evaluation (the Optuna pruning hook); ``stop`` (an ``agents.solve.StopTarget``)
    ends training once the policy reaches it; ``critic_warmup`` env steps train the critic alone first (PPO's
    fine-tune of a distilled actor: ``CriticWarmup``). KeyboardInterrupt saves and returns status 130;
    ``optuna.TrialPruned`` raised by the hook saves and propagates."""
    import torch  # the train extra

    torch.set_num_threads(1)
    (run_dir / "monitor").mkdir(parents=True, exist_ok=True)
    config, state, venv, eval_env, model = _start(config, run_dir, seed, total_timesteps, resume, verbose)
    eval_callback, stopper, callbacks = _callbacks(config, run_dir, eval_env, after_eval, stop, verbose, critic_warmup)
    if state is not None:
        _keep_history(eval_callback, run_dir)
    write_state(run_dir, "running", model.num_timesteps, config.n_timesteps)
    start, status, finished = time.time(), 0, False
    try:
        model.learn(
            total_timesteps,
            callback=callbacks,
            progress_bar=progress,
            tb_log_name="run",
            reset_num_timesteps=not resume,
        )
        finished = True
    except KeyboardInterrupt:
        print(f"\ninterrupted at {model.num_timesteps} steps: saving to {run_dir}", file=sys.stderr)
        status = 130
    finally:
        _finish(model, venv, config, run_dir, stopper, time.time() - start, finished)
    print(f"saved {run_dir / MODEL_FILE} after {model.num_timesteps} steps in {time.time() - start:.0f} s")
    if stopper is not None:
        print(describe(stopper.record))
    record = None if stopper is None else stopper.record
    return TrainResult(
        status, int(model.num_timesteps), float(eval_callback.last_mean_reward), time.time() - start, record
    )
