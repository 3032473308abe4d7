import math

import pytest

from swimmer_env import dynamics
from swimmer_env.models import get_model
from swimmer_env.params import (
    SwimmerParams,
    deformation_inertia_from_exit_location,
    friction_factor_from_reynolds,
)
from swimmer_env.reference import calibrated_natural_frequency, emptying_time


def test_defaults_are_the_papers_vehicle():
    p = SwimmerParams()
    assert (p.b0, p.exit_area, p.drag_coefficient, p.friction_factor, p.hull) == (0.2, 0.05, 0.05, 0.25, True)
    assert p.body_length == 0.18
    assert p.stiffness == pytest.approx(p.deformation_inertia, rel=1e-15)
    assert p.natural_frequency == pytest.approx(1.0, rel=1e-15)
    assert p.psi_max == pytest.approx(0.025 * p.stiffness, rel=1e-15)


def test_exit_location_closed_form():
    p = SwimmerParams()
    # pi b0^2 (1 - x_e^2) = a_e
    assert math.pi * p.b0**2 * (1 - p.exit_location**2) == pytest.approx(p.exit_area, rel=1e-12)
    assert p.exit_location == pytest.approx(math.sqrt(1 - 0.05 / (math.pi * 0.04)), rel=1e-14)


def test_deformation_inertia_near_papers_17_at_exit_location_08():
    # the paper: "if b = 0.2 and x_e = 0.8 then I_f ~ 17 rho L^3"
    value = deformation_inertia_from_exit_location(0.8)
    assert value == pytest.approx((16 / 9) * math.pi * (2 * math.log(10) + 0.8 - 34 / 15), rel=1e-14)
    assert 16.0 < value < 18.0


def test_translation_coefficients_closed_forms():
    b, bdot, u, a_e, c_d = 0.3, -0.1, 2.0, 0.05, 0.05
    assert dynamics.translation_inertia(b) == pytest.approx(2 / 3 * math.pi * b**2 * (2 + b), rel=1e-14)
    # c_u u = pi b^2 (2 bdot + C_D |u| / 2) u split into added-mass variation and drag
    c_u = math.pi * b**2 * (2 * bdot + 0.5 * c_d * abs(u))
    total = -(dynamics.added_mass_force(b, bdot, u) + dynamics.drag_force(b, u, c_d))
    assert total == pytest.approx(c_u * u, rel=1e-14)
    assert dynamics.jet_thrust(b, bdot, 1 / a_e, True) == pytest.approx(
        (8 / 3 * math.pi * b * bdot) ** 2 / a_e, rel=1e-14
    )


def test_no_jet_while_inflating():
    assert dynamics.jet_thrust(0.3, 0.1, 20.0, False) == 0.0


def test_friction_factor_helper_eq14():
    x_e = 0.8
    assert friction_factor_from_reynolds(1000.0, x_e) == pytest.approx(32 / 1000 / math.sqrt(1 - 0.64) + 0.5)
    with pytest.raises(ValueError, match="reynolds"):
        friction_factor_from_reynolds(-1.0, x_e)


def test_dimensional_time_scale_matches_the_models_emptying_time():
    # the constant used for L/s must be what the model's own emptying time gives (T = 1 s)
    assert emptying_time() == pytest.approx(get_model("printed").natural_frequency_rad_s, rel=2e-5)
    assert calibrated_natural_frequency() == pytest.approx(SwimmerParams().natural_frequency_rad_s, rel=2e-5)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("b0", 0.0),
        ("b0", -0.1),
        ("b0", float("nan")),
        ("b0", 1.0),
        ("exit_area", 0.0),
        ("exit_area", float("inf")),
        ("exit_area", math.pi * 0.2**2),  # nozzle as large as the resting cross-section
        ("drag_coefficient", 0.0),
        ("friction_factor", -0.1),
        ("friction_factor", float("nan")),
        ("stiffness", -1.0),
        ("psi_max", 0.0),
        ("hull", 1),
        ("body_length", 0.0),
        ("natural_frequency_rad_s", float("nan")),
        ("b0", "0.2"),
    ],
)
def test_invalid_parameters_raise_naming_the_parameter(field, value):
    with pytest.raises(ValueError, match=rf"SwimmerParams\.{field}=.*allowed"):
        SwimmerParams(**{field: value})


def test_params_are_frozen_and_resolved():
    p = SwimmerParams(stiffness=4.0 * SwimmerParams().deformation_inertia)
    assert p.natural_frequency == pytest.approx(2.0)
    assert p.psi_max == pytest.approx(0.025 * p.stiffness)
    with pytest.raises(AttributeError):
        p.b0 = 0.3  # type: ignore[misc]


def test_nozzle_too_far_from_the_tip_for_eq12_is_a_clear_error():
    from swimmer_env.params import MIN_EXIT_LOCATION

    x = MIN_EXIT_LOCATION
    assert abs(2 * math.log(2 / (1 - x)) + x - 34 / 15) < 1e-4  # where eq. 12 crosses zero
    with pytest.raises(
        ValueError, match=r"SwimmerParams\.exit_area=0\.07 is invalid with b0=0\.15.*allowed: exit_area <"
    ):
        SwimmerParams(b0=0.15, exit_area=0.07)
