"""The direct optimum of many designs at once, the design grid, and the co-design search."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from agents.baselines import BangBangPolicy, CosinePolicy, FourierGait
from evaluation.generalist.compute import bang_bang_grid, fourier_optimum, grid_designs, other_designs, speeds
from swimmer_env.design import DesignSpace
from swimmer_env.params import SwimmerParams

ROOT = Path(__file__).parents[1]
DESIGNS = [SwimmerParams(), SwimmerParams(exit_area=0.03, b0=0.25), SwimmerParams(exit_area=0.08, b0=0.28)]


def test_a_batch_of_designs_measures_as_each_design_alone():
    gait = FourierGait([[1.3, 0.1, 1.5, 0.0, 0.4, -0.2]] * len(DESIGNS))
    together = speeds(gait, DESIGNS, periods=24)
    alone = [speeds(FourierGait([[1.3, 0.1, 1.5, 0.0, 0.4, -0.2]]), [d], periods=24)[0] for d in DESIGNS]
    np.testing.assert_allclose(together, alone, rtol=1e-12)
    assert len(set(np.round(together, 6))) == len(DESIGNS)  # the designs really differ


def test_the_batched_optimum_is_never_below_its_seeds():
    periods = 24
    result = fourier_optimum(DESIGNS, periods, harmonics=2, size=8, generations=3, seed=1)
    cosine = speeds(CosinePolicy(), DESIGNS, periods)  # the cosine at omega_n is in every initial population
    assert np.all(result.speed >= cosine - 1e-12) and result.best.shape == (3, 6)
    np.testing.assert_allclose(speeds(FourierGait(result.best), DESIGNS, periods), result.speed, rtol=1e-12)
    best, phase, centre = bang_bang_grid(DESIGNS, periods, phases=12, centres=(0.0, 0.02))
    assert np.all(best >= speeds(BangBangPolicy(), DESIGNS, periods) - 1e-12)  # phase 0, centre 0 is on the grid
    np.testing.assert_allclose(speeds(BangBangPolicy(1.0, phase, centre), DESIGNS, periods), best, rtol=1e-12)


def test_the_design_grid_marks_invalid_vehicles_and_adds_robustness_designs():
    space = DesignSpace(SwimmerParams(), {"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)})
    grid = grid_designs(space, 5)
    assert len(grid) == 25
    invalid = [d.values for d in grid if d.params is None]
    assert {"exit_area": 0.1, "b0": 0.15} in invalid and all(v["exit_area"] >= 0.06 for v in invalid)
    others = other_designs(space, 3)
    kinds = [d.kind for d in others]
    assert kinds == ["nominal"] + ["off-grid"] * 3 + ["robustness"] * 4
    robust = [d.params for d in others if d.kind == "robustness"]
    nominal = SwimmerParams()
    assert [p.stiffness / nominal.stiffness for p in robust[:2]] == pytest.approx([0.8, 1.2])
    assert all(p.psi_max == nominal.psi_max for p in robust)  # the actuator's bound stays nominal


def test_codesign_scores_penalise_invalid_designs_and_unsteady_gaits():
    from evaluation.codesign.compute import PENALTY, Problem

    problem = Problem("speed", "printed", 1, 24, 0.0, {"exit_area": (0.02, 0.10), "b0": (0.15, 0.30)})
    designs = [{"exit_area": 0.05, "b0": 0.2}, {"exit_area": 0.10, "b0": 0.15}]
    values, details = problem.score(designs, np.array([[1.0, 0.0, 1.0, 0.0]] * 2))
    assert values[0] == pytest.approx(speeds(CosinePolicy(), [SwimmerParams()], 24)[0])
    assert values[1] == PENALTY["speed"] == problem.worst and not details[1]["valid"]
    cot = Problem("cot", "printed", 1, 24, 10.0, {})  # an unreachable speed floor: infeasible, nearer is better
    slow, fast = cot.score([{}, {}], np.array([[0.7, 0.0, 1.0, 0.0], [1.0, 0.0, 1.0, 0.0]]))[0]
    assert cot.worst > slow > fast > PENALTY["cot"]


@pytest.mark.slow
def test_codesign_command_runs_two_studies_and_reports(tmp_path):
    out = tmp_path / "cd"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "codesign", "--trials", "8", "--popsize", "4"]
    cmd += ["--harmonics", "1", "--periods", "24", "--out", str(out), "--storage", f"sqlite:///{tmp_path / 'cd.db'}"]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    report = json.loads((out / "codesign.json").read_text())
    assert report["paper_vehicle"]["design"]["exit_area"] == 0.05 and report["paper_vehicle"]["design"]["b0"] == 0.2
    for key in ("codesign", "paper_vehicle"):
        assert np.isfinite(report[key]["mean_speed"]) and report[f"{key}_run"]["rounds"] >= 2
    assert report["margin"] == pytest.approx(report["codesign"]["mean_speed"] / report["paper_vehicle"]["mean_speed"])
    assert "Co-design" in (out / "codesign.md").read_text()


def test_stop_at_refuses_a_design_randomised_config():
    from agents.config import load_config
    from agents.solve import stop_target

    config = load_config(ROOT / "configs" / "ppo_speed_generalist.yaml")
    with pytest.raises(ValueError, match="randomises the design"):
        stop_target(config, 0.98, 1000)


@pytest.mark.slow
def test_designs_command_on_a_tiny_generalist(tmp_path):
    run = tmp_path / "gen" / "seed0"
    cmd = [sys.executable, str(ROOT / "train.py"), "--config", str(ROOT / "configs" / "ppo_speed_generalist.yaml")]
    cmd += [
        "--out",
        str(run),
        "--timesteps",
        "4096",
        "--no-progress",
        "--set",
        "n_envs=16",
        "--set",
        "eval.freq=100000",
    ]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    out = tmp_path / "designs"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "generalist", str(run), "--points", "2", "--off-grid", "1"]
    cmd += ["--generations", "1", "--size", "4", "--episodes", "1", "--periods", "16", "--out", str(out)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    record = json.loads((out / "designs.json").read_text())
    kinds = [d["kind"] for d in record["designs"]]
    assert kinds.count("grid") == 4 and kinds.count("off-grid") == 1 and kinds.count("robustness") == 4
    assert [c["id"] for c in record["claims"]] == ["generalist_mean", "generalist_worst", "off_grid_as_good"]
    valid = [d for d in record["designs"] if d["valid"]]
    assert all(d["optimum"] >= d["cosine"] - 1e-9 for d in valid if np.isfinite(d["cosine"]))
    assert (out / "designs.png").stat().st_size > 10_000 and "| target |" in (out / "designs.md").read_text()


def test_the_committed_design_claims_follow_from_the_committed_data():
    from evaluation.generalist.compute import Design
    from evaluation.generalist.page import design_claims

    record = json.loads((ROOT / "docs" / "design" / "designs" / "designs.json").read_text())
    designs = []
    for d in record["designs"]:
        results = {k: v for k, v in d.items() if k not in ("kind", "values", "valid")}
        designs.append(Design(d["kind"], d["values"], SwimmerParams() if d["valid"] else None, results))
    claims = [c.as_dict() for c in design_claims(designs, record["generalist"])]
    assert claims == record["claims"]
    for d in record["designs"]:
        if d["valid"]:
            assert d["optimum"] == max(d["fourier"]["speed"], d["bang_bang_phased"]["speed"])
            for group in record["groups"]:
                run = d["runs"][group]
                assert run["over_optimum"] == pytest.approx(run["mean"] / d["optimum"], nan_ok=True)


def test_the_design_and_robustness_pages_are_made_from_the_committed_results(tmp_path):
    from evaluation.design.page import write_design_page
    from evaluation.robustness.page import write_page

    write_design_page(ROOT / "docs" / "design", tmp_path / "design.md")
    assert (tmp_path / "design.md").read_text() == (ROOT / "docs" / "design.md").read_text()
    write_page(ROOT / "docs" / "robustness", tmp_path / "robustness.md")
    assert (tmp_path / "robustness.md").read_text() == (ROOT / "docs" / "robustness.md").read_text()


def test_the_performance_page_is_made_from_the_committed_benchmark_records(tmp_path):
    from evaluation.performance.page import write_page
    from evaluation.performance.records import COLD_STARTS, performance_claims

    claims = write_page(ROOT / "docs", tmp_path / "performance.md")
    assert (tmp_path / "performance.md").read_text() == (ROOT / "docs" / "performance.md").read_text()
    cold = {
        f"{kind}_{model}"
        for kind in ("cold_single", "cold_single_moonshot", "cold_vector", "warm_single")
        for model in COLD_STARTS
    }
    assert {c.id for c in claims} == {"single", "batched", "moonshot", "audit", "consistent", "flat"} | cold
    regression = {"results": {}}
    scaling = {"rows": [{"n": 256, "ns_per_swimmer_step": 1.0}, {"n": 4096, "ns_per_swimmer_step": 2.0}]}
    missing = performance_claims(regression, scaling)  # nothing measured: every target missed, none met
    assert all(c.verdict == "not reproduced" for c in missing)
