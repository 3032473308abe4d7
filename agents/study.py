"""Optuna studies over training runs: hyperparameter search (``train.py sweep``) and multi-seed runs
(``train.py seeds``) on shared relational storage, so the same command started on many machines works
on one study.

How work is shared and survives dead workers:
* The worker that creates the study enqueues every requested trial up front (creation is atomic in the
  database, so exactly one worker does it). Workers then only pop WAITING trials, which the storage
  hands to exactly one of them, so N requested trials run exactly once each, however many workers.
* Every running trial records a heartbeat (``heartbeat_interval``). A trial whose worker died stops
  beating; after ``grace_period`` the next worker to look marks it FAIL and Optuna's
  ``RetryFailedTrialCallback`` enqueues a copy with the same parameters, which a live worker runs.
  A worker with nothing left to pop waits while other trials are still RUNNING, so that a dead worker's
  trial is picked up, and leaves when every trial is finished.
"""

from __future__ import annotations

import copy
import threading
import time
import warnings
from pathlib import Path
from typing import Any

import yaml

from swimmer_env.provenance import head_commit

from .config import ConfigError, Experiment, set_path, validate
from .solve import stop_target, time_to_solve_score
from .training import train

DISTRIBUTION_TYPES = ("float", "int", "categorical")
# what a sweep optimizes: (direction, label); the objective is stored on the study for its report
OBJECTIVES = {
    "return": ("maximize", "mean eval return"),
    "time-to-solve": ("minimize", "training seconds to the stop target"),
}
HEARTBEAT_INTERVAL = 10
GRACE_PERIOD = 30
MAX_RETRY = 3


def load_search_space(path: str | Path) -> dict[str, dict[str, Any]]:
    source = str(path)
    try:
        raw = yaml.safe_load(Path(path).read_text())
    except OSError as error:
        raise ConfigError(source, "<file>", f"cannot read: {error.strerror}") from None
    except yaml.YAMLError as error:
        raise ConfigError(source, "<yaml>", f"invalid YAML: {error}") from None
    if not isinstance(raw, dict) or not raw:
        raise ConfigError(source, "<top>", "expected a mapping of config paths to distributions")
    for key, spec in raw.items():
        if not isinstance(spec, dict) or spec.get("type") not in DISTRIBUTION_TYPES:
            raise ConfigError(source, key, f"expected {{type: {'|'.join(DISTRIBUTION_TYPES)}, ...}}, got {spec!r}")
        allowed = {
            "float": {"type", "low", "high", "log"},
            "int": {"type", "low", "high", "log"},
            "categorical": {"type", "choices"},
        }[spec["type"]]
        unknown = sorted(set(spec) - allowed)
        if unknown:
            raise ConfigError(source, f"{key}.{unknown[0]}", f"unknown key; allowed: {', '.join(sorted(allowed))}")
        if spec["type"] == "categorical":
            if not isinstance(spec.get("choices"), list) or not spec["choices"]:
                raise ConfigError(source, f"{key}.choices", "expected a non-empty list")
        else:
            for bound in ("low", "high"):
                if not isinstance(spec.get(bound), (int, float)) or isinstance(spec.get(bound), bool):
                    raise ConfigError(source, f"{key}.{bound}", f"expected a number, got {spec.get(bound)!r}")
            if spec["low"] >= spec["high"]:
                raise ConfigError(source, key, f"low {spec['low']} must be < high {spec['high']}")
    return raw


def config_point(config_raw: dict[str, Any], space: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """The config's own values at the space's keys, where the space holds them: enqueued as a sweep's first
    trial, so the search starts from the config as given and cannot pick worse than it on its objective."""
    point = {}
    for key, spec in space.items():
        value: Any = config_raw
        for part in key.split("."):
            value = value.get(part) if isinstance(value, dict) else None
        if spec["type"] == "categorical":
            held = value in spec["choices"]
        else:
            held = isinstance(value, (int, float)) and not isinstance(value, bool)
            held = held and spec["low"] <= value <= spec["high"]
        if held:
            point[key] = value
    return point


def suggest(trial, space: dict[str, dict[str, Any]]) -> list[str]:
    """Sample the space into ``--set``-style overrides."""
    overrides = []
    for key, spec in space.items():
        if spec["type"] == "float":
            value = trial.suggest_float(key, spec["low"], spec["high"], log=bool(spec.get("log", False)))
        elif spec["type"] == "int":
            value = trial.suggest_int(key, int(spec["low"]), int(spec["high"]), log=bool(spec.get("log", False)))
        else:
            value = trial.suggest_categorical(key, spec["choices"])
        overrides.append((key, value))
    return overrides


def _apply(config_raw: dict[str, Any], pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    raw = copy.deepcopy(config_raw)
    for key, value in pairs:
        set_path(raw, key.split("."), value, "search space", key)
    return raw


def make_storage(
    url: str, heartbeat_interval: int = HEARTBEAT_INTERVAL, grace_period: int = GRACE_PERIOD, attempts: int = 8
):
    """Optuna RDB storage with heartbeat and retry of trials whose worker died.

    Workers started together on a new database race to create its tables; the losers see an integrity
    or operational error and retry after a short random wait."""
    import random

    import optuna
    import sqlalchemy.exc

    # heartbeat, retry and fail_stale_trials are marked experimental by Optuna; the tests pin their behaviour
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    if hasattr(optuna.storages, "RetryHeartbeatStaleTrialCallback"):  # Optuna >= 4.9
        callback = {
            "heartbeat_stale_trial_callback": optuna.storages.RetryHeartbeatStaleTrialCallback(max_retry=MAX_RETRY)
        }
    else:
        callback = {"failed_trial_callback": optuna.storages.RetryFailedTrialCallback(max_retry=MAX_RETRY)}
    for attempt in range(attempts):
        try:
            return optuna.storages.RDBStorage(
                url,
                heartbeat_interval=heartbeat_interval,
                grace_period=grace_period,
                engine_kwargs={"pool_pre_ping": True},
                **callback,
            )
        except (sqlalchemy.exc.IntegrityError, sqlalchemy.exc.OperationalError):
            if attempt == attempts - 1:
                raise
            time.sleep(0.5 + random.random())
    raise AssertionError("unreachable")


def open_study(
    storage,
    name: str,
    enqueue: list[dict[str, Any]],
    objective: str = "return",
    seed: int | None = None,
    prune: bool = True,
):
    """Create the study and enqueue its trials, or load it if another worker made it. Hyperparameter
    sweeps on the return prune bad trials (median rule on the periodic evaluations); time-to-solve sweeps
    (bounded by their time limit instead) and seed studies never prune."""
    import os

    import optuna

    # each worker needs its own sampler stream: workers seeded alike would propose the same parameters
    if seed is None:
        seed = (os.getpid() * 7919 + time.time_ns()) % (2**31)
    sampler = optuna.samplers.TPESampler(seed=seed)
    prune = prune and objective == "return"
    pruner = optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=1) if prune else optuna.pruners.NopPruner()
    direction, label = OBJECTIVES[objective]
    try:
        study = optuna.create_study(
            storage=storage, study_name=name, direction=direction, sampler=sampler, pruner=pruner
        )
    except optuna.exceptions.DuplicatedStudyError:
        return optuna.load_study(storage=storage, study_name=name, sampler=sampler, pruner=pruner), False
    for params in enqueue:
        study.enqueue_trial(params)
    study.set_user_attr("requested_trials", len(enqueue))
    study.set_user_attr("objective", objective)
    study.set_user_attr("objective_label", label)
    study.set_user_attr("commit", head_commit())  # the code (and so the task) the study ran on
    return study, True


class _Heartbeat:
    """Records the running trial's heartbeat from a thread while it trains."""

    def __init__(self, storage, trial_id: int, interval: float) -> None:
        self.storage, self.trial_id, self.interval = storage, trial_id, interval
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            self.storage.record_heartbeat(self.trial_id)
            self._stop.wait(self.interval)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()


def run_worker(study, objective, poll_interval: float | None = None) -> int:
    """Pop and run WAITING trials until none is left and none is running; returns how many it ran."""
    import optuna
    from optuna.trial import TrialState

    storage = study._storage
    interval = storage.get_heartbeat_interval() or HEARTBEAT_INTERVAL
    poll = poll_interval if poll_interval is not None else max(1.0, interval / 2)
    done = 0
    while True:
        optuna.storages.fail_stale_trials(study)  # dead workers' trials -> FAIL -> retried copies WAITING
        trial_id = study._pop_waiting_trial_id()  # atomic: each WAITING trial goes to one worker
        if trial_id is None:
            if study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
                time.sleep(poll)
                continue
            return done
        trial = optuna.trial.Trial(study, trial_id)
        with _Heartbeat(storage, trial_id, interval):
            try:
                value = objective(trial)
            except optuna.TrialPruned:
                study.tell(trial, state=TrialState.PRUNED)
            except Exception:
                study.tell(trial, state=TrialState.FAIL)
                raise
            else:
                study.tell(trial, value)
        done += 1


def trial_objective(
    config_raw: dict[str, Any],
    source: str,
    runs_root: Path,
    space: dict[str, Any] | None,
    total_timesteps: int | None,
    stop: dict[str, float] | None = None,
):
    """The objective: one normal training run per trial, in ``runs_root/trial_<number>``, scored by
    its last periodic evaluation's mean return (reporting every evaluation for pruning), or with ``stop``
    (``{"fraction", "every", "time_limit_s", "seeds"}``, ``every`` 0 for the config's eval.stop_every or eval.freq) by
    its time to solve (``agents.solve.time_to_solve_score``, averaged over ``seeds``)."""
    import optuna  # the train extra
    from stable_baselines3.common.callbacks import BaseCallback

    class ReportToTrial(BaseCallback):
        def __init__(self, trial) -> None:
            super().__init__()
            self.trial, self.evaluations = trial, 0

        def _on_step(self) -> bool:
            self.evaluations += 1
            self.trial.report(float(self.parent.last_mean_reward), self.evaluations)
            if self.trial.should_prune():
                raise optuna.TrialPruned(f"pruned after evaluation {self.evaluations}")
            return True

    def objective(trial) -> float:
        pairs = suggest(trial, space) if space else []
        # seeds studies: the seed is the trial's (enqueued) parameter; sweeps use the config's seed
        seed = trial.suggest_int("seed", 0, 10**9) if space is None else None
        raw = _apply(config_raw, pairs)
        try:
            config = validate(raw, f"{source} (trial {trial.number})")
        except ConfigError as error:
            raise optuna.TrialPruned(f"invalid sampled config: {error}") from None
        if seed is None:
            seed = config.seeds[0]
        run_dir = runs_root / f"trial_{trial.number}"
        trial.set_user_attr("run_dir", str(run_dir))
        trial.set_user_attr("seed", seed)
        steps = total_timesteps or config.n_timesteps
        if stop is not None:
            return _time_to_solve(config, run_dir, seed, steps, stop, trial)
        result = train(config, run_dir, seed, steps, progress=False, verbose=0, after_eval=ReportToTrial(trial))
        if result.status != 0:
            raise KeyboardInterrupt
        value = result.last_mean_reward
        if value != value:  # no evaluation happened: score the final model once
            raise optuna.TrialPruned("no evaluation within the budget; lower eval.freq")
        return value

    return objective


def _time_to_solve(config: Experiment, run_dir: Path, seed: int, steps: int, stop: dict[str, Any], trial):
    """The mean time-to-solve score over the trial's seeds (``stop["seeds"]``, default the config's
    first), one run directory per seed; every seed's outcome is kept on the trial."""
    every = int(stop["every"]) or config.eval.stop_interval
    target = stop_target(config, stop["fraction"], every, stop["time_limit_s"])
    seeds = stop.get("seeds") or [seed]
    scores, reached, timesteps = [], [], []
    for s in seeds:
        result = train(config, run_dir / f"seed{s}" if len(seeds) > 1 else run_dir, s, steps, stop=target)
        if result.status != 0:
            raise KeyboardInterrupt
        scores.append(time_to_solve_score(result.stop, result.wall_clock_s))
        reached.append(result.stop.reached)
        timesteps.append(result.num_timesteps)
    trial.set_user_attr("seeds", seeds)
    trial.set_user_attr("scores", scores)
    trial.set_user_attr("reached", all(reached))
    trial.set_user_attr("timesteps", timesteps if len(seeds) > 1 else timesteps[0])
    return sum(scores) / len(scores)


def parse_seeds(text: str) -> list[int]:
    """'0-9' -> [0..9]; '1,3,5' -> [1, 3, 5]."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            if "-" in part:
                a, b = part.split("-")
                seeds += list(range(int(a), int(b) + 1))
            else:
                seeds.append(int(part))
    except ValueError:
        raise ValueError(f"--seeds {text!r}: expected e.g. 0-9 or 1,3,5") from None
    if not seeds or min(seeds) < 0 or len(set(seeds)) != len(seeds):
        raise ValueError(f"--seeds {text!r}: expected distinct integers >= 0")
    return seeds


__all__ = [
    "load_search_space",
    "make_storage",
    "open_study",
    "parse_seeds",
    "run_worker",
    "trial_objective",
]
