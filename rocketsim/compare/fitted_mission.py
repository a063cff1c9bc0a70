"""Write the calibrated mission ``<stem>-fitted.toml`` of ``rocketsim compare --fit cd``.

The mission's own TOML document is kept, key for key, with two changes: each stage's
``aero`` carries the fitted drag (:mod:`rocketsim.compare.drag`: a scaled ``cd`` or
``cd_mach``, or ``cd_scale`` for drag from the build-up), and every file path in
it (motor ``file``, ``atmosphere.file`` / ``files``; a motor named from the ``motors/``
folder beside the mission becomes that motor's file) is rewritten relative to the folder
the fitted mission is written to, so ``rocketsim fly`` flies it there (docs/mission.md: paths
resolve against the mission file's own folder). Comments of the original cannot be kept
(tomli-w writes none); a header comment says where the file came from and how good the
fit is. Written atomically.
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path
from typing import Any

import tomli_w

from rocketsim.compare.drag import DragCorrection, corrected_aero
from rocketsim.errors import InputError
from rocketsim.values.mission import Mission
from rocketsim.mission.writer import comment
from rocketsim.atomic import atomic_write_text


def _relocate(value: str, base: Path, target_dir: Path) -> str:
    path = Path(value)
    if not path.is_absolute():
        path = base / path
    try:
        return Path(os.path.relpath(path.resolve(), target_dir.resolve())).as_posix()
    except ValueError:  # another drive (Windows): keep it absolute
        return str(path.resolve())


def _motor_tables(table: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    if isinstance(table.get("motor"), dict):
        out.append(table["motor"])
    if isinstance(table.get("motors"), list):
        out += [m for m in table["motors"] if isinstance(m, dict)]
    return out


def _local_motor_files(doc_stages: list[dict[str, Any]], mission: Mission, base: Path, target_dir: Path) -> None:
    """A motor given by name and found in the ``motors/`` folder beside the mission is
    written as that file: the fitted mission's own folder has no such ``motors/``."""
    local = (base / "motors").resolve()
    if not local.is_dir():
        return
    for table, stage in zip(doc_stages, mission.stages):
        entries = _motor_tables(table)
        if len(entries) != len(stage.motors):
            continue
        for entry, mount in zip(entries, stage.motors):
            source = Path(mount.motor.source)
            if isinstance(entry.get("name"), str) and source.is_file() and local in source.resolve().parents:
                entry.pop("name")
                entry["file"] = _relocate(str(source), base, target_dir)


def _relocate_paths(doc: dict[str, Any], base: Path, target_dir: Path) -> None:
    atmosphere = doc.get("atmosphere")
    if isinstance(atmosphere, dict):
        if isinstance(atmosphere.get("file"), str):
            atmosphere["file"] = _relocate(atmosphere["file"], base, target_dir)
        files = atmosphere.get("files")
        if isinstance(files, dict):
            atmosphere["files"] = {k: _relocate(v, base, target_dir) if isinstance(v, str) else v for k, v in files.items()}
        elif isinstance(files, list):
            atmosphere["files"] = [_relocate(v, base, target_dir) if isinstance(v, str) else v for v in files]
    stage_tables = [doc["rocket"]] if isinstance(doc.get("rocket"), dict) else []
    stage_tables += [s for s in doc.get("stages", []) if isinstance(s, dict)]
    for table in stage_tables:
        for motor in _motor_tables(table) + [m for pod in table.get("pods", []) if isinstance(pod, dict)
                                             for m in _motor_tables(pod)]:
            if isinstance(motor.get("file"), str):
                motor["file"] = _relocate(motor["file"], base, target_dir)


def _aero_keys(aero, corr: DragCorrection) -> dict[str, Any]:
    new = corrected_aero(aero, corr)
    keys: dict[str, Any] = {}
    if new.cd_scale != 1.0:
        keys["cd_scale"] = round(float(new.cd_scale), 6)
    if new.cd is not None:
        keys["cd"] = round(float(new.cd), 6)
    if new.cd_mach:
        keys["cd_mach"] = [[round(m, 6), round(c, 6)] for m, c in new.cd_mach]
    if new.cd_mach_power_on:
        keys["cd_mach_power_on"] = [[round(m, 6), round(c, 6)] for m, c in new.cd_mach_power_on]
    return keys


def fitted_mission_text(mission: Mission, corr: DragCorrection, target: Path, header: list[str]) -> str:
    """The fitted mission's TOML text, to be written at ``target``."""
    if mission.path is None:
        raise InputError.single("<mission>", "", "the mission has no file to calibrate")
    source = mission.source_label
    try:
        doc = tomllib.loads(Path(mission.path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise InputError.single(source, "", f"cannot be read again to write the fitted mission ({exc})") from None
    tables = [doc["rocket"]] if isinstance(doc.get("rocket"), dict) else [s for s in doc.get("stages", [])]
    if len(tables) != len(mission.stages):
        raise InputError.single(source, "", "its stages could not be matched to write the fitted mission")
    for table, stage in zip(tables, mission.stages):
        aero = dict(table.get("aero") or {})
        for key in ("cd", "cd_mach", "cd_mach_power_on", "cd_scale"):
            aero.pop(key, None)
        aero.update(_aero_keys(stage.aero, corr))
        table["aero"] = aero
    base = Path(mission.path).resolve().parent
    _relocate_paths(doc, base, Path(target).parent)
    _local_motor_files(tables, mission, base, Path(target).parent)
    head = "\n".join(comment(line) for line in header)
    return head + "\n\n" + tomli_w.dumps(doc)


def write_fitted_mission(mission: Mission, corr: DragCorrection, target: Path, header: list[str]) -> Path:
    """Write :func:`fitted_mission_text` to ``target`` atomically; returns the path."""
    return atomic_write_text(target, fitted_mission_text(mission, corr, target, header))
