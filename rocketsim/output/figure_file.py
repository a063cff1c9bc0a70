"""Figures saved atomically: rendered into memory, cropped to their content, then written
through :func:`rocketsim.atomic.atomic_write_bytes`, so a failure while drawing leaves no file."""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

from rocketsim.atomic import atomic_write_bytes


def save_figure(fig: Any, path: str | os.PathLike[str], dpi: int = 150, fmt: str | None = None) -> Path:
    """Render a matplotlib ``fig`` to ``path`` atomically (tight bounding box), then release
    it from pyplot if pyplot made it.

    The image is rendered into memory first, so a failure while drawing leaves no file.
    ``fmt`` defaults to the path's suffix (``png``, ``svg``, ``pdf``). A PNG is drawn once
    and cropped to its content (:func:`rocketsim.output.tight_png.tight_png`), or, when its
    content reaches the canvas edge, laid out by matplotlib's tight box.
    """
    target = Path(path)
    fmt = fmt or (target.suffix.lstrip(".").lower() or "png")
    pad_inches = 0.15
    # Taken before rendering: tight_png gives the figure a canvas of its own (no manager).
    made_by_pyplot = getattr(getattr(fig, "canvas", None), "manager", None) is not None
    try:
        data = None
        if fmt == "png":
            from rocketsim.output.tight_png import tight_png

            data = tight_png(fig, dpi, pad_inches)
        if data is None:
            buf = io.BytesIO()
            fig.savefig(buf, format=fmt, dpi=dpi, bbox_inches="tight", pad_inches=pad_inches)
            data = buf.getvalue()
    finally:
        if made_by_pyplot:
            _close_pyplot_figure(fig)
    return atomic_write_bytes(target, data)


def _close_pyplot_figure(fig: Any) -> None:
    """Remove ``fig`` from pyplot's registry, which keeps it (and its memory) until closed.
    Figures from :mod:`rocketsim.output.plots` never enter pyplot and are freed with their
    last reference; none is cleared (``Figure.clear`` re-creates every axes' ticks, a tenth
    of a figure's drawing time for nothing)."""
    import matplotlib.pyplot as plt  # only when pyplot already manages the figure

    plt.close(fig)
