"""The committed reproduction must be what the code produces now."""

import json
import math
from pathlib import Path

import pytest

from evaluation.reproduce import run_reproduction

COMMITTED = Path(__file__).parents[1] / "docs" / "reproduction" / "reproduction.json"
# the integration is deterministic; 1e-6 relative leaves room for libm and compiler differences only
TOLERANCE = 1e-6


def _compare(new, old, path="$"):
    if isinstance(old, dict):
        assert set(new) == set(old), f"{path}: keys differ"
        for key in old:
            _compare(new[key], old[key], f"{path}.{key}")
    elif isinstance(old, list):
        assert len(new) == len(old), f"{path}: lengths differ"
        for i, (a, b) in enumerate(zip(new, old, strict=True)):
            _compare(a, b, f"{path}[{i}]")
    elif isinstance(old, float) and isinstance(new, float):
        assert math.isclose(new, old, rel_tol=TOLERANCE, abs_tol=1e-12), f"{path}: {new} != {old}"
    else:
        assert new == old, f"{path}: {new!r} != {old!r}"


def test_committed_reproduction_is_current(tmp_path):
    assert COMMITTED.is_file(), "run: python evaluate.py reproduce --out docs/reproduction"
    run_reproduction(tmp_path, plots=False)
    new = json.loads((tmp_path / "reproduction.json").read_text())
    old = json.loads(COMMITTED.read_text())
    _compare(new, old)


def test_reproduction_headline_numbers(tmp_path):
    result = json.loads(COMMITTED.read_text())
    escape = result["escape"]["hull_on"]
    assert escape["peak_speed_body_lengths_per_s"] > 10.0  # the paper's claim
    assert escape["emptying_time_s"] == pytest.approx(1.0, abs=1e-3)  # the calibration
    assert result["escape"]["hull_off"]["termination_reason"].startswith("b_below_min")
    ratios = [r["frequency_ratio"] for r in result["pulsed"]["hull_on"]]
    assert len(ratios) >= 13 and 1.0 in ratios and min(ratios) == 0.5 and max(ratios) == 2.0
