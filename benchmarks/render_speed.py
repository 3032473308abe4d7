"""Frames per second of the rgb_array renderer (Pillow) against the matplotlib renderer it replaced,
measured in the same run on the same states (a recorded episode of the cosine at omega_n from the
inflated start), and the ratio.

    python benchmarks/render_speed.py [--frames 200]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from evaluation.provenance import head_commit
from swimmer_env.params import SwimmerParams
from swimmer_env.render import SwimmerRenderer


class MatplotlibRenderer:
    """The renderer before this benchmark (matplotlib artists redrawn on an Agg canvas), the reference."""

    width_px, height_px = 480, 240

    def __init__(self, params: SwimmerParams) -> None:
        import matplotlib

        matplotlib.use("Agg", force=False)
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.patches import Ellipse, Polygon

        self.params = params
        dpi = 80
        self.figure = Figure(figsize=(self.width_px / dpi, self.height_px / dpi), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.axes = self.figure.add_axes((0, 0, 1, 1))
        self.axes.set_xlim(-2.0, 2.0)
        self.axes.set_ylim(-1.0, 1.0)
        self.axes.set_aspect("equal")
        self.axes.set_facecolor("#0b3d5c")
        self.axes.set_xticks([])
        self.axes.set_yticks([])
        self.body = Ellipse((0, 0), 2.0, 2 * params.b0, facecolor="#f4a261", edgecolor="white", lw=1.5)
        self.hull = Ellipse((0, 0), 2.0, 2 * params.b0, fill=False, edgecolor="#264653", ls="--", lw=1.0)
        self.jet = Polygon(np.zeros((3, 2)), closed=True, facecolor="#a8dadc", alpha=0.8)
        self.axes.add_patch(self.jet)
        self.axes.add_patch(self.body)
        self.axes.add_patch(self.hull)
        self.hull.set_visible(params.hull)
        self.marks = self.axes.plot([], [], "|", color="#9ec5e8", ms=10)[0]
        self.text = self.axes.text(-1.95, 0.85, "", color="white", fontsize=11, va="top", family="monospace")

    def draw(self, state: np.ndarray, t: float, psi: float, on_hull: bool) -> np.ndarray:
        x, u, b, bdot = (float(v) for v in state)
        self.body.set_height(2 * b)
        jet_on = bdot < 0.0
        self.jet.set_visible(jet_on)
        if jet_on:
            # exit at the tail; length grows with the outflow rate (8/3 pi b |bdot|) / a_e
            length = min(1.0, 0.05 * (8.0 / 3.0) * np.pi * b * -bdot / self.params.exit_area)
            half = np.sqrt(self.params.exit_area / np.pi)
            self.jet.set_xy([[-0.98, half], [-0.98, -half], [-0.98 - length, 0.0]])
        # ground marks every body length scroll past to show motion
        marks = np.arange(np.floor(x) - 3, np.floor(x) + 4) - x
        self.marks.set_data(marks, np.full(marks.shape, -0.92))
        ls = self.params.speed_to_body_lengths_per_second(u)
        self.text.set_text(
            f"t = {t:6.2f} ({self.params.time_to_seconds(t):5.2f} s)\nu = {u:6.3f} ({ls:5.2f} L/s)\n"
            f"b = {b:5.3f}{'  on hull' if on_hull else ''}   psi = {psi:+.3f}"
        )
        self.canvas.draw()
        rgba = np.asarray(self.canvas.buffer_rgba())
        return np.array(rgba[:, :, :3], dtype=np.uint8)

    def close(self) -> None:
        self.figure.clear()


def _states(frames: int):
    import gymnasium as gym

    import swimmer_env  # noqa: F401

    env = gym.make("SizeChangingSwimmer-v0").unwrapped
    env.reset(seed=0, options={"start": "inflated"})
    rows = []
    for k in range(frames):
        _, _, _, _, info = env.step(np.array([np.cos(k * env.dt)], np.float32))
        rows.append((env.state, env.time, info["psi"], env.on_hull))
    return rows


def frames_per_second(renderer, states) -> float:
    renderer.draw(*states[0])  # warm-up (fonts, canvas)
    start = time.perf_counter()
    for row in states:
        renderer.draw(*row)
    return len(states) / (time.perf_counter() - start)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--json", type=Path, help="write the figures and the commit measured here")
    args = parser.parse_args(argv)
    commit = head_commit()  # the code measured, read before anything runs
    states = _states(args.frames)
    new = frames_per_second(SwimmerRenderer(SwimmerParams()), states)
    old = frames_per_second(MatplotlibRenderer(SwimmerParams()), states)
    print(f"Pillow renderer:     {new:8.1f} frames/s")
    print(f"matplotlib renderer: {old:8.1f} frames/s")
    print(f"ratio: {new / old:.1f}")
    if args.json:
        record = {"commit": commit, "command": "python benchmarks/render_speed.py" + (" --json " + str(args.json)),
                  "frames": args.frames, "pillow_fps": new, "matplotlib_fps": old, "ratio": new / old}  # fmt: skip
        args.json.write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
