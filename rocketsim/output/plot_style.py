"""Shared look of rocketsim's plots: colours per flight phase and per stage, and 3-D axes
with equal scaling in metres east / north / up.

Figures are made with :class:`matplotlib.figure.Figure` directly, never through pyplot,
so the library holds no global figure state and never opens a window (STYLE §10).
"""

from __future__ import annotations

from collections.abc import Iterable

import mpl_toolkits.mplot3d  # noqa: F401  registers the "3d" projection
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

#: Colour of each phase of a single-stage flight (segment names of ``rocketsim.flight``).
SEGMENT_COLOURS: dict[str, str] = {
    "rail": "tab:blue",
    "ascent": "tab:blue",
    "ballistic": "tab:purple",
    "drogue": "tab:orange",
    "main": "tab:green",
}

#: Legend wording of each phase; rail and ascent share one entry.
SEGMENT_LABELS: dict[str, str] = {
    "rail": "ascent",
    "ascent": "ascent",
    "ballistic": "ballistic descent",
    "drogue": "drogue descent",
    "main": "main descent",
}

#: Manual Fig. 2: stages joined green, upper stage blue, booster red.
LEG_COLOURS: dict[str, str] = {
    "main": "tab:blue",
    "combined": "tab:green",
    "upper": "tab:blue",
    "booster": "tab:red",
}

#: Line style per phase, so canopy descents stay distinguishable within one stage colour.
SEGMENT_LINESTYLES: dict[str, str] = {
    "rail": "-",
    "ascent": "-",
    "ballistic": "-",
    "drogue": "--",
    "main": ":",
}

PAD_COLOUR = "black"
TARGET_COLOUR = "crimson"
GROUND_TRACK_COLOUR = "0.6"
FONT_SIZE = 9


def segment_colour(name: str) -> str:
    """Colour of a flight phase by its segment name (grey when unknown)."""
    return SEGMENT_COLOURS.get(name, "tab:gray")


def leg_colour(name: str) -> str:
    """Colour of a stage's path by its leg name (grey when unknown)."""
    return LEG_COLOURS.get(name, "tab:gray")


def new_3d_figure(figsize: tuple[float, float] = (7.5, 8.0)):
    """A fresh (Figure, 3-D Axes) pair, axes labelled east / north / up in metres."""
    fig = Figure(figsize=figsize, layout=None)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlabel("East (m)", fontsize=FONT_SIZE, labelpad=10)
    ax.set_ylabel("North (m)", fontsize=FONT_SIZE, labelpad=10)
    ax.set_zlabel("Up (m)", fontsize=FONT_SIZE, labelpad=16)
    ax.tick_params(labelsize=FONT_SIZE - 1)
    ax.tick_params(axis="z", pad=9)
    return fig, ax


def thin_ticks(ax, limits: np.ndarray) -> None:
    """Few enough ticks that 3-D tick labels never run into each other: the number on
    each horizontal axis follows its drawn length relative to the vertical one."""
    spans = limits[:, 1] - limits[:, 0]
    biggest = float(spans.max())
    for axis, span in zip((ax.xaxis, ax.yaxis), spans[:2]):
        axis.set_major_locator(MaxNLocator(nbins=max(2, int(round(7 * span / biggest))), steps=[1, 2, 2.5, 5, 10]))
    ax.zaxis.set_major_locator(MaxNLocator(nbins=max(3, int(round(8 * spans[2] / biggest)))))


def equal_limits(points: Iterable[np.ndarray], min_horizontal_fraction: float = 0.35,
                 min_span_m: float = 20.0, margin: float = 0.06) -> np.ndarray:
    """(3, 2) axis limits in m that hold every point with one scale on all three axes.

    ``points`` are (n, 3) arrays. Each horizontal span is widened (about its centre) to at
    least ``min_horizontal_fraction`` of the vertical span so a near-vertical flight does
    not become a needle; that only adds empty space, the scale stays equal. ``margin`` is
    the fraction added on every side. The ground (z = 0) is always inside.
    """
    stacked = np.vstack([np.asarray(p, dtype=float).reshape(-1, 3) for p in points] + [np.zeros((1, 3))])
    stacked = stacked[np.all(np.isfinite(stacked), axis=1)]
    lo, hi = stacked.min(axis=0), stacked.max(axis=0)
    lo[2] = min(lo[2], 0.0)
    span = np.maximum(hi - lo, min_span_m)
    span[:2] = np.maximum(span[:2], min_horizontal_fraction * span[2])
    centre = 0.5 * (lo + hi)
    centre[2] = lo[2] + 0.5 * span[2]
    span *= 1.0 + 2.0 * margin
    return np.column_stack([centre - 0.5 * span, centre + 0.5 * span])


def apply_equal_3d(ax, points: Iterable[np.ndarray], **kwargs: float) -> np.ndarray:
    """Set ``ax`` limits from :func:`equal_limits` and its box aspect to the spans, so a
    metre is as long on every axis. Returns the limits."""
    limits = equal_limits(points, **kwargs)
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    ax.set_zlim(*limits[2])
    ax.set_box_aspect(tuple(limits[:, 1] - limits[:, 0]), zoom=0.9)
    thin_ticks(ax, limits)
    return limits
