"""Imports find every motor the design stores that rocketsim's library holds: OpenRocket's
motor configurations (every .ork of the reference set) and the motor of Rocksim's stored
simulation (every .rkt that stores one). The stored names are read here from the XML,
independently of the importers."""

from __future__ import annotations

import gzip
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from rocketsim.importers.design import import_design, import_rocksim
from rocketsim.motors.library import find_entry


def _mission_motor_names(toml: str) -> list[str]:
    doc = tomllib.loads(toml)
    tables = [doc["rocket"]] if "rocket" in doc else doc.get("stages", [])
    names = []
    for t in tables:
        for m in ([t["motor"]] if "motor" in t else t.get("motors", [])):
            names.append(m["name"])
    return names


def _ork_xml(path: Path) -> ET.Element:
    """The design's XML: a ZIP or gzip container, or plain XML."""
    data = path.read_bytes()
    if data[:2] == b"\x1f\x8b":
        data = gzip.decompress(data)
    elif data[:2] == b"PK":
        with zipfile.ZipFile(path) as z:
            data = z.read(next(n for n in z.namelist() if n.endswith(".ork") or n.endswith(".xml")))
    return ET.fromstring(data)


def _stored_rocksim_motors(path: Path) -> list[str]:
    root = ET.parse(path).getroot()
    result = root.find("SimulationResultsList/SimulationResults")
    if result is None:
        return []
    return [f"{(e.findtext('EngineMfg') or '').strip()} {(e.findtext('EngineCode') or '').strip()}".strip()
            for tag in ("Stage3Engines", "Stage2Engines", "Stage1Engines") for e in result.findall(f"{tag}/EngineSet")]


def test_every_openrocket_designs_motors_are_found(reference: Path) -> None:
    files = sorted((reference / "openrocket").glob("*.ork"))
    assert len(files) >= 10
    for path in files:
        stored = {f"{(m.findtext('manufacturer') or '').strip()} {(m.findtext('designation') or '').strip()}"
                  for m in _ork_xml(path).iter("motor") if m.findtext("designation")}
        if not stored:
            continue
        result = import_design(path)
        assert result.details["motors"] and all(m["found"] for m in result.details["motors"]), (path.name, result.details)
        for name in _mission_motor_names(result.toml_text):
            find_entry(name)


def test_every_rocksim_designs_stored_motor_is_written(reference: Path) -> None:
    tried = 0
    for path in sorted((reference / "rocksim").glob("*.rkt")):
        stored = _stored_rocksim_motors(path)
        if not stored:
            continue
        tried += 1
        result = import_rocksim(path)
        assert _mission_motor_names(result.toml_text) == stored, path.name
        assert not any("not written" in w for w in result.warnings)
    assert tried >= 2  # TubeFins1 and TubeFins2 store the Estes C6


def test_a_stored_motor_the_library_has_under_another_maker_is_written(reference: Path, tmp_path: Path) -> None:
    text = (reference / "rocksim" / "TubeFins1.rkt").read_text(encoding="utf-8", errors="replace")
    assert "<EngineMfg>Estes</EngineMfg>" in text
    apogee = tmp_path / "apogee.rkt"
    apogee.write_text(text.replace("<EngineMfg>Estes</EngineMfg>", "<EngineMfg>Apogee</EngineMfg>")
                      .replace("<EngineCode>C6</EngineCode>", "<EngineCode>E6</EngineCode>"), encoding="utf-8")
    assert _mission_motor_names(import_rocksim(apogee).toml_text) == ["Apogee E6"]
    missing = tmp_path / "missing.rkt"
    missing.write_text(text.replace("<EngineCode>C6</EngineCode>", "<EngineCode>C66</EngineCode>"), encoding="utf-8")
    result = import_rocksim(missing)
    assert _mission_motor_names(result.toml_text) == []
    assert any("Estes C66" in w and "not written" in w for w in result.warnings)
