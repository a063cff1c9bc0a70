"""Write a commented mission TOML (docs/mission.md) from an imported design.

The importers (Rocksim, OpenRocket) describe the mission as plain data, a
:class:`MissionPlan` of :class:`StagePlan` s holding :class:`PartEntry` s (a part type and
its TOML keys in the order written); this module only turns that into text. The text is
written by hand (tomli-w cannot write comments) and is TOML 1.0: parts are
``[[rocket.parts]]`` / ``[[stages.parts]]`` tables, each preceded by a comment naming the
design component it came from; motors an array of inline tables; the importer's warnings
are listed in the header. Values are SI (m, kg, m², s; angles in degrees), floats printed
with 9 significant digits.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

from rocketsim.mission.schema import FIN_PLANFORM_KEYS, FIN_SHAPE_KEYS
from rocketsim.values.parts import PART_TYPES, FinSet, Parachute, Part, file_keys

#: Part type → TOML keys of a part dataclass in the order written (``name`` is written
#: last, separately): the part's own keys (:func:`rocketsim.values.parts.file_keys`).
PART_KEYS: dict[str, tuple[str, ...]] = {
    kind: tuple(key.name for key in file_keys(kind) if key.name != "name") for kind in PART_TYPES
}


@dataclass(frozen=True)
class PartEntry:
    """One part: its ``type``, its TOML keys (in order) and the comment naming its origin."""

    type: str
    keys: dict[str, object]
    origin: str
    note: str = ""
    ref: str = ""  # the importer's own key for the component (not written)

    @property
    def mass(self) -> float:
        return float(self.keys.get("mass", 0.0) or 0.0)


@dataclass(frozen=True)
class StagePlan:
    """One stage: name, parts, motors (each a dict of motor keys), a comment on the motors,
    ``main_altitude`` (m AGL, None to omit), mass overrides, separation event, finish and
    aerodynamic overrides (dicts of TOML keys, None to omit)."""

    name: str
    parts: tuple[PartEntry, ...]
    motors: tuple[dict[str, object], ...] = ()
    motor_comments: tuple[str, ...] = ()
    main_altitude: float | None = None
    overrides: dict[str, float] | None = None
    separation: dict[str, object] | None = None
    finish: str | float | None = None
    aero: dict[str, object] | None = None
    #: Side boosters: ``{"radial_position": m, "count": n}`` (None: on the rocket's axis).
    side: dict[str, object] | None = None


@dataclass(frozen=True)
class MissionPlan:
    """A whole mission: where it came from, launch, atmosphere and the stages top first.
    ``staging`` is the toolbox's two-stage table (Rocksim), None for event-driven stages."""

    name: str
    origin: str
    stages: tuple[StagePlan, ...]
    warnings: tuple[str, ...] = ()
    launch: dict[str, object] = field(default_factory=lambda: {"rail_length": 6.0, "declination": 0.0, "bearing": 0.0})
    launch_comment: str = "defaults: edit for your launch (rail length m; declination from vertical and bearing, degrees)"
    atmosphere: dict[str, object] = field(default_factory=lambda: {"source": "isa"})
    atmosphere_comment: str = ""
    staging: dict[str, float] | None = None
    staging_comment: str = ""
    notes: tuple[str, ...] = ()


def toml_value(value: object) -> str:
    """A TOML 1.0 literal: bool, int, float (9 significant digits), str, list, dict (inline)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"cannot write the non-finite number {value!r} to a mission")
        text = f"{value:.9g}"
        if text in ("-0", "0"):
            return "0.0"
        return text if any(c in text for c in ".en") else text + ".0"
    if isinstance(value, str):
        # A JSON string is a TOML basic string, once DEL (which JSON leaves raw and TOML
        # forbids) is escaped too.
        return json.dumps(value, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return inline(value)
    raise TypeError(f"cannot write {type(value).__name__} to TOML")


def inline(pairs: dict[str, object]) -> str:
    """An inline table (keys with None values are left out)."""
    items = [f"{k} = {toml_value(v)}" for k, v in pairs.items() if v is not None]
    return "{ " + ", ".join(items) + " }" if items else "{}"


def comment(text: str) -> str:
    """One comment line; newlines in design text never break out of the comment, and the
    control characters TOML forbids in comments become ``?``."""
    clean = "".join("?" if (ord(ch) < 0x20 and ch not in "\t\n\r") or ord(ch) == 0x7f else ch for ch in str(text))
    return "# " + " ".join(clean.split())


def part_entry_of(part: Part, origin: str, note: str = "") -> PartEntry:
    """Describe a rocketsim Part dataclass through :data:`PART_KEYS`."""
    kind = part.type
    keys: dict[str, object] = {}
    skip: tuple[str, ...] = ()
    if isinstance(part, FinSet):  # each fin shape takes only its own planform keys
        skip = tuple(k for k in FIN_PLANFORM_KEYS if k not in FIN_SHAPE_KEYS[part.shape])
    for key in PART_KEYS[kind]:
        value = getattr(part, key)
        if value is None or key in skip:
            continue
        if key == "points":
            value = [[float(x), float(y)] for x, y in value]
        if isinstance(part, Parachute) and key == "cd_s" and part.cd is not None and part.area is not None:
            continue  # written as cd and area
        if key == "lag" and value == 0.0:
            continue
        if key == "cant" and value == 0.0:
            continue
        if key == "deploy":
            value = {"event": value.event, "altitude": value.altitude, "delay": value.delay or None}
        keys[key] = float(value) if isinstance(value, float) else value
    if part.name:
        keys["name"] = part.name
    return PartEntry(kind, keys, origin, note)


def part_lines(entry: PartEntry, table: str) -> list[str]:
    """The comment and ``[[table]]`` block for one part."""
    lines = ["", comment(entry.origin + (f" -- {entry.note}" if entry.note else "")), f"[[{table}]]",
             f"type = {toml_value(entry.type)}"]
    for key, value in entry.keys.items():
        if value is None:
            continue
        lines.append(f"{key} = {toml_value(value)}")
    return lines


def _stage_body(plan: StagePlan, staged: bool) -> list[str]:
    lines: list[str] = []
    if plan.finish is not None:
        lines.append(f"finish = {toml_value(plan.finish)}")
    if plan.separation is not None:
        lines.append(f"separation = {inline(plan.separation)}")
    for key, value in (plan.side or {}).items():
        lines.append(f"{key} = {toml_value(value)}")
    lines += [comment(c) for c in plan.motor_comments]
    if plan.motors:
        lines.append("motors = [")
        lines += [f"  {inline(m)}," for m in plan.motors]
        lines.append("]")
    if plan.overrides:
        lines.append(comment("the design's own override of the airframe without motors (mass kg, CG m from the nose tip)"))
        lines.append(f"overrides = {inline(plan.overrides)}")
    if plan.aero:
        lines.append(f"aero = {inline(plan.aero)}")
    if staged:
        lines.append(f"recovery = {inline({'main_altitude': float(plan.main_altitude or 0.0)})}")
    return lines


def mission_toml(plan: MissionPlan) -> str:
    """The whole mission file. One stage → ``[rocket]``; several → ``[[stages]]`` top
    first (with the toolbox's ``[staging]`` table when ``plan.staging`` is given)."""
    lines = [
        comment(f"rocketsim mission imported from {plan.origin} ({plan.name})."),
        comment("SI units; positions are m from the nose tip of the stacked rocket to each part's foremost point."),
        comment("Each part below names the design component it came from. Check the launch settings and the warnings."),
    ]
    lines += [comment(n) for n in plan.notes]
    if plan.warnings:
        lines.append(comment("Importer warnings:"))
        lines += [comment(f"  - {w}") for w in plan.warnings]
    lines += ["", "[mission]", f"name = {toml_value(plan.name)}", "", "[launch]"]
    if plan.launch_comment:
        lines.append(comment(plan.launch_comment))
    lines += [f"{k} = {toml_value(v)}" for k, v in plan.launch.items() if v is not None]
    lines += ["", "[atmosphere]"]
    if plan.atmosphere_comment:
        lines.append(comment(plan.atmosphere_comment))
    lines += [f"{k} = {toml_value(v)}" for k, v in plan.atmosphere.items() if v is not None]
    if len(plan.stages) == 1:
        stage = plan.stages[0]
        lines += ["", "[rocket]", *_stage_body(stage, staged=False)]
        for entry in stage.parts:
            lines += part_lines(entry, "rocket.parts")
        if stage.main_altitude is not None:
            lines += ["", "[recovery]", comment("m above the pad at which the main opens; the drogue opens at apogee"),
                      f"main_altitude = {toml_value(float(stage.main_altitude))}"]
        return "\n".join(lines) + "\n"
    if plan.staging is not None:
        lines += ["", "[staging]"]
        if plan.staging_comment:
            lines.append(comment(plan.staging_comment))
        lines += [f"{k} = {toml_value(float(v))}" for k, v in plan.staging.items()]
    for stage in plan.stages:
        lines += ["", "[[stages]]", f"name = {toml_value(stage.name)}", *_stage_body(stage, staged=True)]
        for entry in stage.parts:
            lines += part_lines(entry, "stages.parts")
    return "\n".join(lines) + "\n"


def part_count(plan: MissionPlan) -> int:
    return sum(len(s.parts) for s in plan.stages)
