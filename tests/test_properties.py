"""Property-based tests: whatever the actions and parameters, no NaN, observations in the box, clear errors."""

import math

import gymnasium as gym
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from swimmer_env import SwimmerParams

params_strategy = st.fixed_dictionaries(
    {
        "b0": st.floats(0.1, 0.4),
        "exit_fraction": st.floats(0.05, 0.9),
        "drag_coefficient": st.floats(0.005, 1.0),
        "friction_factor": st.floats(0.0, 2.0),
        "stiffness_factor": st.floats(0.25, 4.0),
        "psi_fraction": st.floats(0.001, 0.2),
        "hull": st.booleans(),
    }
)


def _make_params(d) -> SwimmerParams:
    exit_area = d["exit_fraction"] * math.pi * d["b0"] ** 2
    probe = SwimmerParams(b0=d["b0"], exit_area=exit_area)
    stiffness = d["stiffness_factor"] * probe.deformation_inertia
    return SwimmerParams(
        b0=d["b0"],
        exit_area=exit_area,
        drag_coefficient=d["drag_coefficient"],
        friction_factor=d["friction_factor"],
        stiffness=stiffness,
        psi_max=d["psi_fraction"] * stiffness,
        hull=d["hull"],
    )


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    d=params_strategy,
    actions=st.lists(st.floats(-3.0, 3.0, allow_nan=False), min_size=1, max_size=300),
    start=st.sampled_from(["rest", "inflated"]),
    seed=st.integers(0, 2**31 - 1),
)
def test_never_nan_and_always_in_the_box(d, actions, start, seed):
    env = gym.make("SizeChangingSwimmer-v0", params=_make_params(d), reward="efficiency")
    obs, _ = env.reset(seed=seed, options={"start": start})
    assert env.observation_space.contains(obs)
    for a in actions:
        obs, reward, term, trunc, info = env.step(np.array([a], np.float32))
        assert obs.dtype == np.float32 and env.observation_space.contains(obs), (obs, env.observation_space)
        assert math.isfinite(reward)
        assert all(math.isfinite(v) for v in info.values() if isinstance(v, float))
        if term:
            assert info["termination_reason"]
            break
        if trunc:
            break


@settings(max_examples=80, deadline=None)
@given(
    field=st.sampled_from(["b0", "exit_area", "drag_coefficient", "stiffness", "psi_max", "body_length"]),
    value=st.one_of(st.floats(max_value=0.0), st.just(float("nan")), st.just(float("inf")), st.just(-float("inf"))),
)
def test_bad_parameters_always_a_clear_error(field, value):
    try:
        SwimmerParams(**{field: value})
    except ValueError as error:
        assert f"SwimmerParams.{field}" in str(error) and "allowed" in str(error)
    else:
        raise AssertionError(f"{field}={value} accepted")


@settings(max_examples=60, deadline=None)
@given(
    action=st.one_of(
        st.just(float("nan")),
        st.just(float("inf")),
        st.lists(st.floats(-1, 1), min_size=2, max_size=4),
        st.lists(st.floats(-1, 1), min_size=0, max_size=0),
    )
)
def test_bad_actions_always_a_clear_error(action):
    env = gym.make("SizeChangingSwimmer-v0").unwrapped
    env.reset(seed=0)
    arr = np.atleast_1d(np.array(action, dtype=np.float64))
    try:
        env.step(arr)
    except ValueError as error:
        assert "action" in str(error)
    else:
        raise AssertionError(f"action {action!r} accepted")
