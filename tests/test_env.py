import math
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import swimmer_env
from swimmer_env import SizeChangingSwimmerEnv, SwimmerParams
from swimmer_env.models import BASE_SUBSTEPS, STIFFNESS_LIMIT, models
from tests.golden import INFO_KEYS as V0_INFO_KEYS

INFO_KEYS = set(V0_INFO_KEYS)  # the keys documented before the energy audit was added


def rollout(env, actions, seed=0, options=None):
    obs, _ = env.reset(seed=seed, options=options)
    out = [obs]
    infos = []
    rewards = []
    for a in actions:
        obs, r, term, trunc, info = env.step(np.array([a], dtype=np.float32))
        out.append(obs)
        rewards.append(r)
        infos.append(info)
        if term or trunc:
            break
    return np.array(out), np.array(rewards), infos


ENV_IDS = [m.env_id for m in models() if m.env_id is not None]


# Gymnasium's and SB3's checkers, with the other clients: tests/test_clients.py


def test_env_ids_come_from_the_model_registry():
    """v0 is the printed model with the printed defaults; v1 the consistent one with its own."""
    for model in models():
        env = gym.make(model.env_id)
        assert env.unwrapped.params.model == model.name
        assert env.spec.max_episode_steps == model.max_episode_steps
        assert env.unwrapped.energy_cost_weight == model.energy_cost_weight
        assert (env.unwrapped.substeps, env.unwrapped.stiffness_limit) == (BASE_SUBSTEPS, STIFFNESS_LIMIT)
        vec = gym.make_vec(model.env_id, num_envs=2, vectorization_mode="vector_entry_point")
        assert vec.unwrapped.core.params[0].model == model.name
        assert vec.unwrapped.core.max_episode_steps == model.max_episode_steps
    assert gym.make("SizeChangingSwimmer-v0").spec.kwargs == {}  # v0 unchanged: no registered keywords


@pytest.mark.slow
def test_the_model_keyword_on_v0_makes_the_models_own_env_step_for_step():
    """``gym.make("SizeChangingSwimmer-v0", model="consistent")`` (the committed consistent agents' config) and
    ``SizeChangingSwimmer-v1`` give the same observations, rewards and infos bit for bit over v0's episode, both
    rewards; their specs differ in the time limit alone (the sentence the README's env-ids section prints)."""
    from evaluation.sections.page import spec_differences

    assert spec_differences("consistent") == {"max_episode_steps": (512, 1024)}
    actions = np.random.default_rng(3).uniform(-1, 1, (512, 1)).astype(np.float32)
    for reward in ("speed", "efficiency"):
        on_v0 = gym.make("SizeChangingSwimmer-v0", model="consistent", reward=reward)
        own = gym.make("SizeChangingSwimmer-v1", reward=reward)
        a, b = on_v0.reset(seed=5), own.reset(seed=5)
        assert np.array_equal(a[0], b[0])
        for k, action in enumerate(actions):
            a, b = on_v0.step(action), own.step(action)
            assert np.array_equal(a[0], b[0]) and a[1] == b[1] and a[2] == b[2], (reward, k)
            assert a[4].keys() == b[4].keys() and all(np.array_equal(a[4][key], b[4][key]) for key in a[4])
        assert a[3] and not b[3]  # v0's time limit ends the episode at 512 steps; v1's runs to 1024


def test_make_without_prior_import_and_without_torch():
    code = (
        "import sys; sys.modules['torch'] = None; sys.modules['stable_baselines3'] = None\n"
        "import gymnasium as gym, numpy as np\n"
        "env = gym.make('swimmer_env:SizeChangingSwimmer-v0')\n"
        "env.reset(seed=1); obs, r, *_ = env.step(np.array([1.0], dtype=np.float32))\n"
        "assert np.isfinite(r) and obs.shape == (3,)\n"
        "print('ok', env.spec.max_episode_steps)\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["ok", "512"]


def test_spaces_and_control_interval():
    env = gym.make("SizeChangingSwimmer-v0")
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (1,), np.float32)
    assert env.observation_space.dtype == np.float32 and env.observation_space.shape == (3,)
    assert np.all(np.isfinite(env.observation_space.low)) and np.all(np.isfinite(env.observation_space.high))
    assert env.unwrapped.dt == pytest.approx(2 * math.pi / 16)
    env32 = gym.make("SizeChangingSwimmer-v0", steps_per_period=32)
    assert env32.unwrapped.dt == pytest.approx(2 * math.pi / 32)


def test_truncates_after_32_periods():
    env = gym.make("SizeChangingSwimmer-v0")
    env.reset(seed=0)
    for k in range(512):
        _, _, term, trunc, info = env.step(env.action_space.sample())
        assert not term
        assert trunc == (k == 511)
    assert info["t"] == pytest.approx(32 * 2 * math.pi)
    assert gym.make("SizeChangingSwimmer-v0", max_episode_steps=10).spec.max_episode_steps == 10


def test_seeded_reset_reproduces_bit_for_bit():
    env = gym.make("SizeChangingSwimmer-v0")
    actions = np.random.default_rng(3).uniform(-1.2, 1.2, 300)
    a = rollout(env, actions, seed=42)
    b = rollout(env, actions, seed=42)
    c = rollout(env, actions, seed=43)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert a[2] == b[2]
    assert not np.array_equal(a[0][0], c[0][0])


def test_reset_starts_and_options():
    env = gym.make("SizeChangingSwimmer-v0")
    p = SwimmerParams()
    obs, _ = env.reset(seed=0)
    assert abs(obs[1] - p.b0) <= 1e-3 and obs[1] >= np.float32(p.b0) and abs(obs[0]) <= 1e-3
    obs, _ = env.reset(seed=0, options={"start": "inflated", "noise": 0.0})
    np.testing.assert_array_equal(obs, np.array([0.0, p.b0 * math.sqrt(3.5), 0.0], np.float32))
    with pytest.raises(ValueError, match="start"):
        env.reset(options={"start": "deflated"})
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"speed": 1.0})
    with pytest.raises(ValueError, match="noise"):
        env.reset(options={"noise": float("nan")})


def test_the_start_argument_draws_either_start_from_the_seed():
    p = SwimmerParams()
    env = gym.make("SizeChangingSwimmer-v0", task="sprint", start="either")
    walls = np.array([env.reset(seed=s, options={"noise": 0.0})[0][1] for s in range(40)])
    inflated = np.isclose(walls, p.b0 * math.sqrt(3.5), rtol=1e-6)
    assert np.all(inflated | np.isclose(walls, p.b0, rtol=1e-6)) and 10 <= inflated.sum() <= 30
    again = np.array([env.reset(seed=s, options={"noise": 0.0})[0][1] for s in range(40)])
    np.testing.assert_array_equal(walls, again)  # from np_random: the seed decides
    # the options still choose; the argument's default leaves the starts as they were
    assert env.reset(seed=0, options={"start": "rest", "noise": 0.0})[0][1] == np.float32(p.b0)
    plain = gym.make("SizeChangingSwimmer-v0", task="sprint")
    np.testing.assert_array_equal(
        plain.reset(seed=5)[0], gym.make("SizeChangingSwimmer-v0", task="sprint", start="rest").reset(seed=5)[0]
    )
    # a vector env's swimmer i starts as the single env seeded seed + i
    vec = gym.make_vec("SizeChangingSwimmer-v0", num_envs=8, vectorization_mode="vector_entry_point", task="sprint",
                       start="either")  # fmt: skip
    np.testing.assert_array_equal(vec.reset(seed=0, options={"noise": 0.0})[0][:, 1], walls[:8])
    with pytest.raises(ValueError, match="start must be one of"):
        gym.make("SizeChangingSwimmer-v0", start="fast")


def test_the_stroke_or_rest_start_draws_one_of_the_sprint_starts_from_the_seed():
    p = SwimmerParams()
    env = gym.make("SizeChangingSwimmerSprint-v0", start="stroke_or_rest")
    starts = np.array([env.reset(seed=s, options={"noise": 0.0})[0] for s in range(40)])
    from_rest = np.all(starts[:, :3] == np.float32([0.0, p.b0, 0.0]), axis=1)  # (u, b, bdot), then the task's
    assert 10 <= from_rest.sum() <= 30 and np.all(starts[~from_rest, 0] > 0)  # mid-stroke: moving
    np.testing.assert_array_equal(starts, [env.reset(seed=s, options={"noise": 0.0})[0] for s in range(40)])
    vec = gym.make_vec("SizeChangingSwimmerSprint-v0", num_envs=8, vectorization_mode="vector_entry_point",
                       start="stroke_or_rest")  # fmt: skip
    np.testing.assert_array_equal(vec.reset(seed=0, options={"noise": 0.0})[0], starts[:8])


def test_the_stroke_start_is_a_state_the_cosine_reaches_drawn_from_the_seed():
    """The sprint ids start mid-stroke: from rest, the cosine at omega_n of amplitude A for a drawn number of
    whole steps, then x = t = 0; the same state as that run, different per seed, the same in a vector env."""
    from agents.baselines import CosinePolicy
    from swimmer_env.batch import uniform_draws
    from swimmer_env.core import STROKE_START, SwimmerCore
    from swimmer_env.runner import run_gait

    env = gym.make("SizeChangingSwimmerSprint-v0")
    assert env.spec.kwargs["start"] == "stroke"
    starts = np.array([env.reset(seed=s)[0][:3] for s in range(12)])
    assert len({tuple(row) for row in starts}) == 12 and env.unwrapped._core.batch.x[0] == 0.0
    assert env.unwrapped._core.batch.time[0] == 0.0
    # the same state, built by hand: the two draws, the rest start, the continuous cosine for that many steps
    rng = gym.utils.seeding.np_random(7)[0]
    amplitude, periods = uniform_draws(rng, np.arange(1), 2)[0]
    (a_low, a_high), (p_low, p_high) = STROKE_START["amplitude"], STROKE_START["periods"]
    steps = int(np.floor((p_low + (p_high - p_low) * periods) * 16))
    core = SwimmerCore(1, task="sprint")
    core.batch.reset(slice(None), rng, start="rest")
    gait = CosinePolicy(amplitude=a_low + (a_high - a_low) * amplitude, dt=core.dt, continuous=True)
    by_hand = run_gait(gait, SwimmerParams(), [0], steps, initial_state=core.batch.state.copy(), record="all")
    observed = env.reset(seed=7)[0][:3]
    np.testing.assert_allclose(observed, [by_hand["u"][-1, 0], by_hand["b"][-1, 0], by_hand["bdot"][-1, 0]], rtol=1e-6)
    vec = gym.make_vec("SizeChangingSwimmerSprint-v0", num_envs=4, vectorization_mode="vector_entry_point")
    np.testing.assert_array_equal(vec.reset(seed=0)[0][:, :3], starts[:4])


@pytest.mark.parametrize(
    "bad",
    [
        np.array([np.nan], np.float32),
        np.array([np.inf], np.float32),
        np.zeros(2, np.float32),
        np.zeros((1, 1)),
        "a",
        None,
    ],
)
def test_bad_actions_raise(bad):
    env = gym.make("SizeChangingSwimmer-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(bad)


def test_out_of_range_actions_are_clipped():
    env = gym.make("SizeChangingSwimmer-v0").unwrapped
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([5.0], np.float32))
    assert info["psi"] == pytest.approx(env.params.psi_max)
    _, _, _, _, info = env.step(np.array([-7.0]))
    assert info["psi"] == pytest.approx(-env.params.psi_max)


def test_info_keys_and_reward_terms():
    speed = gym.make("SizeChangingSwimmer-v0")
    efficiency = gym.make("SizeChangingSwimmer-v0", reward="efficiency", energy_cost_weight=100.0)
    actions = np.cos(np.arange(64) * speed.unwrapped.dt)
    obs_s, r_s, infos_s = rollout(speed, actions)
    obs_e, r_e, infos_e = rollout(efficiency, actions)
    np.testing.assert_array_equal(obs_s, obs_e)
    for info_s, info_e, rs, re in zip(infos_s, infos_e, r_s, r_e, strict=False):
        assert INFO_KEYS <= set(info_s)
        assert rs == info_s["reward_forward"]
        assert re == pytest.approx(info_e["reward_forward"] - info_e["reward_energy"], abs=1e-15)
        assert info_e["reward_energy"] == pytest.approx(100.0 * info_e["power_in_positive"], rel=1e-12)
        assert info_s["power_in_positive"] >= max(info_s["power_in"], 0.0) - 1e-15
    # the mean speed over the steps is the displacement
    dx = sum(i["reward_forward"] for i in infos_s) * speed.unwrapped.dt
    assert dx == pytest.approx(infos_s[-1]["x"] - 0.0, abs=2e-3)  # reset noise only moves x by o(1e-3)
    assert any(i["hull_contact"] for i in infos_s)
    assert any(i["thrust_jet"] > 0 for i in infos_s)


def test_unknown_reward_and_bad_settings():
    with pytest.raises(ValueError, match="reward must be one of"):
        gym.make("SizeChangingSwimmer-v0", reward="distance")
    with pytest.raises(ValueError, match="energy_cost_weight"):
        gym.make("SizeChangingSwimmer-v0", energy_cost_weight=-1.0)
    with pytest.raises(ValueError, match="steps_per_period"):
        gym.make("SizeChangingSwimmer-v0", steps_per_period=1)
    with pytest.raises(ValueError, match="substeps"):
        gym.make("SizeChangingSwimmer-v0", substeps=0)
    with pytest.raises(ValueError, match="render_mode"):
        SizeChangingSwimmerEnv(render_mode="ansi")


def test_model_parameters_as_kwargs_or_params():
    env = gym.make("SizeChangingSwimmer-v0", exit_area=0.03, drag_coefficient=0.1, hull=False, psi_max=0.2)
    assert env.unwrapped.params == SwimmerParams(exit_area=0.03, drag_coefficient=0.1, hull=False, psi_max=0.2)
    custom = SwimmerParams(b0=0.25)
    assert gym.make("SizeChangingSwimmer-v0", params=custom).unwrapped.params is custom
    with pytest.raises(ValueError, match=r"SwimmerParams\.exit_area"):
        gym.make("SizeChangingSwimmer-v0", exit_area=1.0)
    with pytest.raises(
        TypeError, match=r"SizeChangingSwimmerEnv.__init__\(\) got an unexpected keyword argument 'nozzle'"
    ):
        gym.make("SizeChangingSwimmer-v0", nozzle=0.05)
    with pytest.raises(ValueError, match="not both"):
        gym.make("SizeChangingSwimmer-v0", params=custom, b0=0.3)


def test_hull_off_inflated_start_terminates_with_reason():
    env = gym.make("SizeChangingSwimmer-v0", hull=False)
    obs, _ = env.reset(seed=0, options={"start": "inflated"})
    for _ in range(512):
        obs, r, term, _trunc, info = env.step(np.zeros(1, np.float32))
        assert env.observation_space.contains(obs) and np.isfinite(r)
        if term:
            assert "b_below_min" in info["termination_reason"]
            break
    else:
        pytest.fail("expected termination")


def test_render_rgb_array():
    env = gym.make("SizeChangingSwimmer-v0", render_mode="rgb_array")
    env.reset(seed=0, options={"start": "inflated"})
    env.step(np.zeros(1, np.float32))
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 0
    assert SizeChangingSwimmerEnv.metadata["render_modes"] == ["rgb_array"]
    env.close()


def test_package_exports():
    assert swimmer_env.ENV_ID == "SizeChangingSwimmer-v0"
    assert gym.spec("SizeChangingSwimmer-v0").entry_point == "swimmer_env.env:SizeChangingSwimmerEnv"


def test_default_energy_weight_is_what_its_derivation_gives():
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "reward_weight", Path(__file__).parents[1] / "benchmarks" / "reward_weight.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert swimmer_env.DEFAULT_ENERGY_COST_WEIGHT == pytest.approx(module.derived_weight(), rel=0.01)
    for model in models():  # each registered weight is what the derivation gives for its model
        assert model.energy_cost_weight == pytest.approx(module.derived_weight(model.name), rel=0.01)


def test_the_env_reference_names_everything_the_env_has():
    """docs/env.md's tables come from swimmer_env.env_reference: every constructor argument (the vehicle's
    fields are the parameter table's), public attribute and reset option is there, and nothing else."""
    import inspect

    from swimmer_env import env_reference
    from swimmer_env.core import RESET_OPTIONS
    from swimmer_env.env import SizeChangingSwimmerEnv

    signature = set(inspect.signature(SizeChangingSwimmerEnv.__init__).parameters) - {"self", "param_overrides"}
    assert set(env_reference.ARGUMENTS) == signature
    env = gym.make("SizeChangingSwimmer-v0").unwrapped
    public = {k for k in vars(env) if not k.startswith("_")}
    properties = {k for k, v in vars(SizeChangingSwimmerEnv).items() if isinstance(v, property)}
    assert set(env_reference.ATTRIBUTES) == public | properties
    assert set(env_reference.RESET_OPTION_DOCS) == set(RESET_OPTIONS)
    text = (Path(__file__).resolve().parents[1] / "docs" / "env.md").read_text()
    assert env_reference.arguments_markdown(SizeChangingSwimmerEnv) in text
    assert env_reference.termination_reasons_markdown() in text
