"""The component tree of an OpenRocket design and the reading of its values.

``<rocket><subcomponents><stage>…`` (each component's children in its
``<subcomponents>``) becomes a tree of :class:`Component`. Element names are the component kinds; ``boosterset`` (the old
name) is read as ``parallelstage``. An unknown element under ``<subcomponents>`` is
skipped with its whole subtree and a warning, as OpenRocket does (``ComponentHandler``).

Values: OpenRocket stores SI (m, kg, kg/m³ …) and degrees for component angles, so
the only conversions are deg → the unit asked for and radius → diameter, done by the
callers. :class:`Values` (on :class:`~rocketsim.importers.xml_values.XmlValues`, which the
Rocksim reader shares) reads one file's numbers, never clamps: a non-number, NaN or
infinity, a negative size or an absurd magnitude (:data:`MAX_LENGTH_M` …) is a
:class:`~rocketsim.errors.Problem` naming the element path (``rocket/stage[1]/bodytube[2]/
length``); all problems of a file are reported together.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field

from rocketsim.errors import InputError
from rocketsim.importers.xml_values import Skip, XmlValues, text_of  # noqa: F401 (Skip: what the ork_* modules catch)

#: Component element → kind (a literal registry of OpenRocket's element names, one per
#: component class).
COMPONENT_KINDS: dict[str, str] = {
    **{k: k for k in (
        "stage", "nosecone", "bodytube", "transition", "trapezoidfinset", "ellipticalfinset", "freeformfinset",
        "tubefinset", "launchlug", "railbutton", "innertube", "tubecoupler", "centeringring", "bulkhead",
        "engineblock", "masscomponent", "shockcord", "parachute", "streamer", "podset", "parallelstage",
    )},
    "boosterset": "parallelstage",
}
#: Kinds with no mass of their own (``ComponentAssembly``: ``isMassive()`` is false).
ASSEMBLIES = frozenset({"stage", "podset", "parallelstage"})
#: Kinds whose default axial method is ``after`` (stacked behind the previous sibling).
AFTER_KINDS = frozenset({"nosecone", "bodytube", "transition", "stage"})
FIN_KINDS = frozenset({"trapezoidfinset", "ellipticalfinset", "freeformfinset"})

#: Largest length, radius or position accepted (m): a 1e300 m tube is an input error, not a
#: number to fly (the tallest rocket flown, Saturn V, was 111 m).
MAX_LENGTH_M = 1000.0
#: Largest mass accepted for one component (kg).
MAX_MASS_KG = 1.0e5
#: Largest material density accepted: bulk kg/m³ (osmium 22 590), surface kg/m², line kg/m.
MAX_DENSITY = {"bulk": 1.0e5, "surface": 1.0e3, "line": 1.0e3}
MAX_INSTANCES = 1000


@dataclass(eq=False)
class Component:
    """One component element: ``kind`` (see :data:`COMPONENT_KINDS`), its element, path
    for messages, name, parent and children (document order)."""

    kind: str
    elem: ET.Element
    where: str
    name: str
    parent: "Component | None" = None
    children: list["Component"] = field(default_factory=list)

    @property
    def label(self) -> str:
        """``bodytube 'Body tube'``: how warnings name a component."""
        return f"{self.kind} {self.name!r}"

    def child_text(self, tag: str) -> str | None:
        """The stripped text of child element ``tag`` (None: absent or empty)."""
        return text_of(self.elem, tag)

    def stage(self) -> "Component | None":
        """The axial stage this component belongs to (None for the rocket)."""
        node: Component | None = self
        while node is not None and node.kind != "stage":
            node = node.parent
        return node


class Values(XmlValues):
    """Reads numbers, flags and words of one OpenRocket file (SI as stored); records
    problems and warnings. Adds to :class:`XmlValues` the magnitude limits and the element
    paths of the component tree."""

    def number(self, comp: Component | ET.Element, tag: str, default: float | None = None, *,
               kind: str = "length", minimum: float | None = 0.0, positive: bool = False) -> float:
        """A child element's number: ``kind`` picks the magnitude check ("length" m,
        "mass" kg, "angle" deg, "time" s, "ratio", "count"); ``minimum`` (None: any sign)."""
        elem = comp.elem if isinstance(comp, Component) else comp
        base = comp.where if isinstance(comp, Component) else elem.tag
        where = f"{base}/{tag}"
        text = text_of(elem, tag) or ""
        if not text:
            if default is None:
                raise self.fail(where, "missing")
            return default
        return self.checked(self.parse(text, where), where, kind=kind, minimum=minimum, positive=positive)

    def checked(self, value: float, where: str, *, kind: str = "length", minimum: float | None = 0.0,
                positive: bool = False) -> float:
        """``value`` after the sign and magnitude checks of :meth:`number`."""
        if positive and value <= 0.0:
            raise self.fail(where, f"must be > 0, got {value:g}")
        if minimum is not None:
            self.at_least(value, minimum, where)
        limit = {"length": MAX_LENGTH_M, "mass": MAX_MASS_KG, "angle": 3600.0, "time": 1.0e6,
                 "ratio": 1.0e6, "count": float(MAX_INSTANCES), "altitude": 1.0e6}[kind]
        if abs(value) > limit:
            raise self.fail(where, f"absurd value {value:g} (larger than {limit:g}); not a real design")
        return value

    def auto(self, comp: Component, tag: str) -> tuple[bool, float | None]:
        """An ``auto``-able value: (is automatic, the stored number or None).

        ``auto 0.0125`` (1.8+) is automatic with its last computed value; plain ``auto``
        carries no number (older files); a number alone is fixed."""
        text = comp.child_text(tag)
        if text is None or not text:
            return False, None
        where = f"{comp.where}/{tag}"
        if text.lower().startswith("auto"):
            rest = text[4:].strip()
            if not rest:
                return True, None
            return True, self.checked(self.parse(rest, where), where)
        return False, self.checked(self.parse(text, where), where)

    def flag(self, comp: Component | ET.Element, tag: str, default: bool = False) -> bool:
        elem = comp.elem if isinstance(comp, Component) else comp
        text = (text_of(elem, tag) or "").lower()
        if not text:
            return default
        if text in ("true", "false"):
            return text == "true"
        base = comp.where if isinstance(comp, Component) else elem.tag
        raise self.fail(f"{base}/{tag}", f"must be true or false, got {text[:20]!r}")

    def integer(self, comp: Component, tag: str, default: int, *, lo: int = 1, hi: int = MAX_INSTANCES) -> int:
        value = self.number(comp, tag, float(default), kind="count", minimum=None)
        where = f"{comp.where}/{tag}"
        self.whole(value, where)
        if not lo <= value <= hi:
            raise self.fail(where, f"must be {lo}..{hi}, got {int(value)}")
        return int(value)

    def word(self, comp: Component, tag: str, default: str, allowed: tuple[str, ...] | None = None) -> str:
        """An enum value as OpenRocket writes it (lower case, ``_`` removed)."""
        text = comp.child_text(tag)
        if not text:
            return default
        word = text.lower().replace("_", "")
        if allowed is not None and word not in allowed:
            raise self.fail(f"{comp.where}/{tag}", f"unknown value {text[:40]!r} (expected one of {', '.join(allowed)})")
        return word


def design_name(root: ET.Element, fallback: str) -> str:
    name = (root.findtext("rocket/name") or "").strip()
    return " ".join(name.split()) or fallback


def file_version(root: ET.Element, values: Values) -> int:
    """The ``version`` attribute as OpenRocket keeps it: major·100 + minor, so "1.10"
    (110) is newer than "1.9" (109). Unknown versions only warn."""
    text = (root.get("version") or "").strip()
    match = re.fullmatch(r"(\d{1,3})\.(\d{1,2})", text)
    if match is None:
        values.warn(f"file version {text[:20]!r} is not MAJOR.MINOR; read as the newest known (1.11)")
        return 111
    version = int(match.group(1)) * 100 + int(match.group(2))
    if not 100 <= version <= 111:
        values.warn(f"file version {text} is outside 1.0–1.11 (what this importer knows); reading it anyway")
    return version


def build_tree(root: ET.Element, values: Values) -> Component:
    """The ``<rocket>`` component with its stages and their subtrees."""
    rocket = root.find("rocket")
    if rocket is None:
        raise InputError.single(values.source, "openrocket", "missing: no <rocket> in the design")
    top = Component("rocket", rocket, "rocket", design_name(root, "rocket"))
    _children(top, values)
    if not any(c.kind == "stage" for c in top.children):
        raise InputError.single(values.source, "rocket/subcomponents", "missing: the rocket has no <stage>")
    return top


def _children(parent: Component, values: Values) -> None:
    sub = parent.elem.find("subcomponents")
    if sub is None:
        return
    seen: Counter[str] = Counter()
    for elem in sub:
        if not isinstance(elem.tag, str):
            continue
        seen[elem.tag] += 1
        where = f"{parent.where}/{elem.tag}[{seen[elem.tag]}]"
        kind = COMPONENT_KINDS.get(elem.tag)
        name = " ".join((elem.findtext("name") or elem.tag).split())[:120]
        if kind is None:
            values.warn(f"{where} {name!r}: unknown OpenRocket component <{elem.tag[:40]}>; skipped with everything in it")
            continue
        if parent.kind == "rocket" and kind != "stage":
            values.warn(f"{where} {name!r}: a {kind} directly under the rocket (only stages belong there); skipped")
            continue
        child = Component(kind, elem, where, name, parent)
        parent.children.append(child)
        _children(child, values)


def walk(comp: Component):
    """``comp`` and all its descendants, depth first in document order."""
    yield comp
    for child in comp.children:
        yield from walk(child)
