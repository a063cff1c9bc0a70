"""OpenRocket components → rocketsim parts (docs/mission.md), with their masses placed.

One builder per component kind (a literal registry). Positions are the resolved fronts
(m from the nose tip, ``ork_placement``); radii become diameters. Each part carries the
mass OpenRocket computes for its component (``ork_mass``) when rocketsim's own rule puts
that mass's centre where OpenRocket does (tubes, rings, lugs and tube fins at half their
length, fins at their planform centroid, parachutes and point masses where they are
placed); otherwise — nose cones and transitions (shell, shoulders, caps), rail buttons in
a row, overridden CGs — the part is written massless and a point mass carries the mass at
OpenRocket's CG, so the airframe mass and CG are OpenRocket's exactly.

Components rocketsim has no part for (pods, booster sets that stay attached, clusters of
inner tubes off the axis) are kept as point masses at their CG and distance from the axis,
and named in a warning.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from rocketsim.importers.ork_events import Trigger, deployment
from rocketsim.importers.ork_mass import MassItem, polygon_area_centroid
from rocketsim.importers.ork_motors import cluster_points, radial_groups
from rocketsim.importers.ork_placement import Layout, fin_outline, tube_fin_radius
from rocketsim.importers.ork_shapes import rocketsim_shape
from rocketsim.importers.ork_tree import Component, Values
from rocketsim.mission.writer import PartEntry

#: CG within this of rocketsim's rule for the part: the part keeps its own mass (m).
CG_TOLERANCE_M = 5e-4
#: OpenRocket's ``Parachute.DEFAULT_CD`` (an ``auto`` canopy Cd).
DEFAULT_CHUTE_CD = 0.8
#: OpenRocket finish names → rocketsim's (the five shared classes) or a roughness in m
#: (``rc/ExternalComponent.Finish``: rough unfinished 250 µm, optimum paint 5 µm,
#: polished 0.5 µm, mirror 0).
FINISHES: dict[str, str | float] = {
    "rough": "rough", "roughunfinished": 250e-6, "unfinished": "unfinished", "normal": "regular",
    "smooth": "smooth", "optimum": 5e-6, "polished": "polished", "finishpolished": 0.5e-6, "mirror": 0.0,
}
_PROFILES = {"square": "square", "rounded": "rounded", "airfoil": "airfoil", "triangular": "airfoil"}


@dataclass
class Context:
    values: Values
    layout: Layout
    configid: str | None
    stage_delays: dict[int, list[float | None]] = field(default_factory=dict)


def _origin(c: Component) -> str:
    return f"OpenRocket {c.label} ({c.where})"


def _entry(kind: str, keys: dict[str, object], c: Component, note: str = "") -> PartEntry:
    return PartEntry(kind, keys, _origin(c), note, c.where)


def finish_of(v: Values, c: Component) -> str | float | None:
    word = v.word(c, "finish", "normal")
    if word not in FINISHES:
        v.warn(f"{c.where} {c.name!r}: unknown finish {word!r}; read as regular paint (60 µm)")
        return "regular"
    return FINISHES[word]


def _nose(ctx: Context, c: Component) -> PartEntry:
    body = ctx.layout.body[id(c)]
    base = max(body.profile.fore, body.profile.aft)
    choice = rocketsim_shape(body.profile.shape, body.profile.parameter, nose=True)
    if choice.warning:
        ctx.values.warn(f"{c.where} {c.name!r}: {choice.warning}")
    front = ctx.layout.front_of(c)
    if body.flipped:
        ctx.values.warn(f"{c.where} {c.name!r}: a nose cone turned aft is imported as a transition to a point")
        return _entry("transition", {"shape": choice.shape, "exponent": choice.exponent, "upstream_diameter": 2.0 * base,
                                        "downstream_diameter": 0.0, "length": body.profile.length, "mass": 0.0,
                                        "position": front, "name": c.name}, c)
    keys = {"shape": choice.shape, "exponent": choice.exponent, "length": body.profile.length, "diameter": 2.0 * base,
            "mass": 0.0, "position": front, "name": c.name}
    return _entry("nose", keys, c)


def _tube(ctx: Context, c: Component) -> PartEntry:
    body = ctx.layout.body[id(c)]
    r = body.profile.fore
    front = ctx.layout.front_of(c)
    if body.filled or r - body.thickness <= 0.0:
        return _entry("cylinder", {"surface": True, "length": body.profile.length, "diameter": 2.0 * r, "mass": 0.0,
                                      "position": front, "name": c.name}, c, "filled body tube")
    return _entry("tube", {"surface": True, "length": body.profile.length, "inner_diameter": 2.0 * (r - body.thickness),
                              "outer_diameter": 2.0 * r, "mass": 0.0, "position": front, "name": c.name}, c)


def _transition(ctx: Context, c: Component) -> PartEntry:
    body = ctx.layout.body[id(c)]
    choice = rocketsim_shape(body.profile.shape, body.profile.parameter, nose=False)
    if choice.warning:
        ctx.values.warn(f"{c.where} {c.name!r}: {choice.warning}")
    if body.profile.fore <= 0.0 and body.profile.aft <= 0.0:
        raise ctx.values.fail(f"{c.where}/foreradius", "a transition needs a non-zero radius at one end")
    keys = {"shape": choice.shape, "exponent": choice.exponent, "upstream_diameter": 2.0 * body.profile.fore,
            "downstream_diameter": 2.0 * body.profile.aft, "length": body.profile.length, "mass": 0.0,
            "position": ctx.layout.front_of(c), "name": c.name}
    return _entry("transition", keys, c)


def _fins(ctx: Context, c: Component) -> PartEntry:
    v = ctx.values
    count = v.integer(c, "fincount", v.integer(c, "instancecount", 3, hi=64), hi=64)
    if count > 16:
        raise v.fail(f"{c.where}/fincount", f"rocketsim takes at most 16 fins in a set, got {count}")
    thickness = v.number(c, "thickness", 0.003, positive=True)
    cant = v.number(c, "cant", 0.0, kind="angle", minimum=None)
    if abs(cant) > 15.0:
        raise v.fail(f"{c.where}/cant", f"must be within ±15° (OpenRocket's limit), got {cant:g}")
    section = v.word(c, "crosssection", "square", tuple(_PROFILES))
    if section == "triangular":
        v.warn(f"{c.where} {c.name!r}: triangular leading-edge fins imported with the airfoil profile")
    keys: dict[str, object] = {"count": count}
    if c.kind == "trapezoidfinset":
        keys |= {"shape": "trapezoidal", "root_chord": ctx.layout.length_of(c), "tip_chord": v.number(c, "tipchord", 0.0),
                 "sweep": v.number(c, "sweeplength", 0.0, minimum=None), "span": v.number(c, "height", positive=True)}
    elif c.kind == "ellipticalfinset":
        keys |= {"shape": "elliptical", "root_chord": ctx.layout.length_of(c), "span": v.number(c, "height", positive=True)}
    else:
        keys |= {"shape": "freeform", "points": [list(p) for p in _root_on_axis(ctx, c)]}
    keys |= {"thickness": thickness, "profile": _PROFILES[section], "cant": cant or None, "mass": 0.0,
             "position": ctx.layout.front_of(c), "name": c.name}
    return _entry("finset", keys, c)


def _root_on_axis(ctx: Context, c: Component) -> list[tuple[float, float]]:
    """A freeform outline with heights from the local body surface, so that the root lies
    on y = 0 also where the fin sits on a nose cone or transition (docs/mission.md, ``points``)."""
    front = ctx.layout.front_of(c)
    r0 = ctx.layout.radius_at(c.parent, front)
    points = []
    for x, y in fin_outline(ctx.values, ctx.layout, c):
        drop = ctx.layout.radius_at(c.parent, front + x) - r0
        points.append((round(x, 12), round(max(y - drop, 0.0), 12)))
    points[0] = (0.0, 0.0)
    points[-1] = (points[-1][0], 0.0)
    return points


def _lug(ctx: Context, c: Component) -> PartEntry:
    v = ctx.values
    r = v.number(c, "radius", positive=True)
    t = v.number(c, "thickness", 0.0)
    count = v.integer(c, "instancecount", 1, hi=16)
    return _entry("launch_lug", {"length": ctx.layout.length_of(c), "outer_diameter": 2.0 * r,
                                    "inner_diameter": 2.0 * max(r - t, 0.0), "count": count, "mass": 0.0,
                                    "position": ctx.layout.front_of(c), "name": c.name}, c)


def _button(ctx: Context, c: Component) -> PartEntry:
    v = ctx.values
    d = v.number(c, "outerdiameter", 0.0097, positive=True)
    return _entry("rail_button", {"count": v.integer(c, "instancecount", 1, hi=16), "diameter": d,
                                     "height": v.number(c, "height", 0.0097, positive=True), "mass": 0.0,
                                     "position": ctx.layout.front_of(c) - d / 2.0, "name": c.name}, c)


def _tube_fins(ctx: Context, c: Component) -> PartEntry:
    v = ctx.values
    r = tube_fin_radius(v, ctx.layout, c)
    parent_t = ctx.layout.body[id(c.parent)].thickness if c.parent is not None and id(c.parent) in ctx.layout.body else 0.0
    t = v.number(c, "thickness", parent_t)
    count = v.integer(c, "fincount", v.integer(c, "instancecount", 6, hi=64), hi=64)
    if r <= 0.0:
        raise v.fail(f"{c.where}/radius", "the tube fins have no radius (is the set on a body section?)")
    return _entry("tube_fins", {"count": count, "length": ctx.layout.length_of(c), "outer_diameter": 2.0 * r,
                                   "inner_diameter": 2.0 * max(r - t, 0.0), "mass": 0.0,
                                   "position": ctx.layout.front_of(c), "name": c.name}, c)


def _ring(ctx: Context, c: Component) -> PartEntry | None:
    outer, inner = ctx.layout.rings[id(c)]
    length = ctx.layout.length_of(c)
    if outer <= 0.0 or length <= 0.0 or outer - inner <= 1e-9:
        ctx.values.warn(f"{c.where} {c.name!r}: a {c.kind} without wall or length (no volume, no mass); no part written")
        return None
    if c.kind == "innertube" and len(cluster_points(ctx.values, c)) > 1:
        return None  # off-axis tubes: point masses (a coaxial tube would enclose the cluster's motors)
    keys = {"surface": False, "length": length}
    if inner > 0.0:
        return _entry("tube", keys | {"inner_diameter": 2.0 * inner, "outer_diameter": 2.0 * outer, "mass": 0.0,
                                         "position": ctx.layout.front_of(c), "name": c.name}, c)
    return _entry("cylinder", keys | {"diameter": 2.0 * outer, "mass": 0.0, "position": ctx.layout.front_of(c),
                                         "name": c.name}, c)


def _deploy_keys(ctx: Context, c: Component, trig: Trigger) -> dict[str, object] | None:
    """rocketsim's ``deploy`` for an OpenRocket deployment; None: it never opens."""
    delay = trig.delay or None
    if trig.event == "apogee":
        return {"event": "apogee", "delay": delay}
    if trig.event == "altitude":
        if trig.altitude < 0.0:
            raise ctx.values.fail(f"{c.where}/deployaltitude", f"must be >= 0 m above the site, got {trig.altitude:g}")
        return {"event": "altitude", "altitude": trig.altitude, "delay": delay}
    if trig.event == "launch":
        return {"event": "time", "delay": trig.delay}
    if trig.event == "ejection":
        delays = ctx.stage_delays.get(id(c.stage()), [])
        if not any(d is not None for d in delays):
            return None
        return {"event": "ejection", "delay": delay}
    if trig.event == "lowerstageseparation":
        ctx.values.warn(f"{c.where} {c.name!r}: opens at the lower stage's separation in OpenRocket, which rocketsim "
                        "has no deploy event for; imported to open at apogee")
        return {"event": "apogee"}
    return None


def _recovery(ctx: Context, c: Component) -> PartEntry | None:
    v = ctx.values
    trig = deployment(v, c, ctx.configid)
    deploy = _deploy_keys(ctx, c, trig)
    if deploy is None:
        why = "is set never to open" if trig.event == "never" else "opens at an ejection charge no motor of its stage has (plugged or no motor)"
        v.warn(f"{c.where} {c.name!r}: {why} in this configuration; kept as mass only")
        return None
    position = ctx.layout.front_of(c) + ctx.layout.length_of(c) / 2.0  # its packed CG: where its mass is
    auto, cd = v.auto(c, "cd")
    if c.kind == "parachute":
        diameter = v.number(c, "diameter", 0.3, positive=True)
        cd = DEFAULT_CHUTE_CD if cd is None else cd
        if cd <= 0.0:
            raise v.fail(f"{c.where}/cd", f"must be > 0, got {cd:g}")
        role = "drogue" if deploy["event"] == "apogee" else "main"
        return _entry("parachute", {"role": role, "cd": cd, "area": math.pi * diameter**2 / 4.0, "mass": 0.0,
                                    "position": position, "deploy": deploy, "name": c.name}, c, f"{trig.event} in OpenRocket")
    keys = {"length": v.number(c, "striplength", positive=True), "width": v.number(c, "stripwidth", positive=True),
            "cd": None if auto or cd is None else cd, "mass": 0.0, "position": position, "deploy": deploy, "name": c.name}
    return _entry("streamer", keys, c, f"{trig.event} in OpenRocket")


#: Component kind → part builder (None from a builder: the component is mass only).
BUILDERS: dict[str, Callable[[Context, Component], PartEntry | None]] = {
    "nosecone": _nose, "bodytube": _tube, "transition": _transition,
    "trapezoidfinset": _fins, "ellipticalfinset": _fins, "freeformfinset": _fins,
    "launchlug": _lug, "railbutton": _button, "tubefinset": _tube_fins,
    "innertube": _ring, "tubecoupler": _ring, "centeringring": _ring, "bulkhead": _ring, "engineblock": _ring,
    "parachute": _recovery, "streamer": _recovery,
}


def rocketsim_cg(entry: PartEntry) -> float | None:
    """Where rocketsim puts a part's mass (m from the nose tip); None for parts whose CG
    rocketsim derives from a shape this importer does not reproduce (noses, transitions)."""
    k = entry.keys
    t = entry.type
    if t in ("tube", "cylinder", "tube_fins") or (t == "launch_lug"):
        return float(k["position"]) + float(k["length"]) / 2.0
    if t in ("parachute", "streamer", "point_mass"):
        return float(k["position"])
    if t == "rail_button":
        return float(k["position"]) + float(k["diameter"]) / 2.0
    if t == "finset":
        if k["shape"] == "freeform":
            outline = np.array(k["points"], dtype=float)
        elif k["shape"] == "elliptical":
            return float(k["position"]) + float(k["root_chord"]) / 2.0
        else:
            root, tip, sweep, span = (float(k[n]) for n in ("root_chord", "tip_chord", "sweep", "span"))
            outline = np.array([(0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0)])
        return float(k["position"]) + polygon_area_centroid(outline)[1]
    return None


def point_mass(item: MassItem, name: str, origin: str, note: str, ref: str = "") -> PartEntry:
    return PartEntry("point_mass", {"mass": item.mass, "position": item.x, "radial_position": item.radial or None,
                                    "name": name}, origin, note, ref)


def place(entry: PartEntry | None, items: list[MassItem], c: Component) -> list[PartEntry]:
    """The part with its mass, or massless plus point masses (see the module docstring)."""
    total = sum(i.mass for i in items)
    out: list[PartEntry] = []
    own_cg = rocketsim_cg(entry) if entry is not None else None
    if entry is not None:
        natural = all(i.natural and i.radial == items[0].radial for i in items)
        cg = sum(i.mass * i.x for i in items) / total if total > 0.0 else None
        if total == 0.0 or (natural and own_cg is not None and cg is not None and abs(cg - own_cg) <= CG_TOLERANCE_M):
            entry.keys["mass"] = total
            return [entry]
        out.append(entry)
    for item in items:
        if item.mass <= 0.0:
            continue
        why = item.note or ("OpenRocket's mass and CG" if entry is not None else
                            ("" if c.kind in ("masscomponent", "shockcord") else "kept as mass only"))
        out.append(point_mass(item, f"{c.name} (mass)" if entry is not None else c.name, _origin(c), why, c.where))
    return out


def radial_masses(v: Values, layout: Layout, c: Component, item: MassItem) -> list[MassItem]:
    """An off-axis inner-tube cluster's mass split by the tubes' distance from the axis."""
    offsets = tuple(cluster_points(v, c))
    groups = radial_groups(offsets)
    n = len(offsets)
    return [MassItem(c, item.mass * count / n, item.x, radius, item.natural, f"{count} tube(s) of the cluster")
            for count, radius in groups]
