"""``evaluate.py video``: runs and baselines swimming the same episode in stacked lanes (GIF or MP4)."""

from __future__ import annotations

import argparse
from pathlib import Path

from evaluation.arguments import periods
from evaluation.video.compute import frames, lanes
from evaluation.video.page import write


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="*", type=Path, help="run directories")
    parser.add_argument("--baselines", default="cosine,bangbang", help="comma-separated: cosine, bangbang (or empty)")
    parser.add_argument("--periods", type=periods, default=8, help="natural periods to film (default 8)")
    parser.add_argument("--fps", type=int, default=16, help="frames per second (16: one natural period per second)")
    parser.add_argument(
        "--out", type=Path, default=Path("runs/video.gif"), help="FILE.gif (Pillow) or FILE.mp4 ([video] extra)"
    )


def run(args: argparse.Namespace) -> int:
    baselines = [b for b in args.baselines.split(",") if b]
    recorded = lanes(args.runs, baselines, args.periods)
    write(args.out, frames(recorded), args.fps)
    print(f"wrote {args.out} ({args.out.stat().st_size / 1e6:.2f} MB, {len(recorded)} lanes)")
    return 0
