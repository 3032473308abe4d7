"""rgb_array frames drawn with Pillow (imported only when rendering): the body at its current size over
its resting outline and the hull, the jet plume while deflating (its length follows the jet speed), inflow
arrows while refilling, distance markers moving past so that speed is visible, and a strip chart of psi
and b over the last natural period. ``draw_lane`` draws one swimmer in a band of an image, so videos can
stack several swimmers on one distance axis (``evaluation.video.compute``).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from .dynamics import volume_rate
from .params import SwimmerParams

WATER, BODY, OUTLINE, HULL, JET, MARK, TEXT = (
    "#0b3d5c",
    "#f4a261",
    "#ffffff",
    "#8ab6d6",
    "#a8dadc",
    "#9ec5e8",
    "#ffffff",
)
PSI_COLOUR, B_COLOUR = "#e9c46a", "#2a9d8f"
PIXELS_PER_LENGTH = 80  # pixels per major semi-axis L
JET_SPEED_FOR_FULL_PLUME = 20.0  # jet speed (L omega_n) drawn as a plume one body length long


def jet_speed(params: SwimmerParams, b: float, bdot: float) -> float:
    """The jet's exit speed while deflating: the volume outflow (8/3) pi b |bdot| over the nozzle area."""
    return volume_rate(b, max(-bdot, 0.0)) / params.exit_area


def font():
    """Pillow's bitmap font: drawing text with it is about ten times faster than with the scalable default."""
    from PIL import ImageFont

    loader = getattr(ImageFont, "load_default_imagefont", None)
    return loader() if loader is not None else ImageFont.load_default()


def draw_lane(draw, box, params: SwimmerParams, state, camera_x: float, label: str = "", speed_text: str = "") -> None:
    """One swimmer in the band ``box`` = (left, top, right, bottom) of an ImageDraw: world x is drawn
    relative to ``camera_x`` (the band's centre), so swimmers of several bands share one distance axis."""
    left, top, right, bottom = box
    x, _, b, bdot = (float(v) for v in state)
    cx, cy, s = (left + right) / 2 + (x - camera_x) * PIXELS_PER_LENGTH, (top + bottom) / 2, PIXELS_PER_LENGTH
    draw.rectangle(box, fill=WATER)
    for mark in range(math.floor(camera_x) - 4, math.floor(camera_x) + 5):  # a marker every body length
        px = (left + right) / 2 + (mark - camera_x) * s
        if left <= px <= right:
            draw.line([(px, bottom - 6), (px, bottom - 1)], fill=MARK, width=1)
    draw.ellipse([cx - s, cy - b * s, cx + s, cy + b * s], fill=BODY, outline=OUTLINE, width=1)
    draw.ellipse(
        [cx - s, cy - params.b0 * s, cx + s, cy + params.b0 * s], outline=HULL, width=1
    )  # resting outline, hull
    if bdot < 0:  # the jet leaves the nozzle at the tail, its plume as long as the jet is fast
        half = max(1.0, math.sqrt(params.exit_area / math.pi) * s)
        length = min(1.0, jet_speed(params, b, bdot) / JET_SPEED_FOR_FULL_PLUME) * 2 * s
        draw.polygon([(cx - s, cy - half), (cx - s, cy + half), (cx - s - length, cy)], fill=JET)
    elif bdot > 0:  # refilling through the opening at the centre of mass
        for side in (-1, 1):
            tip = cy + side * (b * s + 2)
            draw.line([(cx, tip + side * 10), (cx, tip)], fill=JET, width=2)
            draw.polygon([(cx - 3, tip + side * 4), (cx + 3, tip + side * 4), (cx, tip)], fill=JET)
    if label or speed_text:
        draw.text((left + 4, top + 2), label, fill=TEXT, font=draw.font)
        draw.text((left + 4, bottom - 14), speed_text, fill=TEXT, font=draw.font)


def draw_strip(draw, box, psi: list[float], b: list[float], params: SwimmerParams) -> None:
    """psi / psi_max and (b - b0) over the last period, left to right."""
    left, top, right, bottom = box
    draw.rectangle(box, fill="#082c42")
    mid, half = (top + bottom) / 2, (bottom - top) / 2 - 3
    draw.line([(left, mid), (right, mid)], fill="#35556b")
    if len(psi) > 1:
        step = (right - left - 50) / (len(psi) - 1)
        stroke = max(2.0 * params.psi_max / params.stiffness, 1e-9)
        for values, scale, colour in (
            (psi, params.psi_max, PSI_COLOUR),
            ([v - params.b0 for v in b], stroke, B_COLOUR),
        ):
            points = [(left + 50 + i * step, mid - half * max(-1.0, min(1.0, v / scale))) for i, v in enumerate(values)]
            draw.line(points, fill=colour, width=2)
    draw.text((left + 2, top + 1), "psi", fill=PSI_COLOUR, font=draw.font)
    draw.text((left + 2, bottom - 12), "b - b0", fill=B_COLOUR, font=draw.font)


class SwimmerRenderer:
    """Frames of one swimmer: its lane with the camera on the body, the text, and the strip chart."""

    width_px, height_px = 480, 240

    def __init__(self, params: SwimmerParams, steps_per_period: int = 16) -> None:
        from PIL import Image, ImageDraw

        self.params = params
        self._image = Image.new("RGB", (self.width_px, self.height_px))
        self._draw = ImageDraw.Draw(self._image)
        self._draw.font = font()
        self.psi: deque[float] = deque(maxlen=steps_per_period + 1)
        self.b: deque[float] = deque(maxlen=steps_per_period + 1)

    def draw(self, state: np.ndarray, t: float, psi: float, on_hull: bool) -> np.ndarray:
        x, u, b, _ = (float(v) for v in state)
        if t == 0.0:
            self.psi.clear()
            self.b.clear()
        self.psi.append(psi)
        self.b.append(b)
        ls = self.params.speed_to_body_lengths_per_second(u)
        label = f"t = {t:6.2f} ({self.params.time_to_seconds(t):5.2f} s)   b = {b:5.3f}{'  on hull' if on_hull else ''}"
        speed = f"u = {u:6.3f} L omega_n ({ls:5.2f} L/s)   x = {x:7.2f} L"
        draw_lane(self._draw, (0, 0, self.width_px - 1, 170), self.params, state, x, label, speed)
        draw_strip(
            self._draw, (0, 171, self.width_px - 1, self.height_px - 1), list(self.psi), list(self.b), self.params
        )
        return np.asarray(self._image, dtype=np.uint8).copy()

    def close(self) -> None:
        self.psi.clear()
        self.b.clear()
