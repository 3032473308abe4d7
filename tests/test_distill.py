"""DAgger (agents.distill): MPPI labels the states it is shown, the learner's share grows, and the result is a run
directory the score function takes like any other."""

from __future__ import annotations

import json

import numpy as np
import pytest

from agents.distill import DistillConfig, label_episodes


def test_a_dagger_config_names_its_unknown_keys_and_bad_values(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text("network: configs/tasks/printed_sprint_ppo.yaml\nitrations: 3\n")
    with pytest.raises(ValueError, match="itrations: unknown key; did you mean 'iterations'"):
        DistillConfig.load(path)
    path.write_text("network: configs/tasks/printed_sprint_ppo.yaml\nexpert_share: 2\n")
    with pytest.raises(ValueError, match=r"expert_share must lie in \[0, 1\]"):
        DistillConfig.load(path)
    path.write_text("network: configs/tasks/printed_sprint_ppo.yaml\nfinetune_timesteps: -1\n")
    with pytest.raises(ValueError, match="finetune_timesteps must be a whole number >= 0"):
        DistillConfig.load(path)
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

    tuned = finetune(replace(config, finetune_timesteps=4096), 0, tmp_path / "run")
    assert tuned["finetune"]["timesteps"] >= 4096 and tuned["history"] == record["history"]
    times = dict(line.split(": ") for line in (tmp_path / "run" / "train_time.txt").read_text().splitlines())
    assert int(times["timesteps"]) == 128 + tuned["finetune"]["timesteps"]
    assert float(times["wall_clock_s"]) >= record["wall_clock_s"]
    after = score(load_run(tmp_path / "run"), "SizeChangingSwimmerSprint-v0")
    assert after.raw_scores != report.raw_scores  # the fine-tuned model acts otherwise
    with pytest.raises(ValueError, match="already fine-tuned"):
        finetune(replace(config, finetune_timesteps=4096), 0, tmp_path / "run")
