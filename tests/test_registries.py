"""The registries: a third physics model that reuses existing terms runs through reproduce, energy, compare
and sweep with no other edit; gaits and models are named by key, with one-line errors for others."""

from __future__ import annotations

import json
import math

import gymnasium as gym
import numpy as np
import pytest

import swimmer_env
from agents.gaits import BASELINES, DIRECT_FAMILIES, GAITS, get_gait
from evaluation.compare.compute import baselines
from evaluation.energy.compute import run_energy
from evaluation.reproduce.compute import COARSE_RATIOS, run_reproduction, terms_alone_variants
from evaluation.sweep.compute import run_sweep
from swimmer_env.design import RANDOMISABLE
from swimmer_env.models import PhysicsModel, get_model, model_names, models, temporary_model
from swimmer_env.parameter_table import PARAMETERS, markdown_rows
from swimmer_env.params import PARAM_NAMES, SwimmerParams
from swimmer_env.reference import calibrated_natural_frequency
from swimmer_env.vehicle import Vehicle

# suction and refill momentum, no back-pressure: empties to the hull like the printed model
SUCTION_REFILL = PhysicsModel(
    name="suction_refill",
    label="suction and refill",
    description="test model: the added-mass suction and the refill momentum, without the jet back-pressure",
    terms=("added_mass_suction", "refill_momentum"),
    emptying_fraction=1.0,
    natural_frequency_rad_s=1.6,  # recalibrated below from its own emptying time
    energy_cost_weight=200.0,
    episode_periods=32,
    env_version=7,
)


def test_a_model_is_its_registry_entry():
    printed, consistent = get_model("printed"), get_model("consistent")
    assert SwimmerParams().natural_frequency_rad_s == printed.natural_frequency_rad_s
    assert SwimmerParams(model="consistent").energy_consistent and consistent.energy_consistent
    assert gym.spec(printed.env_id).kwargs == {} and gym.spec(consistent.env_id).kwargs == {"model": "consistent"}
    with pytest.raises(ValueError, match=r"SwimmerParams.model='nope' is invalid: allowed one of \['printed'"):
        SwimmerParams(model="nope")
    with pytest.raises(ValueError, match="unknown energy term"):
        PhysicsModel("x", "x", "x", ("magic",), 1.0, 1.0, 1.0, 32)


@pytest.mark.slow
def test_a_third_model_runs_through_every_analysis_with_no_other_edit(tmp_path):
    with temporary_model(SUCTION_REFILL) as draft:
        omega = calibrated_natural_frequency(SwimmerParams(model=draft.name))
    model = PhysicsModel(**{**vars(SUCTION_REFILL), "natural_frequency_rad_s": omega})
    with temporary_model(model):
        assert model.name in model_names() and len(models()) == 3
        params = SwimmerParams(model=model.name)
        assert (params.jet_back_pressure, params.added_mass_suction, params.refill_momentum) == (False, True, 1.0)
        assert params.natural_frequency_rad_s == omega and not params.energy_consistent
        # its env id, from the registry
        swimmer_env.register_envs()
        try:
            env = gym.make(model.env_id)
            assert env.unwrapped.params.model == model.name and env.unwrapped.energy_cost_weight == 200.0
            env.reset(seed=0)
            assert all(math.isfinite(v) for v in env.step(np.ones(1, np.float32))[4].values() if isinstance(v, float))
        finally:
            del gym.registry[model.env_id]
        # reproduce: every model's escape and sweep, its own calibration, the terms-alone table
        result = run_reproduction(tmp_path / "reproduction", COARSE_RATIOS, 8, plots=True)
        escape = result["models"][model.name]["escape"]["hull_on"]
        assert escape["emptying_time_s"] == pytest.approx(1.0, abs=2e-3)
        assert f"{model.name} (added mass suction, refill momentum)" in terms_alone_variants()
        assert model.name in (tmp_path / "reproduction" / "reproduction.md").read_text()
        # energy: its audit and budget beside the others
        energy = run_energy(tmp_path / "energy", COARSE_RATIOS, 8)
        assert {r["model"] for r in energy["audit_closure"]} == set(model_names())
        assert json.loads((tmp_path / "energy" / "energy.json").read_text())["cycle_budget"][model.name]
        # compare's baselines and a sweep on its vehicle
        results, _ = baselines(Vehicle(params, periods=8), [0, 1])
        assert {r.name for r in results} >= {GAITS["cosine"].label, GAITS["zero"].label}
        sweep = run_sweep([("frequency_ratio", np.array([0.8, 1.0]))], "cosine", periods=8, model=model.name)
        assert sweep["model"] == model.name and len(sweep["rows"]) == 2
    assert model.name not in model_names()


def test_gaits_are_named_by_key_and_labels_are_only_labels():
    assert set(BASELINES) == {"zero", "held", "cosine", "bangbang"}
    assert set(DIRECT_FAMILIES) == {"phased_bangbang", "fourier", "piecewise"}
    assert len({g.label for g in GAITS.values()}) == len(GAITS)  # labels tell gaits apart, keys name them
    assert get_gait("cosine").make(frequency_ratio=1.5).frequency_ratio == 1.5
    with pytest.raises(ValueError, match=r"unknown gait 'bang-bang'; allowed: \['zero'"):
        get_gait("bang-bang")
    with pytest.raises(ValueError, match="unknown parameter"):
        get_gait("zero").make(amplitude=1.0)


def test_the_parameter_table_is_the_swimmer_params_fields():
    assert tuple(p.name for p in PARAMETERS) == PARAM_NAMES
    assert RANDOMISABLE == {p.name: p.scale for p in PARAMETERS if p.randomisable}
    assert len(markdown_rows()) == len(PARAMETERS) + 2
    for p in PARAMETERS:  # the documented default is the dataclass's where it is a plain value
        value = getattr(SwimmerParams(), p.name)
        if p.default in ("0.2", "0.05", "0.25", "0.18", "True", "printed"):
            assert str(value) == p.default, p.name


def test_the_env_docstring_documents_every_argument_and_parameter():
    import inspect
    import re

    from swimmer_env.env import SizeChangingSwimmerEnv

    doc = SizeChangingSwimmerEnv.__doc__
    arguments = doc.split("## Arguments", 1)[1].split("## Version History", 1)[0]
    documented = set(re.findall(r"^\s*\| `(\w+)`", arguments, flags=re.M))
    signature = set(inspect.signature(SizeChangingSwimmerEnv.__init__).parameters) - {"self", "param_overrides"}
    assert documented == signature | set(PARAM_NAMES)


def test_the_old_parameter_table_name_is_a_deprecated_alias():
    import importlib
    import sys

    from swimmer_env import parameter_table

    sys.modules.pop("swimmer_env.parameters", None)
    with pytest.warns(DeprecationWarning, match="renamed swimmer_env.parameter_table"):
        alias = importlib.import_module("swimmer_env.parameters")
    assert alias.PARAMETERS is parameter_table.PARAMETERS and alias.BY_NAME is parameter_table.BY_NAME
