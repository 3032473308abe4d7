"""The direct optimizer and the Pareto machinery."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from agents.baselines import BangBangPolicy, CosinePolicy
from evaluation.optimize.compute import measure_gaits, optimize_fourier, sweep_bang_bang
from evaluation.pareto.compute import dominates_front, pareto_front
from swimmer_env import SwimmerParams

ROOT = Path(__file__).parents[1]


def test_optimizer_finds_resonance_of_the_linear_oscillator():
    # hull off, small amplitude: a linear oscillator whose stroke, and so speed, peaks at omega_n
    params = SwimmerParams(hull=False)
    bound = 0.02
    result = optimize_fourier(
        0.0,
        harmonics=1,
        restarts=2,
        maxiter=40,
        popsize=8,
        periods=8,
        params=params,
        polish_iterations=60,
        coefficient_bound=bound,
        ratio_bounds=(0.5, 1.5),
    )
    # the exhaustive answer for a pure cosine of the same amplitude, on a fine grid of ratios
    ratios = np.linspace(0.8, 1.2, 81)
    amplitude = np.full(ratios.shape, bound * np.sqrt(2))
    grid = measure_gaits(CosinePolicy(ratios, amplitude), params, len(ratios), periods=8, seed=0)
    best_grid_ratio = ratios[np.nanargmax(grid.mean_speed)]
    assert abs(best_grid_ratio - 1.0) < 0.06
    assert abs(result.best[0] - best_grid_ratio) < 0.03, (result.best, best_grid_ratio)
    # and it uses the whole amplitude it is allowed, in the first harmonic
    assert np.hypot(result.best[2], result.best[3]) > 0.9 * bound * np.sqrt(2)
    assert result.means["mean_speed"] >= 0.99 * np.nanmax(grid.mean_speed)
    spreads = [r["objective"] for r in result.restarts]
    assert max(spreads) - min(spreads) < 0.05 * max(spreads)


def test_phase_zero_bang_bang_is_the_plain_bang_bang():
    import gymnasium as gym

    grid = sweep_bang_bang(0.0, phases=4, periods=8)
    i = int(np.flatnonzero(np.isclose(grid["phase"], 0.0))[0])
    # the plain bang-bang through the env and SB3's predict, measured over the same window
    env = gym.make("SizeChangingSwimmer-v0")
    obs, _ = env.reset(seed=0)
    speeds = []
    for _ in range(8 * 16):
        obs, reward, *_ = env.step(BangBangPolicy().predict(obs)[0])
        speeds.append(reward)
    assert grid["means"].mean_speed[i] == pytest.approx(np.mean(speeds[64:]), rel=1e-6)


def test_pareto_filter_on_hand_made_points():
    speed = np.array([1.0, 2.0, 3.0, 2.0, 1.5, 3.0, np.nan])
    cost = np.array([1.0, 2.0, 3.0, 1.5, 2.5, 4.0, 0.1])
    front = pareto_front(speed, cost)
    assert front.tolist() == [0, 3, 2]  # (1,1), (2,1.5), (3,3); (2,2),(1.5,2.5),(3,4) dominated; NaN never
    ok, missing = dominates_front((np.array([1.0, 3.0]), np.array([0.9, 2.9])), (speed[front], cost[front]))
    assert not ok and missing == [{"mean_speed": 2.0, "cost_of_transport": 1.5}]
    ok, missing = dominates_front((np.array([2.0, 3.5]), np.array([1.0, 3.0])), (speed[front], cost[front]))
    assert ok and not missing


@pytest.mark.slow
def test_optimize_and_pareto_commands_end_to_end(tmp_path):
    out = tmp_path / "opt"
    r = subprocess.run(
        [sys.executable, str(ROOT / "evaluate.py"), "optimize", "--coarse", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    report = json.loads((out / "optimize.json").read_text())
    assert report["fourier"]["mean_speed"] > 2.0 and report["bangbang"]["best"]["mean_speed"] > 2.0
    assert (out / "best_gaits.png").stat().st_size > 10_000
    out = tmp_path / "pareto"
    r = subprocess.run(
        [
            sys.executable,
            str(ROOT / "evaluate.py"),
            "pareto",
            "--coarse",
            "--energy-cost-weights",
            "0,300",
            "--out",
            str(out),
            str(ROOT / "trained" / "ppo_speed" / "seed0"),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    summary = json.loads((out / "pareto_summary.json").read_text())
    assert "learned_front_dominates_cosine_front" in summary and summary["best_direct_speed"] > 2.0
    assert (out / "pareto.png").stat().st_size > 10_000
