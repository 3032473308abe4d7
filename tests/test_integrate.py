"""The fixed-step integrator against independent references."""

import math

import numba
import numpy as np
import pytest

from swimmer_env import integrate as kernel
from swimmer_env.env import DEFAULT_SUBSTEPS
from swimmer_env.params import SwimmerParams
from swimmer_env.reference import reference_solve

from .helpers import kernel_run

DT = 2 * math.pi / 16  # the default control interval
P = SwimmerParams()
PSI = P.psi_max


def _compare(params, y0, duration, psi_held, on_hull=False, substeps=DEFAULT_SUBSTEPS, t0=0.0):
    y, contact, status, _, touched = kernel_run(params, y0, duration, substeps, (psi_held, 0, 0, 0), on_hull, t0)
    ref, ref_contact = reference_solve(
        params, np.array(y0, float), (t0, t0 + duration), psi=lambda t: psi_held, on_hull=on_hull
    )
    assert status == kernel.STATUS_VALID
    assert contact == ref_contact
    return y, ref, touched


# one control step from a variety of states, with and without hull contact inside the step
CASES = [
    # (name, params, y0, psi, on_hull)
    ("inflated release", P, [0.0, 0.0, P.inflated_minor_axis, 0.0], 0.0, False),
    ("deflating onto hull", P, [0.0, 4.0, 0.215, -0.06], -PSI, False),
    ("hull hit, outward push lifts", P, [0.0, 4.0, 0.205, -0.03], PSI, False),
    ("on hull, inward push stays", P, [0.0, 3.0, 0.2, 0.0], -PSI, True),
    ("lift off from hull", P, [0.0, 3.0, 0.2, 0.0], PSI, True),
    ("turnaround (jet switch) mid-step", P, [0.0, 2.5, 0.23, 0.015], -PSI, False),
    ("hull off, swing below b0", SwimmerParams(hull=False), [0.0, 2.0, 0.21, -0.05], -PSI, False),
]


@pytest.mark.parametrize(("name", "params", "y0", "psi", "on_hull"), CASES, ids=[c[0] for c in CASES])
def test_one_control_step_matches_solve_ivp(name, params, y0, psi, on_hull):
    y, ref, _ = _compare(params, y0, DT, psi, on_hull)
    assert abs(y[2] - ref[2]) <= 1e-6
    assert abs(y[3] - ref[3]) <= 1e-6
    assert abs(y[1] - ref[1]) <= 1e-5 * abs(ref[1])
    assert abs(y[0] - ref[0]) <= 1e-5 * max(abs(ref[0]), 1e-3)


def test_steps_with_hull_contact_are_covered():
    touched = [_compare(p, y0, DT, psi, h)[2] for _, p, y0, psi, h in CASES[1:5]]
    assert all(touched)


def test_cosine_excitation_over_many_periods_matches_solve_ivp():
    # continuous psi(t): hull contacts and lift-offs at psi = 0 crossings, over 4 natural periods
    y0 = [0.0, 0.0, P.inflated_minor_axis, 0.0]
    duration = 4 * 2 * math.pi
    y, contact, status, _, _ = kernel_run(P, y0, duration, 4 * 16 * DEFAULT_SUBSTEPS, (0.0, PSI, 1.0, 0.0))
    ref, ref_contact = reference_solve(P, np.array(y0), (0.0, duration), psi=lambda t: PSI * math.cos(t))
    assert status == kernel.STATUS_VALID and contact == ref_contact
    assert abs(y[2] - ref[2]) < 1e-6 and abs(y[3] - ref[3]) < 1e-6
    assert abs(y[1] - ref[1]) < 1e-5 * abs(ref[1])


def test_fourth_order_convergence_across_events():
    # one long step containing a jet switch and a hull contact: halving the sub-step cuts the error ~16x
    y0 = [0.0, 0.0, P.inflated_minor_axis, 0.0]
    duration = 2.0  # the release, the jet, and the contact at t = 1.571
    ref, _ = reference_solve(P, np.array(y0), (0.0, duration))
    errors = []
    for substeps in (8, 16, 32):
        y = kernel_run(P, y0, duration, substeps)[0]
        errors.append(abs(y[1] - ref[1]))
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    for ratio in ratios:
        assert 12.0 < ratio < 20.0, (errors, ratios)


def test_fourth_order_convergence_in_free_oscillation():
    params = SwimmerParams(hull=False)
    y0 = [0.0, 1.0, 0.24, 0.0]
    duration = 6.0  # two jet switches
    ref, _ = reference_solve(params, np.array(y0), (0.0, duration), psi=lambda t: 0.3 * PSI)
    errs = [
        np.abs(kernel_run(params, y0, duration, n, (0.3 * PSI, 0, 0, 0))[0][1:] - ref[1:]).max() for n in (16, 32, 64)
    ]
    for ratio in (errs[0] / errs[1], errs[1] / errs[2]):
        assert 12.0 < ratio < 20.0, errs


def _energy_drift(substeps: int) -> tuple[float, float]:
    """Largest |E - E0| over 10 periods at the control rate with C_F = 0, hull off, psi = 0."""
    params = SwimmerParams(friction_factor=0.0, hull=False)
    y = [0.0, 0.0, params.b0 + 0.05, 0.0]

    def energy(state):
        return 0.5 * params.deformation_inertia * state[3] ** 2 + 0.5 * params.stiffness * (state[2] - params.b0) ** 2

    e0, t, worst = energy(y), 0.0, 0.0
    for _ in range(10 * 16):
        y, _, status, _, _ = kernel_run(params, y, DT, substeps, t0=t)
        t += DT
        assert status == kernel.STATUS_VALID
        worst = max(worst, abs(energy(y) - e0))
    return worst, e0


def test_deformation_energy_conserved_without_friction():
    # absolute drift (energy in rho L^5 omega_n^2) below 1e-8 at the environment's default sub-steps;
    # relative drift is 2.5e-7 there (RK4's (h omega)^6 / 72 per step) and below 1e-8 at 16 sub-steps
    worst, e0 = _energy_drift(DEFAULT_SUBSTEPS)
    assert worst < 1e-8
    assert worst / e0 < 1e-6
    worst16, _ = _energy_drift(16)
    assert worst16 / e0 < 1e-8


def test_small_free_oscillation_runs_at_natural_frequency():
    params = SwimmerParams(hull=False)
    y = [0.0, 0.0, params.b0 + 1e-4, 0.0]
    times, t = [], 0.0
    prev = y[3]
    for _ in range(10 * 64):
        y, _, _, _, _ = kernel_run(params, y, DT / 4, 2, t0=t)
        t += DT / 4
        if prev < 0 <= y[3]:  # upward zero of bdot: once per period
            times.append(t)
        prev = y[3]
    period = np.diff(times).mean()
    assert 2 * math.pi / period == pytest.approx(params.natural_frequency, rel=5e-3)


def test_inelastic_hull_contact():
    y, contact, status, _, touched = kernel_run(P, [0.0, 3.0, 0.21, -0.05], DT, DEFAULT_SUBSTEPS, (-PSI, 0, 0, 0))
    assert touched and contact and status == 0
    assert y[2] == P.b0 and y[3] == 0.0
    # stays while psi <= 0
    y2, contact2, _, _, _ = kernel_run(P, y, DT, DEFAULT_SUBSTEPS, (0.0, 0, 0, 0), on_hull=True)
    assert contact2 and y2[2] == P.b0 and y2[1] < y[1]  # coasting, drag slows it
    # lifts off as soon as the push is outward
    y3, contact3, _, _, _ = kernel_run(P, y2, DT, DEFAULT_SUBSTEPS, (PSI, 0, 0, 0), on_hull=True)
    assert not contact3 and y3[2] > P.b0 and y3[3] > 0


def test_leaving_the_valid_range_stops_before_it():
    params = SwimmerParams(hull=False)
    y = [0.0, 0.0, params.inflated_minor_axis, 0.0]
    t = 0.0
    for _ in range(200):
        y_new, _, status, means, _ = kernel_run(params, y, DT, DEFAULT_SUBSTEPS, t0=t)
        assert np.all(np.isfinite(y_new))
        assert y_new[2] > params.min_minor_axis
        if status != kernel.STATUS_VALID:
            assert status == kernel.STATUS_BELOW_MIN_MINOR_AXIS
            assert means[kernel.M_ELAPSED] < DT
            break
        y, t = y_new, t + DT
    else:
        pytest.fail("the free oscillation from the inflated start should undershoot b_min")


def test_batch_rows_are_independent_and_equal_single_runs():
    params = [P, SwimmerParams(hull=False), SwimmerParams(exit_area=0.03)]
    y0s = [[0.0, 1.0, 0.25, -0.02], [0.0, 2.0, 0.22, 0.01], [0.0, 0.0, 0.3, 0.0]]
    psis = [0.5 * PSI, -PSI, PSI]
    state = np.array(y0s, float)
    contact = np.zeros(3, bool)
    time = np.zeros(3)
    table = np.stack([kernel.params_row(p) for p in params])
    exc = np.zeros((3, 4))
    exc[:, 0] = psis
    means = np.zeros((3, kernel.N_MEANS))
    kernel.advance(state, contact, time, table, exc, DT, 8, means, np.zeros(3, bool), np.zeros(3, np.int64))
    for i in range(3):
        single = kernel_run(params[i], y0s[i], DT, 8, (psis[i], 0, 0, 0))
        np.testing.assert_array_equal(state[i], single[0])
        np.testing.assert_array_equal(means[i], single[3])


def _advance_all(params, state, on_hull, excitation, level):
    n = len(state)
    means, touched, status = np.zeros((n, kernel.N_MEANS)), np.zeros(n, bool), np.zeros(n, np.int64)
    time, table = np.zeros(n), np.tile(kernel.params_row(params), (n, 1))
    kernel.advance(
        state, on_hull, time, table, excitation, DT, 8, means, touched, status, level=level, stiffness_limit=0.5
    )
    return means, touched, status


@pytest.mark.parametrize("model", ["printed", "consistent"])
def test_the_parallel_kernel_equals_each_swimmer_alone_bit_for_bit(model):
    """300 swimmers take the parallel kernel (tasks of up to 160 swimmers, lanes of 32), with events, hull
    contacts and, under the consistent model, different sub-step counts side by side; each must come out
    as it does alone (N = 1, the serial kernel)."""
    params, n, rng = SwimmerParams(model=model), 300, np.random.default_rng(1)
    state = np.column_stack(
        [
            np.zeros(n),
            rng.uniform(-0.5, 1.0, n),
            rng.uniform(P.b0, P.inflated_minor_axis, n),
            rng.uniform(-0.05, 0.05, n),
        ]
    )
    on_hull = rng.uniform(size=n) < 0.2
    state[on_hull, kernel.B], state[on_hull, kernel.BDOT] = P.b0, 0.0
    excitation = np.column_stack([rng.uniform(-1, 1, n) * PSI, np.zeros((n, 3))])
    row = kernel.params_row(params)
    counts = {int(kernel.stiff_substeps(state[i], row, excitation[i], DT, 8, 0.5)) for i in range(n)}
    assert counts == {8} if model == "printed" else len(counts) > 2
    together, together_hull = state.copy(), on_hull.copy()
    outputs = _advance_all(params, together, together_hull, excitation, kernel.LEVEL_AUDIT)
    for i in range(n):
        alone, alone_hull = state[i : i + 1].copy(), on_hull[i : i + 1].copy()
        single = _advance_all(params, alone, alone_hull, excitation[i : i + 1], kernel.LEVEL_AUDIT)
        assert np.array_equal(alone[0], together[i]) and alone_hull[0] == together_hull[i]
        for one, all_ in zip(single, outputs, strict=True):
            assert np.array_equal(one[0], all_[i])


def test_the_kernels_cosine_is_libms_to_a_unit_in_the_last_place():
    """psi(t) of a continuous excitation uses a polynomial cosine (vectorized across lanes): within 2.3e-16
    of math.cos over the arguments an episode reaches and beyond, at the quadrant boundaries and at 0."""
    from swimmer_env.dynamics import cosine

    rng = np.random.default_rng(0)
    arguments = np.concatenate(
        [
            rng.uniform(-10.0, 10.0, 4000),
            rng.uniform(-1e6, 1e6, 4000),
            np.arange(-64, 65) * (math.pi / 4),  # the quadrant boundaries and their midpoints
            np.nextafter(np.arange(-8, 9) * (math.pi / 4), np.inf),
            [0.0, -0.0, 1e-300],
        ]
    )
    worst = max(abs(cosine(x) - math.cos(x)) for x in arguments)
    assert worst <= 2.3e-16, worst
    assert cosine(0.0) == 1.0


@pytest.mark.parametrize("level", range(len(kernel.LEVEL_INTEGRALS)))
def test_every_function_a_level_compiles_sees_that_levels_constants(level):
    """Walk the calls from a level's chunk function through the globals each compiled function is bound to:
    every one that reads a level constant (N_Y, FORCES, AUDIT) reads that level's value, so no function
    whose code depends on the level was left out of its per-level copies."""
    expected = {
        "N_Y": 4 + kernel.LEVEL_INTEGRALS[level],
        "FORCES": level >= kernel.LEVEL_FORCES,
        "AUDIT": level >= kernel.LEVEL_AUDIT,
    }
    chunk, parallel = kernel.level_kernels(level)
    seen, stack, checked = set(), [chunk.py_func, parallel.py_func], 0
    while stack:
        function = stack.pop()
        if function in seen:
            continue
        seen.add(function)
        names, namespace = kernel._global_names(function.__code__), function.__globals__
        for name in names & set(expected):
            assert namespace[name] == expected[name], f"{function.__name__} reads {name} = {namespace[name]}"
            checked += 1
        stack += [
            namespace[n].py_func for n in names if isinstance(namespace.get(n), numba.core.registry.CPUDispatcher)
        ]
    assert checked >= 10  # the walk reached the functions that read them


def test_the_parameter_rows_are_packed_by_name():
    """Each P_* column holds its named entry of the kernel's parameter table, and the right-hand side's
    parameters are columns of it."""
    params = SwimmerParams(model="consistent", exit_area=0.04)
    row = kernel.params_row(params)
    assert row.shape == (kernel.N_PARAMS,) == (len(kernel.PARAM_COLUMN),)
    assert row[kernel.P_INVERSE_EXIT_AREA] == 1.0 / params.exit_area and row[kernel.P_B0] == params.b0
    assert row[kernel.P_JET_BACK_PRESSURE] == 1.0 and row[kernel.P_REFILL_MOMENTUM] == params.refill_momentum
    assert set(kernel.RhsParameters._fields) <= set(kernel.PARAM_COLUMN)
