"""The benchmark's references, package data versioned with the task ids: per (env id, start), per evaluation
episode, the 0 of the normalised scale and its 1.

* 0: the trivial reference, the best fixed-amplitude cosine at omega_n (no feedback; its amplitude chosen on
  the tuning episodes), scored on the episode.
* 1: the best known, the best score anything has reached on the episode: a search with preview (MPPI that
  knows the episode's future) and every committed controller (baselines, MPPI, learned runs), refined. It is
  an estimate, not a bound: a score above 1 beats the best known, and the reference is then improved in a new
  references version (a new file), never rewritten in place. Each episode's best known comes with the action
  sequence that reached it (``best-known-actions-v<N>.npz``), so that replaying it checks the number.

A references file names the task revision (``swimmer_env.tasks.Task.revision``) it was measured at;
:func:`reference` refuses one of another revision or another version.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from ..tasks import get_task
from .protocol import EVALUATION_SEEDS

REFERENCES_VERSION = 13
DATA = Path(__file__).resolve().parent / "data"


def references_file(version: int = REFERENCES_VERSION) -> Path:
    return DATA / f"references-v{version}.json"


def actions_file(version: int = REFERENCES_VERSION) -> Path:
    return DATA / f"best-known-actions-v{version}.npz"


@dataclass(frozen=True)
class Reference:
    """One (env id, start)'s two ends, per evaluation episode, and where they come from."""

    env_id: str
    start: str
    task: str
    task_revision: int
    higher_is_better: bool
    zero: np.ndarray  # (episodes,) the trivial reference's scores
    one: np.ndarray  # (episodes,) the best known scores
    record: dict[str, Any]  # the file's entry: methods, parameters, sources, candidates

    def normalize(self, raw: np.ndarray) -> np.ndarray:
        """(runs, episodes) raw scores -> normalised: 0 the trivial reference, 1 the best known, per episode."""
        return (np.asarray(raw, dtype=float) - self.zero) / (self.one - self.zero)

    def beats_best_known(self, raw: np.ndarray, tolerance: float = 1e-9) -> np.ndarray:
        """(runs, episodes) bool: where a raw score is better than the episode's best known."""
        sign = 1.0 if self.higher_is_better else -1.0
        return sign * (np.asarray(raw, dtype=float) - self.one) > tolerance * np.maximum(1.0, np.abs(self.one))


@cache
def _load(path: str) -> dict[str, Any]:
    file = Path(path)
    if not file.is_file():
        raise FileNotFoundError(f"no benchmark references at {file} (python evaluate.py references --write makes them)")
    return json.loads(file.read_text())


def load_references(version: int = REFERENCES_VERSION, path: Path | None = None) -> dict[str, Any]:
    """The references file of ``version`` (or at ``path``), as written."""
    data = _load(str(path or references_file(version)))
    if data.get("references_version") != version:
        raise ValueError(f"{path or references_file(version)} holds references version "
                         f"{data.get('references_version')!r}; this package reads version {version}")  # fmt: skip
    return data


def reference(env_id: str, start: str, data: dict[str, Any] | None = None) -> Reference:
    """The references of (env id, start), checked against the installed task's revision and the protocol."""
    data = data or load_references()
    entry = next((e for e in data["entries"] if (e["env_id"], e["start"]) == (env_id, start)), None)
    if entry is None:
        have = sorted({f"{e['env_id']} (start {e['start']})" for e in data["entries"]})
        raise ValueError(f"references version {data['references_version']} has no {env_id} from start {start!r}; "
                         f"it has: {', '.join(have)}")  # fmt: skip
    revision = get_task(entry["task"]).revision
    if entry["task_revision"] != revision:
        raise ValueError(f"the references of {env_id} were measured at task revision {entry['task_revision']}; "
                         f"the installed {entry['task']} task is revision {revision}: use references made for it")  # fmt: skip
    if tuple(data["protocol"]["evaluation_seeds"]) != EVALUATION_SEEDS:
        raise ValueError("the references were measured on other evaluation seeds than this package's protocol")
    return Reference(
        env_id, start, entry["task"], revision, get_task(entry["task"]).higher_is_better,
        np.array(entry["zero"]["episode_scores"]), np.array(entry["best_known"]["episode_scores"]), entry,
    )  # fmt: skip


def best_known_actions(env_id: str, start: str, version: int = REFERENCES_VERSION) -> np.ndarray:
    """(episodes, steps) the actions that reached each episode's best known (replay them open loop)."""
    with np.load(actions_file(version)) as data:
        return np.array(data[f"{env_id}|{start}"], dtype=np.float64)
