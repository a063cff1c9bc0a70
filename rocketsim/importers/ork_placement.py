"""Where every OpenRocket component is, and its size: the design's geometry.

Axial placement: each component stores an
offset relative to its parent; its front is resolved to rocketsim's frame (m from the nose
tip of the top stage, aft positive) by summing down the parent chain, with x the
component's front relative to its parent's front, L its length and Lp the parent's:
``after`` x = previous stacked sibling's front + length (first: 0; the default for nose
cones, body tubes, transitions and stages, never written), ``top`` x = offset, ``middle``
x = offset + (Lp − L)/2, ``bottom`` x = offset + Lp − L, ``absolute`` x = offset − the
parent's absolute front. An assembly's length (stage, pod, booster set) is the sum of
its stacked children's lengths.

Radii: ``auto`` radii carry their last value from 1.8 on (``auto 0.0125``); a plain
``auto`` (older files) takes the neighbouring section's radius (previous first for tubes,
next for a nose cone's base), else OpenRocket's default 0.025 m. Ring components whose
outer radius is automatic fill their parent's inner radius over their length (the smaller
of the two ends), a centering ring's automatic inner radius is the largest sibling inner
tube that overlaps it (``rc/ThicknessRingComponent``, ``rc/CenteringRing``). Tube fins
with automatic radius touch their neighbours (r = R sin(π/n)/(1 − sin(π/n)) for n ≥ 3,
the body radius for fewer, ``rc/TubeFinSet``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rocketsim.importers.ork_shapes import SHAPES, Profile, Shoulder
from rocketsim.importers.ork_tree import AFTER_KINDS, ASSEMBLIES, FIN_KINDS, Component, Skip, Values, walk

DEFAULT_RADIUS = 0.025  # m, OpenRocket's SymmetricComponent.DEFAULT_RADIUS
BODY_KINDS = frozenset({"nosecone", "bodytube", "transition"})
RING_KINDS = frozenset({"innertube", "tubecoupler", "centeringring", "bulkhead", "engineblock"})
MASS_OBJECT_KINDS = frozenset({"masscomponent", "shockcord", "parachute", "streamer"})
_METHODS = ("top", "middle", "bottom", "absolute", "after")
#: Axial method when none is stored (the component's constructor default in OpenRocket).
_DEFAULT_METHOD = {"launchlug": "middle", "railbutton": "middle", "trapezoidfinset": "bottom",
                   "ellipticalfinset": "bottom", "freeformfinset": "bottom", "tubefinset": "bottom"}


@dataclass
class Body:
    """A nose cone, body tube or transition: profile (radii in m), wall, shoulders."""

    profile: Profile
    thickness: float
    filled: bool
    fore_shoulder: Shoulder = field(default_factory=Shoulder)
    aft_shoulder: Shoulder = field(default_factory=Shoulder)
    flipped: bool = False

    def inner_radius(self, x: float) -> float:
        if self.filled:
            return 0.0
        return max(float(self.profile.radius(x)[0]) - self.thickness, 0.0)


@dataclass
class Layout:
    """The resolved geometry: per component (by identity) its absolute front (m from the
    nose tip), length, body profile, ring radii and radial distance from the axis."""

    values: Values
    front: dict[int, float] = field(default_factory=dict)
    length: dict[int, float] = field(default_factory=dict)
    body: dict[int, Body] = field(default_factory=dict)
    rings: dict[int, tuple[float, float]] = field(default_factory=dict)  # (outer, inner) radius
    radial: dict[int, float] = field(default_factory=dict)
    fin_points: dict[int, list[tuple[float, float]]] = field(default_factory=dict)

    def front_of(self, c: Component) -> float:
        return self.front[id(c)]

    def length_of(self, c: Component) -> float:
        return self.length.get(id(c), 0.0)

    def radius_at(self, c: Component | None, x_abs: float) -> float:
        """The outer radius of body section ``c`` at ``x_abs`` (m from the nose tip)."""
        if c is None or id(c) not in self.body:
            return 0.0
        return float(self.body[id(c)].profile.radius(x_abs - self.front_of(c))[0])


def _num(v: Values, c: Component, tag: str, default: float | None = None, **kw) -> float:
    return v.number(c, tag, default, **kw)


def _radius(v: Values, c: Component, tag: str) -> tuple[bool, float | None]:
    return v.auto(c, tag)


def _body(v: Values, c: Component) -> tuple[Body, tuple[bool, float | None], tuple[bool, float | None]]:
    """The body section with radii still possibly automatic (resolved by the caller)."""
    length = _num(v, c, "length", positive=True)
    thickness_text = (c.child_text("thickness") or "").lower()
    filled = thickness_text == "filled"
    thickness = 0.0 if filled else _num(v, c, "thickness", 0.002)
    if c.kind == "bodytube":
        r = _radius(v, c, "radius")
        return Body(Profile(0.0, 0.0, length), thickness, filled), r, r
    shape = v.word(c, "shape", "conical")
    if shape not in SHAPES:
        raise v.fail(f"{c.where}/shape", f"unknown shape {shape[:30]!r} (expected one of {', '.join(SHAPES)})")
    default_p = {"ogive": 1.0, "power": 0.5, "parabolic": 1.0}.get(shape, 0.0)
    parameter = _num(v, c, "shapeparameter", default_p, kind="ratio")
    clipped = v.flag(c, "shapeclipped", True)
    aft = _radius(v, c, "aftradius")
    fore = (False, 0.0) if c.kind == "nosecone" else _radius(v, c, "foreradius")
    shoulders = []
    for end in ("fore", "aft"):
        shoulders.append(Shoulder(_num(v, c, f"{end}shoulderradius", 0.0), _num(v, c, f"{end}shoulderlength", 0.0),
                                  _num(v, c, f"{end}shoulderthickness", 0.0), v.flag(c, f"{end}shouldercapped", False)))
    flipped = c.kind == "nosecone" and v.flag(c, "isflipped", False)
    body = Body(Profile(0.0, 0.0, length, shape, parameter, clipped), thickness, filled, shoulders[0], shoulders[1], flipped)
    return body, fore, aft


def _resolve_chain(v: Values, layout: Layout, chain: list[Component]) -> None:
    """Read the stacked body sections of one chain (a stage sequence or one pod) and
    resolve their automatic radii from their neighbours."""
    raw: list[tuple[Component, Body, list[tuple[bool, float | None]]]] = []
    for c in chain:
        try:
            body, fore, aft = _body(v, c)
        except Skip:
            continue
        raw.append((c, body, [fore, aft]))
    resolved: list[list[float]] = []
    for i, (c, body, ends) in enumerate(raw):
        radii = []
        for end, (auto, stored) in enumerate(ends):
            value = _neighbour_radius(raw, i, end) if auto or stored is None else stored
            radii.append(value if value is not None else (stored if stored is not None else DEFAULT_RADIUS))
        resolved.append(radii)
    for (c, body, _), (fore, aft) in zip(raw, resolved):
        if c.kind == "bodytube":
            aft = fore
        if body.flipped:  # a nose cone pointing aft: its base is at the front
            fore, aft = aft, 0.0
        body.profile = Profile(float(fore), float(aft), body.profile.length, body.profile.shape,
                               body.profile.parameter, body.profile.clipped)
        if not body.filled and body.thickness > max(fore, aft):
            body.thickness = max(fore, aft)  # OpenRocket caps the wall at the radius (SymmetricComponent)
        layout.body[id(c)] = body


def _neighbour_radius(raw: list, i: int, end: int) -> float | None:
    """An automatic radius (``rc/BodyTube.getAutoOuterRadius``, ``rc/Transition``): the
    nearest fixed radius facing it, looking past automatic body tubes (a transition or nose
    cone whose facing end is itself automatic ends the search); a body tube looks forward
    first, then aft; a transition's fore end forward, its aft end and a nose cone's base aft.
    None when no fixed radius is found."""
    kind = raw[i][0].kind
    if kind == "bodytube":
        directions = (-1, 1)
    elif kind == "nosecone" or end == 1:
        directions = (1,)
    else:
        directions = (-1,)
    for step in directions:
        j = i + step
        while 0 <= j < len(raw):
            other, _, ends = raw[j]
            auto, stored = ends[1] if step < 0 else ends[0]  # the end that faces us
            if not auto and stored is not None:
                return stored
            if other.kind != "bodytube":
                break
            j += step
    return None


def _own_length(v: Values, layout: Layout, c: Component) -> float:
    if c.kind in BODY_KINDS:
        return layout.body[id(c)].profile.length if id(c) in layout.body else 0.0
    if c.kind in ("trapezoidfinset", "ellipticalfinset"):
        return _num(v, c, "rootchord", positive=True)
    if c.kind == "freeformfinset":
        points = _fin_points(v, c)
        layout.fin_points[id(c)] = points
        return points[-1][0]
    if c.kind in MASS_OBJECT_KINDS:
        return _num(v, c, "packedlength", 0.0)
    if c.kind in RING_KINDS or c.kind in ("launchlug", "tubefinset"):
        return _num(v, c, "length", 0.0)
    return 0.0  # rail buttons (placed by their centre) and assemblies (set from their children)


def _fin_points(v: Values, c: Component) -> list[tuple[float, float]]:
    """Freeform fin outline (m): x aft from the root's leading edge, y outward; the first
    point moved to (0, 0) (``rc/FreeformFinSet.setPoints``)."""
    holder = c.elem.find("finpoints")
    points: list[tuple[float, float]] = []
    for i, p in enumerate(holder.findall("point") if holder is not None else []):
        where = f"{c.where}/finpoints/point[{i + 1}]"
        x = v.checked(v.parse(p.get("x", ""), where + "/@x"), where + "/@x", minimum=None)
        y = v.checked(v.parse(p.get("y", ""), where + "/@y"), where + "/@y", minimum=None)
        points.append((x, y))
    if len(points) < 3:
        raise v.fail(f"{c.where}/finpoints", f"a freeform fin needs at least 3 points, got {len(points)}")
    x0, y0 = points[0]
    points = [(x - x0, y - y0) for x, y in points]
    if points[-1][0] <= 0.0:
        raise v.fail(f"{c.where}/finpoints", "the last point must lie aft of the first (it closes the root)")
    return points


def _axial(v: Values, c: Component, own: float, parent_front: float, parent_len: float, prev_end: float | None) -> float:
    """Absolute front of ``c``."""
    elem = c.elem.find("axialoffset")
    if elem is None:
        elem = c.elem.find("position")
    method = (elem.get("method") or elem.get("type") or "") if elem is not None else ""
    method = method.strip().lower() or ("after" if c.kind in AFTER_KINDS else _DEFAULT_METHOD.get(c.kind, "top"))
    if method not in _METHODS:
        raise v.fail(f"{c.where}/axialoffset", f"unknown axial method {method[:20]!r} (expected one of {', '.join(_METHODS)})")
    if method == "after" or (c.kind in AFTER_KINDS and elem is None):
        return parent_front + (prev_end if prev_end is not None else 0.0)
    text = (elem.text or "").strip() if elem is not None else ""
    offset = v.checked(v.parse(text, f"{c.where}/axialoffset"), f"{c.where}/axialoffset", minimum=None) if text else 0.0
    rel = {"top": offset, "middle": offset + (parent_len - own) / 2.0, "bottom": offset + parent_len - own,
           "absolute": offset - parent_front}[method]
    return parent_front + rel


def build_layout(v: Values, rocket: Component) -> Layout:
    """Resolve every component's geometry and position; problems go to ``v``."""
    layout = Layout(v)
    _resolve_chain(v, layout, [b for s in rocket.children for b in s.children if b.kind in BODY_KINDS])
    for c in walk(rocket):  # pods and boosters: each its own stack, known before it is placed
        if c.kind in ("podset", "parallelstage"):
            _resolve_chain(v, layout, [b for b in c.children if b.kind in BODY_KINDS])
    _place_children(v, layout, rocket, 0.0, 0.0)
    for c in walk(rocket):  # inner tubes may come after the rings that centre them
        if c.kind == "centeringring" and id(c) in layout.rings:
            try:
                _centering_inner(v, layout, c)
            except Skip:
                continue
    return layout


def _assembly_length(v: Values, layout: Layout, c: Component) -> float:
    total = 0.0
    for child in c.children:
        if child.kind in AFTER_KINDS:
            if child.kind == "stage":
                total += _assembly_length(v, layout, child)
            else:
                total += _own_length(v, layout, child)
    return total


def _place_children(v: Values, layout: Layout, parent: Component, parent_front: float, parent_len: float) -> None:
    prev_end: float | None = None
    for c in parent.children:
        try:
            own = _assembly_length(v, layout, c) if c.kind in ASSEMBLIES else _own_length(v, layout, c)
            if c.kind in BODY_KINDS and id(c) not in layout.body:
                continue
            front = _axial(v, c, own, parent_front, parent_len, prev_end)
        except Skip:
            continue
        layout.front[id(c)] = front
        layout.length[id(c)] = own
        if c.kind in AFTER_KINDS:
            prev_end = front - parent_front + own
        layout.radial[id(c)] = layout.radial.get(id(parent), 0.0)
        try:
            if c.kind in ("podset", "parallelstage"):
                layout.radial[id(c)] = _pod_radius(v, layout, c, parent)
            if c.kind in RING_KINDS:
                _ring_radii(v, layout, c, parent)
        except Skip:
            del layout.front[id(c)]
            continue
        _place_children(v, layout, c, front, own)


def _pod_radius(v: Values, layout: Layout, pod: Component, parent: Component) -> float:
    """Distance (m) of a pod's or booster's axis from the rocket axis."""
    elem = pod.elem.find("radiusoffset")
    method = (elem.get("method") or "surface").lower() if elem is not None else "surface"
    offset = v.number(pod, "radiusoffset", 0.0, minimum=None)
    parent_r = layout.radius_at(parent, layout.front_of(pod)) if id(parent) in layout.body else 0.0
    own_r = max((layout.body[id(b)].profile.fore for b in pod.children if id(b) in layout.body), default=0.0)
    own_r = max([own_r] + [layout.body[id(b)].profile.aft for b in pod.children if id(b) in layout.body])
    if method == "free":
        return abs(offset)
    if method == "coaxial":
        return 0.0
    return parent_r + own_r + (offset if method == "relative" else 0.0)


def _parent_inner(layout: Layout, parent: Component, x_abs: float) -> float:
    if id(parent) in layout.body:
        return layout.body[id(parent)].inner_radius(x_abs - layout.front_of(parent))
    if id(parent) in layout.rings:
        return layout.rings[id(parent)][1]
    return 0.0


def _ring_radii(v: Values, layout: Layout, c: Component, parent: Component) -> None:
    front, length = layout.front_of(c), layout.length_of(c)
    p_front, p_len = layout.front.get(id(parent), front), layout.length.get(id(parent), length)
    auto_outer, outer = v.auto(c, "outerradius")
    if auto_outer or outer is None:
        a = min(max(front, p_front), p_front + p_len)
        b = min(max(front + length, p_front), p_front + p_len)
        outer = min(_parent_inner(layout, parent, a), _parent_inner(layout, parent, b))
    if c.kind in ("innertube", "tubecoupler", "engineblock"):
        thickness = v.number(c, "thickness", 0.0)
        inner = max(outer - thickness, 0.0)
    elif c.kind == "centeringring":
        inner = 0.0  # set by _centering_inner once the whole tree is placed
    else:  # bulkhead
        inner = 0.0
    layout.rings[id(c)] = (float(outer), float(inner))


def _centering_inner(v: Values, layout: Layout, c: Component) -> None:
    """A centering ring's inner radius: stored, or (automatic) the largest outer radius of
    the sibling inner tubes it overlaps axially, never above its own outer radius."""
    outer, _ = layout.rings[id(c)]
    auto_inner, inner = v.auto(c, "innerradius")
    if auto_inner or inner is None:
        inner = 0.0
        front, length = layout.front_of(c), layout.length_of(c)
        for sib in c.parent.children if c.parent is not None else []:
            if sib.kind != "innertube" or id(sib) not in layout.front:
                continue
            s_front, s_len = layout.front_of(sib), layout.length_of(sib)
            if front + length >= s_front and front <= s_front + s_len:
                inner = max(inner, v.number(sib, "outerradius", 0.0))
    layout.rings[id(c)] = (outer, min(inner, outer))


def tube_fin_radius(v: Values, layout: Layout, c: Component) -> float:
    """Outer radius of one tube fin (m), automatic or stored."""
    auto, stored = v.auto(c, "radius")
    if stored is not None and not auto:
        return stored
    parent = c.parent
    body_r = layout.radius_at(parent, layout.front_of(c)) if parent is not None else 0.0
    count = v.integer(c, "fincount", v.integer(c, "instancecount", 6, hi=64), hi=64)
    if count < 3:
        return body_r
    s = math.sin(math.pi / count)
    return body_r * s / (1.0 - s)


def fin_outline(v: Values, layout: Layout, c: Component) -> list[tuple[float, float]]:
    """A fin's outline (m, from the root's leading edge) as OpenRocket defines it."""
    if c.kind == "freeformfinset":
        return layout.fin_points[id(c)]
    root = layout.length_of(c)
    span = v.number(c, "height", positive=True)
    if c.kind == "ellipticalfinset":
        a = np.linspace(math.pi, 0.0, 31)
        return [(float(root * (math.cos(t) + 1.0) / 2.0), float(span * math.sin(t))) for t in a]
    tip = v.number(c, "tipchord", 0.0)
    sweep = v.number(c, "sweeplength", 0.0, minimum=None)
    return [(0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0)]


def is_fin(c: Component) -> bool:
    return c.kind in FIN_KINDS
