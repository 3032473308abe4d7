"""The one engine: the table of step quantities, the runner, the metrics function, the vector envs'
per-swimmer parameters and options, and compare on each run's own vehicle."""

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from agents.baselines import CosinePolicy, ZeroPolicy
from swimmer_env import SwimmerParams
from swimmer_env.metrics import measure, steady_metrics
from swimmer_env.quantities import INFO_KEYS, INFO_LEVELS, KERNEL_MEANS, info_keys_markdown, info_quantities
from swimmer_env.reference import reference_solve
from swimmer_env.runner import recorded_fields, run_gait, steady_window
from swimmer_env.vector import SwimmerVectorEnv
from tests.golden import INFO_KEYS as V0_INFO_KEYS

ROOT = Path(__file__).parents[1]


def test_the_table_feeds_info_and_the_readme():
    for level in INFO_LEVELS:
        env = gym.make("SizeChangingSwimmer-v0", info_level=level)
        env.reset(seed=0)
        *_, info = env.step(np.zeros(1, np.float32))
        assert set(info) == {q.name for q in info_quantities(level)}
    # the default is the info documented before the audit; the audit level gives every key of the table
    default = gym.make("SizeChangingSwimmer-v0")
    default.reset(seed=0)
    assert set(default.step(np.zeros(1, np.float32))[4]) == set(V0_INFO_KEYS)
    assert {q.name for q in info_quantities("audit")} == set(INFO_KEYS)
    assert info_keys_markdown() in (ROOT / "docs" / "env.md").read_text(), (
        "docs/env.md: run python evaluate.py sections"
    )
    run = run_gait(ZeroPolicy(), SwimmerParams(), [0], 32, record="all", info_level="audit")
    assert {q.name for q in KERNEL_MEANS} <= set(run.records) and set(INFO_KEYS) <= set(run.records)


def test_each_info_level_integrates_only_its_quantities_and_the_same_trajectory():
    """A cheaper level gives the same states and the same values for its quantities, bit for bit."""
    gait = ZeroPolicy()
    runs = {
        level: run_gait(
            gait, SwimmerParams(model="consistent"), [0, 1], 48, record="all", info_level=level, start="inflated"
        )
        for level in INFO_LEVELS
    }
    for level, run in runs.items():
        for name in recorded_fields(level):
            np.testing.assert_array_equal(run[name], runs["audit"][name], err_msg=f"{level}: {name}")
        with pytest.raises(KeyError, match="did not record"):
            _ = run["energy_residual"] if level != "audit" else run["no such field"]


def test_steady_window_rule():
    assert steady_window(512, 16) == slice(256, 512)
    assert steady_window(500, 16) == slice(500 - 15 * 16, 500)  # whole periods in the second half
    with pytest.raises(ValueError, match="no whole period"):
        steady_window(20, 16)


def test_metrics_on_a_coasting_gait_are_not_steady():
    # inflated start, no excitation: the body is pushed once and coasts; no cost of transport for it
    m = measure(ZeroPolicy(), SwimmerParams(), [0], 64, start="inflated")
    assert not m.steady[0] and math.isnan(m.cost_of_transport[0]) and math.isnan(m.efficiency_eta[0])


def test_runner_continuous_cosine_against_solve_ivp():
    params = SwimmerParams()
    start = np.array([[0.0, 0.0, params.inflated_minor_axis, 0.0]])
    run = run_gait(
        CosinePolicy(1.2, continuous=True),
        params,
        0,
        60,
        control_interval=0.05,
        substeps=8,
        initial_state=start,
        record="all",
    )
    y, _ = reference_solve(params, start[0], (0.0, 3.0), psi=lambda t: params.psi_max * math.cos(1.2 * t))
    assert run["b"][-1, 0] == pytest.approx(y[2], abs=1e-6) and run["u"][-1, 0] == pytest.approx(y[1], rel=1e-5)


def test_both_vector_envs_take_a_list_of_params_and_refuse_mixed_omega_n():
    from swimmer_env.vector import SwimmerVecEnv

    params = [
        SwimmerParams(),
        SwimmerParams(exit_area=0.03, stiffness=SwimmerParams(exit_area=0.03).deformation_inertia),
    ]
    for venv in (SwimmerVecEnv(2, params=params), SwimmerVectorEnv(2, params=params)):
        assert venv.core.params == params
    sb3 = SwimmerVecEnv(2, params=params)
    assert sb3.get_attr("params") == params
    policy = CosinePolicy.for_env(sb3)
    assert policy.dt == pytest.approx(2 * math.pi / 16) and policy.natural_frequency == pytest.approx(1.0)
    with pytest.raises(ValueError, match="share omega_n"):
        SwimmerVecEnv(2, params=[SwimmerParams(), SwimmerParams(stiffness=1.0)])
    with pytest.raises(ValueError, match="share omega_n"):
        SwimmerVectorEnv(2, params=[SwimmerParams(), SwimmerParams(stiffness=1.0)])


def test_sb3_vec_env_per_environment_reset_options():
    from swimmer_env.vector import SwimmerVecEnv

    venv = SwimmerVecEnv(3)
    venv.seed(0)
    venv.set_options([{"start": "inflated", "noise": 0.0}, None, {"start": "rest", "noise": 0.0}])
    obs = venv.reset()
    b0 = SwimmerParams().b0
    assert obs[0, 1] == pytest.approx(b0 * math.sqrt(3.5)) and obs[2, 1] == pytest.approx(b0)
    assert b0 <= obs[1, 1] <= b0 + 1e-3  # default options: rest with noise


def test_gymnasium_vector_env_infos_come_from_the_table():
    venv = SwimmerVectorEnv(2, max_episode_steps=3)
    venv.reset(seed=0)
    for _ in range(4):  # the 4th step resets both (NEXT_STEP autoreset)
        _, _, _, _, infos = venv.step(np.zeros((2, 1), np.float32))
    assert {k for k in infos if not k.startswith("_")} == {"t", "x", "psi", "hull_contact"}  # reset infos only


def test_metrics_per_swimmer_match_one_swimmer_runs():
    ratios = np.array([0.8, 1.0, 1.4])
    batch = steady_metrics(run_gait(CosinePolicy(ratios), SwimmerParams(), [1, 1, 1], 128))
    for i, r in enumerate(ratios):
        one = measure(CosinePolicy(r), SwimmerParams(), [1], 128)
        assert batch.mean_speed[i] == pytest.approx(one.mean_speed[0], rel=1e-14)
        assert batch.cost_of_transport[i] == pytest.approx(one.cost_of_transport[0], rel=1e-14, nan_ok=True)


@pytest.mark.parametrize("level", INFO_LEVELS)
@pytest.mark.parametrize("reward", ["speed", "efficiency"])
def test_the_single_env_lean_path_equals_the_batched_step_output(level, reward):
    from swimmer_env.core import SwimmerCore

    lean, batched = (SwimmerCore(1, reward, info_level=level, hull=False) for _ in range(2))
    rng = np.random.default_rng(3)
    for core in (lean, batched):
        core.reset(slice(None), np.random.default_rng(0), {"start": "inflated"})
    for action in rng.uniform(-1, 1, 80):
        reward_lean, ended_lean, info_lean = lean.step_single(float(action))
        out = batched.step_clipped(np.array([action]))
        assert (reward_lean, ended_lean) == (float(out.reward[0]), bool(out.terminated[0]))
        assert info_lean == out.info(0)
        np.testing.assert_array_equal(lean.observation(0), batched.observations()[0])
        if ended_lean:
            break


def test_every_swimmers_info_at_once_equals_each_info():
    from swimmer_env.core import SwimmerCore

    core = SwimmerCore(5, "efficiency", info_level="audit", hull=False)
    core.reset(slice(None), [np.random.default_rng(s) for s in range(5)], {"start": "inflated"})
    for action in np.random.default_rng(1).uniform(-1, 1, (60, 5, 1)):
        out = core.step(action)
        infos = out.infos()
        assert infos == [out.info(i) for i in range(5)]
        assert all(type(infos[i][key]) is type(value) for i in range(5) for key, value in out.info(i).items())
