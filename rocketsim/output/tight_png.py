"""A figure's PNG cropped to its content in one draw.

matplotlib's ``savefig(bbox_inches="tight")`` lays the figure out twice: once to measure
every artist's extent, once to render into the measured box. A figure drawn once on its
own canvas and cropped to the pixels that differ from the background (plus the same
padding) looks the same and costs about a third less, which matters where the figures are
on a command's critical path (``fly``'s ``trajectory.png``, ``monte``'s three figures).

The crop cannot see ink outside the canvas: when anything touches the canvas edge (a
label that may stick out beyond it), :func:`tight_png` returns None and the caller falls
back to matplotlib's two-pass tight box, which grows the canvas to fit.
"""

from __future__ import annotations

import io
from typing import Any

import numpy as np

#: zlib level of the PNG encoder: level 1 encodes in about a quarter of the default
#: level's time for files about 1.3 times larger (measured on our figures).
PNG_COMPRESS_LEVEL = 1


def content_box(rgba: np.ndarray, background: tuple[int, int, int, int]) -> tuple[int, int, int, int] | None:
    """(top, bottom, left, right) pixel bounds, half-open, of the pixels of ``rgba``
    (H × W × 4, uint8) that differ from ``background``; None when there are none."""
    packed = np.ascontiguousarray(rgba).view(np.uint32)[..., 0]
    ink = packed != np.array([background], dtype=np.uint8).view(np.uint32)[0]
    rows = np.flatnonzero(ink.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(ink.any(axis=0))
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def tight_png(fig: Any, dpi: float, pad_inches: float) -> bytes | None:
    """PNG bytes of ``fig`` at ``dpi``, cropped to its content with ``pad_inches`` of
    background around it; None when the content reaches the canvas edge (or there is
    none), so that the caller renders it with matplotlib's tight box instead."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.colors import to_rgba
    from PIL import Image

    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    rgba = np.asarray(canvas.buffer_rgba())
    background = tuple(int(round(c * 255)) for c in to_rgba(fig.get_facecolor()))
    box = content_box(rgba, background)  # type: ignore[arg-type]
    height, width = rgba.shape[:2]
    if box is None or box[0] == 0 or box[2] == 0 or box[1] == height or box[3] == width:
        return None
    pad = int(round(pad_inches * dpi))
    top, bottom = max(box[0] - pad, 0), min(box[1] + pad, height)
    left, right = max(box[2] - pad, 0), min(box[3] + pad, width)
    return encode_png(Image.fromarray(np.ascontiguousarray(rgba[top:bottom, left:right]), "RGBA"), dpi)


def encode_png(image: Any, dpi: float) -> bytes:
    """PNG bytes of a PIL RGBA ``image`` at :data:`PNG_COMPRESS_LEVEL`, with its resolution;
    stored as RGB when it is opaque throughout (a figure on its white background): the
    same pixels, a quarter less to filter and compress (about 10 ms of a 1430 × 1170
    figure's 50) and a smaller file."""
    if image.mode == "RGBA" and image.getchannel("A").getextrema() == (255, 255):
        image = image.convert("RGB")
    buf = io.BytesIO()
    image.save(buf, format="png", dpi=(dpi, dpi), compress_level=PNG_COMPRESS_LEVEL)
    return buf.getvalue()
