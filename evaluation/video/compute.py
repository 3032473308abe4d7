"""``evaluate.py video``: learned runs and baselines swim the same episode in stacked lanes, each lane's camera
on its own body (distance markers every body length stream past at its speed), labelled with its policy and
running mean speed, and a race track along the bottom of every lane on one shared distance axis (0 to the
leader's final distance), so a viewer sees who pulls ahead. GIFs are written with Pillow; MP4 needs the
``video`` extra (imageio with ffmpeg)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from agents.gaits import BASELINES, GAITS
from agents.runs import load_run
from swimmer_env.render import draw_lane, font
from swimmer_env.runner import run_gait
from swimmer_env.vehicle import Vehicle

LANE_HEIGHT, WIDTH = 80, 480


def lanes(run_dirs: list[Path], baselines: list[str], periods: int, seed: int = 0) -> list[dict[str, Any]]:
    """Every policy's recorded episode on its own vehicle (baselines on the first run's, or the default)."""
    runs = [load_run(path) for path in run_dirs]
    vehicle = Vehicle.from_env_kwargs(runs[0].env_kwargs if runs else {}, periods)
    policies = [
        (
            f"{r.config.algo.upper()} {Path(r.path).parent.name}/{Path(r.path).name}",
            r,
            Vehicle.from_env_kwargs(r.env_kwargs, periods),
        )
        for r in runs
    ]
    for key in baselines:
        if key not in BASELINES:
            raise ValueError(f"--baselines: {key!r} is not one of {list(BASELINES)}")
        policies.append((GAITS[key].label, GAITS[key].make(), vehicle))
    out = []
    for label, gait, v in policies:
        run = run_gait(
            gait, v.params, seed, periods * v.steps_per_period, steps_per_period=v.steps_per_period, record="all"
        )
        state = np.stack([run["x"][:, 0], run["u"][:, 0], run["b"][:, 0], run["bdot"][:, 0]], axis=1)
        out.append({"label": label, "params": v.params, "state": state, "t": run["t"][:, 0]})
    return out


def frames(recorded: list[dict[str, Any]]) -> list[np.ndarray]:
    from PIL import Image, ImageDraw

    image = Image.new("RGB", (WIDTH, LANE_HEIGHT * len(recorded)))
    draw = ImageDraw.Draw(image)
    draw.font = font()
    out = []
    finish = max(float(lane["state"][-1, 0]) for lane in recorded)  # the shared distance axis: 0 .. the leader's end
    for k in range(len(recorded[0]["t"])):
        for i, lane in enumerate(recorded):
            state, t = lane["state"][k], lane["t"][k]
            mean = state[0] / t
            speed = f"mean u {mean:6.3f} L omega_n ({lane['params'].speed_to_body_lengths_per_second(mean):4.2f} L/s)   x = {state[0]:6.1f} L"
            top, bottom = i * LANE_HEIGHT, (i + 1) * LANE_HEIGHT - 2
            draw_lane(draw, (0, top, WIDTH - 1, bottom - 8), lane["params"], state, state[0], lane["label"], speed)
            _track(draw, top=bottom - 7, bottom=bottom, position=max(0.0, state[0]) / finish)
        out.append(np.asarray(image, dtype=np.uint8).copy())
    return out


def _track(draw, top: int, bottom: int, position: float) -> None:
    """The race track: the shared distance axis and this lane's place on it."""
    draw.rectangle((0, top, WIDTH - 1, bottom), fill="#082c42")
    mid = (top + bottom) // 2
    draw.line([(6, mid), (WIDTH - 7, mid)], fill="#35556b", width=1)
    px = 6 + (WIDTH - 13) * min(position, 1.0)
    draw.rectangle((px - 3, top + 1, px + 3, bottom - 1), fill="#f4a261")
