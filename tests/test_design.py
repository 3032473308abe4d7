"""Design randomisation: draws, the stiffness rule, exact values, the observed design and its box."""

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import swimmer_env  # noqa: F401
from swimmer_env.design import RANDOMISABLE, DesignRange, DesignSpace
from swimmer_env.params import PSI_MAX_PER_STIFFNESS, SwimmerParams

WIDE = {"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)}  # the generalist's ranges (some corners invalid)


def _env(**kwargs):
    return gym.make("SizeChangingSwimmer-v0", **kwargs).unwrapped


def test_draws_are_seeded_in_range_valid_and_follow_the_stiffness_rule():
    env = _env(design_ranges=WIDE)
    designs = [env.reset(seed=s)[1]["design"] for s in range(300)]
    again = [env.reset(seed=s)[1]["design"] for s in range(3)]
    assert again == designs[:3]
    for d in designs:
        assert 0.02 <= d["exit_area"] <= 0.10 and 0.15 <= d["b0"] <= 0.30
    env.reset(seed=5)
    p = env.params
    assert (p.exit_area, p.b0) == tuple(env.reset(seed=5)[1]["design"].values())
    assert p.stiffness == pytest.approx(p.deformation_inertia) and p.natural_frequency == pytest.approx(1.0)
    assert p.psi_max == pytest.approx(PSI_MAX_PER_STIFFNESS * p.stiffness)
    # wide nozzles on thin bodies are not valid vehicles: they are redrawn, never returned
    assert all(d["exit_area"] < math.pi * d["b0"] ** 2 for d in designs)
    thin_and_wide = [d for d in designs if d["b0"] < 0.17]
    assert thin_and_wide and max(d["exit_area"] for d in thin_and_wide) < math.pi * 0.17**2
    # uniform over the valid part: a valid quadrant holds about its share
    wide_nozzles = np.mean([d["exit_area"] > 0.06 for d in designs if d["b0"] > 0.2])
    assert 0.3 < wide_nozzles < 0.7


def test_log_uniform_fields_and_a_randomised_stiffness():
    assert RANDOMISABLE["stiffness"] == RANDOMISABLE["drag_coefficient"] == "log"
    r = DesignRange.parse("drag_coefficient", (0.01, 1.0))
    assert r.scale == "log" and r.from_unit(0.5) == pytest.approx(0.1) and r.scaled(0.1) == pytest.approx(0.0)
    assert DesignRange.parse("drag_coefficient", (0.01, 1.0, "uniform")).from_unit(0.5) == pytest.approx(0.505)
    env = _env(design_ranges={"stiffness": (8.0, 32.0)})
    stiffness = [env.reset(seed=s)[1]["design"]["stiffness"] for s in range(400)]
    assert np.median(stiffness) == pytest.approx(16.0, rel=0.1)  # the geometric mean of the range
    assert env.params.psi_max == pytest.approx(PSI_MAX_PER_STIFFNESS * env.params.stiffness)
    assert env.dt == pytest.approx(2 * np.pi / 16)  # the control interval stays the base vehicle's


def test_a_base_stiffness_stays_fixed_when_set():
    env = _env(design_ranges={"b0": (0.18, 0.25)}, stiffness=20.0)
    for s in range(5):
        env.reset(seed=s)
        assert env.params.stiffness == 20.0 and env.params.psi_max == pytest.approx(0.5)


def test_exact_values_on_demand_and_clear_errors():
    env = _env(design_ranges=WIDE, observe_design=True)
    obs, info = env.reset(seed=0, options={"params": {"exit_area": 0.035, "b0": 0.17}})
    assert info["design"] == {"exit_area": 0.035, "b0": 0.17} and env.params.exit_area == 0.035
    np.testing.assert_allclose(obs[3:], [2 * (0.035 - 0.02) / 0.08 - 1, 2 * (0.17 - 0.15) / 0.15 - 1], rtol=1e-6)
    _, info = env.reset(seed=0, options={"params": {"b0": 0.25}})  # the nozzle is drawn
    assert info["design"]["b0"] == 0.25 and info["design"]["exit_area"] != 0.035
    bad = [
        ({"params": {"exit_area": 0.5}}, "must be a number in its range"),
        ({"params": {"stiffness": 15.0}}, "not among the design_ranges fields"),
        ({"params": {"exit_area": 0.1, "b0": 0.15}}, "exit_area"),  # no valid vehicle
        ({"params": [0.1]}, "must be a dict"),
    ]
    for options, message in bad:
        with pytest.raises(ValueError, match=message):
            env.reset(seed=0, options=options)
    with pytest.raises(ValueError, match="needs design_ranges"):
        _env().reset(options={"params": {"b0": 0.25}})
    with pytest.raises(ValueError, match="cannot vary per swimmer"):
        _env(design_ranges={"hull": (0, 1)})
    with pytest.raises(ValueError, match="low < high"):
        _env(design_ranges={"b0": (0.3, 0.2)})
    with pytest.raises(ValueError, match="needs design_ranges"):
        _env(observe_design=True)
    with pytest.raises(ValueError, match="no valid vehicle"):
        _env(design_ranges={"exit_area": (0.09, 0.10), "b0": (0.12, 0.14)})


def test_the_observation_space_holds_every_design_and_passes_the_checker():
    env = _env(design_ranges={**WIDE, "drag_coefficient": (0.03, 0.08)}, observe_design=True, hull=False)
    assert env.observation_space.shape == (6,)
    np.testing.assert_array_equal(env.observation_space.low[3:], -1.0)
    check_env(env, skip_render_check=True)
    rng = np.random.default_rng(0)
    for seed in range(12):
        obs, _ = env.reset(seed=seed, options={"start": "inflated"})
        for _ in range(200):
            assert env.observation_space.contains(obs), obs
            obs, _, terminated, _, _ = env.step(rng.uniform(-1, 1, size=1).astype(np.float32))
            if terminated:
                break
        assert np.all(np.abs(obs[3:]) <= 1)


def test_without_design_ranges_nothing_changes():
    plain, ranged = _env(), DesignSpace(SwimmerParams(), None)
    assert plain.observation_space.shape == (3,) and ranged.fields == ()
    assert "design" not in plain.reset(seed=0)[1]
