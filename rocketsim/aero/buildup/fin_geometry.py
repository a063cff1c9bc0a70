"""Planform of one fin from its outline: area, MAC, sweep angles (SI units).

Frame: x aft from the root leading edge, y outward from the root (the root chord on
y = 0), as the ``points`` of a free-form fin (docs/mission.md).

The outline is the body geometry's polygon (a trapezoid, a half ellipse, or the given
``points``). The planform is cut into :data:`STRIPS` streamwise strips; each strip's
chord runs from the outline's foremost to its aftmost point at that span station (a jagged
edge is filled in, as Niskanen 2009 §3.2.2 does for the CP). Then (Niskanen 2009
eqs. 3.26–3.28, after Barrowman 1967):

* MAC length c̄ = (1/A)∫c² dy, its span station y_MAC = (1/A)∫y c dy and leading edge
  x_MAC = (1/A)∫x_LE c dy;
* the mid-chord sweep Γ_c and leading-edge sweep Γ_L as the averages of cos Γ over the
  strips (the angle between consecutive mid-chord / leading-edge points), equal to the
  geometric angles of a trapezoid;
* the area A itself by the shoelace formula (exact for the polygon).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketsim.body import geometry

STRIPS = 64


def fin_outline(fin: object) -> np.ndarray:
    """(n, 2) outline polygon of one fin, root leading edge at (0, 0): the body geometry's
    :func:`rocketsim.body.geometry.fin_outline` (trapezoid, half ellipse or the points)."""
    return np.asarray(geometry.fin_outline(fin), dtype=float)


def _next_vertices(a: np.ndarray) -> np.ndarray:
    """``a`` shifted one row up, the first row last: each polygon vertex's successor
    (what ``np.roll(a, -1, axis=0)`` gives, without its generic-axis overhead)."""
    return np.concatenate((a[1:], a[:1]))


def _edges_at(poly: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Foremost and aftmost x of the closed polygon at each station y (vectorised)."""
    p0 = poly
    p1 = _next_vertices(poly)
    x1, y1, x2, y2 = p0[:, 0][None, :], p0[:, 1][None, :], p1[:, 0][None, :], p1[:, 1][None, :]
    yy = y[:, None]
    lo, hi = np.minimum(y1, y2), np.maximum(y1, y2)
    crosses = (yy >= lo) & (yy <= hi) & (hi > lo)
    t = np.where(hi > lo, (yy - y1) / np.where(y2 != y1, y2 - y1, 1.0), 0.0)
    x = x1 + t * (x2 - x1)
    lead = np.where(crosses, x, np.inf).min(axis=1)
    trail = np.where(crosses, x, -np.inf).max(axis=1)
    ok = np.isfinite(lead) & np.isfinite(trail)
    return np.where(ok, lead, 0.0), np.where(ok, trail, 0.0)


@dataclass(frozen=True)
class Planform:
    """One fin's planform (m, m²): ``area`` one side, ``span``, ``mac`` length, ``mac_y``,
    ``mac_x`` (MAC leading edge aft of the root LE), ``cos_midchord`` and ``cos_leading``
    (cosines of the mean mid-chord and leading-edge sweep), ``root_chord``, ``tip_chord``
    (chord of the outermost strip, the streamwise tip for the supersonic tip correction)."""

    area: float
    span: float
    mac: float
    mac_y: float
    mac_x: float
    cos_midchord: float
    cos_leading: float
    root_chord: float
    tip_chord: float

    @property
    def aspect_ratio(self) -> float:
        """AR = 2 s²/A, the aspect ratio of the wing made of two such fins (Niskanen 2009)."""
        return 2.0 * self.span**2 / self.area if self.area > 0 else 0.0


def planform(outline: np.ndarray) -> Planform:
    """The :class:`Planform` of an outline polygon (see the module docstring)."""
    poly = np.asarray(outline, dtype=float)
    x, y = poly[:, 0], poly[:, 1]
    area = 0.5 * abs(float(np.dot(x, _next_vertices(y)) - np.dot(y, _next_vertices(x))))
    span = float(y.max())
    if area <= 0.0 or span <= 0.0:
        return Planform(0.0, max(span, 0.0), 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0)
    dy = span / STRIPS
    ys = (np.arange(STRIPS) + 0.5) * dy
    # The strips' mid-stations and, last, the root and the tip, cut in one pass (each
    # station's edges are found on their own).
    stations = np.concatenate((ys, (0.0, span * (1.0 - 1e-9))))
    all_lead, all_trail = _edges_at(poly, stations)
    lead, trail = all_lead[:STRIPS], all_trail[:STRIPS]
    chord = trail - lead
    # Sums and means as the array methods (np.sum's and np.mean's own reductions, without
    # their wrappers); differences of neighbours as np.diff forms them.
    strip_area = float(chord.sum() * dy)
    mac = float((chord**2).sum() * dy) / strip_area
    mac_y = float((ys * chord).sum() * dy) / strip_area
    mac_x = float((lead * chord).sum() * dy) / strip_area
    mid = 0.5 * (lead + trail)
    cos_mid = float((dy / np.hypot(mid[1:] - mid[:-1], dy)).mean()) if STRIPS > 1 else 1.0
    cos_lead = float((dy / np.hypot(lead[1:] - lead[:-1], dy)).mean()) if STRIPS > 1 else 1.0
    root, tip = all_trail[STRIPS:] - all_lead[STRIPS:]
    return Planform(area, span, mac, mac_y, mac_x, cos_mid, cos_lead, float(root), float(max(tip, 0.0)))
