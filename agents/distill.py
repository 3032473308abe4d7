"""The planner distilled: MPPI's actions taught to a policy network of PPO's shape by DAgger (Ross, Gordon and
Bagnell 2011, "A reduction of imitation learning and structured prediction to no-regret online learning").

Iteration 0 runs MPPI itself on fresh training episodes and records (observation, MPPI's action); each later
iteration lets the network act (MPPI's own action at a share ``expert_share ** i`` of the steps, the rest the
network's), MPPI labelling every state the network visits; the network is fitted again on everything gathered.
The network is the ``policy_net`` and ``action_net`` of an SB3 PPO model built from the PPO config of the same
task, its observations normalised by the data's mean and variance (a VecNormalize), so the result is a run
directory like any other (``agents.runs.load_run``, ``swimmer_env.benchmark.score``). With ``finetune_timesteps``
PPO then fine-tunes it on the task's reward (its actor from DAgger's network, its critic from scratch, the PPO
config's hyperparameters; ``critic_warmup`` steps fitting the critic alone first, the actor's exploration from
``finetune_log_std``, its learning rate ``finetune_learning_rate``): the run directory's model is the fine-tuned
one, distill.json records both stages.

    python train.py distill --config configs/tasks/printed_track_dagger.yaml --seed 0 --out trained/tasks/printed_track_dagger/seed0
    python train.py distill --config configs/tasks/printed_station_dagger.yaml --seed 0 --finetune-only   # stage 2 alone
"""

from __future__ import annotations

import inspect
import json
import sys
import time
from dataclasses import MISSING, asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.config import Experiment, load_config
from agents.inference import numpy_actor
from agents.planning import MPPISettings, mppi_cores, plan_step, reference_options
from agents.runs import MODEL_FILE, make_vec_env_from_config, save_config
from swimmer_env.batch import START_CHOICES
from swimmer_env.benchmark.episodes import env_actions
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.params import SwimmerParams
from swimmer_env.suggest import did_you_mean

EPISODE_SEED_BASE = 200_000  # DAgger's training episodes: seed 200000 + 10000 x run seed + ..., none evaluated


@dataclass(frozen=True)
class DistillConfig:
    """A DAgger run: the PPO config whose network and env it fills, and how the data is gathered and fitted."""

    network: str  # the PPO config (configs/tasks/<model>_<task>_ppo.yaml): env id, policy_kwargs, normalize
    iterations: int = 6  # DAgger iterations (the first: MPPI alone)
    episodes: int = 16  # training episodes per iteration and start
    expert_share: float = 0.5  # MPPI acts at this share ** iteration of the steps
    epochs: int = 30  # passes over the data gathered so far, per iteration
    batch_size: int = 256  # labels per gradient step of the fit
    learning_rate: float = 1e-3  # Adam's step size for the fit (mean squared error to MPPI's action)
    starts: tuple[str, ...] = ()  # the starts its episodes begin from (default: the env id's own)
    planner_samples: int | None = None  # MPPI's samples per step as it labels (None: the references' options)
    seeds: tuple[int, ...] = (0,)  # the runs `train.py distill` makes without --seed
    finetune_timesteps: int = 0  # PPO's env steps of fine-tuning after DAgger (0: none)
    critic_warmup: int = 0  # the first of them train PPO's new critic alone, the actor frozen (CriticWarmup)
    finetune_log_std: float | None = None  # the actor's log std as fine-tuning starts (None: the PPO config's)
    finetune_learning_rate: float | None = None  # PPO's learning rate while fine-tuning (None: the PPO config's)
    finetune_start: str | None = None  # the env's start while fine-tuning, e.g. stroke_or_rest (None: the PPO config's)
    second_finetune_timesteps: int = 0  # PPO's env steps of a second fine-tune, continuing the first (0: none)
    second_finetune_learning_rate: float | None = None  # its learning rate (None: the first fine-tune's)

    @classmethod
    def load(cls, path: str | Path) -> DistillConfig:
        """The file's config, checked: an unknown key or a value of the wrong kind is a one-line ValueError."""
        if not Path(path).is_file():
            raise FileNotFoundError(f"{path}: no such DAgger config")
        raw = yaml.safe_load(Path(path).read_text()) or {}
        names = [f.name for f in fields(cls)]
        for key in raw:
            if key not in names:
                raise ValueError(
                    f"{path}: {key}: unknown key;{did_you_mean(key, names)} (every key: agents/distill.py)"
                )
        if "network" not in raw:
            raise ValueError(f"{path}: network: missing (the PPO config whose network it fills)")
        config = cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in raw.items()})
        _check_values(config, path)
        algo = load_config(config.network).algo
        if algo != "ppo":  # DAgger fills PPO's policy_net and action_net, and the fine-tune is PPO's
            raise ValueError(
                f"{path}: network: {config.network} has algo {algo}; DAgger fills a PPO network (algo: ppo)"
            )
        return config


def _check_values(config: DistillConfig, path: str | Path) -> None:
    """A one-line ValueError for the first value out of its range."""
    positive = ("iterations", "episodes", "epochs", "batch_size")
    if any(not isinstance(getattr(config, k), int) or getattr(config, k) < 1 for k in positive):
        raise ValueError(f"{path}: {', '.join(positive)} must be whole numbers >= 1")
    samples = config.planner_samples
    if samples is not None and (isinstance(samples, bool) or not isinstance(samples, int) or samples < 2):
        raise ValueError(f"{path}: planner_samples must be a whole number >= 2 or null, got {samples!r}")
    for key in ("finetune_timesteps", "critic_warmup", "second_finetune_timesteps"):
        if not isinstance(getattr(config, key), int) or getattr(config, key) < 0:
            raise ValueError(f"{path}: {key} must be a whole number >= 0, got {getattr(config, key)!r}")
    if config.critic_warmup > config.finetune_timesteps:
        raise ValueError(f"{path}: critic_warmup ({config.critic_warmup}) exceeds finetune_timesteps "
                         f"({config.finetune_timesteps}): it is the first part of them")  # fmt: skip
    if config.second_finetune_timesteps and not config.finetune_timesteps:
        raise ValueError(f"{path}: second_finetune_timesteps needs finetune_timesteps > 0: it continues that one")
    for key in ("finetune_log_std", "finetune_learning_rate", "second_finetune_learning_rate"):
        value = getattr(config, key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))):
            raise ValueError(f"{path}: {key} must be a number, got {value!r}")
    for key in ("finetune_learning_rate", "second_finetune_learning_rate"):
        if getattr(config, key) is not None and not getattr(config, key) > 0:
            raise ValueError(f"{path}: {key} must be > 0, got {getattr(config, key)!r}")
    if not 0.0 <= config.expert_share <= 1.0:
        raise ValueError(f"{path}: expert_share must lie in [0, 1], got {config.expert_share!r}")
    if config.finetune_start is not None and config.finetune_start not in START_CHOICES:
        raise ValueError(
            f"{path}: finetune_start must be one of {START_CHOICES} or null, got {config.finetune_start!r}"
        )


def config_keys_markdown() -> str:
    """The DAgger config's keys as a Markdown table, from ``DistillConfig``'s fields and their comments (the
    generated section of docs/training.md)."""
    notes = {}
    for line in inspect.getsource(DistillConfig).splitlines():
        name, _, comment = line.strip().partition("#")
        if ":" in name and comment and not name.startswith(("def", "@", "class", '"')):
            notes[name.split(":")[0].strip()] = comment.strip()
    rows = ["| key | default | what it sets |", "|---|---|---|"]
    for f in fields(DistillConfig):
        default = "required" if f.default is MISSING else f"`{f.default!r}`"
        rows.append(f"| `{f.name}` | {default} | {notes.get(f.name, '')} |")
    return "\n".join(rows)


@dataclass
class Labels:
    """States and MPPI's action at each: observations (n, k) float32, actions (n,)."""

    observations: np.ndarray
    actions: np.ndarray
    planner_steps: int  # control steps MPPI planned for them (one per label)
    seconds: float


def label_episodes(env_id: str, start: str, seeds: list[int], follow=None, share: float = 1.0,
                   seed: int = 0, samples: int | None = None) -> Labels:  # fmt: skip
    """One episode per seed of the task id from ``start``: MPPI (at the references' options for the task id's
    own start, whichever ``start`` is, so that committed runs repeat; with ``samples`` per step where given)
    plans at every step and labels the state; the plant follows MPPI at ``share`` of the steps and
    ``follow(observations)`` at the rest."""
    bench = benchmark_id(env_id)
    settings = MPPISettings(**reference_options(env_id, bench.start, samples))
    plant, planner = mppi_cores(SwimmerParams(model=bench.model), bench.task, seeds, start, "speed", settings.samples)
    rng, mix = np.random.default_rng(seed), np.random.default_rng(seed + 1)
    plan = np.zeros((len(seeds), settings.horizon))
    observations, actions = [], []
    started = time.perf_counter()
    for _ in range(bench.steps):
        obs = plant.observations().astype(np.float32)
        plan = plan_step(plant, planner, plan, rng, settings)
        label = env_actions(plan[:, 0])
        action = label
        if follow is not None:
            learner = env_actions(np.clip(np.asarray(follow(obs), np.float64).reshape(-1), -1, 1))
            action = np.where(mix.random(len(seeds)) < share, label, learner)
        plant.step_clipped(action)
        observations.append(obs)
        actions.append(label)
        plan = np.concatenate([plan[:, 1:], plan[:, -1:]], axis=1)
    obs, act = np.concatenate(observations), np.concatenate(actions)
    keep = np.all(np.isfinite(obs), axis=1) & np.isfinite(act)
    return Labels(obs[keep], act[keep], len(seeds) * bench.steps, time.perf_counter() - started)


def fit(model: Any, observations: np.ndarray, actions: np.ndarray, config: DistillConfig, seed: int) -> float:
    """The PPO model's mean action (policy_net, action_net) fitted to the labels by mean squared error on
    already normalised observations; the last epoch's mean loss."""
    import torch

    policy = model.policy
    parameters = [*policy.mlp_extractor.policy_net.parameters(), *policy.action_net.parameters()]
    optimizer = torch.optim.Adam(parameters, lr=config.learning_rate)
    x, y = torch.as_tensor(observations), torch.as_tensor(actions, dtype=torch.float32)[:, None]
    generator = torch.Generator().manual_seed(seed)
    loss_sum = 0.0
    for _ in range(config.epochs):
        order, loss_sum = torch.randperm(len(x), generator=generator), 0.0
        for batch in order.split(config.batch_size):
            mean = policy.action_net(policy.mlp_extractor.policy_net(x[batch]))
            loss = torch.mean((mean - y[batch]) ** 2)
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            loss_sum += loss.item() * len(batch)
    return loss_sum / len(x)


def _normalized(venv: Any, observations: np.ndarray) -> np.ndarray:
    """The data's statistics set as the VecNormalize's, and the observations through them (as load_run does)."""
    venv.obs_rms.mean = observations.mean(axis=0).astype(np.float64)
    venv.obs_rms.var = observations.var(axis=0).astype(np.float64)
    venv.obs_rms.count = float(len(observations))
    return venv.normalize_obs(observations).astype(np.float32)


def _build(network: Experiment, seed: int):
    """The PPO model and VecNormalize of the network's config (the env only gives the spaces)."""
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.training import build_model  # the train extra (SB3), needed only here

    venv = VecNormalize(
        make_vec_env_from_config(network, network.n_envs, EPISODE_SEED_BASE), **(network.normalize or {})
    )
    return build_model(network, venv, seed, None), venv


def _learner(model: Any, venv: Any):
    """The network as it stands, on raw observations (normalised with the statistics of now)."""
    actor, mean, var, clip = numpy_actor(model), venv.obs_rms.mean.copy(), venv.obs_rms.var.copy(), venv.clip_obs
    return lambda obs: actor(np.clip((obs - mean) / np.sqrt(var + venv.epsilon), -clip, clip).astype(np.float32))


def distill(config: DistillConfig, seed: int, out: Path) -> dict[str, Any]:
    """DAgger for one seed into the run directory ``out``: model.zip, vecnormalize.pkl, config.yaml (the PPO
    network's, its seed set), distill.json (the iterations, the planner's labels and time) and train_time.txt.
    Torch fits on one thread, as training does: two runs side by side on two cores otherwise oversubscribe them
    (the printed tracking's 10 iterations: 285 s with a core to itself, 941-1248 s beside another run)."""
    import torch  # the train extra, needed only here

    from agents.checkpoints import FINAL_NAMES, save_model  # the train extra (SB3), needed only here

    torch.set_num_threads(1)
    network = load_config(config.network).with_seed(seed, load_config(config.network).n_timesteps)
    env_id, started = network.env.id, time.perf_counter()
    starts = list(config.starts) or [benchmark_id(env_id).start]
    model, venv = _build(network, seed)
    gathered: list[Labels] = []
    history = []
    for i in range(config.iterations):
        follow = None if i == 0 else _learner(model, venv)
        for j, start in enumerate(starts):
            base = EPISODE_SEED_BASE + 10_000 * seed + (i * len(starts) + j) * config.episodes
            seeds = list(range(base, base + config.episodes))
            share, samples = config.expert_share**i, config.planner_samples
            gathered.append(label_episodes(env_id, start, seeds, follow, share, seed=base, samples=samples))
        observations = np.concatenate([g.observations for g in gathered])
        actions = np.concatenate([g.actions for g in gathered])
        loss = fit(model, _normalized(venv, observations), actions, config, seed + i)
        history.append({"iteration": i, "labels": len(actions), "expert_share": config.expert_share**i, "loss": loss})
        print(f"distill seed {seed}: iteration {i + 1} of {config.iterations}, {len(actions)} labels, fit loss "
              f"{loss:.3g}, {time.perf_counter() - started:.0f} s", file=sys.stderr, flush=True)  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    save_model(model, venv, out, FINAL_NAMES)
    save_config(network, out / "config.yaml")
    record = {"config": asdict(config), "seed": seed, "env_id": env_id, "starts": starts, "history": history,
              "planner_steps": sum(g.planner_steps for g in gathered),
              "planner_seconds": sum(g.seconds for g in gathered), "wall_clock_s": time.perf_counter() - started}  # fmt: skip
    _write_record(out, record)
    return finetune(config, seed, out) if config.finetune_timesteps else record


def _write_record(out: Path, record: dict[str, Any]) -> None:
    """distill.json, and train_time.txt: both stages' wall clock and env steps (MPPI's labels, PPO's steps)."""
    (out / "distill.json").write_text(json.dumps(record, indent=1) + "\n")
    phases = [record[key] for key in ("finetune", "second_finetune") if key in record]
    wall = record["wall_clock_s"] + sum(phase["wall_clock_s"] for phase in phases)
    steps = record["planner_steps"] + sum(phase["timesteps"] for phase in phases)
    (out / "train_time.txt").write_text(f"wall_clock_s: {wall:.1f}\ntimesteps: {steps}\n")


def finetune(config: DistillConfig, seed: int, out: Path) -> dict[str, Any]:
    """Stage 2: PPO fine-tunes the DAgger run in ``out`` for ``config.finetune_timesteps`` env steps (as
    ``train.py --resume``: the run's model, statistics and config), then, with ``second_finetune_timesteps``,
    continues it at ``second_finetune_learning_rate``; each phase the run has not had yet runs, and
    distill.json records it."""
    record = json.loads((out / "distill.json").read_text())
    second = config.second_finetune_timesteps
    if "finetune" in record and (not second or "second_finetune" in record):
        raise ValueError(f"{out}: already fine-tuned ({record['finetune']['timesteps']} steps)")
    if "finetune" not in record:
        record["finetune"] = _first_finetune(config, seed, out)
        _write_record(out, record)
    if second:
        record["second_finetune"] = _second_finetune(config, seed, out)
        _write_record(out, record)
    return record


def _second_finetune(config: DistillConfig, seed: int, out: Path) -> dict[str, Any]:
    """The fine-tuned run continued for ``second_finetune_timesteps`` more env steps, its rate set where given."""
    from agents.checkpoints import model_timesteps  # imports SB3 (the train extra), needed only here
    from agents.training import train  # the train extra (SB3), needed only here

    before = model_timesteps(out / MODEL_FILE)
    if config.second_finetune_learning_rate is not None:
        _finetune_start(out, None, config.second_finetune_learning_rate)
    result = train(load_config(out / "config.yaml"), out, seed, config.second_finetune_timesteps, resume=True)
    return {"timesteps": result.num_timesteps - before, "learning_rate": config.second_finetune_learning_rate,
            "wall_clock_s": result.wall_clock_s}  # fmt: skip


def _first_finetune(config: DistillConfig, seed: int, out: Path) -> dict[str, Any]:
    """PPO's first fine-tune of the DAgger network: its critic warm-up, start, exploration and rate."""
    from agents.training import train  # the train extra (SB3), needed only here

    network = load_config(out / "config.yaml")
    if config.finetune_start is not None:
        kwargs = {**network.env.kwargs, "start": config.finetune_start}
        network = replace(network, env=replace(network.env, kwargs=kwargs))
    if config.finetune_log_std is not None or config.finetune_learning_rate is not None:
        _finetune_start(out, config.finetune_log_std, config.finetune_learning_rate)
    result = train(network, out, seed, config.finetune_timesteps, resume=True, critic_warmup=config.critic_warmup)
    return {"timesteps": result.num_timesteps, "critic_warmup": config.critic_warmup,
            "log_std": config.finetune_log_std, "learning_rate": config.finetune_learning_rate,
            "start": network.env.env_kwargs.get("start"), "wall_clock_s": result.wall_clock_s}  # fmt: skip


def _finetune_start(out: Path, log_std: float | None, learning_rate: float | None) -> None:
    """The run's PPO model with its actor's log std and its learning rate set where given (DAgger fits only the
    mean; the PPO config's log_std_init and learning rate are a from-scratch run's)."""
    from stable_baselines3 import PPO

    from agents.checkpoints import atomic_write  # imports SB3 (the train extra), needed only here

    model = PPO.load(out / MODEL_FILE, device="cpu")
    if log_std is not None:
        model.policy.log_std.data.fill_(float(log_std))
    if learning_rate is not None:
        model.learning_rate = float(learning_rate)
        model._setup_lr_schedule()
    atomic_write(out / MODEL_FILE, model.save)
