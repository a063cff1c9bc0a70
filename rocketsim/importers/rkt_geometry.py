"""Pure geometry helpers for the Rocksim importer (no XML here).

* Rocksim nose/transition ``ShapeCode`` → the nose shapes rocketsim models.
* Elliptical and free-form fins → the equivalent trapezoid: same planform area, same span,
  and (chosen by us) the same axial position of the planform centroid, so the mass CG and,
  to first order, the fin CP stay where they were.

Lengths come out in the unit they go in (the reader passes mm and converts afterwards).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Haack series parameter C: 0 is the von Kármán (LD-Haack) ogive, 1/3 the LV-Haack.
_HAACK_C = {"von_karman": 0.0, "haack": 1.0 / 3.0}


@dataclass(frozen=True)
class NoseShapeChoice:
    """The rocketsim shape for a Rocksim shape code; ``warning`` is set when approximated."""

    shape: str
    exponent: float | None = None
    warning: str = ""


def nose_shape(code: int, parameter: float) -> NoseShapeChoice:
    """Map Rocksim ``ShapeCode`` (0 conical, 1 ogive, 2 parabolic, 3 elliptical, 4 power
    series, 5 parabolic series, 6 Haack) and its ``ShapeParameter`` to a rocketsim shape."""
    direct = {0: "conical", 1: "ogive", 2: "parabolic", 3: "elliptical"}
    if code in direct:
        return NoseShapeChoice(direct[code])
    if code == 4:
        if parameter > 0.0:
            return NoseShapeChoice("power", exponent=parameter)
        return NoseShapeChoice("conical", warning=f"power series with exponent {parameter:g} imported as conical")
    if code == 5:
        # Parabolic series K: K = 1 is the full parabola rocketsim calls "parabolic".
        if abs(parameter - 1.0) < 1e-6:
            return NoseShapeChoice("parabolic")
        return NoseShapeChoice("parabolic", warning=f"parabolic series K = {parameter:g} approximated as the K = 1 parabola")
    if code == 6:
        name = min(_HAACK_C, key=lambda k: abs(_HAACK_C[k] - parameter))
        if abs(_HAACK_C[name] - parameter) < 1e-3:
            return NoseShapeChoice(name)
        return NoseShapeChoice(name, warning=f"Haack series C = {parameter:g} approximated as {name} (C = {_HAACK_C[name]:.3g})")
    return NoseShapeChoice("ogive", warning=f"unknown Rocksim shape code {code} approximated as ogive")


@dataclass(frozen=True)
class Trapezoid:
    """A trapezoidal fin planform: chords, sweep of the tip leading edge behind the root
    leading edge, span, and ``offset`` of the root leading edge behind the fin's front."""

    root_chord: float
    tip_chord: float
    sweep: float
    span: float
    offset: float = 0.0


def trapezoid_centroid_x(root: float, tip: float, sweep: float) -> float:
    """Axial centroid of a trapezoid's area, from the root leading edge."""
    return ((root * root + root * tip + tip * tip) + sweep * (root + 2.0 * tip)) / (3.0 * (root + tip))


def _sweep_for_centroid(root: float, tip: float, x_c: float) -> float:
    """The sweep that puts the trapezoid's area centroid at ``x_c`` behind the root LE."""
    return (3.0 * (root + tip) * x_c - (root * root + root * tip + tip * tip)) / (root + 2.0 * tip)


def elliptical_trapezoid(root: float, span: float) -> Trapezoid:
    """Equivalent trapezoid of a half-ellipse fin (area π·root·span/4, centroid at root/2)."""
    tip = root * (math.pi / 2.0 - 1.0)
    return Trapezoid(root, tip, _sweep_for_centroid(root, tip, root / 2.0), span)


def parse_point_list(text: str) -> list[tuple[float, float]]:
    """Rocksim ``PointList`` ``"x0,y0|x1,y1|...|"`` (mm) → points (mm), consecutive and
    closing duplicates removed. Raises ``ValueError`` on a malformed or non-finite entry."""
    points: list[tuple[float, float]] = []
    for item in text.strip().split("|"):
        if not item.strip():
            continue
        xs, ys = item.split(",")
        x, y = float(xs), float(ys)
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"non-finite point {item!r}")
        if not points or (x, y) != points[-1]:
            points.append((x, y))
    if len(points) > 1 and points[0] == points[-1]:
        points.pop()
    return points


def polygon_trapezoid(points: list[tuple[float, float]]) -> Trapezoid:
    """Equivalent trapezoid of a free-form fin polygon (x aft along the root, y outward).

    Same area and span; the root chord is the polygon's extent along y = 0 (shortened if
    needed to keep the tip chord ≥ 0); the sweep puts the area centroid where the polygon's
    is. Point order (clockwise or not) does not matter. Raises ``ValueError`` for a polygon
    with fewer than three points, no area or no span.
    """
    if len(points) < 3:
        raise ValueError("a free-form fin needs at least three points")
    area2 = 0.0
    cx6 = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        cross = x0 * y1 - x1 * y0
        area2 += cross
        cx6 += (x0 + x1) * cross
    area = abs(area2) / 2.0
    span = max(y for _, y in points) - min(y for _, y in points)
    if area <= 0.0 or span <= 0.0:
        raise ValueError("the free-form fin has no area or no span")
    x_centroid = cx6 / (3.0 * area2)
    y_min = min(y for _, y in points)
    on_root = [x for x, y in points if abs(y - y_min) <= 1e-9 * max(span, 1.0)]
    root_front = min(on_root)
    root = max(on_root) - root_front
    if root <= 0.0 or 2.0 * area / span - root < 0.0:
        root = 2.0 * area / span
    tip = max(2.0 * area / span - root, 0.0)
    sweep = _sweep_for_centroid(root, tip, x_centroid - root_front)
    return Trapezoid(root, tip, sweep, span, offset=root_front)


def root_first_outline(points: list[tuple[float, float]]) -> list[tuple[float, float]] | None:
    """A free-form outline (any start, either direction) as rocketsim wants it: from the
    root's leading edge (0, 0) out over the fin to the root's trailing edge (x > 0, 0),
    heights from the root line (docs/mission.md, fin ``points``). None when the polygon's root is not its
    lowest edge or the outline crosses below it."""
    if len(points) < 3:
        return None
    y_root = min(y for _, y in points)
    tol = 1e-9 * max(max(abs(y) for _, y in points), 1.0)
    on_root = [i for i, (_, y) in enumerate(points) if abs(y - y_root) <= tol]
    if len(on_root) < 2:
        return None
    le = min(on_root, key=lambda i: points[i][0])
    te = max(on_root, key=lambda i: points[i][0])
    n = len(points)
    for step in (1, -1):  # walk from the leading edge over the fin (not along the root) to the trailing edge
        path = [points[(le + step * k) % n] for k in range(n)]
        end = next(k for k in range(n) if (le + step * k) % n == te)
        path = path[: end + 1]
        inner = path[1:-1]
        if inner and all(abs(y - y_root) > tol for _, y in inner):
            x0 = points[le][0]
            return [(x - x0, y - y_root) for x, y in path]
    return None
