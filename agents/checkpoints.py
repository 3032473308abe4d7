"""Nothing lost to a kill: run files written atomically, checkpoints with bounded disk use, the run's state,
and the newest complete state to resume from.

* Every run file (model, VecNormalize statistics, replay buffer, resolved config, stop record, state) is
  written to a temporary file in the same directory, then renamed over the old one (``atomic_write``): a
  kill at any moment leaves the previous complete version. A kill during a write leaves that temporary
  (``.tmp-PID-NAME``) behind; ``remove_orphaned_temporaries`` deletes those of processes that are gone, and
  ``train.py --resume`` calls it first.
* ``Checkpoints`` saves the model, its VecNormalize statistics and, for off-policy algorithms, the replay
  buffer every ``checkpoint_freq`` steps into ``checkpoints/`` (SB3's file names), keeping the newest
  ``checkpoint_keep`` of each (config keys; default 2).
* ``run.json`` records the state: ``running`` (with the last checkpoint's step), ``finished`` or
  ``interrupted``; a run killed without warning stays ``running`` with its process gone.
* ``newest_state(run_dir)`` is what ``train.py --resume`` continues from: the final model or the latest
  checkpoint, whichever has more steps, with the statistics and replay buffer saved beside it.
"""

from __future__ import annotations

import json
import os
import re
import time
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stable_baselines3.common.callbacks import BaseCallback

MODEL_FILE = "model.zip"
VECNORMALIZE_FILE = "vecnormalize.pkl"
REPLAY_BUFFER_FILE = "replay_buffer.pkl"
STATE_FILE = "run.json"
CHECKPOINTS = "checkpoints"
_CHECKPOINT = re.compile(r"model_(\d+)_steps\.zip$")
_TEMPORARY = re.compile(r"\.tmp-(\d+)-")


def atomic_write(path: Path, write: Callable[[Path], Any]) -> None:
    """``write(temporary)`` into a file beside ``path``, then rename it over ``path``; when ``write`` fails
    (or the process dies) the previous ``path`` is left as it was."""
    path = Path(path)
    temporary = path.with_name(f".tmp-{os.getpid()}-{path.name}")  # same suffix: SB3 keeps the name as given
    try:
        write(temporary)
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()


def _process_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, owned by another user
        return True
    return True


def remove_orphaned_temporaries(run_dir: Path) -> list[Path]:
    """Delete the temporaries (``.tmp-PID-NAME``) in a run directory and its checkpoints whose writing
    process no longer runs, left by a kill in the middle of ``atomic_write``; returns what it deleted."""
    run_dir = Path(run_dir)
    removed = []
    for directory in (run_dir, run_dir / CHECKPOINTS):
        for path in directory.glob(".tmp-*") if directory.is_dir() else ():
            match = _TEMPORARY.match(path.name)
            if match and int(match.group(1)) != os.getpid() and not _process_alive(int(match.group(1))):
                path.unlink(missing_ok=True)
                removed.append(path)
    return removed


def write_text(path: Path, text: str) -> None:
    atomic_write(path, lambda temporary: temporary.write_text(text))


def write_state(run_dir: Path, state: str, timesteps: int, total: int) -> None:
    record = {"state": state, "timesteps": int(timesteps), "total_timesteps": int(total), "time": time.time()}
    write_text(run_dir / STATE_FILE, json.dumps(record, indent=2) + "\n")


def read_state(run_dir: Path) -> dict[str, Any] | None:
    path = run_dir / STATE_FILE
    return json.loads(path.read_text()) if path.is_file() else None


def model_timesteps(path: Path) -> int:
    """The step count saved in an SB3 model file; a one-line ValueError naming the file when it is not a
    complete SB3 model (truncated, or not one at all); a one-line FileNotFoundError when there is none (a run
    still training, or killed, has only its checkpoints)."""
    path = Path(path)
    if not path.exists():
        state = read_state(path.parent)
        hint = f" (run.json: {state['state']} at {state['timesteps']} steps)" if state else ""
        raise FileNotFoundError(
            f"{path}: no such model file{hint}; a run writes it when it finishes, checkpoints as it trains"
        )
    try:
        with zipfile.ZipFile(path) as archive:
            return int(json.loads(archive.read("data")).get("num_timesteps", 0))
    except (zipfile.BadZipFile, KeyError, ValueError, OSError) as error:
        raise ValueError(
            f"{path}: not a complete Stable-Baselines3 model ({type(error).__name__}); delete it to resume "
            "from the latest checkpoint, or train the run again"
        ) from None


def save_model(model, vecnormalize, directory: Path, names: dict[str, str]) -> None:
    """The model, its VecNormalize statistics (when normalizing) and the replay buffer (off-policy), each
    written atomically under ``names`` (keys model, vecnormalize, replay_buffer)."""
    if vecnormalize is not None:
        atomic_write(directory / names["vecnormalize"], lambda p: vecnormalize.save(str(p)))
    if hasattr(model, "save_replay_buffer"):
        atomic_write(directory / names["replay_buffer"], model.save_replay_buffer)
    atomic_write(directory / names["model"], model.save)  # last: a model file means its companions exist


def _checkpoint_names(steps: int) -> dict[str, str]:
    return {
        "model": f"model_{steps}_steps.zip",
        "vecnormalize": f"model_vecnormalize_{steps}_steps.pkl",
        "replay_buffer": f"model_replay_buffer_{steps}_steps.pkl",
    }


def checkpoint_at(model_file: Path) -> tuple[Path, dict[str, str]] | None:
    """For a checkpoint's model file (``RUN/checkpoints/model_N_steps.zip``): its run directory and its
    files' names relative to that directory; None for any other path."""
    model_file = Path(model_file)
    match = _CHECKPOINT.match(model_file.name)
    if match is None or model_file.parent.name != CHECKPOINTS:
        return None
    names = _checkpoint_names(int(match.group(1)))
    return model_file.parent.parent, {key: f"{CHECKPOINTS}/{name}" for key, name in names.items()}


FINAL_NAMES = {"model": MODEL_FILE, "vecnormalize": VECNORMALIZE_FILE, "replay_buffer": REPLAY_BUFFER_FILE}


class Checkpoints(BaseCallback):
    """Every ``every`` steps: an atomic checkpoint, the oldest beyond ``keep`` removed, the run's state."""

    def __init__(self, run_dir: Path, every: int, keep: int, total: int) -> None:
        super().__init__()
        self.run_dir, self.every, self.keep, self.total = Path(run_dir), int(every), int(keep), int(total)
        self.next_save = self.every

    def _on_training_start(self) -> None:
        self.next_save = self.num_timesteps + self.every

    def _on_step(self) -> bool:
        if self.num_timesteps < self.next_save:
            return True
        self.next_save = self.num_timesteps + self.every
        directory = self.run_dir / CHECKPOINTS
        directory.mkdir(parents=True, exist_ok=True)
        save_model(self.model, self.model.get_vec_normalize_env(), directory, _checkpoint_names(self.num_timesteps))
        for steps in checkpoint_steps(self.run_dir)[: -self.keep]:
            for name in _checkpoint_names(steps).values():
                (directory / name).unlink(missing_ok=True)
        write_state(self.run_dir, "running", self.num_timesteps, self.total)
        return True


def clear_checkpoints(run_dir: Path) -> int:
    """Remove a run folder's checkpoints before a fresh (not resumed) run trains into it: left over from an
    earlier run, they would outrank the new run's (the newest by step count is kept, and resumed from).
    Returns how many files went."""
    directory = Path(run_dir) / CHECKPOINTS
    stale = [p for p in directory.iterdir() if p.is_file()] if directory.is_dir() else []
    for path in stale:
        path.unlink()
    return len(stale)


def checkpoint_steps(run_dir: Path) -> list[int]:
    """The step counts of the run's checkpoints, oldest first."""
    directory = Path(run_dir) / CHECKPOINTS
    found = [_CHECKPOINT.match(p.name) for p in directory.glob("model_*_steps.zip")] if directory.is_dir() else []
    return sorted(int(m.group(1)) for m in found if m)


@dataclass(frozen=True)
class ResumeState:
    """Where a run continues from: the model file, its companions (None where absent) and its step."""

    kind: str  # "final model" or "checkpoint"
    model: Path
    vecnormalize: Path | None
    replay_buffer: Path | None
    timesteps: int

    def describe(self) -> str:
        return f"resuming from the {self.kind} {self.model} at {self.timesteps} steps"


def _existing(path: Path) -> Path | None:
    return path if path.is_file() else None


def newest_state(run_dir: Path) -> ResumeState:
    """The newest complete state of a run directory: the final model or the latest checkpoint, whichever
    has more steps; FileNotFoundError (one line) when it has neither."""
    run_dir = Path(run_dir)
    candidates = []
    final = run_dir / MODEL_FILE
    if final.is_file():
        candidates.append(
            ResumeState(
                "final model",
                final,
                _existing(run_dir / VECNORMALIZE_FILE),
                _existing(run_dir / REPLAY_BUFFER_FILE),
                model_timesteps(final),
            )
        )
    steps = checkpoint_steps(run_dir)
    if steps:
        names = _checkpoint_names(steps[-1])
        directory = run_dir / CHECKPOINTS
        path = directory / names["model"]
        candidates.append(
            ResumeState(
                "checkpoint",
                path,
                _existing(directory / names["vecnormalize"]),
                _existing(directory / names["replay_buffer"]),
                model_timesteps(path),
            )
        )
    if not candidates:
        raise FileNotFoundError(
            f"{run_dir}: no {MODEL_FILE} and no checkpoint to resume from; start it again with --config"
        )
    return max(candidates, key=lambda c: c.timesteps)
