"""Outer body profile of a stage, from its surface parts (SI units).

Frame: ``x`` is measured aft along the rocket axis from the nose tip of the complete
(stacked) rocket, the same coordinate as every part's ``position`` (docs/mission.md).

The *body* is the nose, the surface tubes and cylinders and the surface transitions.
Fin sets are not body parts but count in the total length when they reach aft of the body
(the DATCOM drag table, manual §9, uses that total length).

Where two surface parts overlap along ``x``, the one that starts further aft defines the
local outer diameter (a boattail drawn over the end of a body tube wins there). This keeps
the profile consistent with the boattail rule below, which follows the CRS table builder:
a boattail is a transition that is the last body part and narrows downstream.

A shaped ``transition`` part follows the nose profile of its ``shape`` between its two
radii, with the profile's tip at the smaller end (OpenRocket's convention: a boattail's
curve starts tangent to the body it leaves): r = r_small + (r_big − r_small)·f(ξ) with
f = nose_profile_radius / R and ξ the fraction of the length from the small end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketsim.values.parts import Cylinder, FinSet, Nose, Part, Transition, Tube

BodyPart = Nose | Tube | Cylinder | Transition

_TOL = 1e-9  # m, tolerance when comparing part ends


def body_parts(parts: tuple[Part, ...] | list[Part]) -> list[BodyPart]:
    """The parts whose outer surface is the body skin, in order of position (fore first)."""
    body = [p for p in parts if isinstance(p, Nose) or (isinstance(p, (Tube, Cylinder, Transition)) and p.surface)]
    return sorted(body, key=lambda p: p.position)


def fin_sets(parts: tuple[Part, ...] | list[Part]) -> list[FinSet]:
    """The fin sets, in order of position."""
    return sorted((p for p in parts if isinstance(p, FinSet)), key=lambda p: p.position)


def nose_profile_radius(shape: str, length: float, radius: float, xi: np.ndarray | float, exponent: float | None = None) -> np.ndarray:
    """Local radius in m of a nose of base ``radius`` at fraction ``xi`` = x/L of its length.

    Profiles (``xi`` = 0 at the tip, 1 at the base):

    * conical: r = R ξ;
    * ogive: tangent ogive, r = √(ρ² − (L − x)²) + R − ρ with ρ = (R² + L²)/(2R);
    * parabolic: the paraboloid r = R √ξ (power series n = ½), the body Barrowman's
      "parabola" CP of L/2 belongs to (Barrowman & Barrowman 1966, table of nose CPs);
    * elliptical: r = R √(1 − (1 − ξ)²);
    * von_karman / haack: Haack series r = (R/√π) √(θ − sin 2θ/2 + C sin³θ),
      θ = arccos(1 − 2ξ), with C = 0 (LD-Haack, Von Kármán) or C = 1/3 (LV-Haack);
    * power: r = R ξⁿ.
    """
    xi = np.clip(np.asarray(xi, dtype=float), 0.0, 1.0)
    if shape == "conical":
        return radius * xi
    if shape == "ogive":
        rho = (radius**2 + length**2) / (2.0 * radius)
        x = xi * length
        return np.sqrt(np.maximum(rho**2 - (length - x) ** 2, 0.0)) + radius - rho
    if shape == "parabolic":
        return radius * np.sqrt(xi)
    if shape == "elliptical":
        return radius * np.sqrt(np.maximum(1.0 - (1.0 - xi) ** 2, 0.0))
    if shape in ("von_karman", "haack"):
        c = 0.0 if shape == "von_karman" else 1.0 / 3.0
        theta = np.arccos(1.0 - 2.0 * xi)
        return radius / math.sqrt(math.pi) * np.sqrt(np.maximum(theta - np.sin(2.0 * theta) / 2.0 + c * np.sin(theta) ** 3, 0.0))
    if shape == "power":
        n = 0.5 if exponent is None else float(exponent)
        return radius * xi**n
    raise ValueError(f"unknown nose shape {shape!r}")


def transition_diameter(part: Transition, xi: np.ndarray | float) -> np.ndarray | float:
    """Outer diameter in m of a transition at fraction ``xi`` = (x − position)/length.

    Conical: linear between the two diameters (the toolbox's cone transition). Other shapes:
    the nose profile of that shape, its tip at the smaller end (module docstring).
    """
    d_u, d_d = part.upstream_diameter, part.downstream_diameter
    if part.shape == "conical" or d_u == d_d:
        return d_u + (d_d - d_u) * np.asarray(xi, dtype=float)
    small, big = min(d_u, d_d), max(d_u, d_d)
    from_small = np.asarray(xi, dtype=float) if d_u < d_d else 1.0 - np.asarray(xi, dtype=float)
    step = (big - small) / 2.0  # the radius the profile climbs (the ogive's radius depends on it)
    f = nose_profile_radius(part.shape, part.length, step, from_small, part.exponent) / step
    return small + (big - small) * f


def _part_end(part: BodyPart | FinSet) -> float:
    length = part.root_chord if isinstance(part, FinSet) else part.length
    return part.position + length


def _local_diameter(part: BodyPart, x: float) -> float:
    """Outer diameter in m of one body part at ``x`` (the caller checks coverage)."""
    xi = (x - part.position) / part.length
    if isinstance(part, Nose):
        return 2.0 * float(nose_profile_radius(part.shape, part.length, part.diameter / 2.0, xi, part.exponent))
    if isinstance(part, Transition):
        return float(transition_diameter(part, min(max(xi, 0.0), 1.0)))
    if isinstance(part, Tube):
        return part.outer_diameter
    return part.diameter


def _part_max_diameter(part: BodyPart) -> float:
    if isinstance(part, Nose):
        return part.diameter
    if isinstance(part, Transition):
        return max(part.upstream_diameter, part.downstream_diameter)
    if isinstance(part, Tube):
        return part.outer_diameter
    return part.diameter


def body_front(parts: tuple[Part, ...] | list[Part]) -> float:
    """Position in m of the foremost point of the body (0 for a stage with a nose at 0)."""
    body = body_parts(parts)
    return min(p.position for p in body) if body else 0.0


def body_end(parts: tuple[Part, ...] | list[Part]) -> float:
    """Position in m of the aft end of the body (fins excluded)."""
    body = body_parts(parts)
    return max(_part_end(p) for p in body) if body else 0.0


def body_length(parts: tuple[Part, ...] | list[Part]) -> float:
    """Length in m of the body, front of the foremost to aft end of the aftmost body part."""
    return body_end(parts) - body_front(parts)


def total_length(parts: tuple[Part, ...] | list[Part]) -> float:
    """Overall length in m, including fins that reach aft of the body (Reynolds length)."""
    ends = [body_end(parts)] + [_part_end(f) for f in fin_sets(parts)]
    return max(ends) - body_front(parts)


def max_diameter(parts: tuple[Part, ...] | list[Part]) -> float:
    """Largest outer diameter of the body in m (the reference diameter)."""
    body = body_parts(parts)
    return max(_part_max_diameter(p) for p in body) if body else 0.0


def reference_area(parts: tuple[Part, ...] | list[Part]) -> float:
    """Reference area π d_max²/4 in m², for drag and normal force."""
    return math.pi * max_diameter(parts) ** 2 / 4.0


def diameter_at(parts: tuple[Part, ...] | list[Part], x: float) -> float:
    """Body outer diameter in m at ``x`` m from the nose tip; 0 outside the body.

    Where surface parts overlap, the one starting furthest aft defines the surface.
    """
    covering = [p for p in body_parts(parts) if p.position - _TOL <= x <= _part_end(p) + _TOL]
    if not covering:
        return 0.0
    last = max(covering, key=lambda p: p.position)
    return _local_diameter(last, x)


def nose_length(parts: tuple[Part, ...] | list[Part]) -> float:
    """Length in m of the stage's nose (0 for a stage without one, e.g. a booster)."""
    noses = [p for p in parts if isinstance(p, Nose)]
    return min(noses, key=lambda p: p.position).length if noses else 0.0


@dataclass(frozen=True)
class Boattail:
    """A boattail: ``length`` in m and base (aft) diameter ``base_diameter`` in m."""

    length: float
    base_diameter: float


def boattail(parts: tuple[Part, ...] | list[Part]) -> Boattail | None:
    """The boattail, if the last body part is a transition that narrows downstream.

    "Last" is the body part ending at the body's aft end that starts furthest aft.
    """
    body = body_parts(parts)
    if not body:
        return None
    end = body_end(parts)
    last = max((p for p in body if _part_end(p) >= end - _TOL), key=lambda p: p.position)
    if isinstance(last, Transition) and last.downstream_diameter < last.upstream_diameter:
        return Boattail(length=last.length, base_diameter=last.downstream_diameter)
    return None


def base_diameter(parts: tuple[Part, ...] | list[Part]) -> float:
    """Diameter in m of the body's aft end (the boattail's base when there is one)."""
    bt = boattail(parts)
    if bt is not None:
        return bt.base_diameter
    return diameter_at(parts, body_end(parts))


def fin_planform_area(fin: FinSet) -> float:
    """Exposed planform area of ONE fin in m² (trapezoid, (c_r + c_t)·s/2)."""
    return 0.5 * (fin.root_chord + fin.tip_chord) * fin.span


def side_area(parts: tuple[Part, ...] | list[Part], samples: int = 2001) -> float:
    """Side-view planform area in m²: ∫ d(x) dx of the body plus the fins' projection.

    The fins' projected area is averaged over the roll angle of the view: n fins of
    area A project on average n·A·2/π (the mean of |cos φ|). Used by the drogueless
    recovery rule Cd 0.6 × side area (manual §8).
    """
    front, end = body_front(parts), body_end(parts)
    area = 0.0
    if end > front:
        x = np.linspace(front, end, samples)
        d = np.array([diameter_at(parts, float(xi)) for xi in x])
        area = float(np.sum(0.5 * (d[1:] + d[:-1]) * np.diff(x)))
    for fin in fin_sets(parts):
        area += fin.count * fin_planform_area(fin) * 2.0 / math.pi
    return area


# ---------------------------------------------------------------------------------------
# Fin planforms (part ``type = "finset"``): trapezoidal, elliptical, freeform.

#: Vertices used to draw an elliptical fin's outline (per side of the root).
ELLIPSE_VERTICES = 64


def fin_outline(fin: FinSet) -> np.ndarray:
    """The fin's planform as an (n, 2) polygon of (x, y) in m from the root's leading edge
    (x aft, y outward from the root, root edge on y = 0), from the root LE round to the root TE.

    * trapezoidal: (0, 0), (sweep, span), (sweep + tip_chord, span), (root_chord, 0);
    * elliptical: chord c(y) = c_r √(1 − (y/s)²) centred on the root's mid-chord
      (OpenRocket's elliptical fin, Niskanen 2009 §3.3), sampled at ELLIPSE_VERTICES heights;
    * freeform: the ``points`` as given.
    """
    if fin.shape == "freeform" and fin.points is not None:
        return np.asarray(fin.points, dtype=float)
    if fin.shape == "elliptical":
        theta = np.linspace(0.0, math.pi, 2 * ELLIPSE_VERTICES + 1)
        half = fin.root_chord / 2.0
        return np.column_stack([half - half * np.cos(theta), fin.span * np.sin(theta)])
    return np.array([[0.0, 0.0], [fin.sweep, fin.span], [fin.sweep + fin.tip_chord, fin.span], [fin.root_chord, 0.0]])


def _polygon_chords(outline: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(leading edge x, chord) of a planform polygon at each height y (m): the foremost
    crossing of the horizontal line and the total length inside the polygon."""
    closed = np.vstack([outline, outline[:1]])
    x0, y0, x1, y1 = closed[:-1, 0], closed[:-1, 1], closed[1:, 0], closed[1:, 1]
    le = np.empty_like(y)
    chord = np.empty_like(y)
    for k, yk in enumerate(y):
        crosses = (np.minimum(y0, y1) <= yk) & (np.maximum(y0, y1) > yk) & (y0 != y1)
        xs = np.sort(x0[crosses] + (yk - y0[crosses]) * (x1[crosses] - x0[crosses]) / (y1[crosses] - y0[crosses]))
        if xs.size < 2:
            le[k], chord[k] = 0.0, 0.0
            continue
        le[k] = xs[0]
        chord[k] = float(np.sum(xs[1::2][: xs.size // 2] - xs[0::2][: xs.size // 2]))
    return le, chord


def fin_strips(fin: FinSet, n: int = 200) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The planform cut into ``n`` spanwise strips: (y mid-height, dy, leading edge x, chord),
    all in m (x from the root leading edge). Exact for trapezoids up to the midpoint rule."""
    outline = fin_outline(fin)
    span = float(np.max(outline[:, 1]))
    edges = np.linspace(0.0, span, n + 1)
    y = 0.5 * (edges[1:] + edges[:-1])
    le, chord = _polygon_chords(outline, y)
    return y, np.diff(edges), le, chord


def polygon_area_centroid(outline: np.ndarray) -> tuple[float, float, float]:
    """Area (m²) and centroid (x̄, ȳ) of a simple polygon (shoelace formula)."""
    x, y = outline[:, 0], outline[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * float(np.sum(cross))
    if abs(area) < 1e-300:
        return 0.0, float(np.mean(x)), float(np.mean(y))
    cx = float(np.sum((x + xn) * cross)) / (6.0 * area)
    cy = float(np.sum((y + yn) * cross)) / (6.0 * area)
    return abs(area), cx, cy


def equivalent_trapezoid(outline: np.ndarray) -> tuple[float, float, float, float]:
    """(root_chord, tip_chord, sweep, span) of the trapezoid with the outline's root chord,
    span and area, and the same x of the area centroid (m).

    Area A = (c_r + c_t)s/2 gives c_t = 2A/s − c_r (held ≥ 0). For a trapezoid the area
    centroid is x̄ = [c_r² + c_r c_t + c_t² + m(c_r + 2c_t)] / (3(c_r + c_t)), linear in the
    sweep m, which is solved for.
    """
    outline = np.asarray(outline, dtype=float)
    root = outline[np.abs(outline[:, 1]) < 1e-12, 0]
    root_chord = float(np.max(root) - np.min(root)) if root.size >= 2 else float(np.ptp(outline[:, 0]))
    span = float(np.max(outline[:, 1]))
    area, cx, _ = polygon_area_centroid(outline)
    x_root_le = float(np.min(root)) if root.size else float(np.min(outline[:, 0]))
    tip = max(2.0 * area / span - root_chord, 0.0) if span > 0 else 0.0
    cr, ct = root_chord, tip
    sweep = (3.0 * (cr + ct) * (cx - x_root_le) - (cr * cr + cr * ct + ct * ct)) / (cr + 2.0 * ct) if cr + 2 * ct > 0 else 0.0
    return root_chord, tip, sweep, span
