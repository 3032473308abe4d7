"""The task registry (swimmer_env.tasks): every task through every env kind, its draws, rewards and horizon."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import swimmer_env  # noqa: F401
from agents.task_policies import PICosine, StationPI
from swimmer_env.core import SwimmerCore
from swimmer_env.models import models
from swimmer_env.params import SwimmerParams
from swimmer_env.runner import run_gait
from swimmer_env.tasks import TASKS, StationTask, TrackTask

ENV_IDS = [m.env_id for m in models() if m.env_id]
TASK_NAMES = [t for t in TASKS if t != "cruise"]


@pytest.mark.parametrize("env_id", ENV_IDS)
@pytest.mark.parametrize("task", list(TASKS))
def test_check_env_passes_for_every_task(env_id, task):
    env = gym.make(env_id, task=task)
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=3)
    assert obs.shape == (3 + len(TASKS[task].observation_names),)
    assert env.observation_space.contains(obs)


@pytest.mark.parametrize("task", TASK_NAMES)
def test_vector_env_equals_single_env_step_for_step(task):
    from swimmer_env.vector import SwimmerVecEnv

    seeds = [11, 12, 13]
    venv = SwimmerVecEnv(3, task=task, max_episode_steps=512)
    venv.seed(seeds[0])  # SB3 seeds environment i with seeds[0] + i
    obs = venv.reset()
    envs = [gym.make("SizeChangingSwimmer-v0", task=task) for _ in seeds]
    singles = [env.reset(seed=s)[0] for env, s in zip(envs, seeds, strict=True)]
    np.testing.assert_array_equal(obs, np.stack(singles))
    rng = np.random.default_rng(0)
    for _ in range(70):  # past the sprint's horizon: the auto-reset draws from each env's own generator
        actions = rng.uniform(-1, 1, size=(3, 1)).astype(np.float32)
        obs, rewards, dones, infos = venv.step(actions)
        for i, env in enumerate(envs):
            o, r, te, tr, info = env.step(actions[i])
            assert rewards[i] == pytest.approx(r, rel=1e-6, abs=1e-7)
            assert dones[i] == (te or tr)
            assert info["reward_task"] == pytest.approx(infos[i]["reward_task"])
            if te or tr:
                o, _ = env.reset()
            np.testing.assert_array_equal(obs[i], o)


def test_gymnasium_vector_env_runs_every_task():
    for task in TASK_NAMES:
        venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=4, vectorization_mode="vector_entry_point", task=task)
        venv.reset(seed=0)
        for _ in range(3):
            _obs, reward, _terminated, _truncated, info = venv.step(np.zeros((4, 1), np.float32))
        assert np.all(np.isfinite(reward)) and "reward_task" in info


def test_track_error_splits_at_a_segments_first_periods():
    """Made-up records of 10 periods with one switch after 6: the info's u_cmd is the next step's command, so the
    step the new command first applies is one after the info shows it; the first 2 periods of each segment are
    'after a switch', the rest 'holding'."""
    from swimmer_env.models import DEFAULT_STEPS_PER_PERIOD as n

    applied = np.r_[np.full(6 * n, 0.5), np.full(4 * n, 1.0)]  # the command each step's reward used
    answering = np.r_[np.arange(6 * n) < 2 * n, np.arange(4 * n) < 2 * n]
    error = np.where(answering, 0.3, 0.1)
    records = {"reward_task": -error[:, None], "u_cmd": np.r_[applied[1:], applied[-1]][:, None]}
    details = TrackTask.score_details(records)
    assert details == pytest.approx({"error_after_switch": 0.3, "error_holding": 0.1})
    assert TrackTask.score(records)[0] == pytest.approx(error.mean())


@pytest.mark.parametrize("task", TASK_NAMES)
def test_every_further_measure_has_its_words(task):
    """The pages compare two runs' further measures in the task's own words: one entry per measure, no other."""
    from swimmer_env.tasks import get_task

    cls = get_task(task)
    assert set(cls.score_detail_words) == set(cls.score_detail_names)


def test_sprint_and_station_truncate_at_their_horizon():
    for task, horizon in (("sprint", 32), ("station", 512)):
        env = gym.make("SizeChangingSwimmer-v0", task=task)
        env.reset(seed=0)
        steps, truncated = 0, False
        while not truncated:
            _, _, terminated, truncated, _ = env.step(np.array([0.5], np.float32))
            assert not terminated
            steps += 1
        assert steps == horizon


def test_track_command_is_piecewise_constant_within_its_documented_range():
    core = SwimmerCore(64, task="track")
    core.reset(slice(None), np.random.default_rng(1))
    low, high = (f * core.task.cosine_speed for f in TrackTask.LEVELS)
    commands = []
    for _ in range(512):
        commands.append(core.observations()[:, 3].copy())
        core.step_clipped(np.zeros(64))
    commands = np.array(commands)
    assert np.all((commands >= low - 1e-6) & (commands <= high + 1e-6))
    switches = (np.diff(commands, axis=0) != 0).sum(axis=0)
    shortest = TrackTask.SEGMENT_PERIODS[0] * 16
    assert switches.max() <= 512 // shortest and switches.min() >= 512 // (TrackTask.SEGMENT_PERIODS[1] * 16 + 1)


def test_track_reward_is_minus_the_speed_error_and_efficiency_takes_off_the_energy_term():
    speed = SwimmerCore(2, task="track")
    efficient = SwimmerCore(2, task="track", reward="efficiency")
    for core in (speed, efficient):
        core.reset(slice(None), np.random.default_rng(5))
    command = speed.observations()[:, 3].astype(float)
    out = speed.step_clipped(np.array([0.3, -0.2]))
    out_e = efficient.step_clipped(np.array([0.3, -0.2]))
    np.testing.assert_allclose(out.reward, -np.abs(out.reward_forward - command), rtol=1e-6)
    np.testing.assert_allclose(out_e.reward, out.reward - out_e.reward_energy)


def test_station_keeping_is_the_still_water_swim_carried_by_the_current():
    """The body is neutrally buoyant, so in the water's frame its equations are unchanged: its ground
    position is the solve_ivp reference's still-water x less the current's displacement int U_c dt (done
    here by quadrature of the task's U_c), and the observed error follows."""
    from scipy.integrate import quad

    from swimmer_env.reference import reference_solve

    core = SwimmerCore(1, task="station")
    core.reset(slice(None), np.random.default_rng(4))
    task, params, dt = core.task, core.params[0], core.dt
    y = np.array([0.0, *core.batch.state[0, 1:]])
    on_hull = False
    actions = 0.6 * np.cos(2 * np.pi * np.arange(24) / 16)
    for k, action in enumerate(actions):
        out = core.step_clipped(np.array([action]))
        y, on_hull = reference_solve(params, y, (k * dt, (k + 1) * dt), psi=lambda t, a=action: a * params.psi_max,
                                     on_hull=on_hull)  # fmt: skip
    t = len(actions) * dt
    carried, _ = quad(lambda s: float(task.current(np.array([s]))[0]), 0.0, t, epsabs=1e-12, limit=200)
    expected = y[0] - carried - task.mark[0]
    assert out.task_info["position_error"][0] == pytest.approx(expected, abs=1e-6)
    assert core.observations()[0, 3] == pytest.approx(expected, abs=1e-5)
    assert np.all(task.current(np.linspace(0.0, 1000.0, 50)) > 0)  # always against the heading


def test_station_reward_is_one_in_the_band_and_decays_outside():
    task = StationTask(3, "printed", 16, 2 * np.pi / 16)
    task.reset(np.arange(3), np.random.default_rng(0))
    carried = task.displacement(np.full(3, task.dt))
    error = np.array([0.0, StationTask.BAND + StationTask.MARGIN, -StationTask.BAND - 3 * StationTask.MARGIN])
    reward = task.task_reward(np.zeros(3), carried + task.mark + error)
    # 1 inside the band, 0.1 a margin beyond it, then as 1 / distance: 1 / (3 x 9 + 1) three margins out
    assert reward[0] == 1.0 and reward[1] == pytest.approx(0.1) and reward[2] == pytest.approx(1 / 28)
    records = {"position_error": np.array([[-2.0, 1.0], [-1.0, 0.1], *([[0.1, 2.0]] * 200)])}
    # revision 2: every step counts (revision 1 counted from the arrival, the first step inside the band)
    np.testing.assert_allclose(
        StationTask.score(records), [(2.0 + 1.0 + 0.1 * 200) / 202, (1.0 + 0.1 + 2.0 * 200) / 202]
    )
    assert StationTask.score_details(records)["success_rate"] == 0.5


def test_a_planner_without_preview_holds_the_current_it_measured_over_the_last_step():
    """MPPI's copy of a station task: the mark and the displacement so far exact; the current held at its
    mean over the last control step, (D(t) - D(t - dt)) / dt; with preview the current itself."""
    task = StationTask(2, "printed", 16, 2 * np.pi / 16)
    task.reset(np.arange(2), np.random.default_rng(1))
    task.steps[:] = [0, 37]
    blind, seeing = StationTask(2, "printed", 16, task.dt), StationTask(2, "printed", 16, task.dt)
    for planner, preview in ((blind, False), (seeing, True)):
        planner.copy_from(task, np.arange(2), np.arange(2), preview)
        np.testing.assert_allclose(planner.displacement(), task.displacement(), rtol=1e-12)
        np.testing.assert_array_equal(planner.mark, task.mark)
    t = task.steps * task.dt
    measured = (task.displacement(t) - task.displacement(t - task.dt))[1] / task.dt
    later = t + 5 * task.dt
    assert blind.current()[0] == 0.0 and blind.current()[1] == pytest.approx(measured, rel=1e-12)
    assert blind.displacement(later)[1] == pytest.approx(task.displacement()[1] + 5 * task.dt * measured, rel=1e-12)
    np.testing.assert_allclose(seeing.displacement(later), task.displacement(later), rtol=1e-12)
    assert abs(measured - task.current()[1]) < 0.01 * task.current()[1]  # a step's mean: close to U_c(t)


def test_the_env_docstring_names_every_task_observation_component():
    """The env's docstring (Gymnasium's page) lists each task's observation components by name."""
    from swimmer_env.env import SizeChangingSwimmerEnv

    doc = " ".join(SizeChangingSwimmerEnv.__doc__.split())
    missing = [n for task in TASKS.values() for n in task.observation_names if n not in doc]
    assert not missing, f"the env docstring does not name {missing}"


def test_every_task_has_an_env_id_of_its_own():
    """One id per (model, task) from the two registries: the task set, the model's keywords, the task's own
    episode; a script that takes only an id (CleanRL, rl_zoo3) runs every task."""
    from swimmer_env import env_ids
    from swimmer_env.tasks import task_env_id

    ids = env_ids()
    assert len(ids) == len(ENV_IDS) * len(TASKS)
    for env_id, (model, task) in ids.items():
        env = gym.make(env_id)
        assert env.unwrapped._core.task.name == task and env.unwrapped.params.model == model.name
        horizon = TASKS[task].horizon_periods
        assert env.spec.max_episode_steps == (model.max_episode_steps if horizon is None else round(16 * horizon))
        obs, _ = env.reset(seed=0)
        assert obs.shape == (3 + len(TASKS[task].observation_names),)
    assert task_env_id("station", "SizeChangingSwimmer-v1") == "SizeChangingSwimmerStation-v1"


def test_the_stop_task_is_retired_with_its_reason():
    with pytest.raises(ValueError, match=r"stop was retired.*station"):
        gym.make("SizeChangingSwimmer-v0", task="stop")


@pytest.mark.parametrize("bad", [{"task": "swim"}, {"task": 3}, {"task": "sprint", "reward": "efficiency"}])
def test_bad_task_settings_are_one_line_errors(bad):
    with pytest.raises(ValueError) as error:
        gym.make("SizeChangingSwimmer-v0", **bad)
    assert "\n" not in str(error.value) and "task" in str(error.value)


@pytest.mark.parametrize("task", TASK_NAMES)
def test_the_batched_runner_runs_every_task(task):
    params = SwimmerParams()
    dt = SwimmerCore(1, params=params).dt
    gait = {"track": PICosine(1.0, 0.1, dt), "station": StationPI(0.3, 0.01, dt, 3.0)}.get(task)
    steps = {"sprint": 32, "station": 128, "track": 128}[task]
    run = run_gait(gait or PICosine(1.0, 0.0, dt), params, [0, 1], steps, record="all", task=task)
    assert run["reward"].shape == (steps, 2) and np.all(np.isfinite(run["reward"]))
    np.testing.assert_allclose(run["reward"], run["reward_task"])


@pytest.mark.slow
@pytest.mark.parametrize("model", [m for m in models() if m.cosine_speed is not None], ids=lambda m: m.name)
def test_cosine_speed_is_the_resonant_cosines_steady_speed(model):
    from agents.baselines import CosinePolicy
    from swimmer_env.metrics import measure

    metrics = measure(CosinePolicy(), SwimmerParams(model=model.name), [0], model.max_episode_steps)
    assert float(metrics.mean_speed[0]) == pytest.approx(model.cosine_speed, rel=0.01)


def test_the_committed_task_verdicts_are_computed_from_the_committed_reports():
    import json
    from pathlib import Path

    from evaluation.leaderboard.compute import read_entries
    from evaluation.tasks.page import claims, target_record

    root = Path(__file__).resolve().parents[1]
    reports = read_entries(root / "docs" / "leaderboard")
    record = json.loads((root / "docs" / "tasks.json").read_text())
    recomputed = []
    for env_id, start in sorted({(r.env_id, r.start) for r in reports}):
        found = claims(env_id, start, [r for r in reports if (r.env_id, r.start) == (env_id, start)])
        recomputed += [target_record(env_id, c, v) for c, v in found]
    key = lambda t: t["id"]  # noqa: E731
    assert sorted(recomputed, key=key) == sorted(record["targets"], key=key) and recomputed


def test_the_compute_claim_is_the_numpy_actors_share_of_mppis_time(tmp_path, monkeypatch):
    """A learned family's compute target reads benchmarks/control_compute.py's record: its NumPy actor's seconds
    per control step over MPPI's, met at 1/20 or less, missed above; no record, no claim."""
    import json

    import evaluation.tasks.page as page

    row = {"env_id": "SizeChangingSwimmerSprint-v0", "mppi_s": 2e-3, "families": {}}
    row["families"]["ppo"] = {"numpy_actor_s": 2e-5, "policy_predict_s": 3e-4, "sb3_predict_s": 3e-4}
    row["families"]["sac"] = {"numpy_actor_s": 2e-4, "policy_predict_s": 3e-4, "sb3_predict_s": 3e-4}
    record = tmp_path / "control_compute.json"
    record.write_text(json.dumps({"command": "c", "commit": "x", "cpus": 2, "rows": [row]}))
    monkeypatch.setattr(page, "COMPUTE_RECORD", record)
    ((ppo, share),) = page._compute_claim("SizeChangingSwimmerSprint-v0", "ppo")
    assert share == pytest.approx(0.01) and ppo.verdict == "reproduced"
    ((sac, share),) = page._compute_claim("SizeChangingSwimmerSprint-v0", "sac")
    assert share == pytest.approx(0.1) and sac.verdict == "not reproduced"
    assert page._compute_claim("SizeChangingSwimmerTrack-v0", "ppo") == []
    assert "| SizeChangingSwimmerSprint-v0 | 2.00 | SAC | 200.0 |" in "\n".join(page.compute_lines())
    monkeypatch.setattr(page, "COMPUTE_RECORD", tmp_path / "none.json")
    assert page._compute_claim("SizeChangingSwimmerSprint-v0", "ppo") == [] and page.compute_rows() == {}


def test_the_best_known_claim_counts_the_episodes_a_policy_wins():
    """The claim's count is the number of (run, episode) scores better than the episode's best known: 0 when
    the best known is the best of them all, each one counted otherwise."""
    from swimmer_env.benchmark.references import Reference

    ends = Reference("id", "rest", "track", 1, False, np.full(4, 2.0), np.full(4, 1.0), {})
    raw = np.array([[1.0, 1.5, 0.5, 1.0], [1.0 + 1e-12, 1.2, 1.0, 0.9]])  # tracking error: lower is better
    assert ends.beats_best_known(raw).sum() == 2
    np.testing.assert_allclose(ends.normalize(raw)[0], [1.0, 0.5, 1.5, 1.0])


@pytest.mark.slow
def test_evaluate_tasks_writes_its_page_from_the_reports_and_only_where_asked(tmp_path):
    import evaluate
    from swimmer_env.benchmark import REFERENCES_VERSION

    assert evaluate.main(["tasks", "--no-plots", "--out", str(tmp_path)]) == 0
    page = (tmp_path / "tasks.md").read_text()
    assert (
        "## How to report a score" in page and "station_pi" in page and f"references-v{REFERENCES_VERSION}.json" in page
    )
    assert evaluate.main(["tasks", "--trained", str(tmp_path / "none"), "--out", str(tmp_path)]) == 2  # no folder


def test_the_task_evaluation_names_no_task():
    """A task's score, targets, starts, plot and baselines come from its registry entry: evaluation/tasks
    names no task, so a new task is one registry entry (and its baselines)."""
    from pathlib import Path

    folder = Path(__file__).resolve().parents[1] / "evaluation" / "tasks"
    for path in folder.glob("*.py"):
        text = path.read_text()
        for name in TASKS:
            assert f'"{name}"' not in text and f"'{name}'" not in text, f"{path.name} names the task {name!r}"


def test_the_page_names_what_a_config_set_after_its_search():
    from evaluation.tasks.page import changed_after_search

    best = {"env": {"id": "SizeChangingSwimmer-v1"}, "n_timesteps": 4_000_000, "eval": {"freq": 20000},
            "hyperparams": {"learning_rate": 0.0007689055, "ent_coef": 0.0}}  # fmt: skip
    config = {"env": {"id": "SizeChangingSwimmer-v0"}, "n_timesteps": 6_000_000, "eval": {"freq": 10**7},
              "hyperparams": {"learning_rate": 0.0007689, "ent_coef": 0.01}}  # fmt: skip
    # the model, the evaluation's schedule and a float kept to 4 digits are not changes
    assert changed_after_search(config, best) == [
        "`hyperparams.ent_coef` 0.0 -> 0.01",
        "`n_timesteps` 4000000 -> 6000000",
    ]


def test_the_page_names_the_trial_each_config_took_when_it_is_not_the_best():
    """A search's best trial may lose on the config's other seeds; a config that took another trial's values is
    named with that trial, and what it set after the search is measured from that trial."""
    from evaluation.tasks.page import _applied_words, _held_trials, changed_after_search

    ranked = [{"trial": 8, "params": {"n_envs": 128, "hyperparams.clip_range": 0.1, "hyperparams.n_epochs": 3}},
              {"trial": 5, "params": {"n_envs": 128, "hyperparams.clip_range": 0.1, "hyperparams.n_epochs": 10}},
              {"trial": 0, "params": {"n_envs": 32, "hyperparams.clip_range": 0.3, "hyperparams.n_epochs": 10}}]  # fmt: skip
    summary = {"states": {"COMPLETE": 3}, "best_trial": 8, "complete_params": ranked}
    fifth = {"n_envs": 128, "hyperparams": {"clip_range": 0.1, "n_epochs": 10, "ent_coef": 0.01}}
    given = {"n_envs": 32, "hyperparams": {"clip_range": 0.3, "n_epochs": 10, "ent_coef": 0.01}}
    held = _held_trials(summary, {"consistent": fifth, "printed": given})
    assert held == {"consistent": ranked[1]}  # the config as given (trial 0) is not a trial applied
    assert _applied_words(summary, held) == "trial 5: consistent"
    best = {"n_envs": 128, "hyperparams": {"clip_range": 0.1, "n_epochs": 3, "ent_coef": 0.0}}
    assert changed_after_search(fifth, best, ranked[1]["params"]) == ["`hyperparams.ent_coef` 0.0 -> 0.01"]
    both = _held_trials(
        summary, {"consistent": fifth, "printed": {**fifth, "hyperparams": {"n_epochs": 3, "clip_range": 0.1}}}
    )
    assert _applied_words(summary, both) == "yes: printed; trial 5: consistent"
    assert _applied_words(summary, {}) == "no: the config as given kept"
    # a best trial not yet trained on more seeds (no *_search.json record) is not called rejected
    assert _applied_words(summary, {}, seeded=False).startswith("not yet: trial 8 has trained one seed")


def test_a_learning_rate_schedule_set_after_the_search_holds_the_trials_start():
    """A config that took a trial's learning rate and then decays it linearly (``lin_X``, rl-zoo's notation)
    still holds the trial, and the page lists the schedule as set after the search."""
    from evaluation.tasks.page import _applied, changed_after_search

    trial = {"hyperparams.learning_rate": 0.002783, "n_envs": 64}
    decayed = {"n_envs": 64, "hyperparams": {"learning_rate": "lin_0.002783"}}
    assert _applied(decayed, trial)
    assert not _applied({"n_envs": 64, "hyperparams": {"learning_rate": "lin_0.001"}}, trial)
    best = {"n_envs": 64, "hyperparams": {"learning_rate": 0.002783}}
    assert changed_after_search(decayed, best, trial) == ["`hyperparams.learning_rate` 0.002783 -> lin_0.002783"]


def test_a_detail_target_is_judged_on_the_worst_of_the_runs_values():
    """A station family's success target takes its lowest success rate over the runs, not the success of the run
    that scores worst: two made-up runs where the worse-scoring one keeps station more often."""
    from dataclasses import replace
    from pathlib import Path

    from evaluation.tasks.page import _target_claim
    from swimmer_env.benchmark.report import Report

    env_id = "SizeChangingSwimmerStation-v0"
    committed = Report.read(Path(__file__).resolve().parents[1] / "docs" / "leaderboard" / env_id / "dagger.json")
    family = replace(
        committed,
        runs=["a", "b"],
        normalized_scores=[[0.5] * 16, [0.9] * 16],
        measures=[{"success_rate": 0.75}, {"success_rate": 0.25}],
    )
    assert family.worst_run() == 0
    success = next(t for t in StationTask.targets if t.key == "success")
    claim, value = _target_claim(success, family, {}, env_id, "rest", "tag", "who")
    assert value == 0.25 and claim.verdict == "not reproduced"


def test_the_best_family_claim_and_the_moonshot_are_judged_on_the_worst_runs():
    """Made-up reports on one id: the per-family rows judge each family within 0.05 of MPPI, the best-family
    row takes the family whose worst run is highest, and the moonshot line names the family that misses it."""
    from dataclasses import replace
    from pathlib import Path

    from evaluation.tasks.page import claims, moonshot_line
    from swimmer_env.benchmark.report import Report

    env_id = "SizeChangingSwimmerStation-v0"
    folder = Path(__file__).resolve().parents[1] / "docs" / "leaderboard" / env_id
    made_up = {"mppi": 0.90, "ppo": 0.86, "sac": 0.93, "dagger": 0.84}  # the worst run of each family
    reports = []
    for policy, worst in made_up.items():
        committed = Report.read(folder / f"{policy}.json")
        runs = [[worst + 0.01 * i] * 16 for i in range(len(committed.runs))]
        reports.append(replace(committed, normalized_scores=runs, beats_best_known=0))
    by_id = {c.id: (c, v) for c, v in claims(env_id, "rest", reports)}
    best, margin = by_id["printed_station_best_vs_mppi"]
    assert margin == pytest.approx(0.03) and best.verdict == "reproduced" and "SAC" in best.note
    assert by_id["printed_station_ppo_vs_mppi"][0].verdict == "reproduced"  # -0.04: within 0.05
    assert by_id["printed_station_dagger_vs_mppi"][0].verdict == "not reproduced"  # -0.06
    line = moonshot_line(reports)
    assert "held on 0 of 1" in line and "DAGGER -0.060 from MPPI" in line and "the best 0.930" in line


def test_a_training_length_record_names_the_run_its_config_now_trains_as():
    """The page computes which of a record's runs the family's config holds (its changes against the record's
    reference), leaving out checkpoints of the same run."""
    from agents.config import load_config
    from evaluation.tasks.page import _held_variants, config_changes

    now = load_config("configs/tasks/consistent_track_ppo.yaml").as_dict()
    reference = {**now, "n_timesteps": 1234}
    same = config_changes(now, reference)
    assert same == {"n_timesteps": [1234, now["n_timesteps"]]}
    record = {"env_id": "SizeChangingSwimmerTrack-v1", "reference_config": reference,
              "variants": [{"label": "before", "run": "runs/a/seed0", "changes": {}},
                           {"label": "a point", "run": "runs/b/seed0/checkpoints/model_8_steps.zip", "changes": same},
                           {"label": "longer", "run": "runs/b/seed0", "changes": same}]}  # fmt: skip
    assert _held_variants(record).endswith("now trains as: longer.")
    record["reference_config"] = now
    assert _held_variants(record).endswith("now trains as: before.")
