"""The walk over one Rocksim stage's part tree (the machinery of :mod:`rocketsim.importers.rkt_parts`).

:class:`PartWalker` holds one walk's state and everything the part builders share: the
external parts (``NoseCone``, ``BodyTube``, ``Transition``) stacked nose to tail in
document order — also when a ``SubAssembly`` in the stage list groups them — each built
here with its motor mount; every other part placed from its parent :class:`Frame` through
``Xb``/``LocationMode`` and handed to the builder its tag names (the registry
:class:`~rocketsim.importers.rkt_parts.StageWalker` fills in); Rocksim's stored mass and CG
of each part kept, on the part when its own CG agrees with Rocksim's, else as a point mass
at Rocksim's CG; and the mass-only fallbacks (unknown or unmodelled parts, parts inside a
pod). Values arrive in SI from :class:`~rocketsim.importers.rkt_design.Reader`; positions in m from
the nose tip of the stacked rocket.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, replace
from typing import Callable, Iterator

from rocketsim.importers import rkt_geometry as geo
from rocketsim.importers.rkt_design import ImportedPart, MotorMountInfo, PartSkipped, PodDesign, Reader, StageDesign
from rocketsim.values.parts import Nose, Part, PointMass, Transition, Tube

EXTERNAL: tuple[str, ...] = ("NoseCone", "BodyTube", "Transition")
_CG_TOLERANCE_M = 5e-4  # a part keeps its mass when its own CG is within 0.5 mm of Rocksim's


@dataclass(frozen=True)
class Frame:
    """The parent a child is placed from: front and length in m; ``pod`` names the
    enclosing external pod (its contents become mass only); ``mount`` indexes the
    enclosing motor mount; ``radial`` is the pod's distance from the axis, m."""

    front: float
    length: float
    pod: str | None = None
    mount: int | None = None
    radial: float = 0.0


def children(element: ET.Element, where: str) -> Iterator[tuple[ET.Element, str]]:
    """Child elements with their path, numbered per tag from 1 (``BodyTube[2]``)."""
    seen: Counter[str] = Counter()
    for child in element:
        seen[child.tag] += 1
        yield child, f"{where}/{child.tag}[{seen[child.tag]}]"


class PartWalker:
    """One stage's walk: its state, placement, mass bookkeeping and external parts; the
    builders of attached parts are added by :class:`~rocketsim.importers.rkt_parts.StageWalker`."""

    def __init__(self, reader: Reader) -> None:
        self.r = reader
        self._parts: list[ImportedPart] = []
        self._mounts: list[MotorMountInfo] = []
        self._pods: list[PodDesign] = []
        self._in_pod = False
        self._builders: dict[str, Callable[[ET.Element, str, float, Frame], None]] = {}

    # -- walking -------------------------------------------------------------------------
    def stage(self, element: ET.Element, where: str, name: str, front: float) -> StageDesign:
        """All parts of one ``StageNParts`` list whose first external part starts at
        ``front`` (m from the nose tip)."""
        self._parts, self._mounts, self._pods = [], [], []
        end = self._stack(element, where, front, front)
        return StageDesign(name, tuple(self._parts), front, end - front, mounts=tuple(self._mounts), pods=tuple(self._pods))

    def _stack(self, element: ET.Element, where: str, x: float, stage_front: float) -> float:
        """Stack the external parts of a list nose to tail from ``x``; returns where the
        last one ends. A ``SubAssembly`` in the list groups external parts: they are
        stacked in its place, with whatever is attached to them (fins on any section)."""
        for child, cwhere in children(element, where):
            if child.tag == "SubAssembly":
                attached = child.find("AttachedParts")
                inner = [c for c in attached if c.tag in EXTERNAL] if attached is not None else []
                if inner:
                    try:
                        if self._removed(child, cwhere):
                            continue
                    except PartSkipped:
                        continue
                    x = self._stack(attached, f"{cwhere}/AttachedParts", x, stage_front)
                    continue
            if child.tag not in EXTERNAL:
                self.r.warnings.append(f"{cwhere}: a {child.tag} directly in the stage list; placed from the stage's front")
                self.attached(child, cwhere, Frame(stage_front, 0.0))
                continue
            try:
                if self._removed(child, cwhere):
                    continue
                length = self.r.num(child, "Len", cwhere)
                if length <= 0.0:
                    raise self.r.fail(f"{cwhere}/Len", "must be > 0 for an external part")
                frame = self._external(child, cwhere, x, length)
            except PartSkipped:
                continue
            x += length
            self._walk(child, cwhere, frame)
        return x

    def _walk(self, parent: ET.Element, where: str, frame: Frame) -> None:
        attached = parent.find("AttachedParts")
        if attached is not None:
            for child, cwhere in children(attached, f"{where}/AttachedParts"):
                self.attached(child, cwhere, frame)

    def attached(self, child: ET.Element, where: str, frame: Frame) -> None:
        """Place and build one attached part (and, through it, its own children)."""
        try:
            if self._removed(child, where):
                return
            front = self._position(child, where, frame)
            builder = self._builders.get(child.tag)
            if builder is None:
                self.r.warnings.append(f"{where}: unknown Rocksim part <{child.tag}>; kept as mass only")
                builder = self._mass_only_unmodelled
            if frame.pod is not None and child.tag not in ("ExternalPod", "SubAssembly"):
                builder = self._pod_content
            builder(child, where, front, frame)
        except PartSkipped:
            return

    def _removed(self, elem: ET.Element, where: str) -> bool:
        if self.r.flag(elem, "Removed", where, 0) == 1:
            self.r.warnings.append(f"{where} {self._name(elem)!r}: marked Removed in Rocksim; not imported")
            return True
        return False

    def _own_length(self, elem: ET.Element, where: str) -> float:
        if elem.tag in ("FinSet", "CustomFinSet"):
            return self.r.num(elem, "RootChord", where)
        if elem.tag in ("ExternalPod", "SubAssembly"):
            return 0.0
        return self.r.num(elem, "Len", where, 0.0)

    def _position(self, elem: ET.Element, where: str, frame: Frame) -> float:
        """Front of ``elem`` in m from the nose tip (SCHEMA §4)."""
        mode = self.r.flag(elem, "LocationMode", where, 0)
        xb = self.r.num(elem, "Xb", where, 0.0, nonneg=False)
        if mode == 0:
            return frame.front + xb
        if mode == 1:
            return xb
        if mode == 2:
            return frame.front + frame.length - xb - self._own_length(elem, where)
        raise self.r.fail(f"{where}/LocationMode", f"must be 0, 1 or 2, got {mode}")

    # -- mass ----------------------------------------------------------------------------
    def _mass_cg(self, elem: ET.Element, where: str, own_length: float) -> tuple[float, float]:
        """Rocksim's mass (kg) and CG (m from the part's front) for this part alone.

        ``MassObject`` CGs are put at the object's centre: their ``KnownCG`` repeats ``Xb``
        in every file we have, and only the centre reproduces the stored stage CG of
        BodyTubeChildrenTest (426.63 mm).
        """
        if self.r.flag(elem, "UseKnownCG", where, 0) == 1:
            mass = self.r.num(elem, "KnownMass", where, 0.0)
            cg = self.r.num(elem, "KnownCG", where, 0.0, nonneg=False)
            if elem.tag == "MassObject":
                cg = own_length / 2.0
            elif cg == 0.0:  # an unset KnownCG: Rocksim keeps its own computed CG
                cg = self.r.num(elem, "CalcCG", where, own_length / 2.0, nonneg=False)
            return mass, cg
        mass = self.r.num(elem, "CalcMass", where, -1.0, nonneg=False) if elem.find("CalcMass") is not None else -1.0
        if mass < 0.0:
            self.r.warnings.append(f"{where} {self._name(elem)!r}: no usable stored CalcMass; imported with mass 0")
            return 0.0, own_length / 2.0
        return mass, self.r.num(elem, "CalcCG", where, own_length / 2.0, nonneg=False)

    def _emit(self, elem: ET.Element, part: Part, mass: float, cg: float, own_cg: float | None, note: str = "") -> None:
        """Add ``part`` carrying ``mass`` if its own CG (m, from the tip) is Rocksim's ``cg``;
        otherwise add it massless plus a point mass at Rocksim's CG."""
        name = self._name(elem)
        serial = self._serial(elem)
        if mass == 0.0 or (own_cg is not None and abs(own_cg - cg) <= _CG_TOLERANCE_M):
            self._parts.append(ImportedPart(replace(part, mass=mass), name, elem.tag, serial, note))
            return
        self._parts.append(ImportedPart(replace(part, mass=0.0), name, elem.tag, serial, note))
        point = PointMass(mass=mass, position=cg, radial_position=0.0, name=f"{name} (mass)")
        self._parts.append(ImportedPart(point, name, elem.tag, None, f"Rocksim's mass and CG of {name!r}"))

    def _name(self, elem: ET.Element) -> str:
        return " ".join(self.r.text(elem, "Name", elem.tag).split())

    def _serial(self, elem: ET.Element) -> int | None:
        text = self.r.text(elem, "SerialNo")
        return int(text) if text.isdigit() else None

    # -- external parts ------------------------------------------------------------------
    def _external(self, elem: ET.Element, where: str, front: float, length: float) -> Frame:
        mass, cg = self._mass_cg(elem, where, length)
        name = self._name(elem)
        if elem.tag == "NoseCone":
            choice = geo.nose_shape(self.r.flag(elem, "ShapeCode", where, 1), self.r.num(elem, "ShapeParameter", where, 0.0))
            if choice.warning:
                self.r.warnings.append(f"{where} {name!r}: {choice.warning}")
            diameter = self._positive(elem, "BaseDia", where)
            part: Part = Nose(choice.shape, length, diameter, 0.0, front, choice.exponent, name)
            self._emit(elem, part, mass, front + cg, None)
            return Frame(front, length)
        if elem.tag == "Transition":
            self._emit(elem, self._transition_part(elem, where, front, length, name), mass, front + cg, None)
            return Frame(front, length)
        outer = self._positive(elem, "OD", where)
        inner = self.r.num(elem, "ID", where, 0.0)
        if inner >= outer:
            raise self.r.fail(f"{where}/ID", f"must be < OD ({outer * 1e3:g} mm), got {inner * 1e3:g} mm")
        self._emit(elem, Tube(length, inner, outer, 0.0, front, True, name), mass, front + cg, front + length / 2.0)
        return Frame(front, length, mount=self._mount(elem, where, front, length))

    def _transition_part(self, elem: ET.Element, where: str, front: float, length: float, name: str) -> Transition:
        """A transition with its profile's shape (the nose shape codes, SCHEMA §6)."""
        choice = geo.nose_shape(self.r.flag(elem, "ShapeCode", where, 0), self.r.num(elem, "ShapeParameter", where, 0.0))
        if choice.warning:
            self.r.warnings.append(f"{where} {name!r}: {choice.warning}")
        fore, aft = self.r.num(elem, "FrontDia", where), self.r.num(elem, "RearDia", where)
        if fore <= 0.0 and aft <= 0.0:
            raise self.r.fail(f"{where}/FrontDia", "a transition needs a diameter > 0 at one end")
        return Transition(fore, aft, length, 0.0, front, True, name, choice.shape, choice.exponent)

    def _positive(self, elem: ET.Element, name: str, where: str) -> float:
        value = self.r.num(elem, name, where)
        if value <= 0.0:
            raise self.r.fail(f"{where}/{name}", "must be > 0")
        return value

    def _mount(self, elem: ET.Element, where: str, front: float, length: float) -> int | None:
        if self.r.flag(elem, "IsMotorMount", where, 0) != 1:
            return None
        overhang = self.r.num(elem, "EngineOverhang", where, 0.0, nonneg=False)
        self._mounts.append(MotorMountInfo(self._name(elem), front, front + length, overhang=overhang))
        return len(self._mounts) - 1

    # -- mass-only parts -----------------------------------------------------------------
    def _mass_only_unmodelled(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        mass, cg = self._mass_cg(elem, where, self._own_length(elem, where))
        name = self._name(elem)
        self.r.warnings.append(
            f"{where} {name!r}: {elem.tag} is not modelled aerodynamically; kept as a {mass * 1e3:.4g} g point mass"
        )
        self._emit(elem, PointMass(0.0, front + cg, 0.0, name), mass, front + cg, front + cg, note=f"{elem.tag}: mass only")
        self._walk(elem, where, Frame(front, self._own_length(elem, where), frame.pod, frame.mount, frame.radial))

    def _pod_content(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        mass, cg = self._mass_cg(elem, where, self._own_length(elem, where))
        name = self._name(elem)
        point = PointMass(0.0, front + cg, frame.radial, name)
        self._emit(elem, point, mass, front + cg, front + cg, note=f"{elem.tag} in pod {frame.pod!r}: mass only")
        self._walk(elem, where, Frame(front, self._own_length(elem, where), frame.pod, None, frame.radial))
