"""The NumPy actor gives the committed agents' deterministic actions as SB3's predict does (PPO and SAC)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("run", ["trained/tasks/printed_station_ppo/seed0", "trained/tasks/consistent_track_sac/seed0",
                                 "trained/ppo_speed/seed0", "trained/sac_speed/seed0"])  # fmt: skip
def test_the_numpy_actor_equals_sb3_predict(run):
    pytest.importorskip("stable_baselines3")
    from agents.inference import numpy_actor
    from agents.runs import load_run

    trained = load_run(ROOT / run)
    rng = np.random.default_rng(0)
    raw = rng.normal(size=(256, trained.model.observation_space.shape[0])).astype(np.float32) * 3.0
    observations = trained.normalize_obs(raw)
    expected, _ = trained.model.predict(observations, deterministic=True)
    np.testing.assert_allclose(numpy_actor(trained.model)(observations), expected, rtol=1e-5, atol=1e-6)
