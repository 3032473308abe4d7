"""Optuna studies: search spaces, SQLite and PostgreSQL storage, two workers, a killed worker."""

import json
import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

optuna = pytest.importorskip("optuna")
pytest.importorskip("stable_baselines3")

from agents.config import ConfigError  # noqa: E402
from agents.study import config_point, load_search_space, parse_seeds  # noqa: E402

ROOT = Path(__file__).parents[1]
TINY = [
    "--set",
    "eval.freq=128",
    "--set",
    "eval.episodes=1",
    "--set",
    "env.kwargs.max_episode_steps=32",
    "--set",
    "n_envs=2",
    "--set",
    "hyperparams.n_steps=64",
    "--set",
    "hyperparams.batch_size=64",
]
DEFAULT_URL = "postgresql://postgres@127.0.0.1:55432/swimmer_test"


def postgres_url() -> str:
    """The test server's URL (SWIMMER_TEST_POSTGRES_URL, or the one scripts/start_postgres.sh starts)."""
    url = os.environ.get("SWIMMER_TEST_POSTGRES_URL", DEFAULT_URL)
    try:
        import sqlalchemy

        engine = sqlalchemy.create_engine(url)
        with engine.connect():
            pass
        engine.dispose()
    except Exception as error:  # no server here
        message = (
            f"no PostgreSQL server at {url} ({type(error).__name__}); start one with: bash scripts/start_postgres.sh"
        )
        if os.environ.get("SWIMMER_REQUIRE_POSTGRES") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return url


def test_search_spaces_load_and_bad_ones_are_clear(tmp_path):
    for path in (ROOT / "configs" / "search").glob("*.yaml"):
        assert load_search_space(path)
    bad = tmp_path / "bad.yaml"
    for text, expected in [
        ("hyperparams.gamma: {type: uniform, low: 0.9, high: 0.99}", "expected {type"),
        ("hyperparams.gamma: {type: float, low: 0.99, high: 0.9}", "must be < high"),
        ("hyperparams.gamma: {type: categorical, choices: []}", "non-empty list"),
        ("hyperparams.gamma: {type: float, low: 0.9, high: 0.99, step: 2}", "unknown key"),
    ]:
        bad.write_text(text)
        with pytest.raises(ConfigError, match=expected):
            load_search_space(bad)


def test_a_sweep_starts_from_the_configs_own_values():
    space = {
        "n_envs": {"type": "categorical", "choices": [32, 64]},
        "hyperparams.learning_rate": {"type": "float", "low": 1e-4, "high": 1e-2, "log": True},
        "hyperparams.gamma": {"type": "categorical", "choices": [0.98, 0.99]},
        "hyperparams.clip_range": {"type": "float", "low": 0.1, "high": 0.3},
    }
    raw = {"n_envs": 64, "hyperparams": {"learning_rate": 1e-3, "gamma": 0.995, "clip_range": 0.5}}
    # values outside the space (gamma 0.995, clip_range 0.5) are left to the sampler
    assert config_point(raw, space) == {"n_envs": 64, "hyperparams.learning_rate": 1e-3}


def test_parse_seeds():
    assert parse_seeds("0-3") == [0, 1, 2, 3]
    assert parse_seeds("1,5,7-8") == [1, 5, 7, 8]
    for bad in ("a", "3,3", "-1", ""):
        with pytest.raises(ValueError, match="--seeds"):
            parse_seeds(bad)


def _worker(command, study, storage, runs, *extra, timesteps=256):
    cmd = [
        sys.executable,
        str(ROOT / "train.py"),
        command,
        "--config",
        str(ROOT / "configs" / "ppo_speed.yaml"),
        "--study",
        study,
        "--storage",
        storage,
        "--runs",
        str(runs),
        "--timesteps",
        str(timesteps),
        *extra,
        *TINY,
    ]
    if command == "sweep":
        cmd += ["--search", str(ROOT / "configs" / "search" / "ppo.yaml")]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _states(study):
    return [t.state.name for t in study.get_trials(deepcopy=False)]


@pytest.mark.slow
def test_sqlite_sweep_and_seeds(tmp_path):
    url = f"sqlite:///{tmp_path / 'study.db'}"
    proc = _worker("sweep", "s", url, tmp_path, "--trials", "3")
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-3000:]
    study = optuna.load_study(study_name="s", storage=url)
    assert _states(study) == ["COMPLETE"] * 3
    assert all(Path(t.user_attrs["run_dir"], "model.zip").is_file() for t in study.trials)
    proc = _worker("seeds", "seeds", url, tmp_path, "--seeds", "4-5")
    _out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-3000:]
    study = optuna.load_study(study_name="seeds", storage=url)
    assert sorted(t.params["seed"] for t in study.trials) == [4, 5] and _states(study) == ["COMPLETE"] * 2
    # the study report
    report = tmp_path / "report"
    result = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "study", "--storage", url, "--study", "s", "--out", str(report)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert (report / "best_config.yaml").is_file() and (report / "trials.md").is_file()
    assert (report / "history.png").stat().st_size > 5000 and (report / "importances.png").stat().st_size > 5000
    assert json.loads((report / "study.json").read_text())["commit"] == study.user_attrs["commit"]


def test_a_study_keeps_the_commit_it_was_created_at(tmp_path):
    from agents.study import make_storage, open_study
    from swimmer_env.provenance import head_commit

    storage = make_storage(f"sqlite:///{tmp_path / 'commit.db'}")
    _, created = open_study(storage, "c", [{}])
    again, created_again = open_study(storage, "c", [])
    assert created and not created_again
    assert again.user_attrs["commit"] == head_commit() != ""


@pytest.mark.slow
def test_two_workers_share_one_postgres_study(tmp_path):
    url = postgres_url()
    name = f"two-workers-{uuid.uuid4().hex[:8]}"
    n = 8
    first = _worker("sweep", name, url, tmp_path, "--trials", str(n), timesteps=4096)
    _wait_for_running(name, url)
    # the first worker alone needs ~30 s for the 8 trials; the second joins within a few seconds
    second = _worker("sweep", name, url, tmp_path, "--trials", str(n), timesteps=4096)
    outputs = [p.communicate(timeout=600) for p in (first, second)]
    for p, (_out, err) in zip((first, second), outputs, strict=True):
        assert p.returncode == 0, err[-3000:]
    assert "created study" in outputs[0][0] and "joined study" in outputs[1][0]
    ran = [int(out.strip().splitlines()[-1].split("ran ")[1].split()[0]) for out, _ in outputs]
    study = optuna.load_study(study_name=name, storage=url)
    trials = study.get_trials(deepcopy=False)
    assert sorted(t.number for t in trials) == list(range(n))  # the requested trials, each once
    assert set(_states(study)) <= {"COMPLETE", "PRUNED"}  # a sweep may prune bad trials
    assert sum(ran) == n and all(r >= 1 for r in ran), ran  # both workers took part


def _wait_for_running(name: str, url: str, timeout: float = 300) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            if "RUNNING" in _states(optuna.load_study(study_name=name, storage=url)):
                return
        except KeyError:
            pass
        time.sleep(0.3)
    raise AssertionError(f"no trial of {name} started within {timeout} s")


@pytest.mark.slow
def test_killed_worker_trial_is_retried_and_the_study_finishes(tmp_path):
    url = postgres_url()
    name = f"killed-{uuid.uuid4().hex[:8]}"
    fast = ["--heartbeat", "1", "--grace", "3"]
    victim = _worker("seeds", name, url, tmp_path, "--seeds", "0-3", *fast, timesteps=4096)
    # wait until the victim has a trial running, then start the survivor and kill the victim mid-trial
    _wait_for_running(name, url)
    survivor = _worker("seeds", name, url, tmp_path, "--seeds", "0-3", *fast, timesteps=4096)
    time.sleep(1.0)
    victim.send_signal(signal.SIGKILL)
    victim.communicate(timeout=60)
    _out, err = survivor.communicate(timeout=900)
    assert survivor.returncode == 0, err[-3000:]
    trials = optuna.load_study(study_name=name, storage=url).get_trials(deepcopy=False)
    states = [t.state.name for t in trials]
    assert states.count("FAIL") >= 1  # the killed worker's trial, failed by the heartbeat check
    complete = [t for t in trials if t.state.name == "COMPLETE"]
    # every requested seed accounted for: each completed exactly once (a retry stands in for the failure)
    assert sorted(t.params["seed"] for t in complete) == [0, 1, 2, 3]
    assert "RUNNING" not in states and "WAITING" not in states
    retried = [t for t in complete if "retry_history" in t.system_attrs]
    assert retried, "the failed trial should have been retried"


@pytest.mark.slow
def test_workers_do_not_propose_the_same_parameters(tmp_path):
    from agents.study import make_storage, open_study

    url = f"sqlite:///{tmp_path / 'dup.db'}"
    storage = make_storage(url)
    a, _ = open_study(storage, "dup", [{} for _ in range(4)])
    b, _ = open_study(storage, "dup", [])
    ta, tb = a.ask(), b.ask()
    assert ta.suggest_float("x", 0, 1) != tb.suggest_float("x", 0, 1)
