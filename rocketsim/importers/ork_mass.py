"""Mass and CG of every OpenRocket component, with OpenRocket's override rules.

Masses come from the materials' densities and the geometry unless overridden (OpenRocket
stores no part masses), as OpenRocket computes
them (Niskanen 2009, techdoc §"Mass and moment of inertia calculations": each component's
volume times its density; the classes named are in ``rc/``):

* body tube ρ π (R² − r²) L (``BodyTube``); nose cone and transition: their shell with
  shoulders and caps (:func:`~rocketsim.importers.ork_shapes.section_volume`);
* fins, per fin: planform area (between the outline and the body surface) × thickness ×
  the cross-section's relative volume (square 1, rounded 0.99, airfoil 0.85, ``FinSet``)
  × ρ, plus the tab's area × thickness × ρ and the fillets' ρ_f × cross-section × root
  length; CG at the area centroid;
* ring components and launch lugs ρ π (R² − r²) L per instance (inner-tube clusters count
  every tube); rail buttons: base, post and flange cylinders (and the screw's 2/3 cylinder)
  per button (``RailButton``); tube fins ρ π (R² − r²) L × n;
* mass component ``mass``; shock cord length × line density; parachute π d²/4 × surface
  density + lines × line length × line density (``Parachute``); streamer l × w × surface
  density; mass objects' CG at half their packed length (``MassObject``).

Overrides (``masscalc/MassCalculation.calculateStructure``): ``overridemass`` replaces the
component's own mass (an assembly has none: its override sits at its children's CG and
adds to them); with the "subcomponents" flag the descendants' masses become 0, so the
value is the subtree's. ``overridecg`` (m from the component's own front) moves the own
mass, and with its flag the descendants' too. Motors are never included. Children of an
instanced component (pods, booster sets, motor-mount clusters) count once per instance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rocketsim.importers.ork_placement import BODY_KINDS, Layout, fin_outline, tube_fin_radius
from rocketsim.importers.ork_shapes import section_volume
from rocketsim.importers.ork_tree import ASSEMBLIES, FIN_KINDS, MAX_DENSITY, Component, Skip, Values

#: Relative fin volume by cross-section (OpenRocket ``FinSet.CrossSection``).
CROSS_SECTION_VOLUME = {"square": 1.0, "rounded": 0.99, "airfoil": 0.85, "triangular": 1.0}
#: Densities assumed when a file names no material (OpenRocket's defaults: cardboard,
#: ripstop nylon, elastic cord), kg/m³, kg/m², kg/m.
DEFAULT_DENSITY = {"bulk": 680.0, "surface": 0.067, "line": 0.0018}
_MATERIAL_TAG = {"parachute": ("material", "surface"), "streamer": ("material", "surface"), "shockcord": ("material", "line")}


@dataclass(frozen=True)
class MassItem:
    """Mass (kg, all instances) at CG ``x`` (m from the nose tip), ``radial`` m off the axis.
    ``natural``: the CG is the component's own geometric one (not moved by an override)."""

    comp: Component | None
    mass: float
    x: float
    radial: float = 0.0
    natural: bool = True
    note: str = ""


def density(v: Values, c: Component, tag: str = "material", expected: str = "bulk") -> float:
    """A material's density in its type's unit; a missing material takes the default."""
    elem = c.elem.find(tag)
    where = f"{c.where}/{tag}"
    if elem is None:
        v.warn(f"{c.where} {c.name!r}: no <{tag}>; assumed {DEFAULT_DENSITY[expected]:g} ({expected}, OpenRocket's default)")
        return DEFAULT_DENSITY[expected]
    kind = (elem.get("type") or expected).strip().lower()
    if kind != expected:
        raise v.fail(where, f"a {c.kind} needs a {expected} material, got type {kind[:20]!r}")
    text = elem.get("density")
    if text is None:
        raise v.fail(where + "/@density", "missing")
    value = v.checked(v.parse(text, where + "/@density"), where + "/@density", kind="ratio")
    if value > MAX_DENSITY[expected]:
        raise v.fail(where + "/@density", f"absurd {expected} density {value:g}")
    return value


def _ring(outer: float, inner: float, length: float) -> float:
    return math.pi * max(outer * outer - inner * inner, 0.0) * length


def polygon_area_centroid(points: np.ndarray) -> tuple[float, float]:
    """Area (m², ≥ 0) and x-centroid of a closed polygon (shoelace)."""
    x, y = points[:, 0], points[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cross = x * y1 - x1 * y
    a2 = float(np.sum(cross))
    if abs(a2) < 1e-18:
        return 0.0, float(np.mean(x))
    return abs(a2) / 2.0, float(np.sum((x + x1) * cross) / (3.0 * a2))


def fin_planform(v: Values, layout: Layout, c: Component) -> tuple[float, float]:
    """One fin's area (m²) between its outline and the body surface, and its centroid
    (m behind the root's leading edge). On a body tube this is the outline's own area."""
    outline = np.array(fin_outline(v, layout, c), dtype=float)
    front, length = layout.front_of(c), layout.length_of(c)
    r0 = layout.radius_at(c.parent, front)
    xs = np.linspace(0.0, length, 101)
    body = np.array([layout.radius_at(c.parent, front + x) for x in xs]) - r0
    closed = np.vstack([outline, np.column_stack([xs[::-1], body[::-1]])])
    return polygon_area_centroid(closed)


def _fin_tab(v: Values, layout: Layout, c: Component, length: float) -> tuple[float, float]:
    """One fin tab's area (m²) and centroid (m behind the root's leading edge)."""
    height, tab_len = v.number(c, "tabheight", 0.0), v.number(c, "tablength", 0.0)
    if height * tab_len < 1e-8:
        return 0.0, 0.0
    offset, method = 0.0, "middle"
    for elem in c.elem.findall("tabposition"):
        rel = (elem.get("relativeto") or "").lower()
        rel = {"front": "top", "center": "middle", "end": "bottom"}.get(rel, rel)
        if rel in ("top", "middle", "bottom"):
            method = rel
            offset = v.checked(v.parse((elem.text or "0").strip() or "0", f"{c.where}/tabposition"),
                               f"{c.where}/tabposition", minimum=None)
    start = {"top": offset, "middle": offset + (length - tab_len) / 2.0, "bottom": offset + length - tab_len}[method]
    front = layout.front_of(c)
    xs = np.linspace(start, start + tab_len, 41)
    r = np.array([layout.radius_at(c.parent, front + x) for x in xs])
    depth = r - (min(r[0], r[-1]) - height)
    area = float(np.trapezoid(depth, xs))
    return area, float(np.trapezoid(depth * xs, xs)) / area if area > 0.0 else start + tab_len / 2.0


def _fillet(v: Values, layout: Layout, c: Component, length: float) -> tuple[float, float]:
    """Mass (kg, one fin: both sides) and centroid of the fin's fillets (``FinSet``: a
    concave circular fillet of radius r_f tangent to fin and body, area per side
    tan β r_f²/2 − β r_f²/2 − α R²/2 with α = asin(r_f/(r_f + R)), β = acos(...))."""
    rf = v.number(c, "filletradius", 0.0)
    if rf <= 0.0 or c.parent is None or c.parent.kind not in BODY_KINDS:
        return 0.0, length / 2.0
    rho = density(v, c, "filletmaterial")
    radius = layout.radius_at(c.parent, layout.front_of(c) + length / 2.0)
    hyp = rf + radius
    inner, outer = math.asin(rf / hyp), math.acos(rf / hyp)
    area = 2.0 * (math.tan(outer) * rf * rf / 2.0 - outer * rf * rf / 2.0 - inner * radius * radius / 2.0)
    return max(area, 0.0) * length * rho, length / 2.0


def _fins(v: Values, layout: Layout, c: Component) -> tuple[float, float]:
    count = v.integer(c, "fincount", v.integer(c, "instancecount", 3, hi=64), hi=64)
    length = layout.length_of(c)
    rho = density(v, c)
    area, cx = fin_planform(v, layout, c)
    section = v.word(c, "crosssection", "square", tuple(CROSS_SECTION_VOLUME))
    thickness = v.number(c, "thickness", 0.003)
    fin = area * thickness * CROSS_SECTION_VOLUME[section] * rho
    tab_area, tab_x = _fin_tab(v, layout, c, length)
    tab = tab_area * thickness * rho
    fillet, fillet_x = _fillet(v, layout, c, length)
    each = fin + tab + fillet
    cg = (fin * cx + tab * tab_x + fillet * fillet_x) / each if each > 0.0 else cx
    return each * count, cg


def _line_instances(v: Values, c: Component) -> tuple[int, float]:
    count = v.integer(c, "instancecount", 1)
    return count, v.number(c, "instanceseparation", 0.0, minimum=None) if count > 1 else 0.0


def _rail_button(v: Values, c: Component) -> tuple[float, float]:
    od, idia = v.number(c, "outerdiameter", 0.0097), v.number(c, "innerdiameter", 0.008)
    total, flange = v.number(c, "height", 0.0097), v.number(c, "flangeheight", 0.002)
    base, screw = v.number(c, "baseheight", 0.002), v.number(c, "screwheight", 0.0)
    post = max(total - flange - base, 0.0)
    r_o, r_i = od / 2.0, min(idia, od) / 2.0
    volume = math.pi * (r_o * r_o * (flange + base) + r_i * r_i * post + 2.0 / 3.0 * r_o * r_o * screw)
    count, sep = _line_instances(v, c)
    return volume * density(v, c) * count, sep * (count - 1) / 2.0


def own_mass(v: Values, layout: Layout, c: Component) -> tuple[float, float]:
    """The component's own mass (kg, all instances) and CG (m behind its front)."""
    k = c.kind
    length = layout.length_of(c)
    if k in ASSEMBLIES:
        return 0.0, length / 2.0
    if k in BODY_KINDS:
        body = layout.body[id(c)]
        if k == "bodytube":
            r = body.profile.fore
            inner = 0.0 if body.filled else max(r - body.thickness, 0.0)
            return _ring(r, inner, length) * density(v, c), length / 2.0
        fore, aft = (body.aft_shoulder, body.fore_shoulder) if body.flipped else (body.fore_shoulder, body.aft_shoulder)
        volume, cg = section_volume(body.profile, body.thickness, body.filled, fore, aft)
        return volume * density(v, c), cg
    if k in FIN_KINDS:
        return _fins(v, layout, c)
    if k in ("innertube", "tubecoupler", "engineblock", "centeringring", "bulkhead"):
        outer, inner = layout.rings[id(c)]
        count, sep = _line_instances(v, c) if k in ("centeringring", "bulkhead") else (1, 0.0)
        if k == "innertube":
            count = cluster_count(v, c)
        return _ring(outer, inner, length) * density(v, c) * count, length / 2.0 + sep * (count - 1) / 2.0 * (k != "innertube")
    if k == "launchlug":
        r = v.number(c, "radius", positive=True)
        count, sep = _line_instances(v, c)
        return _ring(r, max(r - v.number(c, "thickness", 0.0), 0.0), length) * density(v, c) * count, length / 2.0 + sep * (count - 1) / 2.0
    if k == "railbutton":
        return _rail_button(v, c)
    if k == "tubefinset":
        r = tube_fin_radius(v, layout, c)
        parent_t = layout.body[id(c.parent)].thickness if c.parent is not None and id(c.parent) in layout.body else 0.0
        t = v.number(c, "thickness", parent_t)
        count = v.integer(c, "fincount", v.integer(c, "instancecount", 6, hi=64), hi=64)
        return _ring(r, max(r - t, 0.0), length) * density(v, c) * count, length / 2.0
    return _mass_object(v, c), length / 2.0


def _mass_object(v: Values, c: Component) -> float:
    if c.kind == "masscomponent":
        return v.number(c, "mass", 0.0, kind="mass")
    if c.kind == "shockcord":
        return v.number(c, "cordlength", 0.0) * density(v, c, "material", "line")
    if c.kind == "streamer":
        return v.number(c, "striplength", 0.0) * v.number(c, "stripwidth", 0.0) * density(v, c, "material", "surface")
    # parachute: canopy + shroud lines (an "auto" line length is 1.5 canopy diameters)
    d = v.number(c, "diameter", 0.3)
    canopy = math.pi * (d / 2.0) ** 2 * density(v, c, "material", "surface")
    lines = v.integer(c, "linecount", 6, lo=0)
    auto, stored = v.auto(c, "linelength")
    line_length = 1.5 * d if auto or stored is None else stored
    return canopy + (lines * line_length * density(v, c, "linematerial", "line") if lines else 0.0)


def cluster_count(v: Values, c: Component) -> int:
    """Tubes in an inner tube's cluster (``rc/ClusterConfiguration``)."""
    from rocketsim.importers.ork_motors import cluster_points

    return len(cluster_points(v, c))


def _override(v: Values, c: Component, what: str) -> tuple[float | None, bool]:
    """(override value or None, the subcomponents flag) for ``what`` = mass or cg."""
    value = c.child_text(f"override{what}")
    if value is None or value == "":
        return None, False
    number = v.number(c, f"override{what}", kind="mass" if what == "mass" else "length", minimum=0.0 if what == "mass" else None)
    flag_tag = f"overridesubcomponents{what}"
    legacy = c.elem.find("overridesubcomponents") is not None
    return number, v.flag(c, flag_tag if c.elem.find(flag_tag) is not None or not legacy else "overridesubcomponents")


def instance_count(v: Values, c: Component) -> int:
    """How many copies of ``c``'s children there are (pods, booster sets, clusters)."""
    if c.kind in ("podset", "parallelstage"):
        return v.integer(c, "instancecount", 1)
    if c.kind == "innertube":
        return cluster_count(v, c)
    return 1


def mass_items(v: Values, layout: Layout, c: Component) -> list[MassItem]:
    """Every mass in ``c``'s subtree after overrides (``c`` itself included)."""
    if id(c) not in layout.front:
        return []
    front = layout.front_of(c)
    radial = layout.radial.get(id(c), 0.0)
    children: list[MassItem] = []
    copies = instance_count(v, c)
    for child in c.children:
        try:
            for item in mass_items(v, layout, child):
                children.append(replace(item, mass=item.mass * copies) if copies > 1 else item)
        except Skip:
            continue
    mass, cg = own_mass(v, layout, c)
    own = MassItem(c, mass, front + cg, radial)
    ov_mass, sub_mass = _override(v, c, "mass")
    ov_cg, sub_cg = _override(v, c, "cg")
    if ov_mass is not None:
        if c.kind in ASSEMBLIES:
            total = sum(i.mass for i in children)
            at = sum(i.mass * i.x for i in children) / total if total > 0.0 else front + layout.length_of(c) / 2.0
            own = MassItem(c, ov_mass, at, radial, False, f"override of {c.label}")
        else:
            own = replace(own, mass=ov_mass, note="overridden mass")
        if sub_mass:
            children = [replace(i, mass=0.0, note=f"included in the override of {c.label}") for i in children]
    if ov_cg is not None:
        own = replace(own, x=front + ov_cg, natural=False, note=(own.note + "; " if own.note else "") + "overridden CG")
        if sub_cg:
            children = [replace(i, x=front + ov_cg, natural=False, note=f"CG moved by the override of {c.label}")
                        for i in children]
    return [own, *children]
