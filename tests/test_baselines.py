import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from agents.baselines import BangBangPolicy, CosinePolicy, FourierGait, HeldPolicy, PiecewiseGait, ZeroPolicy
from swimmer_env import SwimmerParams
from swimmer_env.metrics import measure
from swimmer_env.runner import Swimmers, run_gait

PSI_MAX = SwimmerParams().psi_max
DT = 2 * math.pi / 16
FLOAT32_PSI = 1e-7 * PSI_MAX  # actions are float32 (the action space), psi_max * 2^-24 rounding


def test_cosine_matches_formula_at_env_times_across_resets():
    policy = CosinePolicy(frequency_ratio=1.3, amplitude=0.7)
    env = gym.make("SizeChangingSwimmer-v0", max_episode_steps=23)
    obs, _ = env.reset(seed=0)
    state, start = None, np.array([True])
    checked = resets = 0
    t_before = 0.0
    for _ in range(80):
        action, state = policy.predict(obs, state=state, episode_start=start)
        obs, _, term, trunc, info = env.step(action)
        # psi is held from the start of the step: psi = 0.7 psi_max cos(1.3 t_start)
        assert info["psi"] == pytest.approx(0.7 * PSI_MAX * math.cos(1.3 * t_before), abs=FLOAT32_PSI)
        checked += 1
        t_before = info["t"]
        start = np.array([term or trunc])
        if term or trunc:
            obs, _ = env.reset()
            t_before = 0.0
            resets += 1
    assert checked == 80 and resets == 3


def test_cosine_in_a_vectorized_env_with_auto_reset():
    from stable_baselines3.common.env_util import make_vec_env

    venv = make_vec_env("SizeChangingSwimmer-v0", n_envs=3, seed=0, env_kwargs={"max_episode_steps": 17})
    policy = CosinePolicy.for_env(venv, frequency_ratio=0.8)
    obs = venv.reset()
    state, start = None, np.ones(3, dtype=bool)
    t_before = np.zeros(3)
    for _ in range(60):
        actions, state = policy.predict(obs, state=state, episode_start=start)
        obs, _, dones, infos = venv.step(actions)
        for i, info in enumerate(infos):
            assert info["psi"] == pytest.approx(PSI_MAX * math.cos(0.8 * t_before[i]), abs=FLOAT32_PSI)
            t_before[i] = 0.0 if dones[i] else info["t"]
        start = dones
    assert policy.dt == pytest.approx(DT)


def test_bang_bang_sign_logic():
    policy = BangBangPolicy()
    obs = np.array([[0.0, 0.21, 0.3], [1.0, 0.22, -1e-9], [2.0, 0.2, 0.0]], np.float32)
    actions, _ = policy.predict(obs)
    np.testing.assert_array_equal(actions, np.array([[1.0], [-1.0], [1.0]], np.float32))
    single, _ = policy.predict(obs[1])
    assert single.shape == (1,) and single[0] == -1.0


def test_zero_policy_and_shapes():
    actions, state = ZeroPolicy().predict(np.zeros((4, 3), np.float32))
    assert actions.shape == (4, 1) and not actions.any() and state is None
    with pytest.raises(ValueError, match="shape"):
        ZeroPolicy().predict(np.zeros(4))


def test_bang_bang_swims_faster_than_cosine_at_natural_frequency():
    params = SwimmerParams()
    speeds = {
        name: measure(g, params, [0], 512).mean_speed[0]
        for name, g in {"cosine": CosinePolicy(), "bangbang": BangBangPolicy()}.items()
    }
    # measured: 3.04 vs 2.06 (1.48x): bang-bang puts psi_max into every stroke, the cosine only at its peaks
    assert speeds["bangbang"] > 1.3 * speeds["cosine"]


def _env_episode(policy, seed: int, steps: int, **env_kwargs):
    """The same gait through gymnasium.make and SB3's predict: (obs after each step, infos)."""
    env = gym.make("SizeChangingSwimmer-v0", max_episode_steps=steps, **env_kwargs)
    obs, _ = env.reset(seed=seed)
    state, start, rows, infos = None, np.array([True]), [], []
    for _ in range(steps):
        action, state = policy.predict(obs, state=state, episode_start=start)
        obs, _, _, _, info = env.step(action)
        start = np.array([False])
        rows.append(obs)
        infos.append(info)
    return np.array(rows), infos


@pytest.mark.parametrize("gait", ["cosine", "bangbang", "held", "zero"])
def test_runner_equals_the_env_driven_by_predict(gait):
    """Each gait is written once: its batched ``actions`` in the runner and its SB3 ``predict`` in the
    env give the same episode (to float32 rounding of the action)."""
    policy = {
        "cosine": CosinePolicy(1.3, 0.8),
        "bangbang": BangBangPolicy(),
        "held": HeldPolicy(),
        "zero": ZeroPolicy(),
    }[gait]
    run = run_gait(policy, SwimmerParams(), [5], 64, record="all")
    obs, infos = _env_episode(policy, 5, 64)
    np.testing.assert_allclose(run["b"][:, 0], obs[:, 1], rtol=1e-6)
    np.testing.assert_allclose(run["psi"][:, 0], [i["psi"] for i in infos], atol=FLOAT32_PSI)
    np.testing.assert_allclose(run["x"][:, 0], [i["x"] for i in infos], rtol=1e-5, atol=1e-9)


def test_the_held_step_rings_on_under_the_printed_model_and_down_under_the_consistent_one():
    """One step of the action to +1, then held: the printed model's ring keeps swimming at about 0.8 of the
    cosine (its thrust does not drain the ring's energy), the consistent model's rings down; the first
    periods match the solve_ivp reference of the same held input."""
    from swimmer_env.reference import reference_solve

    for model, lower, upper in (("printed", 0.7, 0.9), ("consistent", 0.0, 0.15)):
        params = SwimmerParams(model=model)
        run = run_gait(HeldPolicy(), params, [0], 16 * 32, record="all")
        cosine = run_gait(CosinePolicy(), params, [0], 16 * 32, record="all")["u"][-64:, 0].mean()
        assert lower < run["u"][-64:, 0].mean() / cosine < upper, model
        noise_free = run_gait(HeldPolicy(), params, [0], 32, record="all", noise=0.0)
        y, _ = reference_solve(params, np.array([0.0, 0.0, params.b0, 0.0]), (0.0, 32 * noise_free.dt),
                               psi=lambda t, p=params: p.psi_max)  # fmt: skip
        np.testing.assert_allclose([noise_free["x"][-1, 0], noise_free["u"][-1, 0]], y[:2], rtol=1e-5, atol=1e-7)


def test_runner_with_steps_per_period_other_than_16():
    run = run_gait(CosinePolicy(), SwimmerParams(), [2], 96, steps_per_period=24, record="all")
    _, infos = _env_episode(CosinePolicy(dt=2 * math.pi / 24), 2, 96, steps_per_period=24)
    assert run.dt == pytest.approx(2 * math.pi / 24) and run.window == slice(48, 96)
    np.testing.assert_allclose(run["x"][:, 0], [i["x"] for i in infos], rtol=1e-5, atol=1e-9)


def test_fourier_gait_with_one_harmonic_is_the_cosine():
    t = np.linspace(0, 10, 7)
    view = Swimmers.from_observations(np.zeros((7, 3), np.float32), t, 0.2, 1.0)
    fourier = FourierGait([1.2, 0.0, 0.7, 0.0]).actions(view)
    np.testing.assert_allclose(fourier, CosinePolicy(1.2, 0.7).actions(view), rtol=1e-14)
    with pytest.raises(ValueError, match="2K"):
        FourierGait([1.0, 0.0, 1.0])


def test_bad_baseline_arguments():
    with pytest.raises(ValueError, match="frequency_ratio"):
        CosinePolicy(frequency_ratio=0.0)
    with pytest.raises(ValueError, match="amplitude"):
        CosinePolicy(amplitude=1.5)
    with pytest.raises(ValueError, match="amplitude"):
        BangBangPolicy(amplitude=float("nan"))


def test_piecewise_gait_holds_its_levels_over_the_period():
    view = Swimmers.from_observations(np.zeros((6, 3), np.float32), np.array([0.0, 1.0, 3.0, 3.2, 6.0, 7.0]), 0.2, 1.0)
    # two levels over a period 2 pi: +1 on [0, pi), -0.5 on [pi, 2 pi); 3.2 and 6.0 are in the second half
    np.testing.assert_array_equal(PiecewiseGait([1.0, 1.0, -0.5]).actions(view), [1.0, 1.0, 1.0, -0.5, -0.5, 1.0])
    with pytest.raises(ValueError, match="K \\+ 1"):
        PiecewiseGait([1.0, 0.5])


@pytest.mark.parametrize("run_dir", ["trained/ppo_speed/seed0", "trained/sac_speed/seed0"])
def test_a_trained_runs_batched_actions_are_sb3_predict(run_dir):
    """``TrainedRun.actions`` skips SB3's per-call checks, not its arithmetic: the same actions as
    ``predict(..., deterministic=True)`` bit for bit, PPO (clipped) and SAC (squashed, unscaled)."""
    from agents.runs import load_run

    run = load_run(Path(__file__).resolve().parent.parent / run_dir)
    observations = np.random.default_rng(0).normal(0.0, [1.0, 0.1, 0.5], size=(64, 3)).astype(np.float32)
    view = Swimmers.from_observations(observations, np.zeros(64), 0.2, 1.0)
    expected, _ = run.predict(observations, deterministic=True)
    np.testing.assert_array_equal(run.actions(view), np.asarray(expected, dtype=np.float64).reshape(-1))
