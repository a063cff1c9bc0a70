"""Body-section profiles and integrals for the build-up (SI units, x aft of the nose tip).

A *section* is the stretch of outer skin one body part shows: a nose, a transition
(shoulder or boattail, any nose shape between two diameters) or a cylinder/tube. Where
surface parts overlap, the one that starts further aft is the skin there (the rule of
:func:`rocketsim.body.geometry.diameter_at`), so a part shows from its front to the
front of the next part aft of it, or to its own end.

Profiles are the body geometry's own (:func:`rocketsim.body.geometry.nose_profile_radius`,
:func:`~rocketsim.body.geometry.transition_diameter`: a transition is the nose profile of
its shape climbing |R₂ − R₁| from its smaller end, the *non-clipped* form of Niskanen 2009
appendix A.7; conical is the straight frustum).

Integrals (trapezoid rule on :data:`SAMPLES` points per section; exact for frusta up to
rounding): wetted area ∫2πr√(1 + r′²)dx, volume ∫πr²dx, planform area ∫2r dx and its
centroid.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from rocketsim.body import geometry

SAMPLES = 241
_TOL = 1e-9


def _nose_radius(shape: str, length: float, radius: float, xi: np.ndarray, exponent: float | None) -> np.ndarray:
    return np.asarray(geometry.nose_profile_radius(shape, length, radius, xi, exponent), dtype=float)


def part_radius(part: object, x: np.ndarray) -> np.ndarray:
    """Outer radius in m of body part ``part`` at stations ``x`` (m from the nose tip)."""
    kind = part.type
    if kind == "tube":  # constant radius: no need for the stations' fractions
        return np.full_like(np.asarray(x, dtype=float), part.outer_diameter / 2.0)
    length = float(part.length)
    xi = np.clip((np.asarray(x, dtype=float) - part.position) / length, 0.0, 1.0)
    if kind == "nose":
        return _nose_radius(part.shape, length, part.diameter / 2.0, xi, part.exponent)
    if kind in ("transition", "cone_transition"):
        return np.asarray(geometry.transition_diameter(part, xi), dtype=float) / 2.0
    return np.full_like(xi, part.diameter / 2.0)


def section_kind(part: object) -> str:
    """"nose", "transition" or "tube" (a surface tube or cylinder)."""
    kind = getattr(part, "type", "")
    if kind == "nose":
        return "nose"
    if kind in ("transition", "cone_transition"):
        return "transition"
    return "tube"


@dataclass(frozen=True, eq=False)
class Section:
    """The visible stretch [x0, x1] (m) of one body part, with its profile samples."""

    part: object
    kind: str
    x0: float
    x1: float
    x: np.ndarray
    r: np.ndarray
    roughness: float

    @property
    def name(self) -> str:
        """The part's name."""
        return str(self.part.name)

    @property
    def length(self) -> float:
        """x1 − x0 in m."""
        return self.x1 - self.x0

    @property
    def r_fore(self) -> float:
        """Radius at the front of the section, m."""
        return float(self.r[0])

    @property
    def r_aft(self) -> float:
        """Radius at the aft end of the section, m."""
        return float(self.r[-1])

    # The integrals below are cached: the calculators read them more than once, and a
    # section's samples do not change.
    @cached_property
    def _dx(self) -> np.ndarray:
        """Widths of the sample intervals, m (np.diff's subtraction, without its wrapper)."""
        return self.x[1:] - self.x[:-1]

    def _trapezoid(self, y: np.ndarray) -> float:
        """∫y dx over the samples by the trapezoid rule (``np.trapezoid`` on the cached
        widths, term for term)."""
        return float((self._dx * (y[1:] + y[:-1]) / 2.0).sum())

    @cached_property
    def wet_area(self) -> float:
        """Outer surface area in m² (∫2πr√(1 + r′²)dx)."""
        ds = np.hypot(self._dx, self.r[1:] - self.r[:-1])
        return float((np.pi * (self.r[1:] + self.r[:-1]) * ds).sum())

    @cached_property
    def volume(self) -> float:
        """Volume under the skin in m³ (∫πr²dx; the r² trapezoid is exact for frusta only
        to O(h²), close enough on :data:`SAMPLES` points)."""
        return self._trapezoid(np.pi * self.r**2)

    @cached_property
    def plan_area(self) -> float:
        """Side-view (planform) area in m², ∫2r dx."""
        return self._trapezoid(2.0 * self.r)

    @cached_property
    def plan_centroid(self) -> float:
        """Centroid of the planform area, m from the nose tip."""
        area = self.plan_area
        if area <= 0.0:
            return 0.5 * (self.x0 + self.x1)
        return self._trapezoid(2.0 * self.r * self.x) / area

    def joint_sine(self) -> float:
        """sin φ of the profile's angle to the axis at the section's aft end (the joint
        angle of a nose with the body, Niskanen 2009 eq. 3.86), from the last 1 % of length."""
        x_end = self.x1
        x_in = self.x1 - 0.01 * self.length
        dr = float(part_radius(self.part, np.array([x_end]))[0] - part_radius(self.part, np.array([x_in]))[0])
        return abs(dr) / float(np.hypot(dr, x_end - x_in))


def body_sections(parts: tuple | list, default_roughness: float) -> tuple[Section, ...]:
    """The configuration's body sections, fore to aft (see the module docstring)."""
    body = geometry.body_parts(parts)
    sections: list[Section] = []
    for i, part in enumerate(body):
        x0 = float(part.position)
        end = x0 + float(part.length)
        later = [float(q.position) for q in body[i + 1:] if q.position > x0 + _TOL]
        x1 = min([end] + later)
        if x1 - x0 <= _TOL:
            continue
        x = np.linspace(x0, x1, SAMPLES)
        finish = getattr(part, "finish", None)
        roughness = default_roughness if finish is None else float(finish)
        sections.append(Section(part, section_kind(part), x0, x1, x, part_radius(part, x), roughness))
    return tuple(sections)
