"""Nothing lost to a kill: a SIGKILLed training resumes from its latest checkpoint and finishes at the
configured total; a failed save leaves the previous file; a truncated model is a one-line error."""

from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from agents.checkpoints import (
    CHECKPOINTS,
    atomic_write,
    checkpoint_steps,
    model_timesteps,
    read_state,
    remove_orphaned_temporaries,
)
from agents.runs import load_run

ROOT = Path(__file__).resolve().parents[1]
TOTAL = 6144
SMALL = {
    "ppo": ("ppo_speed", ["n_envs=2", "hyperparams.n_steps=64", "hyperparams.batch_size=64"]),
    "sac": (
        "sac_speed",
        ["n_envs=2", "hyperparams.learning_starts=64", "hyperparams.batch_size=32", "hyperparams.buffer_size=10000"],
    ),
}


def _command(config: str, out: Path, overrides: list[str]) -> list[str]:
    sets = [*overrides, f"n_timesteps={TOTAL}", "checkpoint_freq=256", "checkpoint_keep=2", "eval.freq=100000"]
    return [
        sys.executable, str(ROOT / "train.py"), "--config", str(ROOT / "configs" / f"{config}.yaml"),
        "--out", str(out), "--no-progress", *(a for s in sets for a in ("--set", s)),
    ]  # fmt: skip


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_a_killed_run_resumes_from_its_latest_checkpoint_and_finishes(tmp_path, algo):
    config, overrides = SMALL[algo]
    out = tmp_path / "run"
    proc = subprocess.Popen(_command(config, out, overrides), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 300
    while not checkpoint_steps(out) and time.time() < deadline and proc.poll() is None:
        time.sleep(0.1)
    assert checkpoint_steps(out), "no checkpoint was written"
    time.sleep(random.uniform(0.0, 1.0))  # a random moment after the first checkpoint
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    killed_at = max(checkpoint_steps(out))
    assert len(checkpoint_steps(out)) <= 2  # checkpoint_keep
    if algo == "sac":
        assert (out / CHECKPOINTS / f"model_replay_buffer_{killed_at}_steps.pkl").is_file()
    resumed = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--resume", str(out), "--no-progress"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert f"resuming from the checkpoint {out / CHECKPOINTS}" in resumed.stdout, resumed.stdout[-2000:]
    assert model_timesteps(out / "model.zip") >= TOTAL
    assert read_state(out)["state"] == "finished"
    assert load_run(out).model.num_timesteps >= TOTAL
    assert not list(out.rglob(".tmp-*")), "a temporary file was left behind"


def test_a_failed_save_leaves_the_previous_file(tmp_path):
    path = tmp_path / "model.zip"
    path.write_bytes(b"the previous complete version")

    def half_write(temporary: Path) -> None:
        temporary.write_bytes(b"the first half of")
        raise OSError("killed in the middle of the save")

    with pytest.raises(OSError, match="middle of the save"):
        atomic_write(path, half_write)
    assert path.read_bytes() == b"the previous complete version"
    assert [p.name for p in tmp_path.iterdir()] == ["model.zip"]


def test_a_kill_in_the_middle_of_a_save_leaves_a_temporary_that_resume_removes(tmp_path):
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()  # a process that wrote half a file and was killed: its pid is no longer running
    (tmp_path / CHECKPOINTS).mkdir()
    orphans = [tmp_path / f".tmp-{gone.pid}-run.json", tmp_path / CHECKPOINTS / f".tmp-{gone.pid}-model_64_steps.zip"]
    live = tmp_path / CHECKPOINTS / f".tmp-{os.getppid()}-model_128_steps.zip"  # a writer still running
    for path in [*orphans, live]:
        path.write_bytes(b"the first half of")
    assert sorted(remove_orphaned_temporaries(tmp_path)) == sorted(orphans)
    assert [p for p in tmp_path.rglob(".tmp-*")] == [live]


def _committed_run(tmp_path: Path) -> Path:
    run = tmp_path / "run"
    shutil.copytree(ROOT / "trained" / "ppo_speed" / "seed0", run)
    return run


@pytest.mark.slow  # two train.py processes: end to end, the full suite's tier
def test_a_truncated_model_and_a_finished_run_are_one_line_answers(tmp_path):
    run = _committed_run(tmp_path)
    finished = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--resume", str(run)], capture_output=True, text=True, timeout=300
    )
    assert finished.returncode == 0 and "already trained" in finished.stdout
    assert "pass --timesteps" in finished.stdout
    data = (run / "model.zip").read_bytes()
    (run / "model.zip").write_bytes(data[: len(data) // 2])
    truncated = subprocess.run(
        [sys.executable, str(ROOT / "train.py"), "--resume", str(run)], capture_output=True, text=True, timeout=300
    )
    assert truncated.returncode == 2
    lines = truncated.stderr.strip().splitlines()
    assert len(lines) == 1 and "model.zip: not a complete Stable-Baselines3 model" in lines[0], truncated.stderr
    assert "Traceback" not in truncated.stderr
    with pytest.raises(ValueError, match="not a complete"):
        load_run(run)
    json.dumps(read_state(run))  # no state file in a committed run: None


def test_a_fresh_run_into_an_old_folder_does_not_keep_the_old_runs_checkpoints(tmp_path):
    """Checkpoints keep the highest step counts, and --resume takes the newest: an earlier run's checkpoints
    left in a folder would outrank a fresh run's, so a fresh run clears them first."""
    from agents.checkpoints import clear_checkpoints

    old = tmp_path / CHECKPOINTS
    old.mkdir()
    for name in ("model_4000256_steps.zip", "model_vecnormalize_4000256_steps.pkl"):
        (old / name).write_bytes(b"an earlier run")
    assert checkpoint_steps(tmp_path) == [4000256]
    assert clear_checkpoints(tmp_path) == 2 and checkpoint_steps(tmp_path) == []
    assert clear_checkpoints(tmp_path / "nothing here") == 0


def test_a_checkpoint_loads_as_a_policy_with_its_own_statistics(tmp_path):
    """``load_policy(RUN/checkpoints/model_N_steps.zip)`` takes the run's config and the checkpoint's own
    VecNormalize statistics, not the final ones: a point on a learning curve is scored as it acted."""
    import pickle

    import numpy as np

    from agents.checkpoints import checkpoint_at
    from agents.runs import load_policy

    run = tmp_path / "run"
    shutil.copytree(ROOT / "trained" / "tasks" / "consistent_track_ppo" / "seed0", run)
    (run / CHECKPOINTS).mkdir()
    model = run / CHECKPOINTS / "model_1024_steps.zip"
    shutil.copy(run / "model.zip", model)
    with (run / "vecnormalize.pkl").open("rb") as f:
        statistics = pickle.load(f)
    statistics.obs_rms.mean = statistics.obs_rms.mean + 1.0
    statistics.class_attributes, statistics.returns = {}, None  # dropped by its __getstate__, unset once loaded
    with (run / CHECKPOINTS / "model_vecnormalize_1024_steps.pkl").open("wb") as f:
        pickle.dump(statistics, f)
    final, checkpoint = load_policy(run), load_policy(model)
    assert checkpoint.path == run and checkpoint.config == final.config
    np.testing.assert_array_equal(checkpoint.obs_mean, final.obs_mean + 1.0)
    assert checkpoint_at(run / "model.zip") is None and checkpoint_at(tmp_path / "model_1024_steps.zip") is None


def test_a_run_still_training_is_a_one_line_error_that_says_so(tmp_path):
    """Scoring a run folder before its model.zip is written names the missing file and the run's state."""
    from agents.checkpoints import write_state

    run = tmp_path / "run"
    shutil.copytree(ROOT / "trained" / "tasks" / "consistent_track_ppo" / "seed0", run)
    (run / "model.zip").unlink()
    write_state(run, "running", 4096, 10000)
    with pytest.raises(FileNotFoundError, match=r"model.zip: no such model file \(run.json: running at 4096 steps\)"):
        load_run(run)
