"""The one-draw tight crop of figures (rocketsim.output.tight_png)."""

from __future__ import annotations

import io

import numpy as np
import pytest

from rocketsim.output.tight_png import content_box, tight_png

WHITE = (255, 255, 255, 255)


def test_content_box_of_a_known_block() -> None:
    image = np.full((40, 60, 4), 255, dtype=np.uint8)
    image[10:13, 20:31] = (0, 0, 0, 255)  # rows 10-12, columns 20-30
    image[25, 5] = (255, 255, 254, 255)  # one pixel off-white by a single level still counts
    assert content_box(image, WHITE) == (10, 26, 5, 31)
    assert content_box(np.full((4, 4, 4), 255, dtype=np.uint8), WHITE) is None


def _figure(spanning: bool):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(3.0, 2.0), facecolor="white")
    if spanning:  # an axes frame on the canvas edge: content may stick out beyond it
        ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    else:
        ax = fig.add_axes((0.3, 0.3, 0.4, 0.4))
        ax.set_xticks([])
        ax.set_yticks([])
    ax.plot([0, 1], [0, 1])
    return fig


def test_crop_keeps_the_padding_around_the_content() -> None:
    from PIL import Image

    dpi, pad = 100, 0.15
    data = tight_png(_figure(spanning=False), dpi, pad)
    assert data is not None
    image = np.asarray(Image.open(io.BytesIO(data)).convert("RGBA"))
    # The axes box is 0.4 × 3 in by 0.4 × 2 in, its frame drawn 0.8 pt wide (centred on
    # the edge, so a pixel or two more); the crop adds 15 px of background on every side.
    height, width = image.shape[:2]
    assert width == pytest.approx(120 + 30, abs=3) and height == pytest.approx(80 + 30, abs=3)
    border = int(round(pad * dpi))
    assert content_box(image, WHITE) == (border, height - border, border, width - border)


def test_content_on_the_canvas_edge_is_left_to_matplotlib() -> None:
    assert tight_png(_figure(spanning=True), 100, 0.15) is None


def test_save_figure_falls_back_to_the_tight_box(tmp_path) -> None:
    """A figure whose content reaches the edge still comes out whole (matplotlib's two-pass
    tight box grows the canvas instead)."""
    from PIL import Image

    from rocketsim.output.figure_file import save_figure

    path = save_figure(_figure(spanning=True), tmp_path / "edge.png", dpi=100)
    width, height = Image.open(path).size
    assert width > 300 and height > 200  # the tick labels outside the axes are kept


def test_an_opaque_figure_is_stored_as_rgb_with_the_same_pixels() -> None:
    from PIL import Image

    from rocketsim.output.tight_png import encode_png

    rng = np.random.default_rng(3)
    opaque = rng.integers(0, 256, size=(40, 60, 4), dtype=np.uint8)
    opaque[..., 3] = 255
    stored = Image.open(io.BytesIO(encode_png(Image.fromarray(opaque, "RGBA"), 100)))
    assert stored.mode == "RGB"
    assert np.array_equal(np.asarray(stored.convert("RGBA")), opaque)
    assert stored.info["dpi"] == pytest.approx((100, 100), abs=0.01)
    see_through = opaque.copy()
    see_through[0, 0, 3] = 10  # one pixel not opaque: the alpha channel is kept
    kept = Image.open(io.BytesIO(encode_png(Image.fromarray(see_through, "RGBA"), 100)))
    assert kept.mode == "RGBA" and np.array_equal(np.asarray(kept), see_through)
