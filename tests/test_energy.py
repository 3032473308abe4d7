"""The energy-consistent variant (``model="consistent"``) and the energy audit, against independent
references: scipy's solve_ivp with the variant's terms, the audit's closure over whole episodes, its
convergence order, and eta <= 1."""

import math

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agents.baselines import CosinePolicy, FourierGait
from swimmer_env import integrate as kernel
from swimmer_env.models import BASE_SUBSTEPS, START_SPEED, STIFFNESS_LIMIT
from swimmer_env.params import SwimmerParams
from swimmer_env.reference import calibrated_natural_frequency, reference_solve
from swimmer_env.runner import run_gait

from .helpers import kernel_run, warnings_as_errors

DT = 2 * math.pi / 16
CONSISTENT = SwimmerParams(model="consistent")
PSI = CONSISTENT.psi_max
TERMS = {
    "consistent": {"model": "consistent"},
    "jet back-pressure alone": {"jet_back_pressure": True},
    "added-mass suction alone": {"added_mass_suction": True},
    "refill momentum alone": {"refill_momentum": 1.0},
    "refill momentum, kappa 0.5": {"model": "consistent", "refill_momentum": 0.5},
}
STATES = [
    # (name, y0, psi, on_hull)
    ("inflated release", [0.0, 0.0, CONSISTENT.inflated_minor_axis, 0.0], 0.0, False),
    ("deflating towards the hull, moving", [0.0, 1.5, 0.212, -0.03], -PSI, False),
    ("inflating while moving (refill)", [0.0, 1.2, 0.21, 0.03], PSI, False),
    ("on the hull, moving: suction lifts it", [0.0, 1.5, 0.2, 0.0], -0.05 * PSI, True),
    ("jet switch mid-step", [0.0, 1.0, 0.23, 0.01], -PSI, False),
]


@pytest.mark.parametrize("hull", [True, False], ids=["hull on", "hull off"])
@pytest.mark.parametrize("terms", TERMS, ids=list(TERMS))
@pytest.mark.parametrize(("name", "y0", "psi", "on_hull"), STATES, ids=[s[0] for s in STATES])
def test_one_control_step_matches_solve_ivp(terms, hull, name, y0, psi, on_hull):
    params = SwimmerParams(hull=hull, **TERMS[terms])
    on_hull = on_hull and hull
    y, contact, status, _, _ = kernel_run(
        params, y0, DT, BASE_SUBSTEPS, (psi, 0, 0, 0), on_hull, stiffness_limit=STIFFNESS_LIMIT
    )
    ref, ref_contact = reference_solve(params, np.array(y0, float), (0.0, DT), psi=lambda t: psi, on_hull=on_hull)
    assert status == kernel.STATUS_VALID and contact == ref_contact
    assert abs(y[2] - ref[2]) <= 1e-6 and abs(y[3] - ref[3]) <= 1e-6
    assert abs(y[1] - ref[1]) <= 1e-5 * max(abs(ref[1]), 1e-3)


def test_suction_lifts_the_membrane_off_the_hull_against_an_inward_psi():
    # psi + pi b0^2 u^2 > 0: the moving body's outer flow pulls the wall out, though psi pushes in
    y, contact, *_ = kernel_run(CONSISTENT, [0.0, 1.5, 0.2, 0.0], DT, 8, (-0.05 * PSI, 0, 0, 0), True)
    assert not contact and y[2] > 0.2
    y, contact, *_ = kernel_run(SwimmerParams(), [0.0, 1.5, 0.2, 0.0], DT, 8, (-0.05 * PSI, 0, 0, 0), True)
    assert contact and y[2] == 0.2  # the printed model stays on the hull


def _random_gait(seed: int, n: int) -> FourierGait:
    rng = np.random.default_rng(seed)
    z = np.column_stack([rng.uniform(0.5, 2.0, n), rng.uniform(-0.5, 0.5, (n, 7))])
    return FourierGait(z)


@pytest.mark.parametrize("hull", [True, False], ids=["hull on", "hull off"])
@pytest.mark.parametrize("kappa", [0.0, 0.5, 1.0])
def test_the_audit_closes_over_whole_episodes(hull, kappa):
    """Sum of the step residuals over 32 natural periods of random gaits, against int |psi bdot|: to
    1e-8 at 32 sub-steps a control step (at the default 8, to what fourth order predicts: 256x more)."""
    params = SwimmerParams(model="consistent", refill_momentum=kappa, hull=hull)
    run = run_gait(_random_gait(1, 6), params, list(range(6)), 512, substeps=32, record="all", info_level="audit")
    assert run.valid.all()
    residual = np.abs(run["energy_residual"].sum(axis=0))
    # int |psi bdot| dt >= |int psi bdot dt| per step; the step means are what the kernel gives
    work = np.abs(run["power_in"]).sum(axis=0) * run.dt
    assert np.all(residual <= 1e-8 * work), residual / work


def test_the_audit_residual_converges_at_fourth_order():
    gait, params = _random_gait(2, 1), SwimmerParams(model="consistent", hull=True)
    residuals = [
        abs(run_gait(gait, params, [0], 128, substeps=s, record="all", info_level="audit")["energy_residual"].sum())
        for s in (4, 8, 16)
    ]
    ratios = [residuals[0] / residuals[1], residuals[1] / residuals[2]]
    assert all(10.0 < r < 24.0 for r in ratios), (residuals, ratios)


def test_the_printed_model_creates_energy():
    """The same audit on the printed model leaves a residual with the sign of energy created: the jet's
    kinetic energy and the added-mass thrust's work, never paid for by the deformation."""
    run = run_gait(CosinePolicy(), SwimmerParams(), [0], 512, record="all", info_level="audit")
    created = run["energy_residual"].sum()
    assert created > 0.1 * np.abs(run["power_in"]).sum() * run.dt  # more than a tenth of the input work
    steady = run.window
    assert run["power_tow"][steady].mean() > run["power_in"][steady].mean()  # eta > 1


params_strategy = st.fixed_dictionaries(
    {
        "b0": st.floats(0.15, 0.3),
        "exit_fraction": st.floats(0.1, 0.6),
        "drag_coefficient": st.floats(0.01, 0.5),
        "friction_factor": st.floats(0.0, 1.0),
        "stiffness_factor": st.floats(0.5, 2.0),
    }
)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(d=params_strategy, gait_seed=st.integers(0, 10_000))
def test_eta_is_at_most_one_under_consistent_physics(d, gait_seed):
    """Hull on, kappa = 1: over the steady window, mean P_tow <= mean P_in - (change of E) / window,
    for every gait (random Fourier gaits, 4 at a time) and parameter set."""
    exit_area = d["exit_fraction"] * math.pi * d["b0"] ** 2
    probe = SwimmerParams(b0=d["b0"], exit_area=exit_area)
    params = SwimmerParams(
        model="consistent",
        b0=d["b0"],
        exit_area=exit_area,
        drag_coefficient=d["drag_coefficient"],
        friction_factor=d["friction_factor"],
        stiffness=d["stiffness_factor"] * probe.deformation_inertia,
    )
    run = run_gait(_random_gait(gait_seed, 4), params, list(range(4)), 256, record="all", info_level="audit")
    window = run.window
    duration = (window.stop - window.start) * run.dt
    change = run["energy"][window.stop - 1] - run["energy"][window.start - 1]  # E over the window
    tow, power_in = run["power_tow"][window].mean(axis=0), run["power_in"][window].mean(axis=0)
    # int P_in = change of E + every loss >= change of E + int P_drag >= change of E + int P_tow (b >= b0)
    assert np.all(~run.valid | (tow <= power_in - change / duration + 1e-9)), (tow, power_in, change)


def test_consistent_model_hull_off_stays_in_range_under_resonant_forcing():
    """The printed model leaves the valid range within two periods of forcing at omega_n with the hull
    off; the jet back-pressure damps the consistent shell so that it stays in range for 32 periods."""
    printed = run_gait(CosinePolicy(), SwimmerParams(hull=False), [0], 512)
    consistent = run_gait(CosinePolicy(), SwimmerParams(model="consistent", hull=False), [0], 512, record="all")
    assert not printed.valid[0] and printed.stopped_at[0] < 2 * 2 * math.pi
    assert consistent.valid[0]
    b = consistent["b"][:, 0]
    assert b.min() > SwimmerParams().min_minor_axis + 0.02 and b.max() < 0.5


def test_the_consistent_calibration_is_its_own_emptying_time():
    assert calibrated_natural_frequency(CONSISTENT) == pytest.approx(CONSISTENT.natural_frequency_rad_s, rel=2e-5)


def test_model_parameters_and_errors():
    assert CONSISTENT.jet_back_pressure and CONSISTENT.added_mass_suction and CONSISTENT.refill_momentum == 1.0
    assert CONSISTENT.energy_consistent and not SwimmerParams().energy_consistent
    one = SwimmerParams(jet_back_pressure=True)
    assert one.model == "printed" and not one.added_mass_suction and one.refill_momentum == 0.0
    for bad in (
        {"model": "exact"},
        {"refill_momentum": 1.5},
        {"refill_momentum": float("nan")},
        {"jet_back_pressure": 1},
    ):
        with pytest.raises(ValueError, match="SwimmerParams"):
            SwimmerParams(**bad)
    with pytest.raises(ValueError, match=r"refill_momentum=1.5 is invalid: allowed a number in \[0, 1\]"):
        gym.make("SizeChangingSwimmer-v0", refill_momentum=1.5)


def test_consistent_env_passes_both_checkers_and_reports_the_audit():
    from gymnasium.utils.env_checker import check_env

    with warnings_as_errors():
        env = gym.make("SizeChangingSwimmer-v0", model="consistent", info_level="audit")
        check_env(env.unwrapped)
        sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")
        sb3_checker.check_env(gym.make("SizeChangingSwimmer-v0", model="consistent", info_level="audit"), warn=True)
    env.reset(seed=0)
    *_, info = env.step(np.ones(1, np.float32))
    for key in (
        "power_drag",
        "power_friction",
        "power_jet",
        "power_refill",
        "power_inflow",
        "energy_hull",
        "energy",
        "energy_residual",
    ):
        assert key in info and math.isfinite(info[key])


def stiff_substeps(params: SwimmerParams, y, psi: float) -> int:
    row, excitation = kernel.params_row(params), np.array([psi, 0.0, 0.0, 0.0])
    return int(kernel.stiff_substeps(np.asarray(y, float), row, excitation, DT, BASE_SUBSTEPS, STIFFNESS_LIMIT))


def test_the_stiffness_rule_adds_substeps_only_where_the_wall_is_stiff():
    inflated = [0.0, 0.0, CONSISTENT.inflated_minor_axis, 0.0]
    moving = [0.0, 2 * START_SPEED, CONSISTENT.inflated_minor_axis, 0.0]
    assert stiff_substeps(CONSISTENT, moving, 0.0) == 13  # the back-pressure on an inflated body
    assert stiff_substeps(CONSISTENT, inflated, 0.0) == 16  # ... which at rest is about to jet: the start floor
    assert stiff_substeps(CONSISTENT, [0.0, 1.0, CONSISTENT.b0, 0.0], PSI) == BASE_SUBSTEPS
    # the printed model's wall (friction only) never needs more, even at the edge of the valid range
    printed = SwimmerParams()
    edge = [0.0, printed.max_speed, 0.999 * printed.max_minor_axis, -printed.max_deformation_rate]
    assert stiff_substeps(printed, edge, -printed.psi_max) == BASE_SUBSTEPS
    # and 8 fixed sub-steps miss 1e-6 of solve_ivp at the inflated start, which is why the rule exists
    ref, _ = reference_solve(CONSISTENT, np.array(inflated), (0.0, DT))
    fixed = kernel_run(CONSISTENT, inflated, DT, BASE_SUBSTEPS)[0]
    ruled = kernel_run(CONSISTENT, inflated, DT, BASE_SUBSTEPS, stiffness_limit=STIFFNESS_LIMIT)[0]
    assert abs(fixed[3] - ref[3]) > 1e-6 > abs(ruled[3] - ref[3])


def test_the_first_jet_from_rest_keeps_the_kernels_tolerance():
    """Half a period of psi = +psi_max from rest, then -psi_max: the first deflation of the stretched wall, with
    the swimmer still at a standstill, gains most of its speed in one control step (u to 0.02). The floor keeps
    that step within 1e-5 relative in u and 1e-6 in b, bdot of solve_ivp; the stiffness rule's 8 did not."""
    from swimmer_env.runner import run_gait

    class SquareWave:
        continuous, k = False, 0

        def actions(self, swimmers):
            self.k += 1
            return np.full(len(swimmers.b), 1.0 if self.k <= 8 else -1.0)

    run = run_gait(SquareWave(), CONSISTENT, [0], 16, record="all")
    k = int(np.flatnonzero(run["psi"][:, 0] < 0)[0])  # the first jet
    y0 = np.array([0.0, run["u"][k - 1, 0], run["b"][k - 1, 0], run["bdot"][k - 1, 0]])
    assert abs(y0[1]) < START_SPEED and y0[2] > 1.1 * CONSISTENT.b0
    psi = float(run["psi"][k, 0])
    ref, _ = reference_solve(CONSISTENT, y0, (0.0, DT), psi=lambda t: psi)
    errors = {}
    for name, substeps, limit in (("default", BASE_SUBSTEPS, STIFFNESS_LIMIT), ("fixed 8", BASE_SUBSTEPS, 0.0)):
        y = kernel_run(CONSISTENT, y0, DT, substeps, (psi, 0, 0, 0), stiffness_limit=limit)[0]
        errors[name] = (abs(y[1] - ref[1]) / max(abs(ref[1]), 1e-3), max(abs(y[2] - ref[2]), abs(y[3] - ref[3])))
    assert ref[1] > 10 * abs(y0[1]) and errors["default"][0] < 1e-5 and errors["default"][1] < 1e-6
    assert errors["fixed 8"][0] > 1e-5  # the state the floor is for


def _episode_states(hull: bool, start: str, seed: int) -> list:
    """(state, on_hull, time, psi) at the steps of one v1 episode under random actions that the test
    checks: the first six (the release from the start state) and every tenth up to step 200."""
    env = gym.make("SizeChangingSwimmer-v1", hull=hull)
    env.reset(seed=seed, options={"start": start})
    batch, rng, states = env.unwrapped._core.batch, np.random.default_rng(seed), []
    for step in range(200):
        action = rng.uniform(-1.0, 1.0)
        if step < 6 or step % 10 == 0:
            states.append((batch.state[0].copy(), bool(batch.on_hull[0]), float(batch.time[0]), action * PSI))
        env.step(np.array([action], np.float32))
    return states


@pytest.mark.parametrize("start", ["inflated", "rest"])
@pytest.mark.parametrize("hull", [True, False], ids=["hull on", "hull off"])
def test_default_substeps_keep_every_control_step_within_1e6_of_solve_ivp(hull, start):
    params = SwimmerParams(model="consistent", hull=hull)
    for y0, on_hull, t0, psi in _episode_states(hull, start, seed=3):
        ref, ref_contact = reference_solve(params, y0, (t0, t0 + DT), psi=lambda t, psi=psi: psi, on_hull=on_hull)
        y, contact, status, _, _ = kernel_run(
            params, y0, DT, BASE_SUBSTEPS, (psi, 0, 0, 0), on_hull, t0, stiffness_limit=STIFFNESS_LIMIT
        )
        assert status == kernel.STATUS_VALID and contact == ref_contact
        assert abs(y[2] - ref[2]) <= 1e-6 and abs(y[3] - ref[3]) <= 1e-6
        assert abs(y[1] - ref[1]) <= 1e-5 * max(abs(ref[1]), 1e-3)
