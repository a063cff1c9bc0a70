"""Mass, centre of mass and moments of inertia of a stage's airframe (manual §5, §13).

Frame: ``x`` aft along the rocket axis from the nose tip (m). ``ixx`` is the pitch (= yaw)
moment of inertia about a transverse axis through the CG, ``izz`` the roll moment about the
rocket axis, both in kg·m². Products of inertia are zero (axisymmetric body, manual Table 6).

Part models (each a textbook result; the CG is the part's own centroid):

* tube: thick-walled cylinder, I_roll = m(R_i² + R_o²)/2, I_pitch = m(3(R_i² + R_o²) + L²)/12;
* cylinder: solid, I_roll = mR²/2, I_pitch = m(3R² + L²)/12;
* nose and transition: thin shell of uniform areal density over the actual profile
  (hollow HPR noses; a conical shell gives CG 2L/3, I_roll = mR²/2, I_pitch = m(R²/4 + L²/18));
  CRS treats the nose as a solid cone (CG 3L/4), which puts more mass aft;
* fin set: n thin flat plates (thickness neglected) integrated over the planform (exactly
  for a trapezoid, in spanwise strips for elliptical and freeform fins); the pitch moment
  uses the roll-average of the fins' radial spread, Σ cos²φ = n/2, exact for n ≥ 3 evenly
  spaced fins (CRS uses point masses at ½(body Ø + span));
* point mass, parachute and streamer: point on (or, for point masses, off) the axis; an
  off-axis point adds m r² in roll and m r²/2 in pitch (average of pitch and yaw);
* launch lugs, tube fins and rail buttons sit outside the body: lugs and tube fins are thick
  tubes whose axes lie R_body + R_o from the rocket's axis, buttons points at
  R_body + height/2; each adds its own inertia plus m r² in roll and m r²/2 in pitch
  (evenly spaced sets: exact for ≥ 3 of them, the roll-average otherwise).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from rocketsim.body import geometry
from rocketsim.values.parts import (
    Cylinder,
    FinSet,
    LaunchLug,
    Nose,
    Parachute,
    Part,
    PointMass,
    RailButton,
    Streamer,
    Transition,
    Tube,
    TubeFins,
)

if TYPE_CHECKING:  # the rocket layer reads the overrides, it does not depend on the mission package
    from rocketsim.values.mission import MassOverrides

#: 5-point Gauss–Legendre nodes and weights on [−1, 1] for the trapezoidal fin integrals: a
#: constant, computed once (numpy finds them from an eigenvalue problem, which costs more
#: than the rest of a fin set's inertia).
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(5)
_GAUSS_NODES.flags.writeable = _GAUSS_WEIGHTS.flags.writeable = False


@dataclass(frozen=True)
class MassProperties:
    """Mass (kg), CG (m from nose tip), pitch/yaw ``ixx`` and roll ``izz`` (kg·m², about the CG)."""

    mass: float
    cg: float
    ixx: float
    izz: float


@dataclass(frozen=True)
class PartInertia:
    """One part: mass (kg), own CG (m from nose tip), I_pitch and I_roll about its own CG (kg·m²)."""

    mass: float
    cg: float
    i_pitch: float
    i_roll: float


def axi_com(masses: np.ndarray | list[float], positions: np.ndarray | list[float]) -> float:
    """Centre of mass of point masses on a line (manual §5): Σ m_i x_i / Σ m_i, in m.

    ``positions`` share one reference point (usually the nose tip). Raises ValueError when
    the total mass is not positive.
    """
    m = np.asarray(masses, dtype=float)
    x = np.asarray(positions, dtype=float)
    total = float(np.sum(m))
    if total <= 0.0:
        raise ValueError("axi_com: total mass must be > 0")
    return float(np.dot(m, x) / total)


def roc_mom_inert(parts: list[PartInertia] | tuple[PartInertia, ...], cg: float | None = None) -> tuple[float, float, float]:
    """Moments of inertia (Ix, Iy, Iz) in kg·m² about ``cg`` (default: the parts' CG) (manual §13).

    Each part's own inertia is shifted with the parallel-axis theorem, I + m·(x_i − x_cg)²,
    for the transverse axes; the roll moments add directly (all parts centred on the axis).
    Ix = Iy (axisymmetry); Iz is the roll moment.
    """
    m = np.array([p.mass for p in parts], dtype=float)
    x = np.array([p.cg for p in parts], dtype=float)
    if cg is None:
        cg = axi_com(m, x)
    ix = float(sum(p.i_pitch for p in parts) + np.dot(m, (x - cg) ** 2))
    iz = float(sum(p.i_roll for p in parts))
    return ix, ix, iz


def cylinder_inertia(mass: float, radius: float, length: float) -> tuple[float, float]:
    """Solid cylinder about its centre: (I_pitch, I_roll) = (m(3R² + L²)/12, mR²/2)."""
    return mass * (3.0 * radius**2 + length**2) / 12.0, mass * radius**2 / 2.0


def tube_inertia(mass: float, inner_radius: float, outer_radius: float, length: float) -> tuple[float, float]:
    """Thick tube about its centre: (m(3(R_i² + R_o²) + L²)/12, m(R_i² + R_o²)/2)."""
    r2 = inner_radius**2 + outer_radius**2
    return mass * (3.0 * r2 + length**2) / 12.0, mass * r2 / 2.0


def shell_of_revolution(mass: float, x: np.ndarray, r: np.ndarray) -> PartInertia:
    """Thin shell of uniform areal density over the profile r(x) (x ascending, m).

    The surface is split into conical frusta; each frustum's mass is proportional to its
    slant area π(r₁ + r₂)·ℓ and is treated as a short band at its mid-point: own roll m r²,
    own pitch m (r²/2 + Δx²/12) (a ring about a diameter plus its axial spread), plus the
    parallel-axis term.
    """
    dx = x[1:] - x[:-1]  # np.diff's own subtraction, without its wrapper
    slant = np.hypot(dx, r[1:] - r[:-1])
    r_mid = 0.5 * (r[1:] + r[:-1])
    area = math.pi * 2.0 * r_mid * slant
    total_area = float(area.sum())
    x_mid = 0.5 * (x[1:] + x[:-1])
    if total_area <= 0.0:
        return PartInertia(mass, float(np.mean(x)), 0.0, 0.0)
    dm = mass * area / total_area
    cg = float(np.dot(dm, x_mid) / mass) if mass > 0 else float(np.dot(area, x_mid) / total_area)
    r2 = r_mid**2
    i_roll = float(np.dot(dm, r2))
    i_pitch = float(np.dot(dm, r2 / 2.0 + dx**2 / 12.0 + (x_mid - cg) ** 2))
    return PartInertia(mass, cg, i_pitch, i_roll)


@functools.cache
def _tip_clustered(samples: int) -> np.ndarray:
    """ξ = u² on ``samples`` + 1 even steps of u in [0, 1]: points cluster toward the tip,
    where blunt profiles change fastest. Read-only; the same for every nose, so built once."""
    xi = np.linspace(0.0, 1.0, samples + 1) ** 2
    xi.flags.writeable = False
    return xi


def _nose_inertia(nose: Nose, samples: int = 2000) -> PartInertia:
    xi = _tip_clustered(samples)
    r = geometry.nose_profile_radius(nose.shape, nose.length, nose.diameter / 2.0, xi, nose.exponent)
    return shell_of_revolution(nose.mass, nose.position + xi * nose.length, r)


@functools.cache
def _even_stations(n: int) -> np.ndarray:
    """``n`` even stations ξ in [0, 1], read-only (the same for every transition)."""
    xi = np.linspace(0.0, 1.0, n)
    xi.flags.writeable = False
    return xi


def _transition_inertia(part: Transition) -> PartInertia:
    # One frustum integrated exactly would need more points; 200 sub-frusta are plenty.
    xi = _even_stations(201)
    rs = np.asarray(geometry.transition_diameter(part, xi), dtype=float) / 2.0
    return shell_of_revolution(part.mass, part.position + xi * part.length, rs)


def _off_axis(mass: float, cg: float, own_pitch: float, own_roll: float, radius: float) -> PartInertia:
    """A part whose own axis lies ``radius`` m from the rocket's (see module docstring)."""
    r2 = radius * radius
    return PartInertia(mass, cg, own_pitch + mass * r2 / 2.0, own_roll + mass * r2)


def _body_radius_at(parts: tuple[Part, ...] | list[Part], position: float, length: float) -> float:
    return geometry.diameter_at(parts, position + length / 2.0) / 2.0


def _strip_fin_inertia(fin: FinSet, body_diameter: float) -> PartInertia:
    """Fin set of any planform: thin plates integrated in spanwise strips (midpoint rule)."""
    y, dy, le, chord = geometry.fin_strips(fin, 400)
    te = le + chord
    w = chord * dy
    area = float(np.sum(w))
    if area <= 0.0:
        return PartInertia(fin.mass, fin.position + fin.root_chord / 2.0, 0.0, 0.0)
    x_mean = fin.position + float(np.sum(dy * (te**2 - le**2) / 2.0)) / area
    x2_about = float(np.sum(dy * ((te - (x_mean - fin.position)) ** 3 - (le - (x_mean - fin.position)) ** 3) / 3.0)) / area
    radius = body_diameter / 2.0 + y
    r2_mean = float(np.sum(w * radius**2)) / area
    m = fin.mass
    return PartInertia(m, x_mean, m * (x2_about + r2_mean / 2.0), m * r2_mean)


def fin_set_inertia(fin: FinSet, body_diameter: float) -> PartInertia:
    """n thin trapezoidal plates on a body of ``body_diameter`` m (see module docstring).

    Per unit span height y (0 at the root, s at the tip) the chord is c(y) = c_r + (c_t − c_r)y/s
    and the leading edge sits at m·y/s. Gauss–Legendre in y (exact: the integrands are
    polynomials of degree ≤ 4), closed form along the chord.
    """
    if fin.shape != "trapezoidal":
        return _strip_fin_inertia(fin, body_diameter)
    y = 0.5 * fin.span * (_GAUSS_NODES + 1.0)
    w = 0.5 * fin.span * _GAUSS_WEIGHTS
    chord = fin.root_chord + (fin.tip_chord - fin.root_chord) * y / fin.span
    le = fin.position + fin.sweep * y / fin.span
    te = le + chord
    area = float(np.dot(w, chord))
    x_mean = float(np.dot(w, (te**2 - le**2) / 2.0)) / area
    x2_mean = float(np.dot(w, (te**3 - le**3) / 3.0)) / area
    radius = body_diameter / 2.0 + y
    r2_mean = float(np.dot(w, chord * radius**2)) / area
    m = fin.mass
    return PartInertia(m, x_mean, m * (x2_mean - x_mean**2 + r2_mean / 2.0), m * r2_mean)


def part_inertia(part: Part, parts: tuple[Part, ...] | list[Part]) -> PartInertia:
    """Mass, CG and own inertia of one part; ``parts`` gives the body diameter at fins."""
    if isinstance(part, Tube):
        ip, ir = tube_inertia(part.mass, part.inner_diameter / 2.0, part.outer_diameter / 2.0, part.length)
        return PartInertia(part.mass, part.position + part.length / 2.0, ip, ir)
    if isinstance(part, Cylinder):
        ip, ir = cylinder_inertia(part.mass, part.diameter / 2.0, part.length)
        return PartInertia(part.mass, part.position + part.length / 2.0, ip, ir)
    if isinstance(part, Nose):
        return _nose_inertia(part)
    if isinstance(part, Transition):
        return _transition_inertia(part)
    if isinstance(part, FinSet):
        return fin_set_inertia(part, geometry.diameter_at(parts, part.position + part.root_chord / 2.0))
    if isinstance(part, PointMass):
        r2 = part.radial_position**2
        return PartInertia(part.mass, part.position, part.mass * r2 / 2.0, part.mass * r2)
    if isinstance(part, (Parachute, Streamer)):
        return PartInertia(part.mass, part.position, 0.0, 0.0)
    if isinstance(part, (LaunchLug, TubeFins)):
        ip, ir = tube_inertia(part.mass, part.inner_diameter / 2.0, part.outer_diameter / 2.0, part.length)
        radius = _body_radius_at(parts, part.position, part.length) + part.outer_diameter / 2.0
        return _off_axis(part.mass, part.position + part.length / 2.0, ip, ir, radius)
    if isinstance(part, RailButton):
        radius = _body_radius_at(parts, part.position, part.diameter) + part.height / 2.0
        return _off_axis(part.mass, part.position + part.diameter / 2.0, 0.0, 0.0, radius)
    raise TypeError(f"no inertia model for part {type(part).__name__}")


def _massless_estimate(parts: tuple[Part, ...] | list[Part], mass: float, cg: float) -> MassProperties:
    # Parts without mass (everything comes from overrides): a thin-walled tube of the body's
    # length and largest diameter, centred on the CG, so that the inertia is never 0.
    length = max(geometry.body_length(parts), 1e-3)
    radius = geometry.max_diameter(parts) / 2.0
    return MassProperties(mass, cg, mass * (6.0 * radius**2 + length**2) / 12.0, mass * radius**2)


def airframe_mass_properties(parts: tuple[Part, ...] | list[Part], overrides: MassOverrides | None = None) -> MassProperties:
    """Airframe (motor excluded) mass, CG and inertia, honouring ``overrides``.

    Each override replaces the computed value. An overridden CG without an overridden
    ``ixx`` gets the parts' pitch inertia about that CG (parallel axis); an overridden mass
    without overridden inertias scales the parts' inertias by the mass ratio. A zero
    inertia (all mass on the axis at one point) is replaced by a thin-tube estimate. When the parts
    carry no mass at all, the inertia not given is that of a thin tube of the body's size
    with the overridden mass (see :func:`_massless_estimate`).
    """
    ov_mass, ov_cg, ov_ixx, ov_izz = (getattr(overrides, k, None) for k in ("mass", "cg", "ixx", "izz"))
    items = [part_inertia(p, parts) for p in parts]
    computed_mass = sum(i.mass for i in items)
    if computed_mass > 0.0:
        cg = axi_com([i.mass for i in items], [i.cg for i in items]) if ov_cg is None else ov_cg
        ixx, _, izz = roc_mom_inert(items, cg)
        props = MassProperties(computed_mass, cg, ixx, izz)
    else:
        front = geometry.body_front(parts)
        cg = ov_cg if ov_cg is not None else front + geometry.body_length(parts) / 2.0
        props = _massless_estimate(parts, ov_mass or 0.0, cg)
    mass = props.mass if ov_mass is None else ov_mass
    ixx, izz = props.ixx, props.izz
    if ov_mass is not None and computed_mass > 0.0:
        # An overridden mass with the parts' mass distribution: inertia scales with mass.
        ixx, izz = ixx * ov_mass / computed_mass, izz * ov_mass / computed_mass
    if (ixx <= 0.0 or izz <= 0.0) and mass > 0.0:
        # Everything on the axis at one point (a bare point-mass design): no real body has
        # zero inertia, and the flight kernel divides by it; use the thin-tube estimate.
        floor = _massless_estimate(parts, mass, props.cg)
        ixx, izz = (ixx if ixx > 0.0 else floor.ixx), (izz if izz > 0.0 else floor.izz)
    return MassProperties(
        mass=mass,
        cg=props.cg,
        ixx=ixx if ov_ixx is None else ov_ixx,
        izz=izz if ov_izz is None else ov_izz,
    )
