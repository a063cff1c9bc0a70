"""OpenRocket nose-cone and transition profiles, their shell mass, and rocketsim's names.

Profiles r(x) (Niskanen 2009, OpenRocket technical documentation, appendix "Nose cone and
transition geometries"), with
x from the small end, L the length, R the large-end radius and the shape parameter p:

* conical ``R x/L``; ogive (p ∈ [0, 1], 1 = tangent) a circular arc of radius
  ρ = √((L² + R²)((2 − p)² L² + p² R²) / (4 p² R²)) through the tip of an extended
  ogive of length L/p; ellipsoid ``R √(2ξ − ξ²)``, ξ = x/L; power ``R (x/L)^p``;
  parabolic series ``R (2ξ − p ξ²)/(2 − p)``; Haack series
  ``R √((θ − sin 2θ / 2 + p sin³θ)/π)``, θ = arccos(1 − 2ξ).
* A transition between radii r₁ < r₂ is the shape's profile from r₁ to r₂: "clipped"
  (ellipsoid, power and Haack, when ``shapeclipped``) takes the part of the full shape of
  base radius r₂ that starts at r₁; otherwise the shape is scaled into r₂ − r₁ and added
  to r₁ (the appendix's two constructions). A transition whose fore end is the larger is
  the mirror image.

Shell mass (OpenRocket's "SymmetricComponent" model): the wall of thickness t measured
normal to the surface is integrated over 128 conical frusta, each a full frustum
π l (r₁² + r₁ r₂ + r₂²)/3 minus the inner one with radii reduced by t·√(Δr² + l²)/l
(never below 0); a filled part has no inner frustum. Shoulders are tubes (and caps discs)
of their own radius, length and thickness beyond the ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: OpenRocket shape names (``<shape>``) this importer knows.
SHAPES = ("conical", "ogive", "ellipsoid", "power", "parabolic", "haack")
_CLIPPABLE = ("ellipsoid", "power", "haack")
_DIVISIONS = 128
_MIN_FEATURE = 0.001  # m: shoulders shorter than this are ignored (OpenRocket's MINFEATURE)


def shape_radius(shape: str, x: np.ndarray, radius: float, length: float, p: float) -> np.ndarray:
    """The profile of ``shape`` from its tip (x = 0) to its base (x = length, r = radius)."""
    x = np.clip(np.asarray(x, dtype=float), 0.0, length)
    xi = x / length
    if shape == "conical":
        return radius * xi
    if shape == "ogive":
        if length < radius:  # an ogive shorter than its radius does not exist: scaled, as OpenRocket does
            x, length = x * radius / length, radius
        if p < _MIN_FEATURE:
            return radius * x / length
        rho = math.sqrt((length**2 + radius**2) * (((2.0 - p) * length) ** 2 + (p * radius) ** 2) / (4.0 * (p * radius) ** 2))
        ell = length / p
        y0 = math.sqrt(max(rho * rho - ell * ell, 0.0))
        return np.sqrt(np.maximum(rho * rho - (ell - x) ** 2, 0.0)) - y0
    if shape == "ellipsoid":
        return radius * np.sqrt(np.maximum(2.0 * xi - xi * xi, 0.0))
    if shape == "power":
        if p <= 1e-5:
            return np.where(x <= 1e-5, 0.0, radius)
        return radius * xi**p
    if shape == "parabolic":
        return radius * (2.0 * xi - p * xi * xi) / (2.0 - p)
    if shape == "haack":
        theta = np.arccos(np.clip(1.0 - 2.0 * xi, -1.0, 1.0))
        return radius * np.sqrt(np.maximum((theta - np.sin(2.0 * theta) / 2.0 + p * np.sin(theta) ** 3) / math.pi, 0.0))
    raise ValueError(f"unknown shape {shape!r}")


def _clip_length(shape: str, r1: float, r2: float, length: float, p: float) -> float:
    """The length c before the small end such that the full shape of length c + L and
    base radius r₂ has radius r₁ at c (bisection, to 0.1 mm as OpenRocket does)."""
    if r1 <= 0.0 or length <= 0.0:
        return 0.0
    lo, hi = 0.0, length
    for _ in range(11):
        if float(shape_radius(shape, np.array([hi]), r2, hi + length, p)[0]) >= r1:
            break
        lo, hi = hi, 2.0 * hi
    while hi - lo > 1e-4:
        mid = 0.5 * (lo + hi)
        if float(shape_radius(shape, np.array([mid]), r2, mid + length, p)[0]) > r1:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class Profile:
    """A body section's outer profile: fore and aft radius, length, shape and parameter."""

    fore: float
    aft: float
    length: float
    shape: str = "conical"
    parameter: float = 0.0
    clipped: bool = False

    def radius(self, x: np.ndarray | float) -> np.ndarray:
        """Outer radius (m) at ``x`` m behind the section's front."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        r1, r2 = self.fore, self.aft
        if r1 == r2 or self.length <= 0.0:
            return np.full_like(x, r1)
        flipped = r1 > r2
        if flipped:
            x = self.length - x
            r1, r2 = r2, r1
        x = np.clip(x, 0.0, self.length)
        if self.clipped and self.shape in _CLIPPABLE:
            c = _clip_length(self.shape, r1, r2, self.length, self.parameter)
            return shape_radius(self.shape, c + x, r2, c + self.length, self.parameter)
        return r1 + shape_radius(self.shape, x, r2 - r1, self.length, self.parameter)


@dataclass(frozen=True)
class Shoulder:
    """A shoulder: radius, length, wall thickness (m) and whether its end is capped."""

    radius: float = 0.0
    length: float = 0.0
    thickness: float = 0.0
    capped: bool = False


def _frustum(l: float, r1: np.ndarray, r2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Volume (m³) and CG (m from the fore end) of solid frusta."""
    s = r1 * r1 + r1 * r2 + r2 * r2
    volume = math.pi / 3.0 * l * s
    cg = np.where(s > 0.0, l * (r1 * r1 + 2.0 * r1 * r2 + 3.0 * r2 * r2) / (4.0 * np.where(s > 0.0, s, 1.0)), l / 2.0)
    return volume, cg


def shell_volume(profile: Profile, thickness: float, filled: bool) -> tuple[float, float]:
    """Volume (m³) of the wall and its centroid (m from the section's front)."""
    if profile.length <= 0.0:
        return 0.0, 0.0
    x = np.linspace(0.0, profile.length, _DIVISIONS + 1)
    r = profile.radius(x)
    l = profile.length / _DIVISIONS
    r1o, r2o = r[:-1], r[1:]
    if filled:
        r1i = r2i = np.zeros_like(r1o)
    else:
        height = thickness * np.hypot(r2o - r1o, l) / l
        r1i, r2i = np.maximum(r1o - height, 0.0), np.maximum(r2o - height, 0.0)
    v_out, c_out = _frustum(l, r1o, r2o)
    v_in, c_in = _frustum(l, r1i, r2i)
    dv = v_out - v_in
    total = float(np.sum(dv))
    if total < 1e-10:  # 0.1 mm³: nothing there
        return 0.0, profile.length / 2.0
    moment = np.sum(v_out * (x[:-1] + c_out) - v_in * (x[:-1] + c_in))
    return total, float(moment) / total


def _ring(outer: float, inner: float, length: float) -> float:
    return math.pi * max(outer * outer - inner * inner, 0.0) * max(length, 0.0)


def section_volume(profile: Profile, thickness: float, filled: bool,
                   fore: Shoulder = Shoulder(), aft: Shoulder = Shoulder()) -> tuple[float, float]:
    """Volume (m³) and centroid (m from the section's front) of a nose cone or transition
    with its shoulders and caps (the fore shoulder lies ahead of x = 0, the aft one
    behind x = length)."""
    volume, cg = shell_volume(profile, thickness, filled)
    pieces = [(volume, cg)]
    if fore.length > _MIN_FEATURE or aft.length > _MIN_FEATURE:
        length = profile.length
        for s, start, sign in ((fore, 0.0, -1.0), (aft, length, 1.0)):
            inner = max(s.radius - s.thickness, 0.0)
            if s.length > _MIN_FEATURE:
                pieces.append((_ring(s.radius, inner, s.length), start + sign * s.length / 2.0))
            if s.capped:
                end = start + sign * s.length
                pieces.append((_ring(inner, 0.0, s.thickness), end - sign * s.thickness / 2.0))
    total = sum(v for v, _ in pieces)
    if total <= 0.0:
        return 0.0, profile.length / 2.0
    return total, sum(v * c for v, c in pieces) / total


@dataclass(frozen=True)
class ShapeChoice:
    """rocketsim's shape for an OpenRocket one; ``warning`` when it is an approximation."""

    shape: str
    exponent: float | None = None
    warning: str = ""


def rocketsim_shape(shape: str, p: float, *, nose: bool) -> ShapeChoice:
    """Map OpenRocket's ``shape`` and parameter onto rocketsim's nose/transition shapes
    (OpenRocket's shape names: ogive 1 = tangent; ellipsoid → elliptical; Haack 0 → von Kármán,
    1/3 → LV-Haack; power p → exponent; parabolic K = 1 → rocketsim's parabolic)."""
    if shape == "conical":
        return ShapeChoice("conical")
    if shape == "ogive":
        if p >= 1.0 - 1e-6:
            return ShapeChoice("ogive")
        if p < _MIN_FEATURE:
            return ShapeChoice("conical")
        return ShapeChoice("ogive", warning=f"secant ogive (shape parameter {p:g}) imported as a tangent ogive")
    if shape == "ellipsoid":
        return ShapeChoice("elliptical")
    if shape == "power":
        if p <= 1e-5:
            return ShapeChoice("power", 1e-3, "power series with exponent 0 (a blunt cylinder) imported with exponent 0.001")
        if abs(p - 1.0) < 1e-9:
            return ShapeChoice("conical")
        return ShapeChoice("power", p)
    if shape == "parabolic":
        if abs(p - 1.0) < 1e-6:
            return ShapeChoice("parabolic")
        if p < 1e-6:
            return ShapeChoice("conical")
        return ShapeChoice("parabolic", warning=f"parabolic series K = {p:g} approximated as the K = 1 parabola")
    if shape == "haack":
        if abs(p) < 1e-3:
            return ShapeChoice("von_karman")
        if abs(p - 1.0 / 3.0) < 1e-3:
            return ShapeChoice("haack")
        name = "von_karman" if p < 1.0 / 6.0 else "haack"
        return ShapeChoice(name, warning=f"Haack series C = {p:g} approximated as {name}")
    return ShapeChoice("ogive", warning=f"unknown shape {shape!r} approximated as a tangent ogive")
