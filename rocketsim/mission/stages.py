"""Build the stages of a mission from its validated schema (docs/mission.md).

The loader calls :func:`build_stages` after the schema has passed. It turns each
``[rocket]`` / ``[[stages]]`` table into a :class:`~rocketsim.values.mission.Stage`:
parts (finish names resolved to roughness heights, fin outlines reduced to their
equivalent trapezoid, streamer and parachute drag areas), motor mounts with their
ignition events (the toolbox's ``[staging]`` table turned into the booster's separation
and the upper motors' ignition), stage names, and recovery-device roles. Every problem is
collected with its key path; none is raised here.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
from pydantic import BaseModel

from rocketsim.errors import InputError, Problem
from rocketsim.formats.motor_delays import is_adjustable_name, parse_delays, split_name_delay
from rocketsim.mission import schema as s
from rocketsim.values.mission import DEFAULT_FINISH_M, AeroOverrides, MassOverrides, PodSet, Recovery, Separation, Stage
from rocketsim.body import geometry
from rocketsim.values import parts as p
from rocketsim.values.motor import Ignition, MotorMount
from rocketsim.values.stage_roles import numbered_stage_name, unnamed_stage_names

#: An ejection charge that never fires (a plugged motor), s.
PLUGGED = float("inf")


def finish_m(value: str | float | None, default: float) -> float:
    """A finish name (``schema.FINISH_ROUGHNESS_M``) or roughness height in m → m."""
    if value is None:
        return default
    if isinstance(value, str):
        return s.FINISH_ROUGHNESS_M[value]
    return float(value)


def _deploy(d: s.DeploySchema | None) -> p.DeployTrigger | None:
    return None if d is None else p.DeployTrigger(d.event, d.altitude, d.delay)


def _fin_set(d: dict, path: str, source: str, problems: list[Problem]) -> p.FinSet:
    """A fin set with its trapezoid fields filled for elliptical and freeform outlines."""
    shape = d["shape"]
    points = d.pop("points")
    if shape == "trapezoidal":
        return p.FinSet(**d)
    if shape == "elliptical":
        d["tip_chord"], d["sweep"] = 0.0, 0.0
        fin = p.FinSet(**d)
        root, tip, sweep, span = geometry.equivalent_trapezoid(geometry.fin_outline(fin))
        return replace(fin, tip_chord=tip, sweep=sweep)
    outline = tuple((float(x), float(y)) for x, y in points)
    problems += _outline_problems(outline, f"{path}.points", source)
    if any(pr.where.startswith(f"{path}.points") for pr in problems):
        return p.FinSet(**{**d, "root_chord": 1.0, "tip_chord": 0.0, "sweep": 0.0, "span": 1.0, "points": outline})
    root, tip, sweep, span = geometry.equivalent_trapezoid(np.asarray(outline))
    return p.FinSet(**{**d, "root_chord": root, "tip_chord": tip, "sweep": sweep, "span": span, "points": outline})


def _outline_problems(outline: tuple[tuple[float, float], ...], where: str, source: str) -> list[Problem]:
    """A freeform fin outline must start at the root's leading edge (0, 0), end on the root
    (y = 0) aft of it, stay outboard (y >= 0) and enclose an area."""
    problems: list[Problem] = []
    if outline[0] != (0.0, 0.0):
        problems.append(Problem(source, where, f"the first point must be the root's leading edge [0, 0], got {list(outline[0])}"))
    if outline[-1][1] != 0.0 or outline[-1][0] <= 0.0:
        problems.append(Problem(source, where, f"the last point must be the root's trailing edge [x > 0, 0], got {list(outline[-1])}"))
    if any(y < 0.0 for _, y in outline):
        problems.append(Problem(source, where, "every point needs y >= 0 (outward from the root)"))
    if not problems:
        area, _, _ = geometry.polygon_area_centroid(np.asarray(outline))
        if area <= 1e-12 or max(y for _, y in outline) <= 0.0:
            problems.append(Problem(source, where, "the outline encloses no area"))
    return problems


def build_part(schema_part: BaseModel, path: str, source: str, stage_finish: float,
               problems: list[Problem]) -> p.Part:
    """One part dataclass from its schema entry (problems appended, not raised)."""
    d = schema_part.model_dump()
    kind = d.pop("type")
    if "finish" in d:
        d["finish"] = None if d["finish"] is None else finish_m(d["finish"], stage_finish)
    if "deploy" in d:
        d["deploy"] = _deploy(schema_part.deploy)
    if kind == "parachute":
        cd, area, cd_s = d.pop("cd"), d.pop("area"), d.pop("cd_s")
        return p.Parachute(cd_s=cd_s if cd_s is not None else cd * area, cd=cd, area=area, **d)
    if kind == "streamer":
        if d["cd"] is not None:
            cd_s = d["cd"] * d["length"] * d["width"]
        else:
            density = d["mass"] / (d["length"] * d["width"]) if d["mass"] > 0 else p.STREAMER_REFERENCE_DENSITY
            cd_s = p.streamer_drag_area(d["length"], d["width"], density)
        return p.Streamer(cd_s=cd_s, **d)
    if kind == "finset":
        return _fin_set(d, path, source, problems)
    return p.PART_TYPES[kind](**d)


def _assign_roles(parts: list[p.Part], where: str, source: str) -> tuple[list[p.Part], list[Problem]]:
    """Give every parachute a role. Chutes without ``deploy`` follow the toolbox's rule:
    stated roles win; otherwise the foremost listed unroled chute is the drogue and the
    next the main (manual §1.2.2, §1.1.1). A chute with its own ``deploy`` event is labelled
    drogue when it opens at apogee and main otherwise, unless its role is stated."""
    out = list(parts)
    problems: list[Problem] = []
    for i, q in enumerate(out):
        if isinstance(q, p.Parachute) and q.deploy is not None and q.role is None:
            out[i] = replace(q, role="drogue" if q.deploy.event == "apogee" else "main")
    chutes = [i for i, q in enumerate(out) if isinstance(q, p.Parachute) and q.deploy is None]
    stated = [out[i].role for i in chutes if out[i].role is not None]
    free = [r for r in ("drogue", "main") if r not in stated]
    for i in chutes:
        if out[i].role is None:
            if not free:
                problems.append(Problem(source, f"{where}[{i}].role", "more than two parachutes: say which is the drogue and which the main, or give each a deploy event"))
                continue
            out[i] = replace(out[i], role=free.pop(0))
    roles = [out[i].role for i in chutes]
    for role in ("drogue", "main"):
        if roles.count(role) > 1:
            problems.append(Problem(source, where, f"more than one {role} parachute without a deploy event"))
    return out, problems


def _ejection_delay(m: s.MotorSchema, key: str, source: str, problems: list[Problem]) -> float | None:
    """The motor's ejection delay (s after burnout; ``PLUGGED``; None: none given): the
    ``delay`` key, else the delay printed at the end of the motor's name as on the packet
    (``"Estes C6-5"`` → 5 s, ``"...-P"`` → plugged); both given and different is refused,
    so that neither silently wins. An adjustable delay (``"Cesaroni K660-17A"``: 17 s as
    sold, cut shorter with the maker's tool) takes a shorter ``delay`` as its setting
    (whether the file's range holds it is the ``ejection_delay`` note's business)."""
    given = None if m.delay is None else PLUGGED if m.delay == "plugged" else float(m.delay)
    printed = split_name_delay(m.name)[1] if m.name else None
    if printed is None:
        return given
    named = PLUGGED if printed == "P" else float(printed)
    if given is not None and given < named and is_adjustable_name(m.name):
        return given
    if given is not None and given != named:
        shown = "plugged" if named == PLUGGED else f"{named:g} s"
        problems.append(Problem(source, f"{key}.delay", f"{m.delay!r} contradicts the {shown} delay printed in the motor "
                                                        f"name {m.name!r}: give one of them"))
    return named if given is None else given


def _mounts(st: s.RocketSchema, where: str, source: str, base_dir: Path, default_ignition: Ignition,
            problems: list[Problem]) -> tuple[MotorMount, ...]:
    if st.motor is not None and st.motors is not None:
        problems.append(Problem(source, f"{where}.motors", "give either motor = {...} or motors = [...], not both"))
        return ()
    entries = [(f"{where}.motor", st.motor)] if st.motor is not None else [
        (f"{where}.motors[{i}]", m) for i, m in enumerate(st.motors or [])]
    mounts: list[MotorMount] = []
    for key, m in entries:
        try:
            motor = resolve_motor(m.name, base_dir / m.file if m.file else None, base_dir)
        except InputError as exc:
            field = "name" if m.name is not None else "file"
            # a fault inside the motor file keeps its own file name and line
            problems += [Problem(source, f"{key}.{field}", str(pr) if pr.where.startswith("line") else pr.message)
                         for pr in exc.problems]
            continue
        if m.count > 1 and m.radial_position <= 0.0:
            problems.append(Problem(source, f"{key}.radial_position", f"a cluster of {m.count} motors needs radial_position > 0 (m from the axis)"))
        ignition = Ignition(m.ignition.event, m.ignition.delay) if m.ignition is not None else default_ignition
        mounts.append(MotorMount(motor, m.position, m.count, m.radial_position, ignition,
                                  _ejection_delay(m, key, source, problems)))
    return tuple(mounts)


def stage_names(m: s.MissionSchema) -> tuple[list[str], bool]:
    """The stages' names, top first, and whether the mission named none of them.

    ``[rocket]`` is one stage called ``main``. Unnamed stages are ``upper``/``booster``
    for two stages (the toolbox's names) and ``stage1``, ``stage2``, … otherwise.
    """
    if m.rocket is not None:
        return unnamed_stage_names(1), False
    stages = m.stages or []
    unnamed = all(not st.name for st in stages)
    if unnamed and len(stages) == 2:
        return unnamed_stage_names(2), True
    return [st.name or numbered_stage_name(i) for i, st in enumerate(stages)], unnamed


def _separation(st: s.StageSchema) -> Separation | None:
    sep = st.separation
    return None if sep is None else Separation(sep.event, sep.delay, sep.time, sep.altitude)


def build_stages(m: s.MissionSchema, source: str, base_dir: Path) -> tuple[list[Stage], list[Problem]]:
    """The mission's stages, top first, with every problem found on the way."""
    names, _ = stage_names(m)
    if m.rocket is not None:
        entries = [("rocket", m.rocket, m.recovery or s.RecoverySchema(), None)]
    else:
        entries = [(f"stages[{i}]", st, st.recovery, st) for i, st in enumerate(m.stages or [])]
    problems: list[Problem] = []
    seen: dict[str, str] = {}
    for (where, _, _, _), name in zip(entries, names):
        if name in seen:
            problems.append(Problem(source, f"{where}.name", f"two stages are called {name!r} ({seen[name]} too): give each stage its own name"))
        seen.setdefault(name, where)
    stages: list[Stage] = []
    last = len(entries) - 1
    for index, ((where, st, recovery, stage_schema), name) in enumerate(zip(entries, names)):
        finish = finish_m(st.finish, DEFAULT_FINISH_M)
        parts = [build_part(q, f"{where}.parts[{i}]", source, finish, problems) for i, q in enumerate(st.parts)]
        parts, role_problems = _assign_roles(parts, f"{where}.parts", source)
        problems += role_problems
        below = (m.stages or [])[index + 1:] if m.stages else []
        if index == last or all(b.radial_position > 0 for b in below):
            # the bottom stage on the axis lights at launch, with any side boosters beside it
            default_ignition = Ignition("launch")
        else:
            delay = m.staging.ignition_delay if m.staging is not None else 0.0
            default_ignition = Ignition("separation", delay)
        mounts = _mounts(st, where, source, base_dir, default_ignition, problems)
        aero = AeroOverrides(
            cd=st.aero.cd,
            model=st.aero.model,
            cd_mach=tuple(tuple(r) for r in st.aero.cd_mach) if st.aero.cd_mach else None,
            cd_mach_power_on=tuple(tuple(r) for r in st.aero.cd_mach_power_on) if st.aero.cd_mach_power_on else None,
            cna=st.aero.cna,
            xcp=st.aero.xcp,
            cd_scale=st.aero.cd_scale,
        )
        ov = st.overrides
        overrides = MassOverrides(ov.mass, ov.cg, ov.ixx, ov.izz) if ov else None
        separation = _separation(stage_schema) if stage_schema is not None else None
        if separation is None and index > 0 and m.staging is not None:
            separation = Separation("time", time=m.staging.separation_time)
        radial = stage_schema.radial_position if stage_schema is not None else 0.0
        count = stage_schema.count if stage_schema is not None else 1
        stages.append(Stage(name, tuple(parts), mounts, Recovery(recovery.main_altitude), aero, overrides,
                            separation, finish, radial, count))
    problems += _recovery_problems(stages, [e[0] for e in entries], source)
    return stages, problems


def fold_pods(stages: list[Stage]) -> list[Stage]:
    """Side boosters that never separate (no ``separation``) become pods of the nearest
    stage above on the rocket's axis: their mass, motors and aerodynamics fly with it."""
    out: list[Stage] = []
    for stage in stages:
        if stage.is_side_boosters and stage.separation is None and out:
            host = next(i for i in range(len(out) - 1, -1, -1) if not out[i].is_side_boosters)
            pod = PodSet(stage.name, stage.parts, stage.count, stage.radial_position, stage.finish, stage.overrides)
            out[host] = replace(out[host], pods=out[host].pods + (pod,), motors=out[host].motors + stage.motors)
            continue
        out.append(stage)
    return out


def _recovery_problems(stages: list[Stage], prefix: list[str], source: str) -> list[Problem]:
    """Ejection deployments need an ejection delay on the stage's motors."""
    problems: list[Problem] = []
    for stage, where in zip(stages, prefix):
        ruled = [q for q in stage.parts if isinstance(q, (p.Parachute, p.Streamer)) and q.deploy is None]
        mains = [i for i, q in enumerate(stage.parts) if q in ruled and isinstance(q, p.Parachute) and q.role == "main"]
        first_open = any(isinstance(q, p.Streamer) or q.role == "drogue" for q in ruled)
        if mains and first_open and stage.recovery.main_altitude <= 0.0:
            # The toolbox's rule opens a lone canopy at apogee when main_altitude is 0, but
            # with a drogue the main would never open: say so rather than fly it.
            key = "recovery.main_altitude" if where == "rocket" else f"{where}.recovery.main_altitude"
            problems.append(Problem(source, key, f"is 0 m, so the main (parts[{mains[0]}]) would never open under the drogue: "
                                    "give the height above the pad at which it opens, or give the main a deploy event"))
        for i, q in enumerate(stage.parts):
            deploy = getattr(q, "deploy", None)
            if deploy is None or deploy.event != "ejection":
                continue
            delays = [mt.ejection_delay for mt in stage.motors if mt.ejection_delay is not None]
            if not stage.motors:
                problems.append(Problem(source, f"{where}.parts[{i}].deploy", "deploy event 'ejection' needs a motor in this stage (its ejection charge opens the device)"))
            elif not delays:
                first = stage.motors[0].motor
                listed = parse_delays(first.delays, first.manufacturer)
                hint = f" (the motor's file gives {listed.shown()})" if listed.known else ""
                key = "motor" if len(stage.motors) == 1 else "motors[0]"
                problems.append(Problem(source, f"{where}.{key}.delay", f"deploy event 'ejection' needs the motor's ejection delay in s{hint}"))
            elif all(d == PLUGGED for d in delays):
                problems.append(Problem(source, f"{where}.parts[{i}].deploy", "deploy event 'ejection' with a plugged motor: the charge never fires; use 'apogee' or 'altitude'"))
    return problems


def resolve_motor(name: str | None, file: Path | None, base_dir: Path):
    """A motor by name (shipped motors/, or a motors/ folder beside the mission) or file."""
    from rocketsim.motors.library import find_motor, load_motor_file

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
