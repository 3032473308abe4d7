import json
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from agents.baselines import CosinePolicy
from evaluation.sweep.compute import parse_grid, run_sweep

ROOT = Path(__file__).parents[1]


def test_parse_grid():
    name, values = parse_grid("exit_area=0.02:0.10:5")
    assert name == "exit_area" and np.allclose(values, [0.02, 0.04, 0.06, 0.08, 0.10])
    assert parse_grid("b0=0.15,0.2")[1].tolist() == [0.15, 0.2]
    for bad in ("nozzle=1:2:3", "exit_area=1:2", "exit_area", "exit_area=a,b", "exit_area=0:1:0"):
        with pytest.raises(ValueError, match="--grid"):
            parse_grid(bad)


def test_sweep_point_equals_the_environment_with_the_cosine_policy():
    result = run_sweep([("frequency_ratio", np.array([1.0, 1.5]))], "cosine", periods=32)
    for row in result["rows"]:
        policy, env = CosinePolicy(row["frequency_ratio"]), gym.make("SizeChangingSwimmer-v0")
        obs, _ = env.reset(seed=0)
        state, speed, positive = None, [], []
        for _ in range(32 * 16):
            action, state = policy.predict(obs, state)
            obs, _, _, _, info = env.step(action)
            speed.append(info["reward_forward"])
            positive.append(info["power_in_positive"])
        # same model, start, gait and steady window; the env's actions are float32 (1e-8 relative)
        assert row["mean_speed"] == pytest.approx(np.mean(speed[256:]), rel=1e-6)
        assert row["cost_of_transport"] == pytest.approx(np.mean(positive[256:]) / np.mean(speed[256:]), rel=1e-6)


def test_sweep_rejects_impossible_designs():
    with pytest.raises(ValueError, match="exit_area"):
        run_sweep([("exit_area", np.array([0.05, 0.5]))], "cosine", periods=4)
    with pytest.raises(ValueError, match="frequency_ratio only"):
        run_sweep([("frequency_ratio", np.array([1.0]))], "bangbang", periods=4)


@pytest.mark.slow
def test_sweep_cli_end_to_end(tmp_path):
    out = tmp_path / "sweep"
    cmd = [
        sys.executable,
        str(ROOT / "evaluate.py"),
        "sweep",
        "--grid",
        "exit_area=0.03:0.07:3",
        "--grid",
        "amplitude=0.5,1.0",
        "--gait",
        "bangbang",
        "--periods",
        "6",
        "--out",
        str(out),
    ]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    data = json.loads((out / "sweep.json").read_text())
    assert data["points"] == 6 and len((out / "sweep.csv").read_text().splitlines()) == 7
    speeds = {(r["exit_area"], r["amplitude"]): r["mean_speed"] for r in data["rows"]}
    assert speeds[(0.03, 1.0)] > speeds[(0.07, 1.0)]  # smaller nozzle, faster jet
    assert speeds[(0.05, 1.0)] > speeds[(0.05, 0.5)]  # more excitation, faster
    for key in ("mean_speed_body_lengths_per_s", "cost_of_transport", "efficiency_eta"):
        assert (out / f"heatmap_{key}.png").stat().st_size > 10_000
    bad = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "sweep", "--grid", "nozzle=1:2:2"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert bad.returncode == 2 and "unknown name" in bad.stderr and "Traceback" not in bad.stderr
