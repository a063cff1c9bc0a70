"""Load a mission TOML file into the validated :class:`~rocketsim.mission.model.Mission`.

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
from rocketsim.mission.checks import physics_problems
from rocketsim.mission.errors import validation_problems
from rocketsim.mission.model import (
    AeroOverrides,
    AtmosphereSpec,
    ConstantWind,
    Launch,
    MassOverrides,
    Mission,
    Recovery,
    Site,
    Stage,
    Staging,
)
from rocketsim.rocket import parts as p
from rocketsim.rocket.motor import MotorMount

PART_SCHEMAS: dict[str, type[BaseModel]] = {
    "nose": s.NoseSchema,
    "cylinder": s.CylinderSchema,
    "tube": s.TubeSchema,
    "cone_transition": s.ConeTransitionSchema,
    "point_mass": s.PointMassSchema,
    "parachute": s.ParachuteSchema,
    "finset": s.FinSetSchema,
}
_ALL_SCHEMAS = [
    s.MissionSchema, s.MissionInfoSchema, s.LaunchSchema, s.SiteSchema, s.AtmosphereSchema, s.WindSchema,
    s.StageSchema, s.MotorSchema, s.AeroSchema, s.OverridesSchema, s.RecoverySchema, s.StagingSchema,
    s.MonteSchema, *PART_SCHEMAS.values(),
]


def load_mission(path: str | Path) -> Mission:
    """Read, validate and resolve a mission file. Raises :class:`InputError` (exit 2)."""
    path = Path(path)
    source = path.name
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError.single(source, "", f"no such mission file ({path})") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(source, "", f"cannot read the file: {exc}") from None
    return parse_mission(text, source=source, base_dir=path.parent, path=path)


def parse_mission(text: str, source: str = "mission.toml", base_dir: Path | None = None, path: Path | None = None) -> Mission:
    """Validate mission TOML text; paths inside resolve against ``base_dir``."""
    base_dir = base_dir or Path.cwd()
    data = _parse_toml(text, source)
    try:
        validated = s.MissionSchema.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_problems(exc, source, data, PART_SCHEMAS, _ALL_SCHEMAS, s.MissionSchema)) from None
    problems = _structure_problems(validated, source) + _missing_files(validated.atmosphere, source, base_dir)
    if problems:
        raise InputError(problems)
    stages, problems = _build_stages(validated, source, base_dir)
    problems += physics_problems(stages, validated, source)
    if problems:
        raise InputError(problems)
    return Mission(
        name=validated.mission.name or (path.stem if path else "mission"),
        launch=_launch(validated.launch),
        atmosphere=_atmosphere(validated.atmosphere, base_dir),
        stages=tuple(stages),
        staging=Staging(validated.staging.separation_time, validated.staging.ignition_delay) if validated.staging else None,
        monte=validated.monte.model_dump(exclude_none=True) if validated.monte else None,
        path=path,
    )


def _parse_toml(text: str, source: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        match = re.search(r"\(at line (\d+), column (\d+)\)", message)
        where = f"line {match.group(1)}" if match else ""
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", message)
        message = message.replace("at end of document", "").strip() or "invalid TOML"
        raise InputError.single(source, where, f"TOML syntax error: {message[0].lower()}{message[1:]}") from None


def _structure_problems(m: s.MissionSchema, source: str) -> list[Problem]:
    problems: list[Problem] = []
    if m.rocket is None and m.stages is None:
        problems.append(Problem(source, "rocket", "a mission needs a [rocket] table (or [[stages]] for a staged rocket)"))
    if m.rocket is not None and m.stages is not None:
        problems.append(Problem(source, "stages", "give either [rocket] or [[stages]], not both"))
    if m.stages is not None:
        if len(m.stages) < 2:
            problems.append(Problem(source, "stages", f"a staged mission needs at least 2 stages, got {len(m.stages)}"))
        if m.staging is None:
            problems.append(Problem(source, "staging", "a staged mission needs a [staging] table with separation_time"))
        if m.recovery is not None:
            problems.append(Problem(source, "recovery", "staged missions give recovery per stage: [[stages]] recovery = { main_altitude = ... }"))
        if m.stages and m.stages[-1].motor is None:
            problems.append(Problem(source, f"stages[{len(m.stages) - 1}].motor", "the bottom stage (booster) needs a motor"))
    if m.rocket is not None and m.staging is not None:
        problems.append(Problem(source, "staging", "[staging] only goes with [[stages]]"))
    problems += _atmosphere_problems(m, source)
    return problems


#: What each atmosphere source needs besides its name (DESIGN §5).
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


def _part(schema_part: BaseModel) -> p.Part:
    d = schema_part.model_dump()
    kind = d.pop("type")
    if kind == "parachute":
        cd, area, cd_s = d.pop("cd"), d.pop("area"), d.pop("cd_s")
        return p.Parachute(cd_s=cd_s if cd_s is not None else cd * area, cd=cd, area=area, **d)
    return p.PART_TYPES[kind](**d)


def _assign_roles(parts: list[p.Part], where: str, source: str) -> tuple[list[p.Part], list[Problem]]:
    """Give every parachute a role: stated roles win; otherwise the foremost listed
    unroled chute is the drogue and the next the main (manual §1.2.2, §1.1.1)."""
    chutes = [i for i, q in enumerate(parts) if isinstance(q, p.Parachute)]
    problems: list[Problem] = []
    stated = [parts[i].role for i in chutes if parts[i].role is not None]
    free = [r for r in ("drogue", "main") if r not in stated]
    out = list(parts)
    for i in chutes:
        if out[i].role is None:
            if not free:
                problems.append(Problem(source, f"{where}[{i}].role", "more than two parachutes: say which is the drogue and which the main"))
                continue
            out[i] = _replace_role(out[i], free.pop(0))
    roles = [out[i].role for i in chutes]
    for role in ("drogue", "main"):
        if roles.count(role) > 1:
            problems.append(Problem(source, where, f"more than one {role} parachute"))
    return out, problems


def _replace_role(chute: p.Parachute, role: str) -> p.Parachute:
    from dataclasses import replace

    return replace(chute, role=role)


def _build_stages(m: s.MissionSchema, source: str, base_dir: Path) -> tuple[list[Stage], list[Problem]]:
    if m.rocket is not None:
        entries = [("rocket", m.rocket, "main", m.recovery or s.RecoverySchema())]
    else:
        entries = [(f"stages[{i}]", st, st.name or f"stage {i + 1}", st.recovery) for i, st in enumerate(m.stages or [])]
    stages: list[Stage] = []
    problems: list[Problem] = []
    for where, st, name, recovery in entries:
        parts = [_part(q) for q in st.parts]
        parts, role_problems = _assign_roles(parts, f"{where}.parts", source)
        problems += role_problems
        mount = None
        if st.motor is not None:
            try:
                motor = _resolve_motor(st.motor.name, base_dir / st.motor.file if st.motor.file else None, base_dir)
                mount = MotorMount(motor, st.motor.position)
            except InputError as exc:
                key = "name" if st.motor.name is not None else "file"
                problems += [Problem(source, f"{where}.motor.{key}", pr.message) for pr in exc.problems]
        aero = AeroOverrides(
            cd=st.aero.cd,
            cd_mach=tuple(tuple(r) for r in st.aero.cd_mach) if st.aero.cd_mach else None,
            cd_mach_power_on=tuple(tuple(r) for r in st.aero.cd_mach_power_on) if st.aero.cd_mach_power_on else None,
            cna=st.aero.cna,
            xcp=st.aero.xcp,
        )
        ov = st.overrides
        overrides = MassOverrides(ov.mass, ov.cg, ov.ixx, ov.izz) if ov else None
        stages.append(Stage(name, tuple(parts), mount, Recovery(recovery.main_altitude), aero, overrides))
    return stages, problems


def _resolve_motor(name: str | None, file: Path | None, base_dir: Path):
    """A motor by name (shipped motors/, or a motors/ folder beside the mission) or file."""
    from rocketsim.rocket.motor_library import find_motor, load_motor_file

    if file is not None:
        if not file.is_file():
            raise InputError.single(file.name, "", f"no such motor file ({file})")
        loaded = load_motor_file(file)
        if isinstance(loaded, (list, tuple)):
            if len(loaded) != 1:
                raise InputError.single(file.name, "", f"holds {len(loaded)} motors; give a file with one")
            loaded = loaded[0]
        return loaded
    local = base_dir / "motors"
    return find_motor(name, search_dirs=[local] if local.is_dir() else None)
