"""The benchmark's public score function, its protocol, its references and the leaderboard built on them."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from swimmer_env.benchmark import (
    EVALUATION_SEEDS,
    REFERENCES_VERSION,
    TUNING_SEEDS,
    PolicyError,
    Report,
    episode_records,
    score,
)
from swimmer_env.benchmark.protocol import benchmark_id, training_seed
from swimmer_env.benchmark.references import best_known_actions, load_references, reference

ROOT = Path(__file__).resolve().parents[1]
ENTRIES = ROOT / "docs" / "leaderboard"


def committed_reports() -> list[Report]:
    from evaluation.leaderboard.compute import read_entries

    return read_entries(ENTRIES)


def test_a_plain_function_is_scored_in_five_lines_as_the_pages_print_its_baseline():
    # the five lines a client writes (docs/tasks.md, "How to report a score"): psi = 0, the escape baseline
    report = score(lambda obs: np.zeros((len(obs), 1)), "SizeChangingSwimmerSprint-v0", name="zero")
    committed = Report.read(ENTRIES / "SizeChangingSwimmerSprint-v0" / "escape.json")
    assert report.raw_scores == committed.raw_scores and report.normalized_scores == committed.normalized_scores
    assert report.aggregates == committed.aggregates  # the seeded bootstrap repeats
    from evaluation.claims import cell

    row = next(line for line in (ROOT / "docs" / "tasks.md").read_text().splitlines() if line.startswith("| `escape`"))
    assert f"| {cell(report.run_means()[0])} |" in row  # the page prints what the function returns


def test_the_batched_engine_and_gymnasium_make_give_the_same_scores():
    def policy(obs):  # feedback on the observation: the rate of b against the last component
        return np.clip(0.8 - 3.0 * obs[:, 2:3] + 0.1 * np.tanh(obs[:, -1:]), -1.0, 1.0).astype(np.float32)

    for env_id in ("SizeChangingSwimmerSprint-v1", "SizeChangingSwimmerStation-v0", "SizeChangingSwimmerTrack-v0"):
        batched = score(policy, env_id, engine="batched")
        one_at_a_time = score(policy, env_id, engine="gymnasium")
        assert batched.raw_scores == one_at_a_time.raw_scores, env_id
        assert batched.measures == one_at_a_time.measures, env_id
    seeds = EVALUATION_SEEDS[:2]  # and every record, to the bit
    batched = episode_records(policy, "SizeChangingSwimmerStation-v1", seeds=seeds)
    one_at_a_time = episode_records(policy, "SizeChangingSwimmerStation-v1", engine="gymnasium", seeds=seeds)
    assert batched.keys() == one_at_a_time.keys()
    for key, values in batched.items():
        np.testing.assert_array_equal(values, one_at_a_time[key], err_msg=key)


def test_a_bad_policy_is_answered_in_one_line_naming_the_step_and_the_episode():
    env_id = "SizeChangingSwimmerSprint-v0"
    with pytest.raises(PolicyError, match=r"shape \(16, 2\) at step 0 \(episode seeds 1000-1015\)"):
        score(lambda obs: np.zeros((len(obs), 2)), env_id)

    def late_nan(obs):  # NaN for one episode from step 3 on (time_left is the last component)
        actions = np.zeros((len(obs), 1))
        if obs[0, -1] <= 1 - 3 / 32 + 1e-6:
            actions[2] = np.nan
        return actions

    with pytest.raises(PolicyError, match=r"returned nan at step 3 \(episode seed 1002\)") as caught:
        score(late_nan, env_id)
    calls = []

    def late_nan_one_at_a_time(obs):  # the third episode's fourth step (32 steps an episode)
        calls.append(1)
        return np.full((len(obs), 1), np.nan if len(calls) == 2 * 32 + 4 else 0.0)

    with pytest.raises(PolicyError, match=r"returned nan at step 3 \(episode seed 1002\)"):
        score(late_nan_one_at_a_time, env_id, engine="gymnasium")  # one episode at a time, the same words

    def raises(obs):
        raise RuntimeError("no model")

    with pytest.raises(PolicyError, match=r"raised RuntimeError: no model at step 0") as caught:
        score(raises, env_id)
    assert "\n" not in str(caught.value) and len(str(caught.value)) < 200
    with pytest.raises(TypeError, match=r"agents\.runs\.load_run"):
        score("trained/tasks/printed_sprint_ppo/seed0", env_id)
    with pytest.raises(ValueError, match="did you mean 'SizeChangingSwimmerStation-v1'"):
        score(lambda obs: obs[:, :1], "sizechangingswimmerstation-v1")


def test_every_committed_report_follows_from_its_raw_scores():
    from evaluation.leaderboard.page import check_report

    reports = committed_reports()
    assert {r.env_id for r in reports} == {e["env_id"] for e in load_references()["entries"]}
    for report in reports:
        assert check_report(report) == [], f"{report.policy} on {report.env_id}"


def test_no_committed_policy_beats_the_best_known_on_any_evaluation_episode():
    for report in committed_reports():
        ends = reference(report.env_id, report.start)
        above = ends.beats_best_known(np.array(report.raw_scores))
        assert not above.any(), f"{report.policy} beats the best known of {report.env_id} on {int(above.sum())}"
        assert report.beats_best_known == 0


def test_the_best_known_replays_to_its_scores():
    from agents.task_policies import SequenceGait
    from evaluation.references.compute import control_interval

    for env_id, start in (("SizeChangingSwimmerSprint-v0", "stroke"), ("SizeChangingSwimmerStation-v1", "rest")):
        bench, ends = benchmark_id(env_id), reference(env_id, start)
        gait = SequenceGait(best_known_actions(env_id, start), control_interval(bench.model))
        scores = bench.task_class.score(episode_records(gait, env_id, start))
        np.testing.assert_array_equal(scores, ends.one)


def test_the_best_known_is_at_least_the_previous_bound_where_the_task_is_unchanged():
    """docs/references_history/hindsight_bound_4a4b7d1.json: the per-episode bound estimates the pages used before
    the references (measured at 4a4b7d1); where the episodes and the score are still the same (tracking; the sprint
    from rest), the best known is at least as good on every episode, to the float32 rounding of the old actions
    (the old planner acted in float64; replayed through the env they move its scores by ~1e-8 relative)."""
    history = json.loads((ROOT / "docs" / "references_history" / "hindsight_bound_4a4b7d1.json").read_text())
    compared = 0
    for entry in (e for e in history["entries"] if e["same_episodes_and_score_now"]):
        ends = reference(entry["env_id"], entry["start"])
        sign = 1.0 if ends.higher_is_better else -1.0
        old = np.array(entry["episode_scores"])
        assert np.all(sign * (ends.one - old) >= -1e-6 * np.abs(old)), entry["env_id"]
        compared += 1
    assert compared == 4  # tracking and the sprint from rest, both models


def test_each_version_s_best_known_is_at_least_the_last_one_s_where_the_task_is_unchanged():
    """A new references version improves on the last, never loses an episode: per (id, start) of the same task
    revision, its best known is at least the previous version's on every evaluation episode."""
    if REFERENCES_VERSION == 1:
        pytest.skip("no earlier version")
    last, now = load_references(REFERENCES_VERSION - 1), load_references()
    earlier = {(e["env_id"], e["start"]): e for e in last["entries"]}
    compared = 0
    for entry in now["entries"]:
        old = earlier.get((entry["env_id"], entry["start"]))
        if old is None or old["task_revision"] != entry["task_revision"]:
            continue
        sign = 1.0 if entry["higher_is_better"] else -1.0
        gain = sign * (np.array(entry["best_known"]["episode_scores"]) - old["best_known"]["episode_scores"])
        assert np.all(gain >= 0), f"{entry['env_id']} from {entry['start']}: below v{REFERENCES_VERSION - 1}"
        compared += 1
    assert compared >= 1


def test_an_update_of_a_version_not_yet_written_starts_from_the_last(tmp_path):
    import shutil

    from evaluation.references.command import _starting_point
    from swimmer_env.benchmark.references import actions_file, references_file

    previous = REFERENCES_VERSION - 1
    if previous < 1:
        pytest.skip("no earlier version")
    with pytest.raises(FileNotFoundError, match=f"neither version {REFERENCES_VERSION} nor {previous}"):
        _starting_point(tmp_path, update=True)
    assert _starting_point(tmp_path, update=False) == (None, {})  # a full measurement starts empty
    shutil.copy(references_file(previous), tmp_path)
    shutil.copy(actions_file(previous), tmp_path)
    old, arrays = _starting_point(tmp_path, update=True)
    assert old["entries"] == load_references(previous)["entries"] and old["made"]["references_version"] == previous
    assert set(arrays) == {f"{e['env_id']}|{e['start']}" for e in old["entries"]}


def test_score_refuses_references_of_another_revision_or_version():
    data = copy.deepcopy(load_references())
    data["entries"][0]["task_revision"] += 1
    with pytest.raises(ValueError, match="task revision"):
        reference(data["entries"][0]["env_id"], data["entries"][0]["start"], data)
    data = copy.deepcopy(load_references())
    data["protocol"]["evaluation_seeds"] = [0, 1]
    with pytest.raises(ValueError, match="other evaluation seeds"):
        reference(data["entries"][0]["env_id"], data["entries"][0]["start"], data)
    with pytest.raises(ValueError, match="version"):
        load_references(version=999, path=ROOT / "swimmer_env" / "benchmark" / "data" / "references-v1.json")


def test_a_report_writes_and_reads_back(tmp_path):
    report = score(lambda obs: np.ones((len(obs), 1)), "SizeChangingSwimmerSprint-v0", name="ones")
    again = Report.read(report.write(tmp_path / "ones.json"))
    assert again == report and again.protocol["references_version"] == REFERENCES_VERSION
    assert again.protocol["evaluation_seeds"] == list(EVALUATION_SEEDS) and "ones on" in again.table()


def test_no_training_tuning_or_search_path_draws_an_evaluation_seed(tmp_path, monkeypatch):
    """Every episode generator is made by gymnasium's seeding.np_random: watch every seed it is given while a
    short training run (with its periodic evaluation), a baseline's tuning grid and MPPI's tuning run."""
    from gymnasium.utils import seeding

    from agents.config import load_config
    from agents.task_policies import BASELINES
    from agents.training import train
    from evaluation.references.compute import tune_mppi, tuned

    drawn: list[int] = []
    original = seeding.np_random

    def watched(seed=None):
        if seed is not None:
            drawn.append(int(seed))
        return original(seed)

    monkeypatch.setattr(seeding, "np_random", watched)
    config = load_config(ROOT / "configs" / "tasks" / "printed_station_sac.yaml",
                         ["n_timesteps=64", "eval.freq=32", "eval.episodes=2", "hyperparams.learning_starts=16"])  # fmt: skip
    train(config, tmp_path / "run", 0, 64)
    bench = benchmark_id("SizeChangingSwimmerSprint-v0")
    tuned(BASELINES["fixed_cosine"], bench, "stroke")
    tune_mppi(bench, "stroke", {"horizon": (0.5,), "temperature": (0.05,), "noise": (0.5,)})
    assert drawn and not set(drawn) & set(EVALUATION_SEEDS)
    assert set(TUNING_SEEDS) <= set(drawn)
    score(lambda obs: np.zeros((len(obs), 1)), "SizeChangingSwimmerSprint-v0")  # the watch sees the evaluation
    assert set(EVALUATION_SEEDS) <= set(drawn)
    assert training_seed(990, 64) == 100_990 and training_seed(0, 64) == 0  # a range that meets them moves


def test_the_pages_regenerate_from_the_committed_reports(tmp_path):
    from evaluation.leaderboard.page import write as leaderboard
    from evaluation.tasks.page import write as tasks

    reports = committed_reports()
    first = (ROOT / "docs" / "leaderboard.md").read_text().splitlines()[2]
    command = first.split("`")[1]
    leaderboard(reports, tmp_path, command)
    assert (tmp_path / "leaderboard.md").read_text() == (ROOT / "docs" / "leaderboard.md").read_text()
    command = (ROOT / "docs" / "tasks.md").read_text().splitlines()[2].split("`")[1]
    tasks(reports, tmp_path, command)
    assert (tmp_path / "tasks.md").read_text() == (ROOT / "docs" / "tasks.md").read_text()
    assert json.loads((tmp_path / "tasks.json").read_text()) == json.loads((ROOT / "docs" / "tasks.json").read_text())


@pytest.mark.slow
def test_mppi_replays_its_committed_report_exactly():
    """The leaderboard's MPPI report of the sprint is what run_mppi gives now, bit for bit (its planner step is
    shared with the DAgger labeller, agents.distill)."""
    from evaluation.leaderboard.compute import mppi_report

    committed = json.loads((ROOT / "docs" / "leaderboard" / "SizeChangingSwimmerSprint-v0" / "mppi.json").read_text())
    assert np.array_equal(mppi_report("SizeChangingSwimmerSprint-v0", "stroke").raw_scores, committed["raw_scores"])
