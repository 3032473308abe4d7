"""The Pillow renderer and evaluate.py video."""

import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import swimmer_env  # noqa: F401
from swimmer_env.params import SwimmerParams
from swimmer_env.render import JET_SPEED_FOR_FULL_PLUME, jet_speed

ROOT = Path(__file__).parents[1]


def test_frames_show_the_jet_the_refill_and_the_strip_chart():
    env = gym.make("SizeChangingSwimmer-v0", render_mode="rgb_array", steps_per_period=20)
    assert env.metadata["render_fps"] == 20 == env.unwrapped.steps_per_period
    env.reset(seed=0, options={"start": "inflated"})
    frames, bdots = [], []
    for k in range(40):
        env.step(np.array([np.cos(0.3 * k)], np.float32))
        frames.append(env.render())
        bdots.append(env.unwrapped.state[3])
    assert all(f.shape == (240, 480, 3) and f.dtype == np.uint8 for f in frames)
    jet = np.array([0xA8, 0xDA, 0xDC])
    for frame, bdot in zip(frames, bdots, strict=True):
        lane = frame[:170]
        behind = lane[:, :160]  # the plume leaves the tail, left of the body
        assert np.any(np.all(behind == jet, axis=2)) == (bdot < 0 and jet_speed(SwimmerParams(), 0.3, bdot) > 0)
    strip = frames[-1][171:]
    assert np.any(np.all(strip == [0xE9, 0xC4, 0x6A], axis=2))  # psi's line
    assert not np.array_equal(frames[5], frames[6])
    assert JET_SPEED_FOR_FULL_PLUME > 0


@pytest.mark.slow
def test_video_command_writes_a_gif_and_says_what_mp4_needs(tmp_path, capsys):
    out = tmp_path / "swim.gif"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "video", str(ROOT / "trained" / "ppo_speed" / "seed0")]
    result = subprocess.run([*cmd, "--periods", "2", "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    from PIL import Image

    gif = Image.open(out)
    assert gif.n_frames == 32 and gif.size == (480, 240)
    try:
        import imageio  # noqa: F401
    except ImportError:
        result = subprocess.run(
            [*cmd, "--periods", "2", "--out", str(tmp_path / "x.mp4")], capture_output=True, text=True
        )
        assert result.returncode == 2 and "pip install -e '.[video]'" in result.stderr
    result = subprocess.run([*cmd, "--baselines", "sine", "--out", str(out)], capture_output=True, text=True)
    assert result.returncode == 2 and "--baselines: 'sine'" in result.stderr
