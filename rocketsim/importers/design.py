"""``rocketsim import``: Rocksim and OpenRocket designs → a commented mission TOML (docs/commands.md, ``import``).

:func:`import_design` reads one design file of either kind, told apart by content (a ZIP,
gzip or plain XML whose root is ``<openrocket>`` or ``<RockSimDocument>``), and returns
an :class:`ImportResult`: the mission text, the importer's warnings, and what a script
wants to know (parts, motors, configuration). OpenRocket designs go through
:func:`rocketsim.importers.ork_mission.build_mission`.

Rocksim designs, two routes to a staged mission (manual §1.1):

* one multi-stage ``.rkt`` (``StageCount`` 2 or 3) becomes ``[[stages]]`` directly;
* the manual's three single-stage files (§1.1.1): ``combined`` (stages joined),
  ``booster`` (booster alone) and ``upper`` (upper stage alone). The upper stage's parts are
  taken from ``upper`` as they are (it sits at the nose); the booster's are shifted aft by
  length(combined) − length(booster); ``combined`` itself only fixes that offset.

Rocksim stores no separation event: each stage below the top separates at its own burnout
(``separation = { event = "burnout" }``) and upper motors light at separation (the
loader's default), both named in the warnings. The manual's rules (§1.1.1): in each stage
the foremost parachute is the drogue and the rearmost the main (a single chute is the
drogue, which opens at apogee); a massless parachute near the nose stands for drogueless
recovery and stays the drogue; files are saved without a motor, so the motor comes from
``motor`` (the booster's in a staged rocket).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Sequence

from rocketsim.errors import InputError
from rocketsim.importers.rkt import parse_rkt, parse_rkt_root
from rocketsim.importers.rkt_design import ImportedPart, RocksimDesign, StageDesign
from rocketsim.importers.rkt_pods import pod_sets
from rocketsim.values.mission import MassOverrides, Recovery, Stage
from rocketsim.mission.writer import MissionPlan, StagePlan, mission_toml, part_count, part_entry_of
from rocketsim.values.parts import Parachute, PointMass
from rocketsim.values.stage_roles import ToolboxRole

DEFAULT_MAIN_ALTITUDE_M = 300.0
SEPARATION_PLACEHOLDER_S = 1.0


@dataclass(frozen=True)
class ImportResult:
    """The mission text and warnings; ``stages`` (Rocksim only) the parts as rocketsim
    Part objects (``Stage.motors`` empty: motors are named in the TOML and resolved by the
    loader); ``details`` what ``--json`` reports (format, parts, motors, configuration)."""

    toml_text: str
    warnings: tuple[str, ...]
    stages: tuple[Stage, ...] = ()
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def parts(self) -> int:
        return int(self.details.get("parts", sum(len(s.parts) for s in self.stages)))


def design_kind(path: Path) -> tuple[str, Any]:
    """("openrocket" | "rocksim", the parsed XML root) of a design file of either kind."""
    from rocketsim.importers.ork import design_root, read_design_file

    root, container = design_root(read_design_file(path), path.name)
    if root.tag == "openrocket":
        return "openrocket", (root, container)
    if root.tag == "RockSimDocument":
        return "rocksim", (root, container)
    raise InputError.single(path.name, root.tag[:40], "neither an OpenRocket (<openrocket>) nor a Rocksim "
                            "(<RockSimDocument>) design")


def import_design(path: Path | str, *, config: str | None = None, simulation: str | int | None = None,
                  motor: str | None = None, motor_position: float | None = None, upper_motor: str | None = None,
                  upper_motor_position: float | None = None, search_dirs: list | None = None) -> ImportResult:
    """Import one design file, Rocksim or OpenRocket (told apart by content)."""
    path = Path(path)
    kind, (root, container) = design_kind(path)
    if kind == "openrocket":
        if motor is not None or upper_motor is not None or motor_position is not None:
            raise InputError.single("rocketsim import", "--motor", "an OpenRocket design names its own motors; "
                                    "pick a motor configuration with --config instead")
        return import_openrocket(path, config=config, simulation=simulation, search_dirs=search_dirs,
                                 _root=(root, container))
    if config is not None or simulation is not None:
        raise InputError.single("rocketsim import", "--config", "a Rocksim design has no motor configurations; give --motor")
    design = parse_rkt_root(root, path.name)
    return _rocksim(design, motor, motor_position, upper_motor, upper_motor_position)


def import_openrocket(path: Path | str, *, config: str | None = None, simulation: str | int | None = None,
                      search_dirs: list | None = None, _root: tuple[Any, str] | None = None) -> ImportResult:
    """Import an OpenRocket ``.ork``: configuration ``config`` (name, id or 1-based
    number; default the design's selected one), launch settings of ``simulation``."""
    from rocketsim.importers.ork import parse_ork, parse_ork_root
    from rocketsim.importers.ork_mission import build_mission

    path = Path(path)
    design = parse_ork_root(_root[0], path.name, _root[1]) if _root is not None else parse_ork(path)
    result = build_mission(design, config, simulation, search_dirs)
    plan = result.plan
    details = {
        "format": "openrocket",
        "file_version": f"{design.version // 100}.{design.version % 100}",
        "container": design.container,
        "parts": part_count(plan),
        "stages": [s.name for s in plan.stages],
        "configuration": None if result.configuration is None else {
            "id": result.configuration.configid, "name": result.configuration.name or None},
        "simulation": None if result.simulation is None else {
            "index": result.simulation.index, "name": result.simulation.name,
            "max_altitude_m": result.simulation.max_altitude},
        "motors": [{"name": m.name, "stage": m.stage, "count": m.count, "delay_s": m.delay, "found": m.found,
                    **({"reason": m.reason} if m.reason else {})} for m in result.motors],
        "airframe_mass_kg": result.airframe_mass,
        "airframe_cg_m": result.airframe_cg,
    }
    return ImportResult(mission_toml(plan), plan.warnings, (), details)


def import_rocksim(
    paths: Sequence[Path] | Path,
    motor: str | None = None,
    motor_position: float | None = None,
    *,
    combined: Path | None = None,
    booster: Path | None = None,
    upper: Path | None = None,
    upper_motor: str | None = None,
    upper_motor_position: float | None = None,
) -> ImportResult:
    """Import one Rocksim design, or the three-file staged route (``combined``/``booster``/
    ``upper``, or three ``paths`` in that order). ``motor`` is a motor name kept as given
    ("K660"); ``motor_position`` in m from the nose tip to the motor's front (default: the
    motor mount's engine block or front). Raises :class:`InputError` on bad input."""
    path_list = [Path(paths)] if isinstance(paths, (str, Path)) else [Path(p) for p in paths]
    if combined or booster or upper:
        if not (combined and booster and upper) or path_list:
            raise InputError.single("rocketsim import", "", "the staged route needs combined, booster and upper files (and no others)")
        path_list = [Path(combined), Path(booster), Path(upper)]
    if len(path_list) == 3:
        designs = [parse_rkt(p) for p in path_list]
        return _three_files(designs, motor, motor_position, upper_motor, upper_motor_position)
    if len(path_list) != 1:
        raise InputError.single("rocketsim import", "", f"give one design, or combined, booster and upper files; got {len(path_list)} files")
    return _rocksim(parse_rkt(path_list[0]), motor, motor_position, upper_motor, upper_motor_position)


def _rocksim(design: RocksimDesign, motor: str | None, motor_position: float | None, upper_motor: str | None,
             upper_motor_position: float | None) -> ImportResult:
    motors = [(upper_motor, upper_motor_position)] * (len(design.stages) - 1) + [(motor, motor_position)]
    altitudes = [design.deploy_altitudes] * len(design.stages)
    return _result(design.name, design.source, list(design.stages), altitudes, motors, list(design.warnings),
                   _rocksim_launch(design))


def _rocksim_launch(design: RocksimDesign) -> tuple[dict[str, object], str] | None:
    """The launch settings Rocksim stored (guide length, launch angle), if any."""
    if design.rail_length is None and design.rail_angle_deg is None:
        return None
    launch = {"rail_length": design.rail_length if design.rail_length is not None else 6.0,
              "declination": design.rail_angle_deg if design.rail_angle_deg is not None else 0.0, "bearing": 0.0}
    return launch, ("from the Rocksim design: launch guide length and the stored simulation's launch angle "
                    "(deg from vertical); bearing 0 (edit)")


def _three_files(
    designs: list[RocksimDesign], motor: str | None, position: float | None, upper_motor: str | None, upper_position: float | None
) -> ImportResult:
    whole, boost, top = designs
    warnings = [f"{d.source}: {w}" for d in designs for w in d.warnings]
    for d, role in zip(designs, (ToolboxRole.JOINED.value, ToolboxRole.BOOSTER.value, ToolboxRole.UPPER.value)):
        if len(d.stages) != 1:
            raise InputError.single(d.source, "RocketDesign/StageCount", f"the {role} file must be single stage (manual §1.1.1)")
    length = lambda d: d.stages[0].length  # noqa: E731 - tiny local accessor
    offset = length(whole) - length(boost)
    if abs(length(top) - offset) > 1e-3:
        warnings.append(
            f"lengths disagree: upper {length(top):.4f} m + booster {length(boost):.4f} m != combined {length(whole):.4f} m; "
            f"the booster is placed {offset:.4f} m behind the nose tip"
        )
    warnings.append(
        f"{boost.source}: its stand-in cylinder for the burnt-out booster motor (manual §1.1.1) is imported as a part; "
        "remove it when the booster stage has its motor"
    )
    upper_stage = replace(top.stages[0], name=ToolboxRole.UPPER.value)
    booster_stage = _shifted(replace(boost.stages[0], name=ToolboxRole.BOOSTER.value), offset)
    motors = [(upper_motor, upper_position), (motor, position)]
    # Serial numbers are per file: each stage's main finds its deploy altitude in its own design.
    altitudes = [top.deploy_altitudes, boost.deploy_altitudes]
    source = f"{whole.source}, {boost.source}, {top.source}"
    return _result(whole.name, source, [upper_stage, booster_stage], altitudes, motors, warnings)


def _shifted(stage: StageDesign, offset: float) -> StageDesign:
    """The stage with every position moved ``offset`` m aft."""
    parts = tuple(replace(p, part=replace(p.part, position=p.part.position + offset)) for p in stage.parts)
    mounts = tuple(replace(m, front=m.front + offset, aft=m.aft + offset,
                           block_aft=None if m.block_aft is None else m.block_aft + offset) for m in stage.mounts)
    overrides = stage.overrides
    if overrides is not None and overrides.cg is not None:
        overrides = replace(overrides, cg=overrides.cg + offset)
    return replace(stage, parts=parts, front=stage.front + offset, mounts=mounts, overrides=overrides)


def _overrides(ov: MassOverrides | None) -> dict[str, float] | None:
    if ov is None:
        return None
    keys = {k: float(v) for k, v in vars(ov).items() if v is not None}
    return keys or None


def _result(
    name: str, source: str, stages: list[StageDesign], deploy_altitudes: list[dict[int, float]],
    motors: list[tuple[str | None, float | None]], warnings: list[str],
    launch: tuple[dict[str, object], str] | None = None,
) -> ImportResult:
    """``deploy_altitudes[i]``: stage i's design's recovery-part serial → DeployAltitude (m)."""
    plans: list[StagePlan] = []
    model: list[Stage] = []
    staged = len(stages) > 1
    pod_plans: dict[int, list[StagePlan]] = {}
    motors = [_stored_motor(stage, motor, position, warnings) for stage, (motor, position) in zip(stages, motors)]
    for index, (stage, altitudes, (motor, position)) in enumerate(zip(stages, deploy_altitudes, motors)):
        parts, main_altitude = _recovery(stage, altitudes, warnings, staged=staged)
        sets, lone, notes = pod_sets(stage)
        parts = parts + tuple(lone)
        warnings += notes
        pod_plans[index] = [StagePlan(pod.name, tuple(part_entry_of(i.part, f"Rocksim {i.element} {i.rocksim_name!r} (pod)", i.note)
                                                      for i in pod.parts),
                                      side={"radial_position": pod.radial, "count": count}) for pod, count in sets]
        model.append(Stage(stage.name, tuple(i.part for i in parts), (), Recovery(main_altitude or 0.0),
                           overrides=stage.overrides))
        motor_entry, comment = _motor(stage, motor, position, warnings)
        entries = tuple(part_entry_of(i.part, f"Rocksim {i.element} {i.rocksim_name!r}", i.note) for i in parts)
        separation = None
        if index > 0:  # Rocksim stores no separation event: at the stage's burnout, or a placeholder time
            separation = {"event": "burnout"} if motor is not None else {"event": "time", "time": SEPARATION_PLACEHOLDER_S}
        plans.append(StagePlan(stage.name, entries, (motor_entry,) if motor_entry else (), (comment,) if comment else (),
                               main_altitude, _overrides(stage.overrides), separation))
        plans += pod_plans[index]  # right after their stage, which carries them (rkt_pods)
    if staged:
        warnings.append("Rocksim stores no separation event: each stage below the top separates at its own burnout "
                        "(separation = { event = \"burnout\" }) and the motors above light at separation; edit if not")
        for plan, (motor, _) in zip([p for p in plans if p.side is None][1:], motors[1:]):
            if motor is None:
                warnings.append(f"stage {plan.name!r} has no motor: it separates at a PLACEHOLDER time of "
                                f"{SEPARATION_PLACEHOLDER_S:g} s after lift-off; set it (or give it a motor)")
        if motors[-1][0] is None:
            warnings.append("the booster stage has no motor: give one (the loader requires it)")
    elif motors[-1][0] is None:
        warnings.append("no motor given: add one with --motor (or edit the file); the mission needs it to fly")
    plan = MissionPlan(name, f"the Rocksim design {source}", tuple(plans), tuple(warnings))
    if launch is not None:
        plan = replace(plan, launch=launch[0], launch_comment=launch[1])
    details = {"format": "rocksim", "parts": part_count(plan), "stages": [p.name for p in plans],
               "motors": [{"name": m["name"], "stage": p.name, "position_m": m["position"]} for p in plans for m in p.motors]}
    return ImportResult(mission_toml(plan), tuple(warnings), tuple(model), details)


def _recovery(
    stage: StageDesign, deploy_altitudes: dict[int, float], warnings: list[str], staged: bool
) -> tuple[tuple[ImportedPart, ...], float | None]:
    """Give the stage's parachutes their roles (manual §1.1.1) and find main_altitude in
    ``deploy_altitudes`` (the stage's own design's, by part serial number)."""
    parts = list(stage.parts)
    chutes = sorted((i for i, p in enumerate(parts) if isinstance(p.part, Parachute)), key=lambda i: parts[i].part.position)
    for k, i in enumerate(chutes):
        item = parts[i]
        chute = item.part
        if 0 < k < len(chutes) - 1:
            warnings.append(f"stage {stage.name!r}: parachute {item.rocksim_name!r} is neither the foremost nor the rearmost; "
                            "kept as mass only (rocketsim flies one drogue and one main)")
            parts[i] = replace(item, part=PointMass(chute.mass, chute.position, 0.0, chute.name), note="extra parachute: mass only")
            continue
        role = "main" if (k == len(chutes) - 1 and len(chutes) > 1) else "drogue"
        note = "drogue (foremost chute)" if role == "drogue" else "main (rearmost chute)"
        if role == "drogue" and chute.mass == 0.0 and chute.position - stage.front < 0.25 * max(stage.length, 1e-9):
            note = "massless chute near the nose: drogueless recovery stand-in (manual §1.1.1), kept as the drogue"
        parts[i] = replace(item, part=replace(chute, role=role), note=note)
    if len(chutes) < 2:
        return tuple(parts), (0.0 if staged else None)
    main = parts[chutes[-1]]
    altitude = deploy_altitudes.get(main.serial) if main.serial is not None else None
    if altitude is None:
        warnings.append(f"stage {stage.name!r}: Rocksim stores no deploy altitude for the main; main_altitude = "
                        f"{DEFAULT_MAIN_ALTITUDE_M:g} m (edit)")
        altitude = DEFAULT_MAIN_ALTITUDE_M
    return tuple(parts), altitude


def _stored_motor(stage: StageDesign, motor: str | None, position: float | None,
                  warnings: list[str]) -> tuple[str | None, float | None]:
    """The stage's motor: the one given, else the motor of the file's stored Rocksim
    simulation when rocketsim's library has it (``"Estes C6"``; the name written as stored)."""
    if motor is not None or not stage.stored_motor:
        return motor, position
    from rocketsim.motors.library import find_entry

    try:
        find_entry(stage.stored_motor)
    except InputError as exc:
        warnings.append(f"stage {stage.name!r}: the file's stored Rocksim simulation used {stage.stored_motor}, which "
                        f"rocketsim's motor library does not hold as named ({exc.problems[0].message}); not written "
                        "(pass --motor with a library motor's name)")
        return None, position
    warnings.append(f"stage {stage.name!r}: motor {stage.stored_motor}, the one the file's stored Rocksim simulation used")
    return stage.stored_motor, position


def _motor_length(motor: str) -> float | None:
    from rocketsim.motors.library import find_motor

    try:
        return find_motor(motor).length_m
    except InputError:
        return None


def _motor(
    stage: StageDesign, motor: str | None, position: float | None, warnings: list[str]
) -> tuple[dict[str, object] | None, str]:
    """The stage's motor entry (name, position) and a comment line for the TOML.

    Without a position: in the aftmost motor mount with the motor's aft end its
    ``EngineOverhang`` behind the mount's (as Rocksim draws it), but never ahead of an
    engine block; in a stage with no mount, flush with the stage's aft end."""
    if motor is None:
        if stage.stored_motor:  # not in the library (said by _stored_motor)
            return None, f"motors = [{{ name = ..., position = ... }}]   # Rocksim's stored simulation used {stage.stored_motor}"
        return None, ""
    if position is not None:
        return {"name": motor, "position": float(position)}, ""
    length = _motor_length(motor)
    if not stage.mounts:
        if length is None:
            raise InputError.single("rocketsim import", "motor_position",
                                    f"stage {stage.name!r} has no motor mount; give the motor position (m from the nose tip)")
        where = stage.front + stage.length - length
        warnings.append(f"stage {stage.name!r} has no motor mount: motor {motor} placed flush with its aft end, "
                        f"{where:.4f} m from the nose tip; check it")
        return {"name": motor, "position": where}, "no motor mount in the design: the motor sits flush with the aft end"
    mount = max(stage.mounts, key=lambda m: m.aft)
    if length is not None:
        where = mount.aft + mount.overhang - length
        how = f"its aft end {mount.overhang * 1e3:.1f} mm behind the mount's (EngineOverhang)"
        if mount.block_aft is not None and where < mount.block_aft:
            where, how = mount.block_aft, "against its engine block"
    else:
        where = mount.block_aft if mount.block_aft is not None else mount.front
        how = "behind its engine block" if mount.block_aft is not None else "at its front"
    warnings.append(f"stage {stage.name!r}: motor {motor} placed in the mount {mount.name!r}, {how}, "
                    f"{where:.4f} m from the nose tip; check it")
    return {"name": motor, "position": float(where)}, f"motor in Rocksim's mount {mount.name!r}, {how}"
