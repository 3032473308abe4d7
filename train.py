#!/usr/bin/env python
"""Train a Stable-Baselines3 agent on any registered env id (the config's env.id) from a YAML config.

    python train.py --config configs/ppo_speed.yaml [--seed N] [--timesteps N] [--out runs/NAME]
                    [--set hyperparams.learning_rate=1e-4 ...] [--no-progress] [--stop-at F [--stop-every K]]
    python train.py --resume runs/NAME [--timesteps N]
    python train.py sweep --config CONFIG --search configs/search/ppo.yaml --trials N [--storage URL] [--study NAME] [--n-jobs K]
    python train.py seeds --config CONFIG --seeds 0-9 [--storage URL]
    python train.py distill --config configs/tasks/NAME_dagger.yaml [--seed N] --out DIR [--finetune-only]   (MPPI by DAgger)

The run directory receives model.zip, vecnormalize.pkl (when the config normalizes), config.yaml
(resolved, overrides included), best_model.zip and eval/evaluations.npz (EvalCallback),
checkpoints/, monitor/ and tb/ (TensorBoard). Ctrl-C saves the model and statistics and exits cleanly.
With --stop-at F, training ends once the deterministic policy's steady speed reaches F times the best
direct speed committed for the vehicle (docs/**/optimize.json), checked every K env steps by one batched
rollout; stop.json records the target and every check.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))  # agents/ and swimmer_env/ beside this file


# The handlers import agents.* inside the functions: they need the train extra (SB3, torch, Optuna), which
# --help and the argument checks do not.


def _parse(argv: list[str]) -> argparse.Namespace:
    usage = "train.py [sweep | seeds | distill] (--config CONFIG | --resume RUN_DIR) [options]"
    parser = argparse.ArgumentParser(
        description=__doc__, usage=usage, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--config", help="experiment YAML (configs/*.yaml)")
    source.add_argument("--resume", metavar="RUN_DIR", help="continue a run directory")
    parser.add_argument("--seed", type=int, help="seed (default: the config's first seed)")
    parser.add_argument("--timesteps", type=int, help="total env steps (with --resume: additional steps)")
    parser.add_argument("--out", help="run directory (default runs/<config>/seed<N>)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a config key")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--verbose", type=int, default=0, help="SB3's verbosity (0 quiet, 1 info, 2 debug)")
    _stop_arguments(parser)
    return parser.parse_args(argv)


def _stop_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--stop-at",
        type=float,
        metavar="F",
        help="stop when the deterministic policy's steady speed reaches F x the vehicle's best direct speed",
    )
    parser.add_argument(
        "--stop-every",
        type=int,
        metavar="K",
        help="env steps between --stop-at checks (default: the config's eval.stop_every, else eval.freq)",
    )


def _stop_target(config, args: argparse.Namespace):
    """The --stop-at target for the config's vehicle, or None; ValueError for a bad one."""
    if args.stop_at is None:
        if args.stop_every is not None:
            raise ValueError("--stop-every needs --stop-at")
        return None
    from agents.solve import stop_target

    every = args.stop_every if args.stop_every is not None else config.eval.stop_interval
    return stop_target(config, args.stop_at, every)


def _study_parser(command: str) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=f"train.py {command}")
    parser.add_argument("--config", required=True)
    if command == "sweep":
        parser.add_argument("--search", required=True, help="search space YAML (configs/search/*.yaml)")
        parser.add_argument("--trials", type=int, required=True, help="trials in the study (enqueued by its creator)")
        parser.add_argument(
            "--objective",
            choices=["return", "time-to-solve"],
            default="return",
            help="maximize the last evaluation's mean return, or minimize the training time to --stop-at",
        )
        parser.add_argument("--stop-at", type=float, default=0.98, help="time-to-solve: the fraction of the optimum")
        parser.add_argument(
            "--stop-every", type=int, default=0, help="time-to-solve: steps between checks (0: the config's)"
        )
        parser.add_argument(
            "--time-limit", type=float, default=60.0, help="time-to-solve: seconds before a run gives up"
        )
        parser.add_argument(
            "--trial-seeds", default=None, help="time-to-solve: train each trial on these seeds (e.g. 0-2) and average"
        )
    else:
        parser.add_argument("--seeds", required=True, help="e.g. 0-9 or 1,3,5 (one trial per seed)")
    parser.add_argument("--storage", help="SQLAlchemy URL (default: sqlite:///<runs>/<study>/study.db)")
    parser.add_argument("--study", help="study name (default: from the config and search file)")
    parser.add_argument("--n-jobs", type=int, default=1, help="worker processes started by this command")
    parser.add_argument("--timesteps", type=int, help="training steps per trial (default: the config's)")
    parser.add_argument("--runs", type=Path, default=Path("runs/studies"), help="where trial run directories go")
    parser.add_argument("--heartbeat", type=int, default=10, help="heartbeat interval in seconds")
    parser.add_argument(
        "--grace", type=int, default=30, help="seconds without heartbeat before a trial is failed and retried"
    )
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    return parser


def _study_plan(command: str, args: argparse.Namespace):
    """(raw config with overrides, search space, enqueued trials, default study name); raises
    ConfigError or ValueError for anything wrong, before anything runs."""
    from agents.config import load_raw, validate
    from agents.study import config_point, load_search_space, parse_seeds

    raw = load_raw(args.config, args.set)  # read once: the trials sample on top of it
    config = validate(raw, args.config)  # the base config is checked before anything runs
    if getattr(args, "objective", "return") == "time-to-solve":
        from agents.solve import stop_target

        if not args.time_limit > 0 or args.stop_every < 0:
            raise ValueError("--time-limit must be > 0 and --stop-every >= 0")
        if args.trial_seeds:
            parse_seeds(args.trial_seeds)
        every = args.stop_every or config.eval.stop_interval
        stop_target(config, args.stop_at, every, args.time_limit)
    if command == "sweep":
        if args.trials < 1:
            raise ValueError("--trials must be >= 1")
        space = load_search_space(args.search)
        enqueue = [config_point(raw, space)] + [{} for _ in range(args.trials - 1)]
        default_name = f"{Path(args.config).stem}-{Path(args.search).stem}"
    else:
        space, enqueue = None, [{"seed": s} for s in parse_seeds(args.seeds)]
        default_name = f"{Path(args.config).stem}-seeds"
    if args.n_jobs < 1 or args.heartbeat < 1 or args.grace <= args.heartbeat:
        raise ValueError("--n-jobs >= 1, --heartbeat >= 1 and --grace > --heartbeat are required")
    return raw, space, enqueue, default_name


def _spawn_workers(command: str, argv: list[str], url: str, name: str, n_jobs: int) -> int:
    """The same command for every worker, without --n-jobs K / --n-jobs=K, on one storage and study."""
    import subprocess

    child, skip = [], False
    for arg in argv:
        if skip or arg.startswith("--n-jobs="):
            skip = False
            continue
        if arg == "--n-jobs":
            skip = True
            continue
        child.append(arg)
    if "--storage" not in child:
        child += ["--storage", url]
    if "--study" not in child:
        child += ["--study", name]
    procs = [subprocess.Popen([sys.executable, __file__, command, *child]) for _ in range(n_jobs)]
    return max(p.wait() for p in procs)


def _study_main(command: str, argv: list[str]) -> int:
    """train.py sweep | seeds: Optuna studies on SQLite (default) or any SQLAlchemy URL."""
    from agents.config import ConfigError
    from agents.study import make_storage, open_study, parse_seeds, run_worker, trial_objective

    args = _study_parser(command).parse_args(argv)
    try:
        raw, space, enqueue, default_name = _study_plan(command, args)
    except (ConfigError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    name = args.study or default_name
    root = args.runs / name
    root.mkdir(parents=True, exist_ok=True)
    url = args.storage or f"sqlite:///{(root / 'study.db').resolve()}"
    if args.n_jobs > 1:
        return _spawn_workers(command, argv, url, name, args.n_jobs)
    storage = make_storage(url, args.heartbeat, args.grace)
    objective = getattr(args, "objective", "return")
    study, created = open_study(storage, name, enqueue, objective=objective, prune=command == "sweep")
    print(f"{'created' if created else 'joined'} study {name!r} on {url.split('@')[-1]}", flush=True)
    stop = None
    if objective == "time-to-solve":
        seeds = parse_seeds(args.trial_seeds) if args.trial_seeds else None
        stop = {"fraction": args.stop_at, "every": args.stop_every, "time_limit_s": args.time_limit, "seeds": seeds}
    ran = run_worker(study, trial_objective(raw, args.config, root, space, args.timesteps, stop))
    print(f"worker done: ran {ran} trial(s)")
    return 0


@dataclass(frozen=True)
class Launch:
    """One training run as train.py works it out, once: the config (loaded once, overrides applied), the run
    directory, the seed, the steps to train, the --stop-at target, and whether it continues a run."""

    config: Any  # agents.config.Experiment
    run_dir: Path
    seed: int
    timesteps: int
    stop: Any  # agents.solve.StopTarget or None
    resume: bool


def _launch(args: argparse.Namespace) -> Launch | None:
    """The run of ``--config`` (a new run directory) or ``--resume RUN_DIR`` (continued from its newest
    complete state: the final model or the latest checkpoint, by --timesteps, default up to n_timesteps);
    None when a resumed run has nothing left to train. ValueError, ConfigError or FileNotFoundError for bad
    input, before anything trains."""
    from agents.checkpoints import newest_state, remove_orphaned_temporaries
    from agents.config import load_config

    run_dir = Path(args.resume) if args.resume else None
    if run_dir is not None and not (run_dir / "config.yaml").is_file():
        raise FileNotFoundError(f"{run_dir}: not a run directory (no config.yaml); start a run with --config")
    config = load_config(run_dir / "config.yaml" if run_dir else args.config, args.set)
    stop = _stop_target(config, args)
    if run_dir is not None:
        remove_orphaned_temporaries(run_dir)  # a kill in the middle of a save leaves its temporary
        done = newest_state(run_dir).timesteps
        remaining = args.timesteps if args.timesteps is not None else config.n_timesteps - done
        if remaining <= 0:
            print(f"{run_dir}: already trained {done} of {config.n_timesteps} steps; pass --timesteps to go on")
            return None
        return Launch(config, run_dir, config.seeds[0], remaining, stop, resume=True)
    seed = args.seed if args.seed is not None else config.seeds[0]
    if seed < 0:
        raise ValueError("--seed must be >= 0")
    timesteps = args.timesteps if args.timesteps is not None else config.n_timesteps
    if timesteps < 1:
        raise ValueError("--timesteps must be >= 1")
    out = Path(args.out) if args.out else Path("runs") / Path(args.config).stem / f"seed{seed}"
    return Launch(config, out, seed, timesteps, stop, resume=False)


def _train(args: argparse.Namespace) -> int:
    """train.py --config CONFIG | --resume RUN_DIR: one launch, one call of agents.training.train."""
    from stable_baselines3 import PPO  # noqa: F401  (fail early if training extras are missing)

    from agents.training import train

    launch = _launch(args)
    if launch is None:
        return 0
    progress, verbose = not args.no_progress, args.verbose
    c = launch
    return train(c.config, c.run_dir, c.seed, c.timesteps, progress, verbose, resume=c.resume, stop=c.stop).status


def _distill_main(argv: list[str]) -> int:
    """train.py distill: MPPI taught to a network of PPO's shape by DAgger (agents.distill), one run per seed."""
    parser = argparse.ArgumentParser(prog="train.py distill", description=_distill_main.__doc__)
    parser.add_argument("--config", required=True, help="DAgger YAML (configs/tasks/*_dagger.yaml)")
    parser.add_argument("--seed", type=int, help="one seed (default: every seed of the config)")
    parser.add_argument("--out", help="run directory for --seed (default trained/tasks/<config>/seed<N>)")
    parser.add_argument("--finetune-only", action="store_true",
                        help="only PPO's fine-tuning of a run whose DAgger stage is done: the phases it has not had")  # fmt: skip
    args = parser.parse_args(argv)
    from agents.distill import DistillConfig, distill, finetune

    try:
        config = DistillConfig.load(args.config)
    except (FileNotFoundError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    for seed in [args.seed] if args.seed is not None else list(config.seeds):
        out = (
            Path(args.out)
            if args.out and args.seed is not None
            else Path("trained/tasks") / Path(args.config).stem / f"seed{seed}"
        )
        if args.finetune_only and not config.finetune_timesteps:
            print(f"error: {args.config}: --finetune-only needs finetune_timesteps > 0", file=sys.stderr)
            return 2
        record = finetune(config, seed, out) if args.finetune_only else distill(config, seed, out)
        steps = sum(record[key]["timesteps"] for key in ("finetune", "second_finetune") if key in record)
        tuned = f", fine-tuned {steps} steps" if "finetune" in record else ""
        print(f"saved {out}: {record['planner_steps']} labels in {record['wall_clock_s']:.0f} s{tuned}")
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] in ("sweep", "seeds"):
        return _study_main(argv[0], argv[1:])
    if argv and argv[0] == "distill":
        return _distill_main(argv[1:])
    args = _parse(argv)
    from agents.config import ConfigError

    try:
        return _train(args)
    except (ConfigError, FileNotFoundError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:  # before training started (imports, env set-up): nothing to save
        print("\ninterrupted before training started; nothing saved", file=sys.stderr)
        sys.exit(130)
