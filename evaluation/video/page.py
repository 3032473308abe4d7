"""The video file: frames to a GIF (Pillow) or an MP4 (the [video] extra)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from evaluation.video.compute import _track, frames, lanes  # noqa: F401


def write(path: Path, images: list[np.ndarray], fps: int) -> None:
    """A GIF (Pillow) or an MP4 (the ``video`` extra); ImportError with what to install."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".gif":
        from PIL import Image

        pictures = [Image.fromarray(f).quantize(colors=32) for f in images]
        pictures[0].save(
            path, save_all=True, append_images=pictures[1:], duration=round(1000 / fps), loop=0, optimize=True
        )
        return
    if path.suffix.lower() != ".mp4":
        raise ValueError(f"--out {path}: expected a .gif or .mp4 file")
    try:
        import imageio.v3 as iio
    except ImportError:
        raise ImportError(
            "MP4 needs the video extra: pip install -e '.[video]' (imageio, imageio-ffmpeg); or write a .gif"
        ) from None
    iio.imwrite(path, np.stack(images), fps=fps)
