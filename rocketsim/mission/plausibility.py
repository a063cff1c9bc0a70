"""``suspect_input``: values that pass the schema and the physics checks but are almost
surely a unit or typing mistake. Warnings, not errors: the rocket still flies, and
``--strict`` exits 5 on them (a safety code, :data:`rocketsim.flight.safety.SAFETY_CODES`).

Each finding names the part and the key at fault (``rocket.parts[2].span: …``). The checks
and their thresholds, with why each bound is where it is:

* **Diameter mismatch** (:data:`DIAMETER_MISMATCH`, 5 %): a nose or a transition whose
  diameter at a joint differs from the body part it joins by more than 5 % of that part's
  diameter. Commercial nose cones and shoulders are made for one tube size: the usual
  slop is a few tenths of a millimetre (about 1 % on a 29 mm tube), while tube sizes one
  step apart differ by 10–40 % (a BT-60's 41.6 mm against a 46 mm tube: 10 %; 54 → 75 mm:
  39 %), so 5 % separates a fit from a part of the wrong size (or a diameter typed wrong).
  A step between two tubes is legitimate (the build-up models steps) and is not checked,
  nor is a diameter under :data:`POINT_DIAMETER_M` (1 mm): a point, such as the tip of a
  transition growing from nothing (OpenRocket's "base-drag hack"), scales by no unit.
* **Gap or overlap** (:data:`JOINT_SLACK_M`, 2 mm): consecutive body parts of one stage
  (sorted by position) must meet: the next part starts where the previous one ends. 2 mm
  is the slack for positions typed to the millimetre. A part lying wholly over the aft end
  of the one before (a boattail drawn over a tube's last centimetres, the toolbox's
  convention, :mod:`rocketsim.body.geometry`) is an overlay, not an overlap. Between
  stages on the axis the lower stage must start at or ahead of the upper one's aft end: it
  may reach over it (an interstage, a dart's boattail inside the booster), not leave a gap.
  Side boosters and pods are bodies of their own (their parts lie on their own axes): each
  is checked alone, never against the core.
* **Fin span** (:data:`MAX_SPAN_CALIBRES`, 5 body diameters at the fin root): real fins
  span 0.5–3 body diameters (the most among the designs the tests cover: 3.2, a Rocksim
  three-stager's booster fins); 5 is beyond any flying design and catches inches typed as
  metres (×39) and millimetres typed as centimetres (×10).
* **Rail length** (:data:`MAX_RAIL_M`, 30 m): amateur rails and towers are 1–12 m (the
  longest among the real flights the tests cover: 12 m); feet typed as metres gives ×3.3,
  inches ×39.
* **Impossible density**: a part's mass over its volume.

  - Upper bound :data:`MAX_DENSITY` (25 000 kg/m³), over the part's *enclosed* volume (a
    tube's or nose's whole outer volume, as if solid): the densest element (osmium,
    22 590 kg/m³, CRC Handbook of Chemistry and Physics) does not reach it, so no part
    can, even solid metal with its contents (an imported tube may carry the mass of what
    it holds; tungsten is 19 300, lead 11 340). Grams typed as kg gives ×1000.
  - Lower bound, where the material volume is known from the geometry (tube walls, launch
    lugs, tube fins: π/4(OD² − ID²)·L; fin sets: planform area × thickness, an upper bound
    on an airfoiled fin's volume; solid cylinders): :data:`MIN_DENSITY` (5 kg/m³), a third
    of the lightest structural foam (expanded polystyrene, about 15 kg/m³) and four times
    air. Kilograms typed where grams were meant (mass ×1/1000) falls far below it.
  - Noses and transitions are hollow shells of unstated wall: their lower bound is on the
    mass per unit of outer surface, :data:`MIN_SHELL_AREAL_DENSITY` (0.05 kg/m², below
    80 g/m² printer paper, the thinnest skin that could hold a nose's shape), with the
    surface of the cone (or frustum) through the part's ends: every nose and transition
    profile here is convex and contains that cone, so its own surface is larger (the
    surface of nested convex bodies grows outward) and the bound stays on the safe side.
  - Parts of mass 0 are skipped: importers put a part's mass on a point mass at its own CG.

* **Tube fins with inner diameter 0**: solid rods, which no tube fin is (a missing value in
  a design file).
* **CP ahead of the nose tip** (:func:`cp_warnings`, on the built configurations): no
  flying rocket's centre of pressure lies ahead of its own nose tip; it happens when the
  fins are missing or reduced to nothing and a boattail's negative normal force
  (Barrowman 1967: CNα = 2((d_aft/d_ref)² − (d_fore/d_ref)²) < 0) is left with the nose's.
"""

from __future__ import annotations

import math
from typing import Iterable

import numpy as np

from rocketsim.values.mission import Stage
from rocketsim.body import geometry
from rocketsim.values import parts as p
from rocketsim.warning import FlightWarning

CODE = "suspect_input"

#: Largest relative difference between a nose's or transition's diameter and the body part
#: it joins (fraction of the joined part's diameter).
DIAMETER_MISMATCH = 0.05
#: A diameter below this at a joint is a point (a tail cone's tip, OpenRocket's "base-drag
#: hack" transition growing from nothing), not a mistyped size, m.
POINT_DIAMETER_M = 1e-3
#: Largest gap (or overlap, within one stage) between consecutive body parts, m.
JOINT_SLACK_M = 2e-3
#: Largest fin span in body diameters at the fin root.
MAX_SPAN_CALIBRES = 5.0
#: Longest plausible launch rail, m.
MAX_RAIL_M = 30.0
#: Densest plausible part, kg/m³, over its enclosed volume (osmium is 22 590).
MAX_DENSITY = 25_000.0
#: Lightest plausible part, kg/m³, over its material volume (EPS foam is about 15).
MIN_DENSITY = 5.0
#: Lightest plausible nose or transition shell, kg per m² of outer surface.
MIN_SHELL_AREAL_DENSITY = 0.05
#: Slack on the CP check, m (a CP at the tip within a millimetre is rounding).
_CP_SLACK_M = 1e-3


def suspect_input_warnings(stages: list[Stage] | tuple[Stage, ...], rail_length: float,
                           prefix: list[str] | None = None) -> list[FlightWarning]:
    """Every ``suspect_input`` finding in the stages (top first, as loaded: side boosters
    and pods still stages of their own) and the launch rail (module docstring)."""
    prefix = prefix or (["rocket"] if len(stages) == 1 else [f"stages[{i}]" for i in range(len(stages))])
    out: list[FlightWarning] = []
    if rail_length > MAX_RAIL_M:
        out.append(_warn(f"launch.rail_length: rail {rail_length:g} m long, more than {MAX_RAIL_M:g} m "
                         "(feet typed as metres?)"))
    for where, stage in zip(prefix, stages):
        out += _joint_warnings([(where, i, q) for i, q in enumerate(stage.parts)])
        for i, q in enumerate(stage.parts):
            out += _part_warnings(q, f"{where}.parts[{i}]", stage.parts)
    # the stages on the axis stack into one body; side boosters and pods lie on their own axes
    axial = [(where, stage) for where, stage in zip(prefix, stages) if not stage.is_side_boosters]
    for upper, lower in zip(axial, axial[1:]):
        out += _stage_joint_warnings(upper, lower)
    return out


def _warn(message: str) -> FlightWarning:
    return FlightWarning(CODE, message)


# -- joints ----------------------------------------------------------------------------

def _fore_diameter(q: geometry.BodyPart) -> float:
    if isinstance(q, p.Nose):
        return 0.0
    if isinstance(q, p.Transition):
        return q.upstream_diameter
    return q.outer_diameter if isinstance(q, p.Tube) else q.diameter


def _aft_diameter(q: geometry.BodyPart) -> float:
    if isinstance(q, p.Transition):
        return q.downstream_diameter
    if isinstance(q, p.Tube):
        return q.outer_diameter
    return q.diameter


def _is_body(q: p.Part) -> bool:
    """A part whose outer surface is the body skin (as :func:`geometry.body_parts`)."""
    return isinstance(q, p.Nose) or (isinstance(q, (p.Tube, p.Cylinder, p.Transition)) and q.surface)


def _label(where: str, i: int, q: p.Part) -> str:
    return f"{where}.parts[{i}] ({q.name or q.type.replace('_', ' ')})"


def _joint_warnings(indexed: list[tuple[str, int, p.Part]]) -> list[FlightWarning]:
    """Gaps, overlaps and diameter mismatches between consecutive body parts of one stage
    (or one side booster). A part lying wholly over the aft end of the one before (a
    boattail drawn over a tube's last centimetres, the toolbox's convention, see
    :mod:`rocketsim.body.geometry`) is an overlay, not an overlap."""
    body = sorted(((w, i, q) for w, i, q in indexed if _is_body(q)), key=lambda t: t[2].position)
    out: list[FlightWarning] = []
    if not body:
        return out
    last = body[0]
    for b in body[1:]:
        (wa, ia, a), (wb, ib, q) = last, b
        reach, end = a.position + a.length, q.position + q.length
        gap = q.position - reach
        if gap > JOINT_SLACK_M or (gap < -JOINT_SLACK_M and end > reach + JOINT_SLACK_M):
            what = "gap" if gap > 0 else "overlap"
            out.append(_warn(f"{wb}.parts[{ib}].position: {abs(gap):.3f} m {what} between {_label(wa, ia, a)}, which "
                             f"ends at {reach:.3f} m, and {_label(wb, ib, q)}, which starts at {q.position:.3f} m "
                             "(consecutive body parts should meet)"))
        else:
            out += _mismatch(last, b, _aft_diameter(a) if gap >= -JOINT_SLACK_M else geometry.diameter_at([a], q.position))
        if end >= reach - JOINT_SLACK_M:
            last = b  # the part that now ends the body (an overlay ending with it included)
    return out


def _mismatch(fore: tuple[str, int, p.Part], aft: tuple[str, int, p.Part], d_fore: float) -> list[FlightWarning]:
    """A nose or transition whose diameter at the joint differs from the part it joins by
    more than :data:`DIAMETER_MISMATCH`. ``d_fore`` is the fore part's diameter at the joint.
    A diameter under :data:`POINT_DIAMETER_M` is no unit mistake but a point: skipped."""
    a, q = fore[2], aft[2]
    d_aft = _fore_diameter(q)
    if isinstance(q, (p.Nose, p.Transition)):
        shaped, key, d_shaped, d_body, joined = aft, "upstream_diameter", d_aft, d_fore, fore
    elif isinstance(a, (p.Nose, p.Transition)):
        key = "diameter" if isinstance(a, p.Nose) else "downstream_diameter"
        shaped, d_shaped, d_body, joined = fore, d_fore, d_aft, aft
    else:
        return []  # a step between two tubes is a legitimate design
    if min(d_shaped, d_body) < POINT_DIAMETER_M or abs(d_shaped - d_body) <= DIAMETER_MISMATCH * d_body:
        return []
    sw, si, sq = shaped
    return [_warn(f"{sw}.parts[{si}].{key}: the {sq.type}'s {d_shaped * 1e3:.1f} mm differs by "
                  f"{abs(d_shaped / d_body - 1.0):.0%} from the {d_body * 1e3:.1f} mm of {_label(*joined)}, "
                  f"which it joins (more than {DIAMETER_MISMATCH:.0%})")]


def _stage_joint_warnings(upper: tuple[str, Stage], lower: tuple[str, Stage]) -> list[FlightWarning]:
    """The joint between two stages on the axis: the lower stage's body must start at or
    ahead of the upper stage's aft end (it may reach over it: an interstage), and its first
    part must fit the upper body's diameter there."""
    (wu, su), (wl, sl) = upper, lower
    ub = [(wu, i, q) for i, q in enumerate(su.parts) if _is_body(q)]
    lb = sorted(((wl, i, q) for i, q in enumerate(sl.parts) if _is_body(q)), key=lambda t: t[2].position)
    if not ub or not lb:
        return []
    first = lb[0]
    end = max(q.position + q.length for _, _, q in ub)
    gap = first[2].position - end
    if gap > JOINT_SLACK_M:
        return [_warn(f"{wl}.parts[{first[1]}].position: {gap:.3f} m gap between the stage above, which ends at "
                      f"{end:.3f} m, and {_label(*first)}, which starts at {first[2].position:.3f} m "
                      "(consecutive body parts should meet)")]
    x = first[2].position
    covering = [t for t in ub if t[2].position - JOINT_SLACK_M <= x <= t[2].position + t[2].length + JOINT_SLACK_M]
    if not covering:
        return []
    fore = max(covering, key=lambda t: t[2].position)
    return _mismatch(fore, first, geometry.diameter_at([fore[2]], min(x, fore[2].position + fore[2].length)))


# -- single parts ----------------------------------------------------------------------

def _part_warnings(q: p.Part, path: str, parts: tuple[p.Part, ...]) -> list[FlightWarning]:
    out: list[FlightWarning] = []
    if isinstance(q, p.FinSet):
        d = geometry.diameter_at(parts, q.position + q.root_chord / 2.0) or geometry.max_diameter(parts)
        if d > 0.0 and q.span > MAX_SPAN_CALIBRES * d:
            out.append(_warn(f"{path}.span: fins span {q.span:.3f} m = {q.span / d:.1f} body diameters ({d * 1e3:.1f} mm "
                             f"at the root), more than {MAX_SPAN_CALIBRES:g} (inches typed as metres?)"))
    if isinstance(q, p.TubeFins) and q.inner_diameter == 0.0:
        out.append(_warn(f"{path}.inner_diameter: 0, so the tube fins are solid rods; give the tubes' inner diameter"))
    out += _density_warnings(q, path)
    return out


def _nose_volume_area(q: p.Nose) -> tuple[float, float]:
    """Enclosed volume (m³) and the outer surface of the cone of the same length and base
    (m², no larger than the profile's own)."""
    xi = np.linspace(0.0, 1.0, 401)
    r = geometry.nose_profile_radius(q.shape, q.length, q.diameter / 2.0, xi, q.exponent)
    volume = float(np.trapezoid(math.pi * r * r, xi * q.length))
    radius = q.diameter / 2.0
    return volume, math.pi * radius * math.hypot(radius, q.length)


def _transition_volume_area(q: p.Transition) -> tuple[float, float]:
    """Enclosed volume (m³) and the frustum's outer surface (m²) of a transition."""
    xi = np.linspace(0.0, 1.0, 401)
    r = np.asarray(geometry.transition_diameter(q, xi), dtype=float) / 2.0
    volume = float(np.trapezoid(math.pi * r * r, xi * q.length))
    r1, r2 = q.upstream_diameter / 2.0, q.downstream_diameter / 2.0
    return volume, math.pi * (r1 + r2) * math.hypot(r1 - r2, q.length)


def _volumes(q: p.Part) -> tuple[float, float | None, float | None]:
    """(enclosed volume m³, material volume m³ or None, outer shell area m² or None)."""
    if isinstance(q, p.Nose):
        enclosed, area = _nose_volume_area(q)
        return enclosed, None, area
    if isinstance(q, p.Transition):
        enclosed, area = _transition_volume_area(q)
        return enclosed, None, area
    if isinstance(q, (p.Tube, p.LaunchLug, p.TubeFins)):
        n = getattr(q, "count", 1)
        outer = n * math.pi / 4.0 * q.outer_diameter**2 * q.length
        return outer, outer - n * math.pi / 4.0 * q.inner_diameter**2 * q.length, None
    if isinstance(q, p.Cylinder):
        solid = math.pi / 4.0 * q.diameter**2 * q.length
        return solid, solid, None
    if isinstance(q, p.FinSet):
        area, _, _ = geometry.polygon_area_centroid(geometry.fin_outline(q))
        solid = q.count * area * q.thickness
        return solid, solid, None
    return 0.0, None, None


def _density_warnings(q: p.Part, path: str) -> list[FlightWarning]:
    if q.mass <= 0.0:
        return []
    enclosed, material, area = _volumes(q)
    what = f"the {q.type.replace('_', ' ')}'s"
    if enclosed > 0.0 and q.mass / enclosed > MAX_DENSITY:
        return [_warn(f"{path}.mass: {q.mass:g} kg in {what} {enclosed:.3g} m³ is {q.mass / enclosed:,.0f} kg/m³, denser "
                      f"than any material (osmium: 22,590 kg/m³); a mass in grams typed as kg?")]
    if material is not None and material > 0.0 and q.mass / material < MIN_DENSITY:
        return [_warn(f"{path}.mass: {q.mass:g} kg in {what} {material:.3g} m³ of material is {q.mass / material:.3g} "
                      f"kg/m³, lighter than any foam (below {MIN_DENSITY:g} kg/m³); a mass in kg typed as grams?")]
    if area is not None and area > 0.0 and q.mass / area < MIN_SHELL_AREAL_DENSITY:
        return [_warn(f"{path}.mass: {q.mass:g} kg over {what} {area:.3g} m² of surface is {q.mass / area * 1e3:.3g} g/m², "
                      f"lighter than paper (below {MIN_SHELL_AREAL_DENSITY * 1e3:g} g/m²); a mass in kg typed as grams?")]
    return []


# -- aerodynamics ----------------------------------------------------------------------

def cp_warnings(configurations: Iterable) -> list[FlightWarning]:
    """A configuration whose centre of pressure at Mach 0 lies ahead of its own nose tip
    (the front of its body), one warning each; ``configurations`` are
    :class:`~rocketsim.rocket.configuration.Configuration` objects."""
    out: list[FlightWarning] = []
    for config in configurations:
        body = geometry.body_parts(config.parts)
        if not body:
            continue
        front = geometry.body_front(config.parts)
        xcp = config.cp_at(0.0)
        if xcp < front - _CP_SLACK_M:
            out.append(_warn(f"{config.name}: the centre of pressure (Mach 0, CNα {config.cna:.2f}/rad) lies "
                             f"{front - xcp:.3f} m ahead of the nose tip: a part's geometry is almost surely wrong "
                             "(fins missing or without area, a diameter or a span typed wrong)"))
    return out
