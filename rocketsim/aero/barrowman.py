"""Barrowman normal-force slope and centre of pressure (manual §6; its INTAB3, manual §1.1.4).

Method: Barrowman & Barrowman, "The theoretical prediction of the center of pressure",
NARAM-8 report (1966), and J. Barrowman's thesis (1967). Subsonic, small α, the body tube
carries no normal force. Fin sets of other planforms (elliptical, freeform) enter through
their equivalent trapezoid (``FinSet`` docstring); tube fins, lugs and buttons carry no
normal force here (the build-up aerodynamics, ``rocketsim.aero.buildup``, models them). All coefficients are per radian and referred to the reference area
π d_ref²/4, with d_ref the largest body diameter (:func:`rocketsim.body.geometry.max_diameter`).
Positions ``xcp`` are in m aft of the nose tip of the complete rocket.

Nose centre of pressure from slender-body theory, X_N = L − V/A_base (V the nose volume,
A_base its base area; Barrowman 1967, nose section): it gives Barrowman's table values
(cone 2L/3, tangent ogive in the slender limit 7L/15 ≈ 0.466L, paraboloid L/2) and, for the
other shapes, ellipsoid L/3, Von Kármán (Haack C = 0) L/2, LV-Haack (C = 1/3) 7L/16 =
0.4375L, power series r ∝ ξⁿ: 2n/(2n + 1)·L. (A power nose's CP is 2n/(2n+1)·L, not
n/(n+1)·L: the latter gives L/2, not 2L/3, for the cone.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocketsim.body import geometry
import numpy as np

from rocketsim.values.parts import FinSet, Nose, Part, Transition

#: Nose CP as a fraction of nose length, X_N = L − V/A_base (see module docstring).
NOSE_CP_FRACTION: dict[str, float] = {
    "conical": 2.0 / 3.0,
    "ogive": 0.466,  # Barrowman & Barrowman 1966; tangent ogive, slender limit 7/15
    "parabolic": 0.5,
    "elliptical": 1.0 / 3.0,
    "von_karman": 0.5,
    "haack": 7.0 / 16.0,
}


@dataclass(frozen=True)
class BarrowmanComponent:
    """One component's normal-force slope ``cna`` (1/rad) and CP ``xcp`` (m from nose tip)."""

    kind: str  # "nose", "transition" or "finset"
    name: str
    cna: float
    xcp: float


@dataclass(frozen=True)
class BarrowmanResult:
    """Total CNa (1/rad, reference area π d_ref²/4), CP in m from the nose tip, and parts."""

    cna: float
    xcp: float
    components: tuple[BarrowmanComponent, ...]


def nose_cp_fraction(shape: str, exponent: float | None = None) -> float:
    """X_cp/L of a nose (slender-body theory, X_N = L − V/A_base)."""
    if shape == "power":
        n = 0.5 if exponent is None else float(exponent)
        return 2.0 * n / (2.0 * n + 1.0)
    return NOSE_CP_FRACTION[shape]


def nose_cna(nose_diameter: float, reference_diameter: float) -> float:
    """Nose CNa = 2 on its own base area, rescaled to the reference area: 2 (d_n/d_ref)²."""
    return 2.0 * (nose_diameter / reference_diameter) ** 2


def transition_cna_xcp(upstream_d: float, downstream_d: float, length: float, reference_d: float) -> tuple[float, float]:
    """Conical transition CNa (1/rad) and CP (m aft of the transition's front).

    CNa = 2[(d_d/d_ref)² − (d_u/d_ref)²] (Barrowman 1966, conical shoulder/boattail);
    X = (L/3)[1 + (1 − d_u/d_d)/(1 − (d_u/d_d)²)]. A boattail (d_d < d_u) has CNa < 0.
    For a cylinder-like transition (d_u = d_d) CNa = 0 and X = L/2 is returned.
    """
    cna = 2.0 * ((downstream_d / reference_d) ** 2 - (upstream_d / reference_d) ** 2)
    if abs(downstream_d - upstream_d) < 1e-12 * max(upstream_d, downstream_d, 1e-300):
        return 0.0, length / 2.0
    # With r = d_u/d_d, (1 − r)/(1 − r²) = 1/(1 + r) = d_d/(d_d + d_u): the same formula
    # without the 0/0 at r = 1 or the division by d_d = 0 (a boattail closing to a point).
    xcp = length / 3.0 * (1.0 + downstream_d / (downstream_d + upstream_d))
    return cna, xcp


def shaped_transition_xcp(part: Transition) -> float:
    """CP in m aft of a transition's front for any profile: X = (L·A_d − V)/(A_d − A_u), the
    slender-body result (Barrowman 1967, body of revolution between two areas), V the
    transition's volume. For a cone it reduces to :func:`transition_cna_xcp`'s X."""
    xi = np.linspace(0.0, 1.0, 401)
    d = np.asarray(geometry.transition_diameter(part, xi), dtype=float)
    area = np.pi * d**2 / 4.0
    volume = float(np.sum(0.5 * (area[1:] + area[:-1]) * np.diff(xi))) * part.length
    a_u, a_d = area[0], area[-1]
    if abs(a_d - a_u) < 1e-15:
        return part.length / 2.0
    return (part.length * a_d - volume) / (a_d - a_u)


def fin_cna_xcp(
    count: int,
    root_chord: float,
    tip_chord: float,
    sweep: float,
    span: float,
    body_diameter: float,
    reference_diameter: float,
) -> tuple[float, float]:
    """Trapezoidal fin set CNa (1/rad) and CP (m aft of the root leading edge).

    Barrowman 1966 fin equations:

    * mid-chord line length l_m = √((m + c_t/2 − c_r/2)² + s²);
    * CNa_F = 4n (s/d_ref)² / (1 + √(1 + (2 l_m/(c_r + c_t))²));
    * fin-body interference K = 1 + R/(s + R), R = body radius at the fins;
    * X_F = m (c_r + 2c_t)/(3(c_r + c_t)) + (c_r + c_t − c_r c_t/(c_r + c_t))/6.

    Written for 3 or 4 fins; for more the linear n scaling over-predicts (fins shield
    one another), a known limit of the method.
    """
    cr, ct, m, s = root_chord, tip_chord, sweep, span
    l_m = math.hypot(m + ct / 2.0 - cr / 2.0, s)
    cna_fins = 4.0 * count * (s / reference_diameter) ** 2 / (1.0 + math.sqrt(1.0 + (2.0 * l_m / (cr + ct)) ** 2))
    radius = body_diameter / 2.0
    k_interference = 1.0 + radius / (s + radius)
    xcp = m * (cr + 2.0 * ct) / (3.0 * (cr + ct)) + (cr + ct - cr * ct / (cr + ct)) / 6.0
    return k_interference * cna_fins, xcp


def fin_body_diameter(parts: tuple[Part, ...] | list[Part], fin: FinSet) -> float:
    """Body diameter in m at a fin set's root, taken at the middle of the root chord."""
    return geometry.diameter_at(parts, fin.position + fin.root_chord / 2.0)


def barrowman(parts: tuple[Part, ...] | list[Part]) -> BarrowmanResult:
    """CNa and Xcp of a stage from its parts (nose, surface transitions, fin sets).

    Total CNa = Σ CNa_i; Xcp = Σ CNa_i X_i / Σ CNa_i (Barrowman 1966). Returns CNa 0 and
    Xcp at the body's middle when nothing carries normal force.
    """
    d_ref = geometry.max_diameter(parts)
    components: list[BarrowmanComponent] = []
    for part in parts:
        if isinstance(part, Nose):
            cna = nose_cna(part.diameter, d_ref)
            x = part.position + nose_cp_fraction(part.shape, part.exponent) * part.length
            components.append(BarrowmanComponent("nose", part.name, cna, x))
        elif isinstance(part, Transition) and part.surface:
            cna, dx = transition_cna_xcp(part.upstream_diameter, part.downstream_diameter, part.length, d_ref)
            if part.shape != "conical" and cna != 0.0:
                dx = shaped_transition_xcp(part)
            components.append(BarrowmanComponent("transition", part.name, cna, part.position + dx))
        elif isinstance(part, FinSet):
            cna, dx = fin_cna_xcp(
                part.count, part.root_chord, part.tip_chord, part.sweep, part.span, fin_body_diameter(parts, part), d_ref
            )
            components.append(BarrowmanComponent("finset", part.name, cna, part.position + dx))
    total = sum(c.cna for c in components)
    if total == 0.0:
        middle = geometry.body_front(parts) + geometry.body_length(parts) / 2.0
        return BarrowmanResult(0.0, middle, tuple(components))
    xcp = sum(c.cna * c.xcp for c in components) / total
    return BarrowmanResult(total, xcp, tuple(components))
