"""``rocketsim import``: Rocksim designs → a commented mission TOML (manual §1.1).

Two routes to a staged mission:

* one multi-stage ``.rkt`` (``StageCount`` 2 or 3) becomes ``[[stages]]`` directly;
* the manual's three single-stage files (§1.1.1): ``combined`` (stages joined),
  ``booster`` (booster alone) and ``upper`` (upper stage alone). The upper stage's parts are
  taken from ``upper`` as they are (it sits at the nose); the booster's are shifted aft by
  length(combined) − length(booster); ``combined`` itself only fixes that offset.

The manual's rules (§1.1.1): in each stage the foremost parachute is the drogue and the
rearmost the main (a single chute is the drogue, which opens at apogee); a massless
parachute near the nose stands for drogueless recovery and stays the drogue; files are saved
without a motor, so the motor comes from ``motor`` (the booster's in a staged rocket).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

from rocketsim.errors import InputError
from rocketsim.formats.rkt import ImportedPart, RocksimDesign, StageDesign, parse_rkt
from rocketsim.mission.model import Recovery, Stage
from rocketsim.mission.writer import StagePlan, mission_toml
from rocketsim.rocket.parts import Parachute, PointMass

DEFAULT_MAIN_ALTITUDE_M = 300.0
SEPARATION_PLACEHOLDER_S = 1.0


@dataclass(frozen=True)
class ImportResult:
    """The mission text, the importer's warnings, and the stages it describes (top first;
    ``Stage.motor`` is None here: motors are named in the TOML and resolved by the loader)."""

    toml_text: str
    warnings: tuple[str, ...]
    stages: tuple[Stage, ...]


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
    design = parse_rkt(path_list[0])
    motors = [(upper_motor, upper_motor_position)] * (len(design.stages) - 1) + [(motor, motor_position)]
    altitudes = [design.deploy_altitudes] * len(design.stages)
    return _result(design.name, design.source, list(design.stages), altitudes, motors, list(design.warnings))


def _three_files(
    designs: list[RocksimDesign], motor: str | None, position: float | None, upper_motor: str | None, upper_position: float | None
) -> ImportResult:
    whole, boost, top = designs
    warnings = [f"{d.source}: {w}" for d in designs for w in d.warnings]
    for d, role in zip(designs, ("combined", "booster", "upper")):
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
    upper_stage = replace(top.stages[0], name="upper")
    booster_stage = _shifted(replace(boost.stages[0], name="booster"), offset)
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


def _result(
    name: str, source: str, stages: list[StageDesign], deploy_altitudes: list[dict[int, float]],
    motors: list[tuple[str | None, float | None]], warnings: list[str],
) -> ImportResult:
    """``deploy_altitudes[i]``: stage i's design's recovery-part serial → DeployAltitude (m)."""
    plans: list[StagePlan] = []
    for stage, altitudes, (motor, position) in zip(stages, deploy_altitudes, motors):
        parts, main_altitude = _recovery(stage, altitudes, warnings, staged=len(stages) > 1)
        motor_entry, comment = _motor(stage, motor, position, warnings)
        plans.append(StagePlan(stage.name, parts, motor_entry, comment, main_altitude, stage.overrides))
    if len(stages) > 2:
        warnings.append(f"{len(stages)} stages: rocketsim's flight model covers two-stage rockets (DESIGN §2); edit before flying")
    if len(stages) > 1:
        warnings.append(f"staging.separation_time = {SEPARATION_PLACEHOLDER_S} s is a placeholder: set the booster burnout time")
        if motors[-1][0] is None:
            warnings.append("the booster stage has no motor: give one (the loader requires it)")
    text = mission_toml(name, plans, source, warnings, SEPARATION_PLACEHOLDER_S if len(stages) > 1 else None)
    model = tuple(
        Stage(p.name, tuple(i.part for i in p.parts), None, Recovery(p.main_altitude or 0.0), overrides=p.overrides)
        for p in plans
    )
    return ImportResult(text, tuple(warnings), model)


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


def _motor(
    stage: StageDesign, motor: str | None, position: float | None, warnings: list[str]
) -> tuple[tuple[str, float] | None, str]:
    """The stage's motor entry (name, position) and a comment line for the TOML."""
    if motor is None:
        if stage.stored_motor:
            warnings.append(f"stage {stage.name!r}: the file's stored Rocksim simulation used {stage.stored_motor}; "
                            "not written (pass --motor with a name rocketsim ships)")
            return None, f"motor = {{ name = ..., position = ... }}   # Rocksim's stored simulation used {stage.stored_motor}"
        return None, ""
    if position is not None:
        return (motor, position), ""
    if not stage.mounts:
        raise InputError.single("rocketsim import", "motor_position",
                                f"stage {stage.name!r} has no motor mount; give the motor position (m from the nose tip)")
    mount = max(stage.mounts, key=lambda m: m.aft)
    where = mount.block_aft if mount.block_aft is not None else mount.front
    how = "behind its engine block" if mount.block_aft is not None else "at its front"
    warnings.append(f"stage {stage.name!r}: motor {motor} placed in the mount {mount.name!r} {how}, "
                    f"{where:.4f} m from the nose tip; check it")
    return (motor, where), f"motor in Rocksim's mount {mount.name!r}, {how}"
