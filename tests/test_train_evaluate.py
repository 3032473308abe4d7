"""Short train -> evaluate round trips (tiny budgets), resume, and frozen VecNormalize statistics."""

import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from agents.runs import load_run

pytestmark = pytest.mark.slow  # trains agents in subprocesses

ROOT = Path(__file__).parents[1]


def _train(tmp_path, config_name, out_name, *extra):
    out = tmp_path / out_name
    cmd = [
        sys.executable,
        str(ROOT / "train.py"),
        "--config",
        str(ROOT / "configs" / f"{config_name}.yaml"),
        "--out",
        str(out),
        "--no-progress",
        "--set",
        "eval.freq=256",
        "--set",
        "eval.episodes=1",
        "--set",
        "env.kwargs.max_episode_steps=64",
        *extra,
    ]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    return out


TINY_PPO = (
    "--timesteps",
    "256",
    "--set",
    "n_envs=2",
    "--set",
    "hyperparams.n_steps=128",
    "--set",
    "hyperparams.batch_size=64",
)


def test_ppo_round_trip_and_resume(tmp_path):
    out = _train(
        tmp_path,
        "ppo_speed",
        "ppo",
        "--timesteps",
        "512",
        "--set",
        "n_envs=2",
        "--set",
        "hyperparams.n_steps=128",
        "--set",
        "hyperparams.batch_size=64",
        "--set",
        "hyperparams.learning_rate=1e-4",
    )
    for name in ("model.zip", "vecnormalize.pkl", "config.yaml", "best_model.zip"):
        assert (out / name).is_file(), name
    assert (out / "eval" / "evaluations.npz").is_file()
    assert list((out / "monitor").glob("*.monitor.csv"))
    assert list((out / "tb").rglob("events.out.tfevents.*"))
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["hyperparams"]["learning_rate"] == 1e-4  # the override is recorded
    assert config["n_timesteps"] == 512
    # resume for 256 more steps
    result = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--resume", str(out), "--timesteps", "256", "--no-progress"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    run = load_run(out)
    assert run.model.num_timesteps == 512 + 256
    # evaluate it against the baselines
    compare_dir = tmp_path / "cmp"
    result = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "compare", str(out), "--episodes", "2", "--out", str(compare_dir)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    report = json.loads((compare_dir / "compare.json").read_text())
    names = [p["name"] for p in report["policies"]]
    assert names[0] == "cosine at omega_n" and "bang-bang" in names and "zero" in names and "ppo (PPO)" in names
    for policy in report["policies"]:
        assert {"mean_speed", "cost_of_transport", "efficiency_eta", "dominant_frequency_ratio"} <= set(policy)
    for png in ("speed_vs_time.png", "gait.png", "phase_portrait.png", "summary.png"):
        assert (compare_dir / png).stat().st_size > 10_000
    assert "| cosine at omega_n |" in (compare_dir / "compare.md").read_text()


def test_sac_round_trip(tmp_path):
    out = _train(
        tmp_path,
        "sac_efficiency",
        "sac",
        "--timesteps",
        "300",
        "--set",
        "hyperparams.learning_starts=100",
        "--set",
        "n_envs=1",
    )
    run = load_run(out)
    assert run.config.algo == "sac" and run.config.env.reward == "efficiency"
    actions, _ = run.predict(np.array([[0.0, 0.2, 0.0]], np.float32))
    assert actions.shape == (1, 1) and np.all(np.abs(actions) <= 1)


def test_evaluation_uses_the_saved_normalization_statistics(tmp_path):
    out = _train(tmp_path, "ppo_speed", "ppo", *TINY_PPO)
    with (out / "vecnormalize.pkl").open("rb") as f:
        stats = pickle.load(f)
    run = load_run(out)
    np.testing.assert_array_equal(run.obs_mean, stats.obs_rms.mean)
    assert not np.allclose(stats.obs_rms.mean, 0.0)  # the statistics were learned, not the defaults
    obs = np.array([[1.0, 0.22, 0.05]], np.float32)
    expected = np.clip(
        (obs - stats.obs_rms.mean) / np.sqrt(stats.obs_rms.var + stats.epsilon), -stats.clip_obs, stats.clip_obs
    )
    np.testing.assert_allclose(run.normalize_obs(obs), expected, rtol=1e-6)
    # and the model is fed the normalized observation
    raw_action, _ = run.model.predict(expected.astype(np.float32), deterministic=True)
    action, _ = run.predict(obs)
    np.testing.assert_array_equal(action, raw_action)


def test_ctrl_c_saves_the_model_and_exits_cleanly(tmp_path):
    import signal
    import time

    out = tmp_path / "interrupted"
    proc = subprocess.Popen(
        [
            sys.executable,
            str(ROOT / "train.py"),
            "--config",
            str(ROOT / "configs" / "ppo_speed.yaml"),
            "--out",
            str(out),
            "--no-progress",
            "--timesteps",
            "10000000",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        # a suite started in the background by a non-interactive shell has SIGINT ignored, which the child
        # would inherit (and Python then keeps it ignored): give the child the default disposition
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.time() + 240
    # wait until training is under way (the first monitor rows are written)
    while time.time() < deadline:
        monitors = list((out / "monitor").glob("*.monitor.csv")) if (out / "monitor").is_dir() else []
        if any(len(m.read_text().splitlines()) > 2 for m in monitors):  # a finished episode (2 header lines)
            break
        time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stderr[-2000:]
    assert "Traceback" not in stderr
    assert "interrupted at" in stderr
    assert (out / "model.zip").is_file() and (out / "vecnormalize.pkl").is_file()
    run = load_run(out)
    assert 0 < run.model.num_timesteps < 10_000_000


def test_compare_runs_the_baselines_on_each_runs_own_vehicle(tmp_path):
    """A run trained on another nozzle is compared with baselines on that nozzle; runs on two vehicles
    get a table each."""
    from agents.baselines import CosinePolicy
    from evaluation.compare.compute import run_compare
    from swimmer_env import SwimmerParams
    from swimmer_env.metrics import measure

    narrow = _train(tmp_path, "ppo_speed", "narrow", *TINY_PPO, "--set", "env.kwargs.exit_area=0.03")
    default = _train(tmp_path, "ppo_speed", "default", *TINY_PPO)
    assert run_compare([narrow, default], 2, tmp_path / "cmp") == 0
    report = json.loads((tmp_path / "cmp" / "compare.json").read_text())
    assert [v["vehicle"] for v in report["vehicles"]] == ["exit_area=0.03", "default vehicle"]
    cosine = report["vehicles"][0]["policies"][0]
    assert cosine["name"] == "cosine at omega_n"
    expected = measure(CosinePolicy(), SwimmerParams(exit_area=0.03), [1000, 1001], 512).mean_speed.mean()
    assert cosine["mean_speed"] == pytest.approx(expected, rel=1e-12)
    assert report["vehicles"][0]["policies"][-1]["name"] == "narrow (PPO)"
    assert "### exit_area=0.03" in (tmp_path / "cmp" / "compare.md").read_text()


def test_the_scripts_work_from_any_working_directory(tmp_path):
    result = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "reproduce", "--coarse", "--no-plots", "--out", "rep"],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert (tmp_path / "rep" / "reproduction.json").is_file()
    result = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--help"], capture_output=True, text=True, cwd=tmp_path
    )
    assert result.returncode == 0 and "--config" in result.stdout


def test_energy_command_writes_the_audit(tmp_path):
    result = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "energy", "--out", str(tmp_path / "energy")],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    data = json.loads((tmp_path / "energy" / "energy.json").read_text())
    closure = {(r["model"], r["substeps"]): r["relative_to_input"] for r in data["audit_closure"]}
    assert abs(closure[("consistent", 32)]) < 1e-8 and closure[("printed", 32)] > 1.0
    assert "## The audit closes" in (tmp_path / "energy.md").read_text()


@pytest.mark.slow
def test_recurrent_ppo_and_a_history_act_alike_through_both_engines(tmp_path):
    """A RecurrentPPO run (ppo_lstm) and a PPO run with an ObservationHistory train on their task id; over two
    evaluation episodes the batched engine (TrainedRun.actions: the LSTM state and the history follow the
    swimmers' clocks) and gymnasium.make one episode at a time (predict with SB3's state and episode_start)
    give the same actions, and the memory matters: the actions differ from a memoryless replay's."""
    from dataclasses import replace

    from swimmer_env.benchmark.episodes import run_batched, run_gymnasium
    from swimmer_env.benchmark.protocol import benchmark_id

    bench = replace(benchmark_id("SizeChangingSwimmerStation-v0"), steps=48)
    for name in ("printed_station_lstm", "printed_station_history"):
        cmd = [sys.executable, str(ROOT / "train.py"), "--config", str(ROOT / "configs" / "observation" / f"{name}.yaml"),
               "--out", str(tmp_path / name), "--no-progress", *TINY_PPO]  # fmt: skip
        result = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=tmp_path)
        assert result.returncode == 0, result.stderr[-3000:]
        run = load_run(tmp_path / name)
        batched = run_batched(run, bench, [1000, 1001], "rest")["action"]
        one_by_one = run_gymnasium(run, bench, [1000, 1001], "rest")["action"]
        np.testing.assert_allclose(batched, one_by_one, atol=1e-6)

        def forget(obs, run=run):  # every step an episode's first: no memory
            return run.predict(obs, episode_start=np.ones(1, bool))[0]

        forgetful = run_gymnasium(forget, bench, [1000], "rest")
        assert np.max(np.abs(forgetful["action"][:, 0] - one_by_one[:, 0])) > 1e-4
