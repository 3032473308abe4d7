"""The paper's claims as records: the comparisons judge what they say, the reproduction's physics holds,
and the committed report is what the code produces now."""

import json
import math
from pathlib import Path

import pytest

from evaluation import claims as c
from evaluation.reproduce.compute import run_reproduction

COMMITTED = Path(__file__).parents[1] / "docs" / "reproduction" / "reproduction.json"


def test_comparisons_judge_what_they_say():
    assert c.approximately("a", "", "", 17.53, 17.0, 0.10).verdict == c.REPRODUCED
    assert c.approximately("a", "", "", 19.0, 17.0, 0.10).verdict == c.NOT_REPRODUCED
    assert c.approximately("a", "", "", math.nan, 17.0, 0.10).verdict == c.NOT_REPRODUCED
    assert c.above("b", "", "", 10.01, 10.0).verdict == c.REPRODUCED
    assert c.above("b", "", "", 9.99, 10.0).verdict == c.NOT_REPRODUCED
    assert c.spans("s", "", "", [0.5, 0.6], [1.9, 2.4], 2.5, "L/s").verdict == c.NOT_REPRODUCED
    assert c.spans("s", "", "", [0.5, 0.6], [1.9, 2.6], 2.5, "L/s").verdict == c.REPRODUCED
    assert c.largest_at("l", "", "", [0.9, 1.0, 1.1], [1, 3, 2], 1.0, 0.05, "r").verdict == c.REPRODUCED
    assert c.largest_at("l", "", "", [0.9, 1.0, 1.1], [1, 2, 3], 1.0, 0.05, "r").verdict == c.NOT_REPRODUCED
    assert c.drops_on_both_sides("d", "", "", [0.5, 1.0, 2.0], [1, 3, 2], 1.0, "r").verdict == c.REPRODUCED
    assert c.drops_on_both_sides("d", "", "", [0.5, 1.0, 2.0], [4, 3, 2], 1.0, "r").verdict == c.NOT_REPRODUCED
    assert c.calibrated("t", "", "", 1.0004, 1.0, 1e-3, "s", "").verdict == c.BY_CONSTRUCTION
    assert c.calibrated("t", "", "", 1.1, 1.0, 1e-3, "s", "").verdict == c.CALIBRATION_BROKEN
    claim = c.approximately("a", "x", "~17", 17.53, 17.0, 0.10, "rho L^3")
    assert claim.comparison == "within 10 % of 17 rho L^3" and claim.value == "17.53 rho L^3"


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    return run_reproduction(tmp_path_factory.mktemp("reproduction"), plots=False)


@pytest.mark.slow
def test_reproduction_physics(fresh):
    printed, consistent = fresh["models"]["printed"], fresh["models"]["consistent"]
    on, off = printed["escape"]["hull_on"], printed["escape"]["hull_off"]
    assert on["peak_speed_body_lengths_per_s"] > 10.0  # the paper's escape claim holds in the printed model
    assert on["emptying_time_s"] == pytest.approx(1.0, abs=1e-3)  # the calibration
    assert consistent["escape"]["hull_on"]["emptying_time_s"] == pytest.approx(1.0, abs=1e-3)  # its own
    assert on["min_b"] == pytest.approx(0.2) and on["first_hull_contact"] == pytest.approx(
        on["emptying_time"], abs=0.01
    )
    assert off["termination_reason"].startswith("b_below_min")
    # the printed model creates energy; the consistent one does not
    assert on["peak_kinetic_energy_fraction"] > 1.0 > consistent["escape"]["hull_on"]["peak_kinetic_energy_fraction"]
    at_one = {
        m: next(r for r in fresh["models"][m]["pulsed"]["hull_on"] if r["frequency_ratio"] == 1.0)
        for m in ("printed", "consistent")
    }
    assert at_one["printed"]["steady"] and at_one["printed"]["efficiency_eta"] > 1.0
    assert all(r["efficiency_eta"] is None or r["efficiency_eta"] <= 1.0 for r in consistent["pulsed"]["hull_on"])
    # the consistent shell stays in range without the hull under every forcing of the sweep
    assert all(r["valid"] for r in consistent["pulsed"]["hull_off"])
    claims = {k["id"]: k for k in printed["claims"]}
    assert claims["escape_peak_hull_on"]["verdict"] == c.REPRODUCED
    assert claims["emptying_time"]["verdict"] == c.BY_CONSTRUCTION
    assert claims["pulsed_eta"]["verdict"] == c.NOT_REPRODUCED


@pytest.mark.slow
def test_committed_reproduction_is_current(fresh):
    committed = json.loads(COMMITTED.read_text())
    for model in ("printed", "consistent"):
        old_claims, new_claims = committed["models"][model]["claims"], fresh["models"][model]["claims"]
        assert [k["id"] for k in old_claims] == [k["id"] for k in new_claims]
        for old, new in zip(old_claims, new_claims, strict=True):
            assert (old["value"], old["verdict"]) == (new["value"], new["verdict"]), (model, old["id"])
        for hull in ("hull_on", "hull_off"):
            for key, value in committed["models"][model]["escape"][hull].items():
                if isinstance(value, float):
                    assert fresh["models"][model]["escape"][hull][key] == pytest.approx(value, rel=1e-6), key


CONSISTENT = Path(__file__).parents[1] / "docs" / "consistent"


@pytest.mark.skipif(not (CONSISTENT / "targets.json").is_file(), reason="docs/consistent not generated")
def test_committed_consistent_targets_are_what_the_results_give():
    from evaluation.consistent.records import consistent_claims

    claims, _ = consistent_claims(CONSISTENT)
    committed = json.loads((CONSISTENT / "targets.json").read_text())
    assert [c.as_dict() for c in claims] == committed
