"""The component tree of an OpenRocket design and the reading of its values.

``<rocket><subcomponents><stage>…`` (``../reference/openrocket/SCHEMA.md`` §4) becomes a
tree of :class:`Component`. Element names are the component kinds; ``boosterset`` (the old
name) is read as ``parallelstage``. An unknown element under ``<subcomponents>`` is
skipped with its whole subtree and a warning, as OpenRocket does (``ComponentHandler``).

Values: OpenRocket stores SI (m, kg, kg/m³ …) and degrees for component angles (§3), so
the only conversions are deg → the unit asked for and radius → diameter, done by the
callers. :class:`Values` reads one file's numbers, never clamps: a non-number, NaN or
infinity, a negative size or an absurd magnitude (:data:`MAX_LENGTH_M` …) is a
:class:`~rocketsim.errors.Problem` naming the element path (``rocket/stage[1]/bodytube[2]/
length``); all problems of a file are reported together.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field

from rocketsim.errors import InputError, Problem

#: Component element → kind (a literal registry; SCHEMA.md §4 "Element name → Java class").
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


class Skip(Exception):
    """Raised after a problem is recorded: the reading of the current item stops there."""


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
        child = self.elem.find(tag)
        return None if child is None or child.text is None else child.text.strip()

    def stage(self) -> "Component | None":
        """The axial stage this component belongs to (None for the rocket)."""
        node: Component | None = self
        while node is not None and node.kind != "stage":
            node = node.parent
        return node


@dataclass
class Values:
    """Reads numbers, flags and words of one file; records problems and warnings."""

    source: str
    problems: list[Problem] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def fail(self, where: str, message: str) -> Skip:
        self.problems.append(Problem(self.source, where, message))
        return Skip(message)

    def warn(self, message: str) -> None:
        if message not in self.warnings:
            self.warnings.append(message)

    def parse(self, text: str, where: str) -> float:
        """A finite number (Java ``Double.parseDouble`` syntax, as OpenRocket writes it)."""
        try:
            value = float(text)
        except ValueError:
            raise self.fail(where, f"not a number: {text[:40]!r}") from None
        if not math.isfinite(value):
            raise self.fail(where, f"not a finite number: {text[:40]!r}")
        return value

    def number(self, comp: Component | ET.Element, tag: str, default: float | None = None, *,
               kind: str = "length", minimum: float | None = 0.0, positive: bool = False) -> float:
        """A child element's number: ``kind`` picks the magnitude check ("length" m,
        "mass" kg, "angle" deg, "time" s, "ratio", "count"); ``minimum`` (None: any sign)."""
        elem = comp.elem if isinstance(comp, Component) else comp
        base = comp.where if isinstance(comp, Component) else elem.tag
        where = f"{base}/{tag}"
        child = elem.find(tag)
        text = (child.text or "").strip() if child is not None else ""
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
        if minimum is not None and value < minimum:
            raise self.fail(where, f"must be >= {minimum:g}, got {value:g}")
        limit = {"length": MAX_LENGTH_M, "mass": MAX_MASS_KG, "angle": 3600.0, "time": 1.0e6,
                 "ratio": 1.0e6, "count": float(MAX_INSTANCES), "altitude": 1.0e6}[kind]
        if abs(value) > limit:
            raise self.fail(where, f"absurd value {value:g} (larger than {limit:g}); not a real design")
        return value

    def auto(self, comp: Component, tag: str) -> tuple[bool, float | None]:
        """An ``auto``-able value: (is automatic, the stored number or None).

        ``auto 0.0125`` (1.8+) is automatic with its last computed value; plain ``auto``
        carries no number (SCHEMA.md §4 "auto values"); a number alone is fixed."""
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
        child = elem.find(tag)
        text = (child.text or "").strip().lower() if child is not None else ""
        if not text:
            return default
        if text in ("true", "false"):
            return text == "true"
        base = comp.where if isinstance(comp, Component) else elem.tag
        raise self.fail(f"{base}/{tag}", f"must be true or false, got {text[:20]!r}")

    def integer(self, comp: Component, tag: str, default: int, *, lo: int = 1, hi: int = MAX_INSTANCES) -> int:
        value = self.number(comp, tag, float(default), kind="count", minimum=None)
        where = f"{comp.where}/{tag}"
        if value != int(value):
            raise self.fail(where, f"must be a whole number, got {value:g}")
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
    (110) is newer than "1.9" (109) (SCHEMA.md §2). Unknown versions only warn."""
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
