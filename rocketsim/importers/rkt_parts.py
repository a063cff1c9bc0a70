"""Rocksim part elements → rocketsim parts (used by :mod:`rocketsim.importers.rkt`).

One :class:`StageWalker` call per stage. The walk itself — stacking the external parts
(``NoseCone``, ``BodyTube``, ``Transition``) nose to tail, placing everything else from its
parent through ``Xb``/``LocationMode``, keeping Rocksim's mass and CG — is
:class:`~rocketsim.importers.rkt_walk.PartWalker`'s; this module holds the builders of the
attached parts, a literal registry (tag → method): transitions attached to a part keep
their profile shape, elliptical fins their shape and free-form fins their outline read
from the root's leading edge (with the equivalent trapezoid filled in for the
trapezoid-only methods), inner tubes, rings (centering rings, bulkheads, engine blocks),
mass objects, parachutes, launch lugs, tube fins and streamers become those rocketsim
parts; an external pod with a body of its own (nose, tube or transition) is built on its
own axis as a :class:`~rocketsim.importers.rkt_design.PodDesign` of the stage (its recovery devices
and any pod inside it mass only; the importer makes twins a set of pods); ring tails and
pods without a body stay mass. Values arrive in SI from
:class:`~rocketsim.importers.rkt_design.Reader`; positions in m from the nose tip of the stacked rocket.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace

from rocketsim.importers import rkt_geometry as geo
from rocketsim.importers.rkt_design import PartSkipped, PodDesign, Reader, UNIT_FACTORS
from rocketsim.importers.rkt_pods import recovery_as_mass
from rocketsim.importers.rkt_walk import EXTERNAL, Frame, PartWalker, children
from rocketsim.values.parts import Cylinder, FinSet, LaunchLug, Parachute, Part, PointMass, Streamer, Tube, TubeFins


class StageWalker(PartWalker):
    """Builds the parts of one stage at a time; holds only that walk's state."""

    def __init__(self, reader: Reader) -> None:
        super().__init__(reader)
        self._builders = {
            "BodyTube": self._inner_tube,
            "Ring": self._ring,
            "FinSet": self._finset,
            "CustomFinSet": self._custom_finset,
            "TubeFinSet": self._tube_fins,
            "RingTail": self._mass_only_unmodelled,
            "MassObject": self._mass_object,
            "Parachute": self._parachute,
            "Streamer": self._streamer,
            "LaunchLug": self._launch_lug,
            "ExternalPod": self._pod,
            "SubAssembly": self._subassembly,
            "NoseCone": self._mass_only_unmodelled,
            "Transition": self._attached_transition,
        }

    # -- attached parts ------------------------------------------------------------------
    def _attached_transition(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        """A transition attached to a part (a mid-body shoulder or a boattail in a
        sub-assembly): a transition part where it sits, not a point mass."""
        length = self._positive(elem, "Len", where)
        mass, cg = self._mass_cg(elem, where, length)
        part = self._transition_part(elem, where, front, length, self._name(elem))
        self._emit(elem, part, mass, front + cg, None)
        self._walk(elem, where, Frame(front, length, frame.pod, frame.mount, frame.radial))

    def _inner_tube(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self._positive(elem, "Len", where)
        outer = self._positive(elem, "OD", where)
        inner = self.r.num(elem, "ID", where, 0.0)
        mass, cg = self._mass_cg(elem, where, length)
        name = self._name(elem)
        if inner < outer:
            part: Part = Tube(length, inner, outer, 0.0, front, False, name)
        else:
            self.r.warnings.append(f"{where} {name!r}: ID >= OD; imported as a solid cylinder")
            part = Cylinder(length, outer, 0.0, front, False, name)
        self._emit(elem, part, mass, front + cg, front + length / 2.0)
        mount = self._mount(elem, where, front, length)
        self._walk(elem, where, Frame(front, length, mount=mount if mount is not None else frame.mount))

    def _ring(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self.r.num(elem, "Len", where, 0.0)
        outer = self.r.num(elem, "OD", where, 0.0)
        inner = self.r.num(elem, "ID", where, 0.0)
        usage = self.r.flag(elem, "UsageCode", where, 0)
        mass, cg = self._mass_cg(elem, where, length)
        name = self._name(elem)
        if length <= 0.0 or outer <= 0.0:
            self.r.warnings.append(f"{where} {name!r}: ring without length or diameter; kept as a point mass")
            self._emit(elem, PointMass(0.0, front + cg, 0.0, name), mass, front + cg, front + cg)
        elif usage == 1 or inner <= 0.0 or inner >= outer:
            if 0.0 < inner and inner >= outer and usage != 1:
                self.r.warnings.append(f"{where} {name!r}: ID >= OD; imported as a solid cylinder")
            self._emit(elem, Cylinder(length, outer, 0.0, front, False, name), mass, front + cg, front + length / 2.0)
        else:
            self._emit(elem, Tube(length, inner, outer, 0.0, front, False, name), mass, front + cg, front + length / 2.0)
        if usage == 2 and frame.mount is not None:
            self._mounts[frame.mount] = replace(self._mounts[frame.mount], block_aft=front + length)
        self._walk(elem, where, Frame(front, length, mount=frame.mount))

    def _fin_common(self, elem: ET.Element, where: str) -> tuple[int, float]:
        count = self.r.flag(elem, "FinCount", where, 0)
        if not 1 <= count <= 16:
            raise self.r.fail(f"{where}/FinCount", f"must be 1..16, got {count}")
        if self.r.num(elem, "CantAngle", where, 0.0, nonneg=False) != 0.0:
            self.r.warnings.append(f"{where} {self._name(elem)!r}: fin cant is not modelled (no roll forcing)")
        return count, self._positive(elem, "Thickness", where)

    def _finset(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        count, thickness = self._fin_common(elem, where)
        root = self._positive(elem, "RootChord", where)
        span = self._positive(elem, "SemiSpan", where)
        if self.r.flag(elem, "ShapeCode", where, 0) == 1:
            # An elliptical fin is a rocketsim shape; the trapezoid fields hold its
            # equivalent (equal area, span and centroid) for the trapezoid-only methods.
            self._add_fins(elem, where, front, count, thickness, geo.elliptical_trapezoid(root, span), "elliptical")
            return
        tip = self.r.num(elem, "TipChord", where, 0.0)
        trap = geo.Trapezoid(root, tip, self.r.num(elem, "SweepDistance", where, 0.0, nonneg=False), span)
        self._add_fins(elem, where, front, count, thickness, trap)

    def _custom_finset(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        count, thickness = self._fin_common(elem, where)
        try:
            points = geo.parse_point_list(self.r.text(elem, "PointList"))
            trap_mm = geo.polygon_trapezoid(points)
        except ValueError as exc:
            raise self.r.fail(f"{where}/PointList", f"not a usable fin outline ({exc})") from None
        k = UNIT_FACTORS["mm"]
        trap = geo.Trapezoid(trap_mm.root_chord * k, trap_mm.tip_chord * k, trap_mm.sweep * k, trap_mm.span * k, trap_mm.offset * k)
        outline = geo.root_first_outline(points)
        if outline is None:
            self.r.warnings.append(
                f"{where} {self._name(elem)!r}: free-form fin outline does not start and end on its root; imported as the "
                f"trapezoid of equal area, span and centroid (root {trap.root_chord * 1e3:.1f}, tip {trap.tip_chord * 1e3:.1f}, "
                f"sweep {trap.sweep * 1e3:.1f} mm)"
            )
            self._add_fins(elem, where, front, count, thickness, trap)
            return
        self._add_fins(elem, where, front, count, thickness, trap, "freeform", tuple((x * k, y * k) for x, y in outline))

    def _add_fins(self, elem: ET.Element, where: str, front: float, count: int, thickness: float, trap: geo.Trapezoid,
                  shape: str = "trapezoidal", points: tuple[tuple[float, float], ...] | None = None) -> None:
        mass, cg = self._mass_cg(elem, where, trap.root_chord)
        x0 = front + trap.offset
        fins = FinSet(count, trap.root_chord, trap.tip_chord, trap.sweep, trap.span, thickness, 0.0, x0, self._name(elem),
                      shape=shape, points=points)
        own_cg = x0 + geo.trapezoid_centroid_x(trap.root_chord, trap.tip_chord, trap.sweep)
        self._emit(elem, fins, mass, front + cg, own_cg)
        self._walk(elem, where, Frame(front, trap.root_chord))

    def _mass_object(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self.r.num(elem, "Len", where, 0.0)
        mass, cg = self._mass_cg(elem, where, length)
        radial = self.r.num(elem, "RadialLoc", where, 0.0)
        part = PointMass(0.0, front + cg, radial, self._name(elem))
        self._emit(elem, part, mass, front + cg, front + cg)

    def _parachute(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self.r.num(elem, "Len", where, 0.0)
        mass, cg = self._mass_cg(elem, where, length)
        diameter = self._positive(elem, "Dia", where)
        spill = self.r.num(elem, "SpillHoleDia", where, 0.0)
        count = self._count(elem, "ChuteCount", where)
        cd = self._positive(elem, "DragCoefficient", where)
        area = count * math.pi / 4.0 * (diameter**2 - spill**2)
        if area <= 0.0:
            raise self.r.fail(f"{where}/SpillHoleDia", "spill hole as large as the canopy")
        # A parachute has no length here: its position is Rocksim's CG of the packed chute.
        chute = Parachute(cd_s=cd * area, mass=0.0, position=front + cg, role="drogue", cd=cd, area=area, name=self._name(elem))
        self._emit(elem, chute, mass, front + cg, front + cg)

    def _count(self, elem: ET.Element, field: str, where: str) -> int:
        """A recovery part's ``ChuteCount``/``StreamerCount`` (default 1 when absent). A stored
        count below 1 is read as 1 (the part is in the design, so there is a canopy) and
        reported in the warnings; the only value rkt.py's "never clamped" rule excepts."""
        count = self.r.flag(elem, field, where, 1)
        if count < 1:
            self.r.warnings.append(f"{where} {self._name(elem)!r}: {field} {count} read as 1")
            return 1
        return count

    def _streamer(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self._positive(elem, "Len", where)
        width = self._positive(elem, "Width", where)
        cd = self._positive(elem, "DragCoefficient", where)
        count = self._count(elem, "StreamerCount", where)
        mass, cg = self._mass_cg(elem, where, length)  # a streamer's Len is its length, also the CG frame
        name = self._name(elem)
        if count > 1:
            self.r.warnings.append(f"{where} {name!r}: {count} streamers imported as one with {count} × Cd {cd:g}")
        streamer = Streamer(length, width, 0.0, front + cg, cd * length * width * count, cd * count, name=name)
        self._emit(elem, streamer, mass, front + cg, front + cg)

    def _launch_lug(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self.r.num(elem, "Len", where, 0.0)
        mass, cg = self._mass_cg(elem, where, length)
        name = self._name(elem)
        outer, inner = self.r.num(elem, "OD", where, 0.0), self.r.num(elem, "ID", where, 0.0)
        if length <= 0.0 or outer <= 0.0 or inner >= outer:
            self.r.warnings.append(f"{where} {name!r}: launch lug without a usable length or diameters; kept as mass")
            self._emit(elem, PointMass(0.0, front + cg, self.r.num(elem, "RadialLoc", where, 0.0), name), mass, front + cg, front + cg)
            return
        self._emit(elem, LaunchLug(length, outer, inner, 0.0, front, 1, name), mass, front + cg, front + length / 2.0)

    def _tube_fins(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        length = self.r.num(elem, "Len", where, 0.0)
        mass, cg = self._mass_cg(elem, where, length)
        name = self._name(elem)
        count = self.r.flag(elem, "TubeCount", where, 0)
        outer, inner = self.r.num(elem, "OD", where, 0.0), self.r.num(elem, "ID", where, 0.0)
        if not 1 <= count <= 16 or length <= 0.0 or outer <= 0.0 or inner >= outer:
            self._mass_only_unmodelled(elem, where, front, frame)
            return
        note = ""
        if inner == 0.0:
            inner, mass = self._hollow_tube_fins(elem, where, name, outer, mass, frame)
            note = "ID 0 in the file: bore from the body tube's wall" if inner > 0.0 else "ID 0 in the file: solid rods"
        self._emit(elem, TubeFins(count, length, outer, inner, 0.0, front, name), mass, front + cg, front + length / 2.0,
                   note)

    def _hollow_tube_fins(self, elem: ET.Element, where: str, name: str, outer: float, mass: float,
                          frame: Frame) -> tuple[float, float]:
        """(inner diameter m, mass kg) of tube fins stored with ``ID`` 0, i.e. as solid rods,
        which no tube fin is: their drag is then a blunt disc per rod and their normal
        force nil, so a finless body with its CP ahead of the nose tip is left.

        A ``TubeFinSet`` stores no wall thickness (only ``TubeCount``, ``OD``, ``ID``,
        ``Len``); the tubes are taken with the wall of the body tube they stand on (tube
        fins are cut from body tubing), and Rocksim's computed mass, a bulk density times
        the solid rods' volume (``DensityType`` 0), is scaled to the hollow tubes' wall
        volume, (OD² − ID²)/OD². A mass the user typed (``UseKnownCG``) is kept. Without
        a parent tube to take the wall from, ``ID`` stays 0 and the loader reports the part
        as ``suspect_input``. Either way the importer says so."""
        parent = next((ip.part for ip in self._parts if isinstance(ip.part, Tube) and ip.part.surface
                       and abs(ip.part.position - frame.front) < 1e-9), None)
        wall = (parent.outer_diameter - parent.inner_diameter) / 2.0 if parent is not None else 0.0
        if not 0.0 < 2.0 * wall < outer:
            self.r.warnings.append(f"{where} {name!r}: tube fins with ID 0 (solid rods) and no body tube to take a wall "
                                   "thickness from; imported as solid rods: give inner_diameter")
            return 0.0, mass
        inner = outer - 2.0 * wall
        known = self.r.flag(elem, "UseKnownCG", where, 0) == 1
        scaled = mass if known or self.r.flag(elem, "DensityType", where, 0) != 0 else mass * (1.0 - (inner / outer) ** 2)
        kept = "kept" if scaled == mass else f"{mass * 1e3:.4g} g as solid rods → {scaled * 1e3:.4g} g"
        self.r.warnings.append(f"{where} {name!r}: tube fins stored with ID 0 (solid rods, which no tube fin is); "
                               f"repaired to ID {inner * 1e3:.2f} mm with the {wall * 1e3:.3f} mm wall of the body tube "
                               f"{parent.name!r} they stand on (mass {kept}); check it")
        return inner, scaled

    def _pod(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        name = self._name(elem)
        radial = frame.radial + self.r.num(elem, "RadialLoc", where, 0.0)
        mass, cg = self._mass_cg(elem, where, 0.0)
        if mass > 0.0:
            self._emit(elem, PointMass(0.0, front + cg, radial, name), mass, front + cg, front + cg)
        attached = elem.find("AttachedParts")
        body = attached is not None and any(c.tag in EXTERNAL for c in attached)
        if frame.pod is None and not self._in_pod and body and radial > 0.0:
            self._pod_body(elem, where, front, name, radial)
            return
        self.r.warnings.append(
            f"{where} {name!r}: an external pod " + ("inside another pod" if frame.pod is not None or self._in_pod
                                                     else "without a body of its own")
            + " is not modelled aerodynamically; its parts are kept as point masses"
        )
        self._walk(elem, where, Frame(front, 0.0, frame.pod or name, None, radial))

    def _pod_body(self, elem: ET.Element, where: str, front: float, name: str, radial: float) -> None:
        """A pod with a body: its external parts placed from the pod's front (``Xb``), each
        with what is attached to it, built into a :class:`PodDesign` on the pod's own axis;
        its recovery devices (rocketsim's pods do not deploy) and pods inside it are mass."""
        host_parts, host_mounts = self._parts, self._mounts
        self._parts, self._mounts, self._in_pod = [], [], True
        pod_frame = Frame(front, 0.0)
        try:
            for child, cwhere in children(elem.find("AttachedParts"), f"{where}/AttachedParts"):
                try:
                    if self._removed(child, cwhere):
                        continue
                    if child.tag in EXTERNAL:
                        length = self.r.num(child, "Len", cwhere)
                        if length <= 0.0:
                            raise self.r.fail(f"{cwhere}/Len", "must be > 0 for an external part")
                        start = self._position(child, cwhere, pod_frame)
                        self._walk(child, cwhere, self._external(child, cwhere, start, length))
                    else:
                        self.attached(child, cwhere, pod_frame)
                except PartSkipped:
                    continue
            parts = recovery_as_mass(self._parts, f"{where} {name!r}", self.r.warnings)
        finally:
            self._parts, self._mounts, self._in_pod = host_parts, host_mounts, False
        if self.r.flag(elem, "Detachable", where, 0) == 1:
            self.r.warnings.append(f"{where} {name!r}: a detachable pod; imported as one that stays attached")
        self._pods.append(PodDesign(name, where, radial, tuple(parts)))

    def _subassembly(self, elem: ET.Element, where: str, front: float, frame: Frame) -> None:
        aft = frame.front + frame.length
        self._walk(elem, where, Frame(front, max(aft - front, 0.0), frame.pod, frame.mount, frame.radial))
