"""DAgger (agents.distill): MPPI labels the states it is shown, the learner's share grows, and the result is a run
directory the score function takes like any other."""

from __future__ import annotations

import json

import numpy as np
import pytest

from agents.distill import DistillConfig, label_episodes

BAD_CONFIGS = [  # (the YAML after `network:`, the one-line error it gets)
    ("itrations: 3", "itrations: unknown key; did you mean 'iterations'"),
    ("expert_share: 2", r"expert_share must lie in \[0, 1\]"),
    ("finetune_timesteps: -1", "finetune_timesteps must be a whole number >= 0"),
    ("finetune_timesteps: 10\ncritic_warmup: 20", r"critic_warmup \(20\) exceeds finetune_timesteps \(10\)"),
    ("finetune_log_std: low", "finetune_log_std must be a number"),
    ("finetune_learning_rate: 0", "finetune_learning_rate must be > 0"),
    ("planner_samples: 1", "planner_samples must be a whole number >= 2 or null, got 1"),
    ("planner_samples: 64.5", "planner_samples must be a whole number >= 2 or null, got 64.5"),
    ("finetune_start: both", "finetune_start must be one of .* or null, got 'both'"),
    ("second_finetune_timesteps: 10", r"second_finetune_timesteps needs finetune_timesteps > 0"),
    ("finetune_timesteps: 10\nsecond_finetune_learning_rate: 0", "second_finetune_learning_rate must be > 0"),
]


@pytest.mark.parametrize(("body", "error"), BAD_CONFIGS)
def test_a_dagger_config_names_its_unknown_keys_and_bad_values(tmp_path, body, error):
    path = tmp_path / "d.yaml"
    path.write_text(f"network: configs/tasks/printed_sprint_ppo.yaml\n{body}\n")
    with pytest.raises(ValueError, match=error):
        DistillConfig.load(path)


def test_a_dagger_config_whose_network_is_not_ppo_is_named(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text("network: configs/tasks/printed_sprint_sac.yaml\n")
    with pytest.raises(ValueError, match=r"printed_sprint_sac\.yaml has algo sac; DAgger fills a PPO network"):
        DistillConfig.load(path)


def test_a_missing_dagger_config_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such DAgger config"):
        DistillConfig.load(tmp_path / "none.yaml")


def test_mppi_labels_every_state_and_the_plant_follows_the_learner_where_asked():
    """With share 1 the plant acts as MPPI labels; with share 0 it acts as the learner, and MPPI still labels each
    state the learner reaches (other states, so other labels)."""
    seeds = [200_000, 200_001]
    alone = label_episodes("SizeChangingSwimmerSprint-v0", "rest", seeds)
    assert alone.observations.shape == (64, 4) and alone.actions.shape == (64,) and alone.planner_steps == 64
    np.testing.assert_array_equal(
        alone.observations[:2], label_episodes("SizeChangingSwimmerSprint-v0", "rest", seeds).observations[:2]
    )
    still = label_episodes(
        "SizeChangingSwimmerSprint-v0", "rest", seeds, follow=lambda obs: np.zeros(len(obs)), share=0.0
    )
    np.testing.assert_array_equal(still.observations[:2], alone.observations[:2])  # the same first states
    assert not np.array_equal(still.observations, alone.observations)  # psi = 0 from then on: other states
    assert np.all(np.abs(still.actions) <= 1)


def test_labels_at_other_planner_samples_are_mppis_own_actions_at_them():
    """``samples`` (a DAgger config's planner_samples) labels as MPPI itself acts with that many samples: with
    the plant following the labels, they are run_mppi's actions at the same options and seed, step by step."""
    from agents.planning import run_mppi
    from swimmer_env.benchmark import reference
    from swimmer_env.params import SwimmerParams

    env_id, seeds = "SizeChangingSwimmerSprint-v0", [200_000, 200_001]
    options = {**reference(env_id, "rest").record["candidates"]["mppi"]["parameters"], "samples": 8}
    labels = label_episodes(env_id, "rest", seeds, seed=5, samples=8)
    mppi = run_mppi(SwimmerParams(model="printed"), "sprint", seeds, 32, "rest", seed=5, **options)
    np.testing.assert_array_equal(labels.actions, mppi.records["action"].ravel())
    assert not np.array_equal(labels.actions, label_episodes(env_id, "rest", seeds, seed=5).actions)  # 256: others


def test_reference_options_are_the_references_mppi_with_the_samples_asked_for_and_the_script_checks_them(capsys):
    import sys
    from pathlib import Path

    from agents.planning import reference_options
    from swimmer_env.benchmark import reference

    env_id = "SizeChangingSwimmerSprint-v0"
    stored = reference(env_id, "rest").record["candidates"]["mppi"]["parameters"]
    assert reference_options(env_id, "rest") == stored
    assert reference_options(env_id, "rest", 8) == {**stored, "samples": 8}
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    from score_mppi import main

    with pytest.raises(SystemExit):
        main(["--env", env_id, "--samples", "1"])
    assert "--samples must be at least 2, got 1" in capsys.readouterr().err


def test_the_critic_warmup_moves_the_critic_alone_and_then_frees_the_actor():
    """CriticWarmup(n): PPO's first n env steps change the value network and leave the actor (policy_net,
    action_net, log_std) bit for bit; the rollouts after them move the actor again."""
    pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO

    from agents.training import CriticWarmup

    model = PPO("MlpPolicy", gym.make("SizeChangingSwimmerSprint-v0"), n_steps=64, batch_size=32, n_epochs=2, seed=0)
    policy = model.policy

    def snapshot(module_names):
        return [p.detach().clone() for name in module_names for p in _parameters(policy, name)]

    actor, critic = ("mlp_extractor.policy_net", "action_net", "log_std"), ("mlp_extractor.value_net", "value_net")
    before_actor, before_critic = snapshot(actor), snapshot(critic)
    model.learn(128, callback=CriticWarmup(128))
    assert all(torch.equal(a, b) for a, b in zip(before_actor, snapshot(actor), strict=True))
    assert not all(torch.equal(a, b) for a, b in zip(before_critic, snapshot(critic), strict=True))
    assert all(p.requires_grad for name in actor for p in _parameters(policy, name))  # freed at the end
    model.learn(128, callback=CriticWarmup(64), reset_num_timesteps=False)  # one frozen rollout, then free
    assert not all(torch.equal(a, b) for a, b in zip(before_actor, snapshot(actor), strict=True))


def _parameters(policy, name: str) -> list:
    target = policy.get_parameter(name) if name == "log_std" else policy.get_submodule(name)
    return [target] if name == "log_std" else list(target.parameters())


@pytest.mark.slow
def test_distill_writes_a_run_the_score_function_takes(tmp_path):
    pytest.importorskip("stable_baselines3")
    from agents.distill import distill
    from agents.runs import load_run
    from swimmer_env.benchmark import score

    config = DistillConfig("configs/tasks/printed_sprint_ppo.yaml", iterations=2, episodes=2, epochs=2)
    record = distill(config, 0, tmp_path / "run")
    assert [h["expert_share"] for h in record["history"]] == [1.0, 0.5] and record["planner_steps"] == 128
    saved = json.loads((tmp_path / "run" / "distill.json").read_text())
    assert saved["history"] == record["history"]
    report = score(load_run(tmp_path / "run"), "SizeChangingSwimmerSprint-v0")
    assert np.all(np.isfinite(report.raw_scores))

    # stage 2: PPO fine-tunes the distilled network; the record and train_time.txt count both stages
    from dataclasses import replace

    from agents.distill import finetune

    stage = replace(config, finetune_timesteps=8192, critic_warmup=2048, finetune_log_std=-2.0,
                    finetune_learning_rate=1e-5, finetune_start="stroke_or_rest")  # fmt: skip
    tuned = finetune(stage, 0, tmp_path / "run")
    assert tuned["finetune"]["timesteps"] >= 8192 and tuned["history"] == record["history"]
    assert tuned["finetune"]["start"] == "stroke_or_rest"  # the env PPO trained on, and the run's resolved config:
    assert load_run(tmp_path / "run").config.env.env_kwargs["start"] == "stroke_or_rest"
    assert tuned["finetune"]["critic_warmup"] == 2048 and tuned["finetune"]["log_std"] == -2.0
    from stable_baselines3 import PPO

    tuned_model = PPO.load(tmp_path / "run" / "model.zip", device="cpu")
    assert tuned_model.learning_rate == 1e-5 and tuned_model.policy.optimizer.param_groups[0]["lr"] == 1e-5
    log_std = float(tuned_model.policy.log_std.item())
    assert abs(log_std + 2.0) < 0.1  # started at -2 (not the PPO config's -0.5): one frozen rollout, one free
    times = dict(line.split(": ") for line in (tmp_path / "run" / "train_time.txt").read_text().splitlines())
    assert int(times["timesteps"]) == 128 + tuned["finetune"]["timesteps"]
    assert float(times["wall_clock_s"]) >= record["wall_clock_s"]
    after = score(load_run(tmp_path / "run"), "SizeChangingSwimmerSprint-v0")
    assert after.raw_scores != report.raw_scores  # the fine-tuned model acts otherwise
    with pytest.raises(ValueError, match="already fine-tuned"):
        finetune(replace(config, finetune_timesteps=4096), 0, tmp_path / "run")

    # a second fine-tune continues the first at its own rate: the phase the run has not had runs alone
    more = replace(stage, second_finetune_timesteps=4096, second_finetune_learning_rate=3e-5)
    continued = finetune(more, 0, tmp_path / "run")
    assert continued["finetune"] == tuned["finetune"] and continued["second_finetune"]["timesteps"] >= 4096
    assert PPO.load(tmp_path / "run" / "model.zip", device="cpu").learning_rate == 3e-5
    times = dict(line.split(": ") for line in (tmp_path / "run" / "train_time.txt").read_text().splitlines())
    assert int(times["timesteps"]) == 128 + tuned["finetune"]["timesteps"] + continued["second_finetune"]["timesteps"]
    with pytest.raises(ValueError, match="already fine-tuned"):
        finetune(more, 0, tmp_path / "run")
