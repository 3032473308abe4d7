"""The benchmark's protocol: which episodes a policy is scored on, and how they run.

Every task id is scored on the same EVALUATION_SEEDS: episode i starts as
``gymnasium.make(env_id).reset(seed=EVALUATION_SEEDS[i])`` (the id's own start unless ``start`` names
another), runs the id's registered number of steps with the policy's deterministic actions, and is scored by
its task's ``Task.score`` on what it recorded. Free parameters of baselines and planners are chosen on
TUNING_SEEDS; training draws its episodes from its own seeds (``seed + i`` for env i of a run, below
EVALUATION_SEEDS[0]) and studies from STUDY_SEED_BASE up. None of them draws an evaluation seed
(tests/test_benchmark.py checks it by watching every seed a training run, a tuning grid and a search draws).
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym

import swimmer_env

from ..suggest import did_you_mean
from ..tasks import Task, get_task

TUNING_SEEDS: tuple[int, ...] = tuple(range(8))
EVALUATION_SEEDS: tuple[int, ...] = tuple(range(1000, 1016))
STUDY_SEED_BASE = 10000  # a study's evaluation episodes (agents.study): seeds 10000 and up
DETERMINISTIC = True  # a stochastic policy is scored by its deterministic action (its mean, or its mode)
CHECKPOINT = "final"  # a run is scored by its final model, never its best evaluation checkpoint


@dataclass(frozen=True)
class BenchmarkId:
    """An env id as the benchmark reads it: its physics model, its task and its default start."""

    env_id: str
    model: str
    task: str
    start: str
    steps: int

    @property
    def task_class(self) -> type[Task]:
        return get_task(self.task)


def benchmark_id(env_id: str) -> BenchmarkId:
    """The task id ``env_id`` (``swimmer_env:`` prefix allowed), with a one-line error for any other."""
    bare = env_id.split(":", 1)[1] if env_id.startswith("swimmer_env:") else env_id
    ids = swimmer_env.env_ids()
    scored = [i for i, (_, task) in ids.items() if get_task(task).baselines]
    if bare not in scored:
        raise ValueError(
            f"{env_id!r} is not a benchmark task id;{did_you_mean(bare, scored)} allowed: {', '.join(scored)}"
        )
    model, task = ids[bare]
    return BenchmarkId(bare, model.name, task, get_task(task).starts[0], gym.spec(bare).max_episode_steps)


def training_seed(seed: int, n_envs: int) -> int:
    """The first env seed of a training (or training-evaluation) VecEnv of ``n_envs`` envs seeded ``seed``,
    ``seed + 1``, ...: ``seed`` itself unless that range would hold an evaluation seed, then ``seed`` moved
    100,000 up, so that no training episode is an evaluation episode (a resumed run seeds at ``seed +
    timesteps``, which may fall anywhere)."""
    low, high = EVALUATION_SEEDS[0], EVALUATION_SEEDS[-1]
    return seed + 100_000 if seed <= high and seed + n_envs - 1 >= low else seed
