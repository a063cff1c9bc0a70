"""The Rocksim design as read: its value types (stages, parts, pods, motor mounts) and the
:class:`Reader` of one ``.rkt`` element's fields in SI (every stored unit goes through
:data:`FIELD_UNITS` → :data:`UNIT_FACTORS`; the checks it shares with the OpenRocket
reader are :class:`~rocketsim.importers.xml_values.XmlValues`). :mod:`rocketsim.importers.rkt` parses a file
into these; :mod:`rocketsim.importers.rkt_parts` builds the parts.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import ClassVar

from rocketsim.errors import InputError
from rocketsim.importers.xml_values import Skip, XmlValues, text_of
from rocketsim.values.mission import MassOverrides
from rocketsim.values.parts import Part

#: File unit → SI factor.
UNIT_FACTORS: dict[str, float] = {"mm": 1e-3, "g": 1e-3, "m": 1.0, "rad": 1.0, "1": 1.0}

#: Rocksim field → the unit it is stored in (Rocksim stores lengths in mm and masses in g).
#: Fields not listed are unitless.
FIELD_UNITS: dict[str, str] = {
    **{k: "mm" for k in (
        "Len", "OD", "ID", "BaseDia", "FrontDia", "RearDia", "Xb", "KnownCG", "CalcCG", "RadialLoc",
        "RootChord", "TipChord", "SemiSpan", "SweepDistance", "Thickness", "Dia", "SpillHoleDia",
        "Width", "MotorDia", "EngineOverhang", "Stage3CG", "Stage2CGAlone", "Stage1CGAlone", "WallThickness",
    )},
    **{k: "g" for k in ("KnownMass", "CalcMass", "Stage3Mass", "Stage2Mass", "Stage1Mass")},
    # Rocket-level BarromanXN list is mm; DeployAltitude: m (inferred, no example > 0).
    "BarromanXN": "mm",
    "DeployAltitude": "m",
    "RadialAngle": "rad",
}

STAGE_ELEMENTS: tuple[str, ...] = ("Stage3Parts", "Stage2Parts", "Stage1Parts")  # top stage first


@dataclass(frozen=True)
class ImportedPart:
    """One rocketsim part and where it came from: the Rocksim part name and element,
    Rocksim's ``SerialNo`` (links recovery events) and a note for the TOML comment."""

    part: Part
    rocksim_name: str
    element: str
    serial: int | None = None
    note: str = ""


@dataclass(frozen=True)
class MotorMountInfo:
    """A Rocksim motor mount: its name, front/aft (m from the nose tip), where an
    engine block inside it stops the motor's forward end (None if it has none), and how
    far the motor sticks out of its aft end (``EngineOverhang``, m)."""

    name: str
    front: float
    aft: float
    block_aft: float | None = None
    overhang: float = 0.0


@dataclass(frozen=True)
class PodDesign:
    """One Rocksim ``ExternalPod`` with a body of its own: its parts on the pod's own axis
    (positions from the stacked nose tip), that axis ``radial`` m from the rocket's."""

    name: str
    where: str
    radial: float
    parts: tuple[ImportedPart, ...]


@dataclass(frozen=True)
class StageDesign:
    """One stage of the design. ``front``/``length``: m, the stage's external parts only;
    ``pods``: its external pods that have a body (the others are mass among ``parts``)."""

    name: str
    parts: tuple[ImportedPart, ...]
    front: float
    length: float
    overrides: MassOverrides | None = None
    mounts: tuple[MotorMountInfo, ...] = ()
    stored_motor: str | None = None
    pods: tuple[PodDesign, ...] = ()


@dataclass(frozen=True)
class RocksimDesign:
    """A parsed Rocksim design: stages top first, positions from the stacked nose tip.

    ``stored_cp`` holds Rocksim's Barrowman CP (m from the tip) for the stacks "top stage
    alone", "top two", "all three" where stored; ``deploy_altitudes`` maps a recovery
    part's ``SerialNo`` to its event's ``DeployAltitude`` (m, only values > 0).
    """

    name: str
    source: str
    stages: tuple[StageDesign, ...]
    warnings: tuple[str, ...]
    stored_cp: tuple[float | None, ...] = ()
    deploy_altitudes: dict[int, float] = field(default_factory=dict)
    rail_length: float | None = None
    rail_angle_deg: float | None = None


class PartSkipped(Skip):
    """Raised inside a part builder after its problem was recorded; the walk goes on."""


class Reader(XmlValues):
    """Reads numbers and flags from one Rocksim file in SI, recording problems and warnings
    (per call of :func:`~rocketsim.importers.rkt.parse_rkt_bytes`; nothing global). Adds to
    :class:`XmlValues` the stored units (:data:`FIELD_UNITS`) and Rocksim's computed fields."""

    skip: ClassVar[type[Skip]] = PartSkipped

    def raw(self, elem: ET.Element, name: str, where: str, default: float | None = None) -> float:
        """A field as a finite number in the file's own unit (``default`` when absent).

        Rocksim's computed fields (``Calc*``: its own results, not inputs) that do not parse
        (``nan.``) are ignored with a warning and read as absent."""
        text = text_of(elem, name) or ""
        if text and name.startswith("Calc"):
            try:
                value = float(text)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                self.warnings.append(f"{where}/{name}: Rocksim's computed value {text[:40]!r} is not a number; ignored")
                text = ""
        if not text:
            if default is None:
                raise self.fail(f"{where}/{name}", "missing (a design needs its geometry; is this a stripped file?)")
            return default
        value = self.parse(text, f"{where}/{name}")
        if abs(value) > 1e9:  # mm or g: a million km or a thousand tonnes is no design
            raise self.fail(f"{where}/{name}", f"absurd value {value:g}; not a real design")
        return value

    def num(self, elem: ET.Element, name: str, where: str, default: float | None = None, *, nonneg: bool = True) -> float:
        """A field converted to SI through :data:`FIELD_UNITS` (``default``, when the field is
        absent, is in SI already); negative values are an error when ``nonneg`` (never
        clamped)."""
        value = self.raw(elem, name, where, None if default is None else math.inf)
        if value == math.inf:  # absent (or an ignored computed field): the default, already SI
            return float(default)
        unit = FIELD_UNITS.get(name, "1")
        if nonneg:
            self.at_least(value, 0.0, f"{where}/{name}", unit)
        return value * UNIT_FACTORS[unit]

    def flag(self, elem: ET.Element, name: str, where: str, default: int = 0) -> int:
        """An integer code or flag (``ShapeCode``, ``LocationMode``, ``UseKnownCG``...)."""
        return self.whole(self.raw(elem, name, where, float(default)), f"{where}/{name}")

    def text(self, elem: ET.Element, name: str, default: str = "") -> str:
        """A text field (CDATA included), stripped."""
        found = text_of(elem, name)
        return default if found is None else found
