"""Read a Rocksim ``.rkt`` design (XML) into rocketsim parts.

Everything the file stores in its own units (mm, g, rad) goes through ONE table,
:data:`FIELD_UNITS` → :data:`UNIT_FACTORS`, into SI. Positions are resolved to "from the nose
tip of the stacked rocket to the part's foremost point" (``LocationMode`` 0: parent's front,
1: nose tip, 2: parent's aft end, positive forward, placing the part's aft end). Values are
never clamped: a negative length or a non-number is an :class:`~rocketsim.errors.InputError`
naming the file and the element path; parts the physics cannot represent are kept as mass
and reported in the design's ``warnings``. Two readings are not the stored value: a
``ChuteCount``/``StreamerCount`` below 1 is taken as 1 (the part is in the design), and a
computed field (``Calc*``, Rocksim's own result, not an input) that does not parse
(``nan.``) is read as absent; both are reported in ``warnings``, naming the part.

The XML is decoded and checked by :mod:`rocketsim.importers.ork_xml` (shared with the
OpenRocket importer): DTDs and entity declarations are refused after decoding, in any
encoding.

Mass and CG of every part are Rocksim's own: ``KnownMass``/``KnownCG`` when ``UseKnownCG``
is 1, else ``CalcMass``/``CalcCG`` (CG from the part's front). A part whose own CG under
rocketsim's rule (tubes, rings and cylinders at L/2, fins at the planform centroid) is not
Rocksim's, and every nose cone and transition (their CG depends on wall, shoulder and
construction, which rocketsim does not model), is written with mass 0 plus a point mass
at Rocksim's CG, so the airframe mass and CG are Rocksim's exactly.

Parts are built by :mod:`rocketsim.importers.rkt_parts`; :mod:`rocketsim.importers.design`
turns a design into a mission file.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path

from rocketsim.errors import InputError, Problem
from rocketsim.importers.ork_xml import safe_xml_root
from rocketsim.importers.rkt_design import (FIELD_UNITS, STAGE_ELEMENTS, UNIT_FACTORS, PartSkipped, Reader, RocksimDesign,
                                           StageDesign)
from rocketsim.values.mission import MassOverrides
from rocketsim.values.parts import Part
from rocketsim.values.stage_roles import ToolboxRole

def parse_rkt(path: str | Path) -> RocksimDesign:
    """Read and parse a Rocksim file. Raises :class:`InputError` (exit 2) on any problem."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError.single(path.name, "", f"cannot read the file ({exc.strerror or exc})") from None
    return parse_rkt_bytes(data, path.name)


def _xml_root(data: bytes, source: str) -> ET.Element:
    """The parsed document root, decoded and checked by :func:`safe_xml_root` (DTDs and
    entity declarations refused after decoding, whatever the encoding)."""
    root = safe_xml_root(data, source)
    if root.tag != "RockSimDocument":
        raise InputError.single(source, root.tag[:40], "not a Rocksim design (the root element is not <RockSimDocument>)")
    return root


def parse_rkt_bytes(data: bytes, source: str) -> RocksimDesign:
    """Parse the bytes of a ``.rkt`` file; ``source`` names it in messages."""
    return parse_rkt_root(_xml_root(data, source), source)


def parse_rkt_root(root: ET.Element, source: str) -> RocksimDesign:
    """Parse an already decoded and checked ``<RockSimDocument>``."""
    from rocketsim.importers.rkt_parts import StageWalker

    if root.tag != "RockSimDocument":
        raise InputError.single(source, root.tag[:40], "not a Rocksim design (the root element is not <RockSimDocument>)")
    design = root.find("DesignInformation/RocketDesign")
    if design is None:
        raise InputError.single(source, "RockSimDocument/DesignInformation/RocketDesign", "missing: no rocket design in the file")
    reader = Reader(source)
    try:
        count = reader.flag(design, "StageCount", "RocketDesign", 1)
    except PartSkipped:
        raise InputError(reader.problems) from None
    if not 1 <= count <= 3:
        raise InputError.single(source, "RocketDesign/StageCount", f"must be 1, 2 or 3, got {count}")
    stages = _read_stages(design, count, reader, StageWalker(reader))
    if reader.problems:
        raise InputError(reader.problems)
    motors = _stored_motor_names(root)
    stages = [replace(st, stored_motor=motors[i]) for i, st in enumerate(stages)]
    return RocksimDesign(
        name=reader.text(design, "Name") or Path(source).stem,
        source=source,
        stages=tuple(stages),
        warnings=tuple(reader.warnings),
        stored_cp=_stored_cp(design, count, reader),
        deploy_altitudes=_deploy_altitudes(design, reader),
        **_launch_settings(root, design, reader),
    )


def _read_stages(design: ET.Element, count: int, reader: Reader, walker) -> list[StageDesign]:
    """Walk the used ``StageNParts`` lists (top first), stacking stages nose to tail."""
    # the toolbox's names (one stage, two), and a middle stage between them for three
    upper, booster = ToolboxRole.UPPER.value, ToolboxRole.BOOSTER.value
    names = {1: (ToolboxRole.LONE_STAGE.value,), 2: (upper, booster), 3: (upper, "middle", booster)}[count]
    stages: list[StageDesign] = []
    front = 0.0
    for index, tag in enumerate(STAGE_ELEMENTS[:count]):
        where = f"RocketDesign/{tag}"
        element = design.find(tag)
        if element is None or len(element) == 0:
            reader.problems.append(Problem(reader.source, where, "missing or empty: the design has no parts here"))
            continue
        stage = walker.stage(element, where, names[index], front)
        stage = _with_stage_overrides(stage, design, index, reader)
        stages.append(stage)
        front += stage.length
    if not any(s.length > 0 for s in stages) and not reader.problems:
        reader.problems.append(Problem(reader.source, "RocketDesign", "no geometry: no nose cone, body tube or transition"))
    return stages


_STAGE_OVERRIDE_FIELDS = (("Stage3Mass", "Stage3CG"), ("Stage2Mass", "Stage2CGAlone"), ("Stage1Mass", "Stage1CGAlone"))


def _with_stage_overrides(stage: StageDesign, design: ET.Element, index: int, reader: Reader) -> StageDesign:
    """Apply Rocksim's whole-stage mass/CG override (``UseKnownMass`` = 1, values > 0).

    A stage CG is measured from that stage's own front (SCHEMA §3, inferred). Values stored
    with ``UseKnownMass`` = 0 are Rocksim's own leftovers: not applied, only reported.
    """
    mass_field, cg_field = _STAGE_OVERRIDE_FIELDS[index]
    try:
        use = reader.flag(design, "UseKnownMass", "RocketDesign", 0)
        mass = reader.num(design, mass_field, "RocketDesign", 0.0)
        cg = reader.num(design, cg_field, "RocketDesign", 0.0)
    except PartSkipped:
        return stage
    if mass <= 0.0 and cg <= 0.0:
        return stage
    if use != 1:
        reader.warnings.append(
            f"stage {stage.name!r}: Rocksim stored {mass_field} = {mass * 1e3:g} g, {cg_field} = {cg * 1e3:g} mm "
            "with UseKnownMass = 0; not applied as an override"
        )
        return stage
    overrides = MassOverrides(mass=mass if mass > 0.0 else None, cg=stage.front + cg if cg > 0.0 else None)
    return replace(stage, overrides=overrides)


def _stored_motor_names(root: ET.Element) -> tuple[str | None, ...]:
    """The motors of the first stored Rocksim simulation, per stage top first
    (``"Estes C6"``), or None per stage without one (SCHEMA §7)."""
    result = root.find("SimulationResultsList/SimulationResults")
    names: list[str | None] = []
    for tag in ("Stage3Engines", "Stage2Engines", "Stage1Engines"):
        engine = result.find(f"{tag}/EngineSet") if result is not None else None
        if engine is None:
            names.append(None)
            continue
        code = (engine.findtext("EngineCode") or "").strip()
        mfg = (engine.findtext("EngineMfg") or "").strip()
        names.append(f"{mfg} {code}".strip() or None)
    return tuple(names)


def _launch_settings(root: ET.Element, design: ET.Element, reader: Reader) -> dict[str, float | None]:
    """The launch guide's length (m; the design's ``LaunchGuideLength``, else the first
    stored simulation's ``LaunchGuideLen``, both mm) and the stored simulation's
    ``LaunchAngle`` (rad → degrees from vertical); None where the file has none."""
    result = root.find("SimulationResultsList/SimulationResults")
    out: dict[str, float | None] = {"rail_length": None, "rail_angle_deg": None}
    for elem, tag, where in ((design, "LaunchGuideLength", "RocketDesign"), (result, "LaunchGuideLen", "SimulationResults")):
        if elem is None or out["rail_length"] is not None:
            continue
        try:
            value = reader.raw(elem, tag, where, -1.0)
        except PartSkipped:
            reader.problems.pop()
            continue
        if value > 0.0:
            out["rail_length"] = value * UNIT_FACTORS["mm"]
    if result is not None:
        try:
            angle = math.degrees(reader.raw(result, "LaunchAngle", "SimulationResults", -100.0))
        except PartSkipped:
            reader.problems.pop()
            angle = -1.0
        if 0.0 <= angle <= 45.0:
            out["rail_angle_deg"] = angle
    return out


def _stored_cp(design: ET.Element, count: int, reader: Reader) -> tuple[float | None, ...]:
    """Rocksim's stored Barrowman CP per stack (m from the tip), slots 1..count."""
    text = reader.text(design, "BarromanXN")
    if not text:
        return ()
    values: list[float | None] = []
    for item in text.split(",")[1 : count + 1]:
        try:
            x = float(item) * UNIT_FACTORS[FIELD_UNITS["BarromanXN"]]
        except ValueError:
            x = float("nan")
        values.append(x if math.isfinite(x) and x > 0.0 else None)
    return tuple(values)


def _deploy_altitudes(design: ET.Element, reader: Reader) -> dict[int, float]:
    """Recovery events' ``DeployAltitude`` (> 0 only) by the linked part's ``SerialNo``."""
    found: dict[int, float] = {}
    for i, event in enumerate(design.findall("SimulationEventList/SimulationEvent")):
        where = f"RocketDesign/SimulationEventList/SimulationEvent[{i + 1}]"
        try:
            serial = reader.flag(event, "PartSerialNo", where, -1)
            altitude = reader.num(event, "DeployAltitude", where, 0.0)
        except PartSkipped:
            continue
        if serial >= 0 and altitude > 0.0:
            found[serial] = altitude
    return found
