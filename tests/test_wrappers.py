"""Sensor and actuator wrappers: defaults, seeded reproducibility, spaces, the env checker, SB3 and make_vec."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import swimmer_env  # noqa: F401
from swimmer_env import sensing
from swimmer_env.params import SwimmerParams
from swimmer_env.wrappers import WRAPPERS as REGISTRY
from swimmer_env.wrappers import (
    ActionDelay,
    ActionGain,
    ObservationHistory,
    ObservationNoise,
    PartialObservation,
    SizeSensor,
    typical_range,
)

WRAPPERS = list(REGISTRY.values())  # every stage of the sensing registry has its wrapper


def _episode(env, seed, steps=40):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for k in range(steps):
        obs, *_ = env.step(np.array([np.cos(0.4 * k)], np.float32))
        out.append(obs)
    return np.array(out)


@pytest.mark.parametrize("wrapper", WRAPPERS, ids=lambda w: w.__name__)
def test_defaults_alone_pass_the_checker_and_are_seeded(wrapper):
    env = wrapper(gym.make("SizeChangingSwimmer-v0"))
    check_env(env, skip_render_check=True)
    a, b = _episode(env, 3), _episode(env, 3)
    np.testing.assert_array_equal(a, b)
    assert all(env.observation_space.contains(o) for o in a)


def test_a_stage_is_one_class_and_gets_its_wrapper():
    """Defining a SensingStage registers it; its Gymnasium wrapper takes its keywords after env."""

    class Blindfold(sensing.SensingStage):  # a stage only this test defines
        def __init__(self, value: float = 0.0) -> None:
            self.value = value

        def observe(self, observations, context):
            return np.full_like(observations, self.value)

    try:
        from swimmer_env.wrappers import _wrapper_of

        assert sensing.SENSORS["Blindfold"] is Blindfold
        env = _wrapper_of(Blindfold)(gym.make("SizeChangingSwimmer-v0"), value=0.5)
        obs, _ = env.reset(seed=0)
        assert env.value == 0.5 and np.all(obs == 0.5) and np.all(env.step(np.zeros(1, np.float32))[0] == 0.5)
        vector = sensing.Sensing(["Blindfold"])
        assert isinstance(vector.stages[0], Blindfold)
    finally:
        del sensing.SENSORS["Blindfold"]


def test_the_size_sensor_differences_b_and_hides_u():
    plain = _episode(gym.make("SizeChangingSwimmer-v0"), 4, 30)
    sensed = _episode(SizeSensor(gym.make("SizeChangingSwimmer-v0"), unknown_speed=1.5), 4, 30)
    assert np.all(sensed[:, 0] == 1.5) and sensed[0, 2] == 0 and np.array_equal(sensed[:, 1], plain[:, 1])
    dt = gym.make("SizeChangingSwimmer-v0").unwrapped.dt
    np.testing.assert_allclose(sensed[1:, 2], np.diff(plain[:, 1].astype(np.float64)) / dt, rtol=1e-4, atol=1e-6)


def test_observation_noise_scales_with_each_components_typical_range():
    plain = _episode(gym.make("SizeChangingSwimmer-v0"), 1, 200)
    env = ObservationNoise(gym.make("SizeChangingSwimmer-v0"), std=0.05)
    noisy = _episode(env, 1, 200)
    scale = 0.05 * typical_range(SwimmerParams())
    np.testing.assert_allclose(scale, [0.15, 0.0025, 0.0025], rtol=1e-6)
    # b is clipped at the hull (b0) from below, so compare u and bdot, away from the bounds
    spread = np.std(noisy[:, [0, 2]] - plain[:, [0, 2]], axis=0)
    np.testing.assert_allclose(spread, scale[[0, 2]], rtol=0.2)
    absolute = ObservationNoise(gym.make("SizeChangingSwimmer-v0"), std=[0.0, 0.0, 0.01], relative=False)
    diff = _episode(absolute, 1, 200) - plain
    assert np.all(diff[:, :2] == 0) and np.std(diff[:, 2]) == pytest.approx(0.01, rel=0.2)
    with pytest.raises(ValueError, match="std must be"):
        ObservationNoise(gym.make("SizeChangingSwimmer-v0"), std=-1)


def test_action_delay_shifts_the_commands_by_whole_steps():
    actions = np.random.default_rng(0).uniform(-1, 1, size=(30, 1)).astype(np.float32)

    def run(env):
        env.reset(seed=2)
        return np.array([env.step(a)[4]["psi"] for a in actions])

    plain, delayed = run(gym.make("SizeChangingSwimmer-v0")), run(ActionDelay(gym.make("SizeChangingSwimmer-v0"), 2))
    psi_max = SwimmerParams().psi_max
    np.testing.assert_allclose(delayed[2:], actions[:-2, 0] * psi_max, rtol=1e-6)
    assert np.all(delayed[:2] == 0) and np.allclose(plain, actions[:, 0] * psi_max, rtol=1e-6)
    np.testing.assert_array_equal(run(ActionDelay(gym.make("SizeChangingSwimmer-v0"), 0)), plain)


def test_action_gain_saturates_the_scaled_command_at_the_bounds():
    """psi = psi_max clip(gain a, -1, 1), the same through the wrapper, the native VecEnv and the batched chain;
    the analyses' own path (Sensing.policy_act) applies it and leaves the delay out."""
    actions = np.linspace(-1, 1, 21, dtype=np.float32)[:, None]
    env = ActionGain(gym.make("SizeChangingSwimmer-v0"), gain=1.25)
    env.reset(seed=1)
    psi = np.array([env.step(a)[4]["psi"] for a in actions])
    psi_max = SwimmerParams().psi_max
    np.testing.assert_allclose(psi, np.clip(1.25 * actions[:, 0], -1, 1) * psi_max, rtol=1e-6)
    assert np.sum(np.abs(psi) >= psi_max * (1 - 1e-6)) == np.sum(np.abs(actions) >= 0.8 - 1e-6) == 6  # |a| >= 1 / gain
    from swimmer_env.vector import SwimmerVecEnv

    gained, plain = SwimmerVecEnv(2, sensing=[{"ActionGain": {"gain": 1.25}}]), SwimmerVecEnv(2)
    for venv in (gained, plain):
        venv.seed(1)
        venv.reset()
    a = gained.step(np.array([[0.5], [0.9]], np.float32))[0]
    np.testing.assert_array_equal(a, plain.step(np.array([[0.625], [1.0]], np.float32))[0])
    chain = sensing.Sensing([{"ActionDelay": {"steps": 1}}, {"ActionGain": {"gain": 2.0}}])
    np.testing.assert_array_equal(chain.policy_act(np.array([[0.3], [-0.7]])), [[0.6], [-1.0]])
    with pytest.raises(ValueError, match="gain must be a finite number > 0"):
        sensing.ActionGain(gain=0)


def test_observation_history_stacks_the_last_frames_in_every_path():
    """The wrapper's observation is the last three plain observations, oldest first, the first repeated before
    there are three; the native VecEnv gives the same across its automatic reset; the analyses' own path
    (Sensing.policy_observe over a batch, by the swimmers' clocks) gives the same again, and starts anew
    where a clock restarts."""
    from swimmer_env.vector import SwimmerVecEnv

    plain_env = gym.make("SizeChangingSwimmer-v0", max_episode_steps=5)
    stacked_env = ObservationHistory(gym.make("SizeChangingSwimmer-v0", max_episode_steps=5), frames=3)
    assert stacked_env.observation_space.shape == (9,)
    plain, stacked = _episode(plain_env, 4, steps=5), _episode(stacked_env, 4, steps=5)
    expected = [np.concatenate([plain[max(k - j, 0)] for j in (2, 1, 0)]) for k in range(len(plain))]
    np.testing.assert_array_equal(stacked, expected)

    venv = SwimmerVecEnv(1, max_episode_steps=5, sensing=[{"ObservationHistory": {"frames": 3}}])
    venv.seed(4)
    observed = [venv.reset()[0]]
    for k in range(7):  # one automatic reset after the fifth step: the new episode's first observation thrice
        obs, _, dones, infos = venv.step(np.array([[np.cos(0.4 * k)]], np.float32))
        observed.append(infos[0]["terminal_observation"] if dones[0] else obs[0])
        if dones[0]:
            np.testing.assert_array_equal(obs[0], np.tile(obs[0][6:], 3))
    np.testing.assert_array_equal(observed[:6], stacked)

    chain = sensing.Sensing([{"ObservationHistory": {"frames": 2}}])
    first, second = np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[5.0, 6.0], [7.0, 8.0]])
    np.testing.assert_array_equal(chain.policy_observe(first, np.zeros(2)), [[1, 2, 1, 2], [3, 4, 3, 4]])
    np.testing.assert_array_equal(chain.policy_observe(second, np.ones(2)), [[1, 2, 5, 6], [3, 4, 7, 8]])
    np.testing.assert_array_equal(chain.policy_observe(second, np.array([2.0, 0.0])), [[5, 6, 5, 6], [7, 8, 7, 8]])
    with pytest.raises(ValueError, match="frames must be an integer >= 1"):
        sensing.ObservationHistory(frames=0)


def test_partial_observation_keeps_the_chosen_components_and_the_design():
    env = PartialObservation(gym.make("SizeChangingSwimmer-v0"), observed=["b"])
    assert env.observation_space.shape == (1,) and env.reset(seed=0)[0].shape == (1,)
    designed = gym.make("SizeChangingSwimmer-v0", design_ranges={"b0": (0.18, 0.25)}, observe_design=True)
    env = PartialObservation(designed)
    obs, _ = env.reset(seed=0)
    assert env.observed == ("b", "bdot") and obs.shape == (3,) and -1 <= obs[2] <= 1
    with pytest.raises(ValueError, match="observed must be"):
        PartialObservation(gym.make("SizeChangingSwimmer-v0"), observed=["x"])


def test_wrappers_under_make_vec_and_sb3():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    vec = gym.make_vec(
        "SizeChangingSwimmer-v0", num_envs=2, vectorization_mode="sync", wrappers=[ObservationNoise, ActionDelay]
    )
    obs, _ = vec.reset(seed=0)
    assert obs.shape == (2, 3)
    venv = make_vec_env("SizeChangingSwimmer-v0", n_envs=2, wrapper_class=PartialObservation)
    model = PPO("MlpPolicy", venv, n_steps=32, batch_size=32, n_epochs=1, device="cpu", seed=0)
    model.learn(64)
    assert model.observation_space.shape == (2,)


def test_configs_take_a_wrappers_list_checked_by_building_it(tmp_path):
    pytest.importorskip("stable_baselines3")
    from pathlib import Path

    from agents.config import ConfigError, load_config
    from agents.runs import make_vec_env_from_config

    base = Path(__file__).parents[1] / "configs" / "ppo_speed.yaml"
    good = [
        "vec_env=dummy",
        "wrappers=[{ObservationNoise: {std: 0.05}}, {ActionDelay: {steps: 2}}, PartialObservation]",
    ]
    config = load_config(base, good)
    assert config.wrappers == [
        {"ObservationNoise": {"std": 0.05}},
        {"ActionDelay": {"steps": 2}},
        {"PartialObservation": {}},
    ]
    venv = make_vec_env_from_config(config, 2, 0)
    assert venv.observation_space.shape == (2,) and venv.reset().shape == (2, 2)
    native = make_vec_env_from_config(load_config(base, good[1:]), 2, 0)  # the same sensing, native VecEnv
    assert native.observation_space.shape == (2,) and native.reset().shape == (2, 2)
    bad = [
        (["vec_env=dummy", "wrappers=[Blur]"], "wrappers[0]"),
        (["vec_env=dummy", "wrappers=[{ActionDelay: {steps: -1}}]"], "steps must be an integer >= 0"),
        (["vec_env=dummy", "wrappers=[{ActionDelay: {lag: 1}}]"], "wrappers[0].ActionDelay"),
    ]
    for overrides, message in bad:
        with pytest.raises(ConfigError, match=message.replace("[", r"\[").replace("]", r"\]")):
            load_config(base, overrides)


def _psi(gait, steps=48):
    from swimmer_env.runner import run_gait

    return run_gait(gait, SwimmerParams(), [0, 1], steps, record="all")["psi"]


def test_sensed_gaits_in_the_batched_runner():
    from agents.baselines import BangBangPolicy, CosinePolicy
    from swimmer_env.runner import Swimmers
    from swimmer_env.sensing import SensedGait

    plain = _psi(BangBangPolicy())
    np.testing.assert_array_equal(_psi(SensedGait(BangBangPolicy())), plain)  # perfect sensing changes nothing
    cosine = _psi(CosinePolicy())
    delayed = _psi(SensedGait(CosinePolicy(), delay=2))
    np.testing.assert_array_equal(delayed[2:], cosine[:-2])
    assert np.all(delayed[:2] == 0)
    noisy = [_psi(SensedGait(BangBangPolicy(), noise=0.1, seed=s)) for s in (5, 5, 6)]
    np.testing.assert_array_equal(noisy[0], noisy[1])
    assert not np.array_equal(noisy[0], noisy[2]) and not np.array_equal(noisy[0], plain)
    # a size sensor only: bdot from the backward difference of b, u replaced
    sensed = SensedGait(BangBangPolicy(), observed=("b",), unknown_speed=1.5)
    params = [SwimmerParams()] * 2
    one = np.ones(2)
    first = Swimmers(np.zeros((2, 3), np.float32), 0.2 * one, 0.3 * one, 0 * one, 0.2 * one, one, one, params)
    second = Swimmers(np.zeros((2, 3), np.float32), 0.21 * one, 0.3 * one, 0.5 * one, 0.2 * one, one, one, params)
    assert np.all(sensed._measure(first).bdot == 0)
    measured = sensed._measure(second)
    np.testing.assert_allclose(measured.bdot, 0.02)
    np.testing.assert_allclose(measured.observations[:, 0], 1.5)
    with pytest.raises(ValueError, match="observed must be"):
        SensedGait(BangBangPolicy(), observed=("u",))


@pytest.mark.slow
def test_robustness_command_writes_its_report(tmp_path):
    import json
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).parents[1]
    out = tmp_path / "rob"
    cmd = [sys.executable, str(root / "evaluate.py"), "robustness", str(root / "trained" / "ppo_speed_fast" / "seed3")]
    cmd += ["--episodes", "1", "--out", str(out)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    report = json.loads((out / "robustness.json").read_text())
    assert list(report["policies"]) == ["cosine at omega_n", "bang-bang", "ppo_speed_fast (PPO)"]
    for rows in report["policies"].values():
        assert [r["kind"] for r in rows] == ["noise"] * 4 + ["delay"] * 3 + ["b only"]
        assert rows[0]["speed_over_nominal"] == 1.0
    assert (out / "robustness.png").stat().st_size > 10_000
