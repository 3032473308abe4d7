"""Native vector environments against the single environment, SyncVectorEnv and DummyVecEnv."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import data_equivalence

from swimmer_env import SwimmerParams
from swimmer_env import integrate as kernel
from swimmer_env.batch import SwimmerBatch
from swimmer_env.vector import SwimmerVectorEnv

CASES = {
    "hull on, rest": ({}, None),
    "hull off, inflated (terminations)": ({"hull": False}, {"start": "inflated"}),
    "efficiency reward, other nozzle": ({"reward": "efficiency", "exit_area": 0.03}, None),
    "design randomised and observed": (
        {"design_ranges": {"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)}, "observe_design": True},
        None,
    ),
    "design randomised, stiffness too, one field exact": (
        {"design_ranges": {"b0": (0.15, 0.30), "stiffness": (12.0, 20.0), "drag_coefficient": (0.04, 0.06)}},
        {"params": {"b0": 0.25}},
    ),
}


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_gymnasium_vector_env_equals_sync_vector_env(case):
    kwargs, options = CASES[case]
    n = 5
    native = gym.make_vec(
        "SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="vector_entry_point", max_episode_steps=25, **kwargs
    )
    sync = gym.make_vec("SizeChangingSwimmer-v0", num_envs=n, vectorization_mode="sync", max_episode_steps=25, **kwargs)
    assert isinstance(native, SwimmerVectorEnv)
    assert native.observation_space == sync.observation_space and native.action_space == sync.action_space
    assert native.single_observation_space == sync.single_observation_space
    assert native.metadata["autoreset_mode"] == sync.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    assert data_equivalence(native.reset(seed=11, options=options), sync.reset(seed=11, options=options), exact=True)
    rng = np.random.default_rng(1)
    ends = 0
    for _ in range(90):
        actions = rng.uniform(-1.3, 1.3, size=(n, 1)).astype(np.float32)
        a, b = native.step(actions), sync.step(actions)
        assert data_equivalence(a, b, exact=True)
        ends += int(np.sum(a[2] | a[3]))
    assert ends >= n  # episodes ended and were auto-reset


def test_batch_trajectories_equal_single_envs_to_1e12_with_per_swimmer_params():
    params = [
        SwimmerParams(),
        SwimmerParams(exit_area=0.03, drag_coefficient=0.1),
        SwimmerParams(hull=False, friction_factor=0.5),
    ]
    seeds = [0, 1, 2]
    dt = 2 * np.pi / 16
    batch = SwimmerBatch(params, 3, dt, 8)
    batch.reset(slice(None), [gym.utils.seeding.np_random(s)[0] for s in seeds])
    singles = [gym.make("SizeChangingSwimmer-v0", params=p) for p in params]
    obs = [env.reset(seed=s)[0] for env, s in zip(singles, seeds, strict=True)]
    np.testing.assert_array_equal(batch.observations(), np.stack(obs))
    actions = np.random.default_rng(5).uniform(-1, 1, size=(200, 3))
    for a in actions:
        q = batch.step(a)
        for i, env in enumerate(singles):
            if q.status[i] != kernel.STATUS_VALID:
                continue
            *_, info = env.step(a[i : i + 1])
            np.testing.assert_allclose(batch.state[i], env.unwrapped.state, rtol=0, atol=1e-12)
            assert abs(q.mean_speed[i] - info["reward_forward"]) <= 1e-12


@pytest.mark.parametrize("design", [False, True], ids=["fixed design", "randomised design"])
def test_sb3_vec_env_equals_dummy_vec_env(design):
    from stable_baselines3.common.env_util import make_vec_env

    from swimmer_env.vector import SwimmerVecEnv

    n = 4
    kwargs = {"max_episode_steps": 30, "hull": False}
    if design:
        kwargs |= {"design_ranges": {"exit_area": (0.02, 0.08), "friction_factor": (0.1, 0.5)}, "observe_design": True}
    native = SwimmerVecEnv(n, **kwargs)
    dummy = make_vec_env("SizeChangingSwimmer-v0", n_envs=n, env_kwargs=kwargs)
    native.seed(7)
    dummy.seed(7)
    native.set_options({"start": "inflated"})
    dummy.set_options({"start": "inflated"})
    np.testing.assert_array_equal(native.reset(), dummy.reset())
    assert data_equivalence(native.reset_infos, dummy.reset_infos, exact=True)
    dones_seen = 0
    for i1, i2, d1 in _steps_side_by_side(native, dummy, n, 100, seed=2):
        for a, b in zip(i1, i2, strict=True):
            b = {k: v for k, v in b.items() if k != "episode"}  # Monitor's wall-clock episode record
            assert data_equivalence(a, b, exact=True), (sorted(a), sorted(b))
        assert data_equivalence(native.reset_infos, dummy.reset_infos, exact=True)
        dones_seen += int(d1.sum())
    assert dones_seen >= n


def _steps_side_by_side(native, dummy, n: int, steps: int, seed: int):
    """Step both VecEnvs with the same random actions, asserting equal observations, rewards and dones;
    yields each step's two info lists and the dones."""
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        actions = rng.uniform(-1, 1, size=(n, 1)).astype(np.float32)
        o1, r1, d1, i1 = native.step(actions)
        o2, r2, d2, i2 = dummy.step(actions)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(d1, d2)
        yield i1, i2, d1


SENSING_CHAINS = {
    "noise and delay": [{"ObservationNoise": {"std": 0.05}}, {"ActionDelay": {"steps": 2}}],
    "delay then partial": [{"ActionDelay": {"steps": 1}}, {"PartialObservation": {"observed": ["b", "bdot"]}}],
    "noise then partial": [{"ObservationNoise": {"std": [0.1, 0.0, 0.02]}}, "PartialObservation"],
    "noise then size sensor": [{"ObservationNoise": {"std": 0.05}}, {"SizeSensor": {"unknown_speed": 1.5}}],
}


@pytest.mark.parametrize("chain", list(SENSING_CHAINS), ids=list(SENSING_CHAINS))
def test_sb3_vec_env_with_sensing_equals_dummy_vec_env_over_wrapped_envs(chain):
    """One implementation of sensing: the native VecEnv's stages equal the Gymnasium wrappers on each single
    env (the same draws from each env's generator), through episode ends and auto-resets."""
    from stable_baselines3.common.env_util import make_vec_env

    from swimmer_env.vector import SwimmerVecEnv
    from swimmer_env.wrappers import WRAPPERS

    items, n, kwargs = SENSING_CHAINS[chain], 3, {"max_episode_steps": 25}

    def wrap(env):
        for item in items:
            name, keywords = (item, {}) if isinstance(item, str) else next(iter(item.items()))
            env = WRAPPERS[name](env, **keywords)
        return env

    native = SwimmerVecEnv(n, sensing=items, **kwargs)
    dummy = make_vec_env("SizeChangingSwimmer-v0", n_envs=n, env_kwargs=kwargs, wrapper_class=wrap)
    assert native.observation_space == dummy.observation_space
    native.seed(3)
    dummy.seed(3)
    np.testing.assert_array_equal(native.reset(), dummy.reset())
    for i1, i2, _ in _steps_side_by_side(native, dummy, n, 60, seed=4):  # two episode ends each
        for a, b in zip(i1, i2, strict=True):
            if "terminal_observation" in a:
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])


def test_sb3_vec_env_under_vecnormalize_and_vecmonitor():
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from swimmer_env.vector import SwimmerVecEnv

    venv = VecNormalize(VecMonitor(SwimmerVecEnv(3, max_episode_steps=20)))
    venv.seed(0)
    venv.reset()
    episodes = 0
    for _ in range(45):
        obs, rewards, dones, infos = venv.step(np.ones((3, 1), np.float32))
        assert np.all(np.isfinite(obs)) and np.all(np.isfinite(rewards))
        for done, info in zip(dones, infos, strict=True):
            if done:
                assert "episode" in info and info["episode"]["l"] == 20
                assert "terminal_observation" in info
                episodes += 1
    assert episodes == 6


def test_minimal_info_mode_and_bad_actions():
    from swimmer_env.vector import SwimmerVecEnv

    venv = SwimmerVecEnv(2, info_mode="minimal", max_episode_steps=3)
    venv.reset()
    for _ in range(3):
        _, _, dones, infos = venv.step(np.zeros((2, 1), np.float32))
    assert dones.all() and set(infos[0]) == {"TimeLimit.truncated", "terminal_observation"}
    assert venv.step_quantities.mean_speed.shape == (2,)
    with pytest.raises(ValueError, match="action"):
        venv.step(np.zeros((3, 1)))
    with pytest.raises(ValueError, match="action must be finite"):
        venv.step(np.array([[np.nan], [0.0]]))
    with pytest.raises(ValueError, match=r"action must be a numeric array of shape \(2, 1\)"):
        venv.step(np.array([["fast"], ["slow"]], dtype=object))
    gym_venv = gym.make_vec("SizeChangingSwimmer-v0", num_envs=2, vectorization_mode="vector_entry_point")
    gym_venv.reset(seed=0)
    with pytest.raises(ValueError, match="action must be finite"):
        gym_venv.step(np.array([[np.inf], [0.0]], np.float32))


def test_native_training_env_from_config_keeps_the_time_limit():
    from agents.config import load_config
    from agents.runs import make_vec_env_from_config

    root = __import__("pathlib").Path(__file__).parents[1]
    config = load_config(root / "configs" / "ppo_speed.yaml", ["vec_env=native"])
    venv = make_vec_env_from_config(config, 2, 0)
    assert venv.venv.core.max_episode_steps == 512  # the registration's 32 natural periods
    config = load_config(root / "configs" / "ppo_speed.yaml", ["vec_env=native", "env.kwargs.max_episode_steps=7"])
    venv = make_vec_env_from_config(config, 2, 0)
    venv.reset()
    for _ in range(7):
        _, _, dones, infos = venv.step(np.zeros((2, 1), np.float32))
    assert dones.all() and infos[0]["episode"]["l"] == 7
    # training gets the infos SB3 reads, not the physics table (a tenth of a fast run's time)
    assert venv.venv.info_mode == "minimal" and infos[0]["TimeLimit.truncated"]
    assert infos[0]["terminal_observation"].shape == (3,) and "power_in" not in infos[0]
