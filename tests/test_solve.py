"""train.py --stop-at: the direct optimum it reads, the batched check, the stopping and its record, and the
time-to-solve objective of the studies."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from agents import solve
from agents.config import load_config
from agents.optima import OPTIMA_FILE, best_direct_speed
from agents.runs import TrainedRun
from agents.solve import StopRecord, StopTarget, policy_speed, stop_target, time_to_solve_score
from evaluation.direct_optima.compute import DOCS, optima_document, recorded_vehicle
from swimmer_env.params import SwimmerParams
from swimmer_env.vehicle import Vehicle

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT))
import train  # noqa: E402


def _family_maximum(path: Path) -> float:
    report = json.loads(path.read_text())
    speeds = [report[k]["mean_speed"] for k in ("fourier", "piecewise") if k in report]
    if "bangbang" in report:
        speeds.append(report["bangbang"]["best"]["mean_speed"])
    return max(speeds)


def test_the_direct_optimum_is_the_best_committed_family_for_that_vehicle():
    printed = best_direct_speed(Vehicle(SwimmerParams()))
    assert printed.speed == _family_maximum(DOCS / "optimality" / "optimize_speed" / "optimize.json")
    assert printed.periods == 32 and printed.family == "fourier"
    consistent = best_direct_speed(Vehicle(SwimmerParams(model="consistent")))
    files = [DOCS / "consistent" / name / "optimize.json" for name in ("optimize_speed", "optimize_piecewise")]
    assert consistent.speed == max(_family_maximum(p) for p in files) and consistent.periods == 64
    with pytest.raises(LookupError, match=r"no committed speed optimum.*exit_area=0\.03"):
        best_direct_speed(Vehicle(SwimmerParams(exit_area=0.03), spec=(("exit_area", 0.03),)))
    with pytest.raises(LookupError, match="32 steps per period"):
        best_direct_speed(Vehicle(SwimmerParams(), 32))


def test_older_optimize_files_are_their_models_default_vehicle_and_new_ones_name_theirs():
    assert recorded_vehicle({"model": "consistent"}) == Vehicle(SwimmerParams(model="consistent"))
    vehicle = Vehicle(SwimmerParams(exit_area=0.03, b0=0.25), 32, 4)
    assert recorded_vehicle({"vehicle": json.loads(json.dumps(vehicle.record()))}) == vehicle


def test_the_committed_direct_optima_file_is_current():
    """docs/direct_optima.json is what `python evaluate.py direct_optima` makes of the committed optimize.json files."""
    assert json.loads(OPTIMA_FILE.read_text()) == json.loads(json.dumps(optima_document()))


def test_bad_stop_targets_are_one_line_errors():
    config = load_config(ROOT / "configs" / "ppo_speed.yaml")
    for fraction in (0.0, -1.0, 2.5, float("nan")):
        with pytest.raises(ValueError, match="--stop-at"):
            stop_target(config, fraction, 1000)
    with pytest.raises(ValueError, match="--stop-every"):
        stop_target(config, 0.98, 0)
    other = load_config(ROOT / "configs" / "ppo_speed.yaml", ["env.kwargs.exit_area=0.03"])
    with pytest.raises(ValueError, match="--stop-at: no committed speed optimum"):
        stop_target(other, 0.98, 1000)
    target = stop_target(config, 0.98, 1000)
    assert target.speed == pytest.approx(0.98 * best_direct_speed(Vehicle(SwimmerParams())).speed)


def test_train_cli_rejects_bad_stop_options(capsys):
    config = str(ROOT / "configs" / "ppo_speed.yaml")
    assert train.main(["--config", config, "--stop-at", "3"]) == 2
    assert "error: --stop-at 3.0" in capsys.readouterr().err
    assert train.main(["--config", config, "--stop-every", "100"]) == 2
    assert "--stop-every needs --stop-at" in capsys.readouterr().err


def test_time_to_solve_score():
    target = StopTarget(0.98, 3.0, "fourier", "x", 32, 100)
    reached = StopRecord(target, [{"fraction_of_optimum": 0.99, "steady": True}], True, 400, 12.5)
    assert time_to_solve_score(reached, 13.0) == 12.5
    checks = [
        {"fraction_of_optimum": 0.49, "steady": True},
        {"fraction_of_optimum": 1.5, "steady": False},  # not steady: does not count
    ]
    assert time_to_solve_score(StopRecord(target, checks), 20.0) == pytest.approx(20.0 * 0.98 / 0.49)
    assert time_to_solve_score(StopRecord(target), 20.0) == pytest.approx(20.0 * 0.98 / 0.01)


def _tiny_ppo(config):
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.runs import make_vec_env_from_config
    from agents.training import build_model

    venv = VecNormalize(make_vec_env_from_config(config, 2, 0), **config.normalize)
    venv.obs_rms.mean[:] = [1.0, 0.21, 0.01]  # statistics that are not the identity
    venv.obs_rms.var[:] = [4.0, 0.0004, 0.04]
    return build_model(config, venv, 0, None), venv


def test_the_check_is_the_compare_measurement_with_the_live_statistics():
    config = load_config(ROOT / "configs" / "ppo_speed.yaml")
    model, venv = _tiny_ppo(config)
    speed, steady = policy_speed(model, venv, config, periods=32, swimmers=3)
    frozen = TrainedRun(Path("."), model, config, venv.obs_rms.mean.copy(), venv.obs_rms.var.copy(), 10.0, 1e-8)
    metrics, _ = Vehicle(SwimmerParams()).measure(frozen, [0, 1, 2], record="window")
    assert speed == pytest.approx(float(np.mean(metrics.mean_speed)), rel=1e-12)
    assert steady == bool(np.all(metrics.steady))


def test_training_stops_at_the_first_check_that_reaches_the_target(tmp_path, monkeypatch):
    from agents.training import train as train_run

    config = load_config(
        ROOT / "configs" / "ppo_speed.yaml",
        ["n_envs=2", "hyperparams.n_steps=64", "hyperparams.batch_size=64", "eval.freq=100000"],
    )
    target = stop_target(config, 0.98, 256)
    speeds = iter([0.5, 0.97, 0.99, 1.0])  # fractions of the optimum, one per check
    monkeypatch.setattr(solve, "policy_speed", lambda *a, **k: (next(speeds) * target.reference_speed, True))
    result = train_run(config, tmp_path / "run", 0, 10_000, stop=target)
    record = json.loads((tmp_path / "run" / "stop.json").read_text())
    assert record["reached"] and result.stop.reached
    assert [round(c["fraction_of_optimum"], 6) for c in record["checks"]] == [0.5, 0.97, 0.99]
    assert record["stopped_at_timesteps"] == result.num_timesteps == 3 * 256
    assert record["target"]["reference_speed"] == target.reference_speed
    assert (tmp_path / "run" / "model.zip").is_file()


@pytest.mark.slow
def test_an_unreached_target_is_recorded_and_the_run_still_saves(tmp_path):
    out = tmp_path / "run"
    cmd = [sys.executable, str(ROOT / "train.py"), "--config", str(ROOT / "configs" / "ppo_speed_fast.yaml")]
    cmd += ["--out", str(out), "--no-progress", "--stop-at", "0.98", "--timesteps", "20000"]
    cmd += ["--set", "n_envs=64", "--stop-every", "8192"]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "did not reach 0.98" in result.stdout
    record = json.loads((out / "stop.json").read_text())
    assert not record["reached"] and record["stopped_at_timesteps"] is None
    assert [c["timesteps"] for c in record["checks"]] == [8192, 16384]
    assert all(np.isfinite(c["mean_speed"]) for c in record["checks"])
    assert (out / "model.zip").is_file()


def _benchmark_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("time_to_solve", ROOT / "benchmarks" / "time_to_solve.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _bench_runs(config, times, reached=True):
    summarize = _benchmark_module().summarize

    rows = [
        {
            "seed": s,
            "reached": reached,
            "process_s": t,
            "training_s": t - 5,
            "timesteps": 1000 * t,
            "steps_per_s": 1000 * t / (t - 5),
            "fraction_of_optimum": 0.981,
            "checks": 3,
        }
        for s, t in enumerate(times)
    ]
    return summarize(config, rows)


def test_the_time_to_solve_report_computes_its_verdicts(tmp_path):
    from evaluation.time_to_solve.page import write_markdown
    from evaluation.time_to_solve.records import time_to_solve_claims

    report = {
        "stop_at": 0.98,
        "numba_compile_s": 20.0,
        "configs": [
            _bench_runs("configs/ppo_speed.yaml", [100, 70, 120]),
            _bench_runs("configs/ppo_speed_fast.yaml", [9, 10, 61]),
            _bench_runs("configs/sac_speed.yaml", [90, 90, 90], reached=False),
            _bench_runs("configs/sac_speed_fast.yaml", [20, 30, 40]),
        ],
    }
    assert report["configs"][1]["median_s"] == 10 and report["configs"][1]["max_s"] == 61
    claims = {c.id: c for c in time_to_solve_claims(report)}
    assert claims["ppo_speed_fast_ratio"].value == "10" and claims["ppo_speed_fast_ratio"].verdict == "reproduced"
    assert claims["ppo_speed_fast_every_seed"].verdict == "not reproduced"  # one seed took 61 s
    assert claims["sac_speed_fast_ratio"].verdict == "reproduced" and "bound" in claims["sac_speed_fast_ratio"].note
    assert "training alone: 19.0 x" in claims["ppo_speed_fast_ratio"].note  # medians: (100 - 5) / (10 - 5)
    report["configs"][1] = _bench_runs("configs/ppo_speed_fast.yaml", [11, 12, 13])
    claims = {c.id: c for c in time_to_solve_claims(report)}
    assert claims["ppo_speed_fast_ratio"].verdict == "not reproduced"  # 100 / 12 < 10
    assert claims["ppo_speed_fast_every_seed"].verdict == "reproduced"
    write_markdown(report, tmp_path / "t.md")
    text = (tmp_path / "t.md").read_text()
    assert "| configs/ppo_speed_fast.yaml | 0, 1, 2 | True | 12.0 |" in text and "| missed |" in text


@pytest.mark.slow
def test_a_time_to_solve_sweep_minimizes_and_reports(tmp_path):
    import optuna

    url = f"sqlite:///{tmp_path / 'study.db'}"
    cmd = [sys.executable, str(ROOT / "train.py"), "sweep", "--config", str(ROOT / "configs" / "ppo_speed_fast.yaml")]
    cmd += ["--search", str(ROOT / "configs" / "search" / "ppo_fast.yaml"), "--trials", "2", "--storage", url]
    cmd += ["--study", "tts", "--runs", str(tmp_path), "--objective", "time-to-solve", "--time-limit", "2"]
    cmd += ["--trial-seeds", "0,1", "--stop-every", "4096", "--timesteps", "50000"]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    study = optuna.load_study(study_name="tts", storage=url)
    assert study.direction.name == "MINIMIZE" and study.user_attrs["objective"] == "time-to-solve"
    for trial in study.trials:
        assert trial.state.name == "COMPLETE" and trial.value > 0 and trial.user_attrs["seeds"] == [0, 1]
        assert len(trial.user_attrs["scores"]) == 2 and trial.value == pytest.approx(
            np.mean(trial.user_attrs["scores"])
        )
        assert Path(trial.user_attrs["run_dir"], "seed1", "stop.json").is_file()
    report = tmp_path / "report"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "study", "--storage", url, "--study", "tts", "--out", str(report)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "training seconds to the stop target (lower is better)" in (report / "trials.md").read_text()
    assert json.loads((report / "study.json").read_text())["direction"] == "minimize"


def test_the_efficiency_section_says_whether_each_group_swims():
    from evaluation.time_to_solve.page import efficiency_lines

    compare = {
        "policies": [
            {"name": "zero", "kind": "baseline", "n_models": 1, "mean_speed": 0.0, "cost_of_transport": float("nan")},
            {"name": "a (PPO)", "kind": "learned", "n_models": 3, "mean_speed": 1.9, "cost_of_transport": 0.0012},
            {
                "name": "b (PPO)",
                "kind": "learned",
                "n_models": 3,
                "mean_speed": -6e-5,
                "cost_of_transport": float("nan"),
            },
        ]
    }
    rows = [line for line in efficiency_lines(compare) if line.startswith("| a") or line.startswith("| b")]
    assert rows == ["| a (PPO) | 3 | 1.9 | 0.0012 | True |", "| b (PPO) | 3 | -6e-05 | - | False |"]
    assert efficiency_lines(None) == []
