"""Load a mission TOML file into the validated :class:`~rocketsim.values.mission.Mission`.

Three passes, each collecting every problem before raising one
:class:`~rocketsim.errors.InputError`: TOML syntax, the schema (types, ranges, unknown
keys), then physics (``rocketsim.mission.checks``) and motor look-up. Relative paths in the
mission (motor, atmosphere and weather files) resolve against the mission file's folder.
"""

from __future__ import annotations

import re
import tomllib
from datetime import date, datetime
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from rocketsim.errors import InputError, Problem
from rocketsim.mission import schema as s
from rocketsim.mission.checks import design_warnings, physics_problems
from rocketsim.mission.problems import validation_problems
from rocketsim.mission.plausibility import suspect_input_warnings
from rocketsim.values.mission import (
    AtmosphereSpec,
    ConstantWind,
    Launch,
    Mission,
    SafetyThresholds,
    Site,
    Staging,
)
from rocketsim.mission.stages import build_stages, fold_pods, resolve_motor, stage_names

PART_SCHEMAS: dict[str, type[BaseModel]] = {
    "nose": s.NoseSchema,
    "cylinder": s.CylinderSchema,
    "tube": s.TubeSchema,
    "transition": s.TransitionSchema,
    "cone_transition": s.ConeTransitionSchema,
    "point_mass": s.PointMassSchema,
    "parachute": s.ParachuteSchema,
    "streamer": s.StreamerSchema,
    "finset": s.FinSetSchema,
    "launch_lug": s.LaunchLugSchema,
    "rail_button": s.RailButtonSchema,
    "tube_fins": s.TubeFinsSchema,
}
_ALL_SCHEMAS = [
    s.MissionSchema, s.MissionInfoSchema, s.LaunchSchema, s.SiteSchema, s.AtmosphereSchema, s.WindSchema,
    s.StageSchema, s.MotorSchema, s.IgnitionSchema, s.SeparationSchema, s.DeploySchema, s.AeroSchema,
    s.OverridesSchema, s.RecoverySchema, s.StagingSchema, s.SafetySchema, s.MonteSchema, *PART_SCHEMAS.values(),
]

#: Kept for importers that resolved motors through the loader.
_resolve_motor = resolve_motor


def load_mission(path: str | Path, *, motor_optional: bool = False) -> Mission:
    """Read, validate and resolve a mission file. Raises :class:`InputError` (exit 2).

    ``motor_optional``: a rocket without a motor is accepted (``rocketsim info`` reports the
    dry rocket of a design before its motor is chosen); flying one stays an error."""
    path = Path(path)
    source = path.name
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        hint = ""
        if path.name == "mission.toml":  # the default a command reads when no MISSION is given
            where = "" if str(path) == "mission.toml" else f" {path}"
            hint = f"; write one with `rocketsim init{where}`, or name the mission file to use"
        raise InputError.single(source, "", f"no such mission file ({path}){hint}") from None
    except OSError as exc:
        raise InputError.single(source, "", f"cannot read the file: {exc}") from None
    from rocketsim.formats.textdecode import decode_text

    # UTF-8 (TOML's encoding), or UTF-16/32 with a byte-order mark; anything else one line
    text = decode_text(data, source, "mission")
    return parse_mission(text, source=source, base_dir=path.parent, path=path, motor_optional=motor_optional)


def parse_mission(text: str, source: str = "mission.toml", base_dir: Path | None = None, path: Path | None = None,
                  *, motor_optional: bool = False) -> Mission:
    """Validate mission TOML text; paths inside resolve against ``base_dir``."""
    base_dir = base_dir or Path.cwd()
    data = _parse_toml(text, source)
    missing_fin_keys = fin_keys_missing(data, source)
    try:
        validated = s.MissionSchema.model_validate(data)
    except ValidationError as exc:
        problems = validation_problems(exc, source, data, PART_SCHEMAS, _ALL_SCHEMAS, s.MissionSchema)
        known = {pr.where for pr in problems}
        raise InputError(problems + [pr for pr in missing_fin_keys if pr.where not in known]) from None
    if missing_fin_keys:
        raise InputError(missing_fin_keys)
    problems = _structure_problems(validated, source) + _missing_files(validated.atmosphere, source, base_dir)
    if motor_optional:
        problems = [pr for pr in problems if pr.message != _NO_BOOSTER_MOTOR]
    if problems:
        raise InputError(problems)
    stages, problems = build_stages(validated, source, base_dir)
    problems = _without_consequences(problems + physics_problems(stages, validated, source))
    rocket = validated.rocket
    if rocket is not None and rocket.motor is None and not rocket.motors and not motor_optional:
        problems.append(Problem(source, "rocket.motor", 'the rocket has no motor: give motor = { name = "K660", position = ... } (or motors = [...])'))
    if problems:
        raise InputError(problems)
    safety = validated.safety
    stages = fold_pods(stages)
    return Mission(
        name=validated.mission.name or (path.stem if path else "mission"),
        launch=_launch(validated.launch),
        atmosphere=_atmosphere(validated.atmosphere, base_dir),
        stages=tuple(stages),
        staging=Staging(validated.staging.separation_time, validated.staging.ignition_delay) if validated.staging else None,
        monte=validated.monte.model_dump(exclude_none=True) if validated.monte else None,
        path=path,
        safety=SafetyThresholds(safety.min_static_margin, safety.min_rail_exit_speed, safety.max_deployment_speed,
                                safety.max_landing_speed, safety.max_deployment_climb),
        unnamed_stages=stage_names(validated)[1],
        notes=tuple(design_warnings(stages) + suspect_input_warnings(stages, validated.launch.rail_length)),
    )


#: The key path of a motor that could not be found or read: its stage's prefix, group 1.
_MOTOR_KEY = re.compile(r"^(.*)\.motors?(?:\[\d+\])?\.(?:name|file)$")


def _without_consequences(problems: list[Problem]) -> list[Problem]:
    """The problems without those that follow from a motor that could not be found: a
    stage whose motor is unknown was checked without it ("deploy event 'ejection' needs a
    motor in this stage"), which would only mislead. The motor's own line stays."""
    failed = {m.group(1) for pr in problems if (m := _MOTOR_KEY.match(pr.where))}
    if not failed:
        return problems
    return [pr for pr in problems if _MOTOR_KEY.match(pr.where)
            or not any(pr.where == f or pr.where.startswith(f + ".") for f in failed)]


def fin_keys_missing(data: dict[str, Any], source: str) -> list[Problem]:
    """Planform keys a fin set's shape needs and the file lacks, one Problem per key.

    Read from the raw TOML so they are reported together with the schema's own errors
    (a mistyped ``spann`` is both an unknown key and a missing ``span``)."""
    tables: list[tuple[str, Any]] = []
    if isinstance(data.get("rocket"), dict):
        tables.append(("rocket", data["rocket"]))
    if isinstance(data.get("stages"), list):
        tables += [(f"stages[{i}]", st) for i, st in enumerate(data["stages"]) if isinstance(st, dict)]
    problems: list[Problem] = []
    for where, table in tables:
        parts = table.get("parts")
        if not isinstance(parts, list):
            continue
        for i, part in enumerate(parts):
            if not isinstance(part, dict) or part.get("type") != "finset":
                continue
            shape = part.get("shape", "trapezoidal")
            needs = s.FIN_SHAPE_KEYS.get(shape, ()) if isinstance(shape, str) else ()
            problems += [Problem(source, f"{where}.parts[{i}].{k}", "missing required key") for k in needs if k not in part]
    return problems


#: Deepest nesting of arrays and tables a mission may use. Real missions nest 3–4 levels
#: ([rocket] parts = [ { points = [[x, y], ...] } ]); tomllib recurses once per level, so
#: thousands of levels would exhaust the interpreter's stack (RecursionError) instead of
#: giving a clean error, and anything deep that does parse would fail later in validation.
MAX_TOML_DEPTH = 64


def _parse_toml(text: str, source: str) -> dict[str, Any]:
    try:
        data = tomllib.loads(text)
    except RecursionError:
        raise InputError.single(source, _deep_line(text, MAX_TOML_DEPTH), "arrays or tables are nested too deeply "
                                f"(more than {MAX_TOML_DEPTH} levels); a mission needs at most a few") from None
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        match = re.search(r"\(at line (\d+), column (\d+)\)", message)
        where = f"line {match.group(1)}" if match else ""
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", message)
        message = message.replace("at end of document", "").strip() or "invalid TOML"
        raise InputError.single(source, where, f"TOML syntax error: {message[0].lower()}{message[1:]}") from None
    path = _too_deep(data, MAX_TOML_DEPTH)
    if path is not None:
        raise InputError.single(source, path, f"arrays or tables are nested too deeply (more than {MAX_TOML_DEPTH} "
                                "levels); a mission needs at most a few")
    return data


def _deep_line(text: str, limit: int) -> str:
    """``line N`` where brackets first nest deeper than ``limit`` (strings and comments
    skipped roughly: enough to point at the faulty line)."""
    depth, quote, comment, line = 0, "", False, 1
    for ch in text:
        if ch == "\n":
            line, comment = line + 1, False
        elif comment:
            continue
        elif quote:
            quote = "" if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            comment = True
        elif ch in "[{":
            depth += 1
            if depth > limit:
                return f"line {line}"
        elif ch in "]}":
            depth -= 1
    return "line 1"


def _too_deep(data: Any, limit: int) -> str | None:
    """The top-level key under which ``data`` nests deeper than ``limit`` levels, else None
    (iterative: no recursion, whatever the depth)."""
    stack: list[tuple[Any, str, int]] = [(v, str(k), 1) for k, v in data.items()]
    while stack:
        node, key, depth = stack.pop()
        if depth > limit:
            return key
        if isinstance(node, dict):
            stack.extend((v, key, depth + 1) for v in node.values())
        elif isinstance(node, list):
            stack.extend((v, key, depth + 1) for v in node)
    return None


def _structure_problems(m: s.MissionSchema, source: str) -> list[Problem]:
    problems: list[Problem] = []
    if m.rocket is None and m.stages is None:
        problems.append(Problem(source, "rocket", "a mission needs a [rocket] table (or [[stages]] for a staged rocket)"))
    if m.rocket is not None and m.stages is not None:
        problems.append(Problem(source, "stages", "give either [rocket] or [[stages]], not both"))
    if m.stages is not None:
        problems += _stages_problems(m, source)
    if m.rocket is not None and m.staging is not None:
        problems.append(Problem(source, "staging", "[staging] only goes with [[stages]]"))
    problems += _atmosphere_problems(m, source)
    return problems


_NO_BOOSTER_MOTOR = "the bottom stage (booster) needs a motor"


def _stages_problems(m: s.MissionSchema, source: str) -> list[Problem]:
    """Structure of ``[[stages]]``: at least two, a separation rule for every stage below
    the top, recovery per stage, a motor in the bottom stage."""
    stages = m.stages or []
    problems: list[Problem] = []
    if len(stages) < 2:
        problems.append(Problem(source, "stages", f"a staged mission needs at least 2 stages, got {len(stages)}"))
    if m.recovery is not None:
        problems.append(Problem(source, "recovery", "staged missions give recovery per stage: [[stages]] recovery = { main_altitude = ... }"))
    axial = [i for i, st in enumerate(stages) if not st.radial_position]
    has_motor = [st.motor is not None or bool(st.motors) for st in stages]
    if axial and not has_motor[axial[-1]] and not any(has_motor[i] for i in range(len(stages)) if i not in axial):
        problems.append(Problem(source, f"stages[{axial[-1]}].motor", _NO_BOOSTER_MOTOR))
    if stages and stages[0].separation is not None:
        problems.append(Problem(source, "stages[0].separation", "the top stage separates from nothing: separation goes on the stages below it"))
    # Side boosters (radial_position > 0) without a separation stay attached (pods).
    separated = [st.separation is not None or bool(st.radial_position) for st in stages[1:]]
    if m.staging is not None:
        if len(stages) != 2:
            problems.append(Problem(source, "staging", f"[staging] is the toolbox's two-stage table; with {len(stages)} stages give each stage below the top its own separation = {{ event = ... }}"))
        if any(separated):
            problems.append(Problem(source, "staging", "give either [staging] separation_time or separation = { ... } on the stages, not both"))
    elif len(stages) >= 2:
        for i, has in enumerate(separated, start=1):
            if not has:
                problems.append(Problem(source, "staging" if len(stages) == 2 else f"stages[{i}].separation",
                                        "a staged mission needs a [staging] table with separation_time, or separation = "
                                        "{ event = \"burnout\" | \"time\" | \"altitude\", ... } on each stage below the top"))
    return problems


#: What each atmosphere source needs besides its name (docs/atmosphere.md).
_SOURCE_NEEDS: dict[str, tuple[str, ...]] = {
    "isa": (),
    "table": ("file",),
    "f214": ("file",),
    "sounding": ("file",),
    "era5": ("file", "time", "site"),
    "metoffice": ("files", "time", "site"),
    "pp": ("files", "time", "site"),
}


def _atmosphere_problems(m: s.MissionSchema, source: str) -> list[Problem]:
    a = m.atmosphere
    problems: list[Problem] = []
    for need in _SOURCE_NEEDS[a.source]:
        if need == "site":
            if m.launch.site.latitude is None or m.launch.site.longitude is None:
                problems.append(Problem(source, "launch.site", f"atmosphere source {a.source!r} needs the site's latitude and longitude"))
        elif getattr(a, need) is None:
            problems.append(Problem(source, f"atmosphere.{need}", f"atmosphere source {a.source!r} needs {need}"))
    if a.source == "metoffice" and a.files is not None and not isinstance(a.files, dict):
        problems.append(Problem(source, "atmosphere.files", "source 'metoffice' needs files = { u, v, p_rho, p_theta, p_surface, temperature }"))
    if a.source == "pp" and isinstance(a.files, dict):
        problems.append(Problem(source, "atmosphere.files", "source 'pp' needs files = [ \"a.pp\", ... ]"))
    return problems


def _missing_files(a: s.AtmosphereSchema, source: str, base_dir: Path) -> list[Problem]:
    """Weather files named in ``[atmosphere]`` that do not exist (relative to the mission)."""
    named: list[tuple[str, str]] = []
    if a.file is not None:
        named.append(("atmosphere.file", a.file))
    if isinstance(a.files, dict):
        named += [(f"atmosphere.files.{key}", value) for key, value in a.files.items()]
    elif isinstance(a.files, list):
        named += [(f"atmosphere.files[{i}]", value) for i, value in enumerate(a.files)]
    return [Problem(source, where, f"no such file ({base_dir / name})") for where, name in named
            if not (base_dir / name).is_file()]


def _launch(l: s.LaunchSchema) -> Launch:
    site = Site(l.site.latitude, l.site.longitude, l.site.altitude)
    return Launch(l.rail_length, l.declination, l.bearing, site)


def _atmosphere(a: s.AtmosphereSchema, base_dir: Path) -> AtmosphereSpec:
    files: dict[str, Path] | tuple[Path, ...] | None = None
    if isinstance(a.files, dict):
        files = {k: base_dir / v for k, v in a.files.items()}
    elif isinstance(a.files, list):
        files = tuple(base_dir / v for v in a.files)
    time = a.time
    if isinstance(time, date) and not isinstance(time, datetime):
        time = datetime(time.year, time.month, time.day)
    wind = ConstantWind(a.wind.speed, a.wind.from_) if a.wind else None
    return AtmosphereSpec(a.source, base_dir / a.file if a.file else None, files, time, wind)
