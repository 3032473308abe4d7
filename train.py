#!/usr/bin/env python
"""Train a Stable-Baselines3 agent on SizeChangingSwimmer-v0 from a YAML config.

    python train.py --config configs/ppo_speed.yaml [--seed N] [--timesteps N] [--out runs/NAME]
                    [--set hyperparams.learning_rate=1e-4 ...] [--no-progress]
    python train.py --resume runs/NAME [--timesteps N]

The run directory receives model.zip, vecnormalize.pkl (when the config normalizes), config.yaml
(resolved, overrides included), best_model.zip and eval/evaluations.npz (EvalCallback),
checkpoints/, monitor/ and tb/ (TensorBoard). Ctrl-C saves the model and statistics and exits cleanly.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any


def _parse(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--config", help="experiment YAML (configs/*.yaml)")
    source.add_argument("--resume", metavar="RUN_DIR", help="continue a run directory")
    parser.add_argument("--seed", type=int, help="seed (default: the config's first seed)")
    parser.add_argument("--timesteps", type=int, help="total env steps (with --resume: additional steps)")
    parser.add_argument("--out", help="run directory (default runs/<config>/seed<N>)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a config key")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--verbose", type=int, default=0)
    return parser.parse_args(argv)


def _policy_kwargs(config: dict[str, Any]) -> dict[str, Any]:
    import torch.nn as nn

    kwargs = dict(config["policy_kwargs"])
    activations = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU}
    if "activation_fn" in kwargs:
        kwargs["activation_fn"] = activations[kwargs["activation_fn"]]
    return kwargs


def _hyperparams(config: dict[str, Any]) -> dict[str, Any]:
    from agents.config import parse_schedule

    params = dict(config["hyperparams"])
    for key in ("learning_rate", "clip_range"):
        if key in params:
            params[key] = parse_schedule(params[key])
    if isinstance(params.get("train_freq"), list):
        params["train_freq"] = tuple(params["train_freq"])
    return params


def train(
    config: dict[str, Any],
    run_dir: Path,
    seed: int,
    total_timesteps: int,
    progress: bool,
    verbose: int,
    resume: bool = False,
) -> int:
    import torch
    from stable_baselines3.common.callbacks import CallbackList, CheckpointCallback, EvalCallback
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.config import algorithm_class
    from agents.runs import MODEL_FILE, VECNORMALIZE_FILE, make_vec_env_from_config, save_config

    torch.set_num_threads(1)
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "monitor").mkdir(exist_ok=True)
    config = dict(config)
    config["seeds"] = [seed] + [s for s in config["seeds"] if s != seed] if not resume else config["seeds"]
    config["n_timesteps"] = total_timesteps if not resume else config["n_timesteps"]
    save_config(config, run_dir / "config.yaml")

    venv = make_vec_env_from_config(config, config["n_envs"], seed, str(run_dir / "monitor"))
    eval_env = make_vec_env_from_config(config, 1, seed + 10_000)
    normalize = config["normalize"]
    if normalize:
        if resume and (run_dir / VECNORMALIZE_FILE).is_file():
            venv = VecNormalize.load(str(run_dir / VECNORMALIZE_FILE), venv)
        else:
            venv = VecNormalize(venv, **normalize)
        eval_env = VecNormalize(eval_env, training=False, norm_obs=normalize.get("norm_obs", True), norm_reward=False)

    cls = algorithm_class(config["algo"])
    if resume:
        model = cls.load(run_dir / MODEL_FILE, env=venv, device="cpu", tensorboard_log=str(run_dir / "tb"))
        buffer = run_dir / "replay_buffer.pkl"
        if hasattr(model, "load_replay_buffer") and buffer.is_file():
            model.load_replay_buffer(buffer)
    else:
        model = cls(
            config["policy"],
            venv,
            seed=seed,
            device="cpu",
            verbose=verbose,
            tensorboard_log=str(run_dir / "tb"),
            policy_kwargs=_policy_kwargs(config),
            **_hyperparams(config),
        )
    n_envs = config["n_envs"]
    callbacks = CallbackList(
        [
            EvalCallback(
                eval_env,
                n_eval_episodes=config["eval"]["episodes"],
                eval_freq=max(config["eval"]["freq"] // n_envs, 1),
                best_model_save_path=str(run_dir),
                log_path=str(run_dir / "eval"),
                deterministic=True,
                verbose=verbose,
            ),
            CheckpointCallback(
                save_freq=max(config["checkpoint_freq"] // n_envs, 1),
                save_path=str(run_dir / "checkpoints"),
                name_prefix="model",
                save_vecnormalize=bool(normalize),
            ),
        ]
    )

    def save() -> None:
        model.save(run_dir / MODEL_FILE)
        if normalize:
            venv.save(str(run_dir / VECNORMALIZE_FILE))
        if hasattr(model, "save_replay_buffer"):
            model.save_replay_buffer(run_dir / "replay_buffer.pkl")  # for --resume; not part of trained/

    start = time.time()
    status = 0
    try:
        model.learn(
            total_timesteps=total_timesteps,
            callback=callbacks,
            progress_bar=progress,
            tb_log_name="run",
            reset_num_timesteps=not resume,
        )
    except KeyboardInterrupt:
        print(f"\ninterrupted at {model.num_timesteps} steps: saving to {run_dir}", file=sys.stderr)
        status = 130
    finally:
        save()
        (run_dir / "train_time.txt").write_text(
            f"wall_clock_s: {time.time() - start:.1f}\ntimesteps: {model.num_timesteps}\n"
        )
    print(f"saved {run_dir / MODEL_FILE} after {model.num_timesteps} steps in {time.time() - start:.0f} s")
    return status


def main(argv: list[str] | None = None) -> int:
    args = _parse(sys.argv[1:] if argv is None else argv)
    from agents.config import ConfigError, load_config

    try:
        if args.resume:
            run_dir = Path(args.resume)
            config = load_config(run_dir / "config.yaml", args.set)
            import zipfile

            from stable_baselines3 import PPO  # noqa: F401  (fail early if training extras are missing)

            with zipfile.ZipFile(run_dir / "model.zip") as archive:
                done = int(__import__("json").loads(archive.read("data")).get("num_timesteps", 0))
            remaining = args.timesteps if args.timesteps is not None else config["n_timesteps"] - done
            if remaining <= 0:
                print(f"{run_dir}: already trained {done} of {config['n_timesteps']} steps; pass --timesteps to go on")
                return 0
            return train(
                config, run_dir, config["seeds"][0], remaining, not args.no_progress, args.verbose, resume=True
            )
        config = load_config(args.config, args.set)
    except (ConfigError, FileNotFoundError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    seed = args.seed if args.seed is not None else config["seeds"][0]
    if seed < 0:
        print("error: --seed must be >= 0", file=sys.stderr)
        return 2
    timesteps = args.timesteps if args.timesteps is not None else config["n_timesteps"]
    if timesteps < 1:
        print("error: --timesteps must be >= 1", file=sys.stderr)
        return 2
    out = Path(args.out) if args.out else Path("runs") / Path(args.config).stem / f"seed{seed}"
    return train(config, out, seed, timesteps, not args.no_progress, args.verbose)


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:  # before training started (imports, env set-up): nothing to save
        print("\ninterrupted before training started; nothing saved", file=sys.stderr)
        sys.exit(130)
