"""Plane geometry of polylines and leader lines on the page, for the label placer.

Everything here is in display units (px), on (…, 2) arrays whose last axis is x, y:
whether segments cross, a polyline resampled at an even step, its segments, and how many
of them a leader line cuts. :func:`rocketsim.output.plot_style.place_labels` scores its
candidate placements with these; the trajectory tests check the drawn figure with them.
"""

from __future__ import annotations

import numpy as np


def segments_cross(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> np.ndarray:
    """Whether segments a0–a1 properly cross segments b0–b1 (arrays broadcast over their
    leading axes; segments that only touch, or lie on one line, do not cross)."""
    def orient(p, q, r):
        return np.sign((q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0]))

    return (orient(a0, a1, b0) * orient(a0, a1, b1) < 0) & (orient(b0, b1, a0) * orient(b0, b1, a1) < 0)


def densify(points: np.ndarray, step_px: float = 4.0) -> np.ndarray:
    """A polyline (n, 2) resampled every ``step_px`` along its length, so a straight
    stretch between two stored samples still counts as covered ground."""
    if len(points) < 2:
        return points
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if not np.isfinite(s[-1]) or s[-1] <= 0.0:
        return points
    grid = np.linspace(0.0, s[-1], max(2, int(s[-1] / step_px) + 1))
    return np.column_stack([np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])])


def path_segments(paths: list[np.ndarray]) -> np.ndarray:
    """(S, 2, 2) segments between consecutive points of each polyline (n_i, 2), never from
    the end of one path to the start of the next."""
    pieces = [np.stack([p[:-1], p[1:]], axis=1) for p in paths if len(p) >= 2]
    return np.concatenate(pieces) if pieces else np.zeros((0, 2, 2))


def path_crossings(anchor: np.ndarray, ends: np.ndarray, segments: np.ndarray, clear: float) -> np.ndarray:
    """(K,) how many of ``segments`` (S, 2, 2) each leader line from ``anchor`` (2,) to each
    of ``ends`` (K, 2) crosses, its first ``clear`` px left out: the anchor is a point on a
    path (an apogee, a landing), or beside one (a booster landing by the pad, next to the
    climb), which the leader leaves at its marker rather than crosses."""
    if not len(segments):
        return np.zeros(len(ends))
    d = ends - anchor[None, :]
    length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
    start = anchor[None, :] + d * np.minimum(clear / length, 1.0)[:, None]
    hit = segments_cross(start[:, None, :], ends[:, None, :], segments[None, :, 0, :], segments[None, :, 1, :])
    return np.count_nonzero(hit, axis=1).astype(float)
