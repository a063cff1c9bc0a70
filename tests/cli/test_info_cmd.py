"""``rocketsim info``: the build-up breakdown, the parts table, ``-o DIR`` files, --json/--quiet.

Hand figures for missions/clv2s1_k660.toml are the ones derived in test_info_motors.py
(masses and CGs of each part, Barrowman CNα 9.168142 and Xcp 1.5360 m); the breakdown's
groups must add up to its total, and aero.csv's columns are those of docs/outputs.md.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
MISSION = REPO / "missions" / "clv2s1_k660.toml"
ENV = {"COLUMNS": "200"}
AERO_HEADER = ["mach", "cd_power_off", "cd_power_on", "cd_friction", "cd_pressure", "cd_base", "cd_fins",
               "cd_parasitic", "cna_per_rad", "xcp_m"]

# Part (name → mass kg, CG m) of the mission, by hand (test_info_motors.py derives each CG):
# conical shell nose at 2L/3, tube at its middle, trapezoid fin centroid 1.86 + 0.07, boattail
# frustum shell 2.085 + 0.016654, point masses where they are.
HAND_PARTS = {
    "N1": (0.025537, 2 * 0.47 / 3), "B1 body tube": (0.074224, 0.47 + 1.65 / 2), "F1": (0.0161, 1.93),
    "C1 boattail": (0.01, 2.101654), "B2 motor mount": (0.007446, 1.77 + 0.35 / 2), "Pm1": (0.473499, 0.25),
    "Pm2": (0.936699, 0.724), "Pm3": (1.0, 1.835), "Pm4": (0.75, 1.09), "Pm5": (0.46, 1.372),
}


def invoke(*args: str):
    return CliRunner().invoke(app, list(args), env=ENV)


@pytest.fixture(scope="module")
def info_json() -> dict:
    result = invoke("info", "--json", str(MISSION))
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_breakdown_adds_up_and_is_printed(info_json):
    (cfg,) = info_json["configurations"]
    b = cfg["cd_buildup"]
    assert b["mach"] == 0.3
    assert b["friction"] + b["pressure"] + b["base"] + b["parasitic"] == pytest.approx(b["total"], abs=2e-4)
    assert 0 < b["fins"] < b["total"]
    # the 54 mm motor's jet fills its nozzle exit, 0.7·54 = 37.8 mm (no exit data in a .eng;
    # Fleeman's powered base drag): (1 − 0.0378²/0.056²) = 54.4 % of the 56 mm base is left
    assert b["base_power_on"] == pytest.approx(b["base"] * (1 - 0.0378**2 / 0.056**2), rel=0.02)
    assert b["total_power_on"] < b["total"]
    # today's figure is still shown beside it
    assert cfg["cd_datcom"] == pytest.approx(0.400, abs=0.01)
    out = invoke("info", str(MISSION)).stdout
    for label in ("total Cd", "friction", "pressure", "base", "parasitic", "fins' share", "toolbox DATCOM"):
        assert label in out


def test_every_part_with_its_mass_and_cg(info_json):
    (cfg,) = info_json["configurations"]
    rows = {r["name"]: r for r in cfg["parts"]}
    for name, (mass, cg) in HAND_PARTS.items():
        assert rows[name]["mass_kg"] == pytest.approx(mass, abs=1e-5), name
        assert rows[name]["cg_m"] == pytest.approx(cg, abs=1e-4), name
    assert {r["type"] for r in cfg["parts"]} >= {"nose", "tube", "finset", "transition", "point_mass", "parachute"}
    out = invoke("info", str(MISSION)).stdout
    assert "B2 motor mount" in out and "0.0074" in out


def test_new_part_types_in_the_parts_table(tmp_path: Path):
    text = MISSION.read_text().replace(
        '  { type = "point_mass", mass = 0.473499',
        '  { type = "launch_lug", length = 0.05, outer_diameter = 0.012, inner_diameter = 0.010, mass = 0.003, position = 1.0, name = "lug" },\n'
        '  { type = "rail_button", count = 2, diameter = 0.011, height = 0.008, mass = 0.004, position = 1.2, name = "buttons" },\n'
        '  { type = "point_mass", mass = 0.473499')
    mission = tmp_path / "lugged.toml"
    mission.write_text(text)
    result = invoke("info", "--json", str(mission))
    assert result.exit_code == 0, result.output
    (cfg,) = json.loads(result.stdout)["configurations"]
    rows = {r["name"]: r for r in cfg["parts"]}
    assert rows["lug"]["mass_kg"] == pytest.approx(0.003) and rows["lug"]["cg_m"] == pytest.approx(1.025, abs=1e-6)
    assert rows["buttons"]["mass_kg"] == pytest.approx(0.004)
    assert cfg["cd_buildup"]["parasitic"] > 0.02  # lug ≈ 0.022 and buttons ≈ 0.019 on this 75 mm body


def test_output_folder_files(tmp_path: Path):
    out = tmp_path / "info"
    result = invoke("info", str(MISSION), "-o", str(out), "--quiet")
    assert result.exit_code == 0, result.output
    assert result.stdout == ""
    for name in ("aero.csv", "aero.png", "intab1.csv", "intab2.csv", "intab3.csv"):
        assert (out / name).is_file(), name
    assert (out / "aero.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with (out / "aero.csv").open(newline="") as handle:
        reader = csv.reader(handle)
        assert next(reader) == AERO_HEADER
        rows = [[float(v) for v in row] for row in reader]
    mach = [r[0] for r in rows]
    assert mach[0] == pytest.approx(0.05) and mach[-1] == pytest.approx(3.0)
    for r in rows:
        assert r[1] == pytest.approx(r[3] + r[4] + r[5] + r[7], rel=1e-7)  # off = friction + pressure + base + parasitic
        assert r[2] <= r[1] and 0 <= r[6] <= r[1]
    with (out / "intab1.csv").open(newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        first = [float(v) for v in next(reader)]
    assert header[:3] == ["time_s", "thrust_N", "mass_kg"] and header[9] == "cg_m" and len(header) == 11
    assert first[2] == pytest.approx(5.702505, abs=1e-5) and first[9] == pytest.approx(1.37226, abs=1e-4)
    with (out / "intab2.csv").open(newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        alphas = [float(row[0]) for row in reader]
    assert header[0] == "alpha_rad" and header[1].startswith("Re_") and alphas[0] == 0.0
    with (out / "intab3.csv").open(newline="") as handle:
        reader = csv.reader(handle)
        assert next(reader) == ["cna_per_rad", "xcp_m"]
        cna, xcp = (float(v) for v in next(reader))
    assert cna == pytest.approx(9.168142, abs=1e-4) and xcp == pytest.approx(1.5360, abs=1e-4)


def test_json_with_output_has_the_files_numbers(tmp_path: Path):
    out = tmp_path / "info"
    result = invoke("info", str(MISSION), "-o", str(out), "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    (cfg,) = doc["configurations"]
    assert sorted(Path(p).name for p in doc["files"]) == ["aero.csv", "aero.png", "intab1.csv", "intab2.csv", "intab3.csv"]
    with (out / "aero.csv").open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [float(r["cd_power_off"]) for r in rows] == pytest.approx(cfg["aero"]["cd_power_off"], rel=1e-8)
    assert cfg["intab3"]["rows"][0] == pytest.approx([9.168142, 1.5360], abs=1e-4)


def test_refuses_another_missions_folder(tmp_path: Path):
    out = tmp_path / "info"
    assert invoke("info", str(MISSION), "-o", str(out), "--quiet").exit_code == 0
    other = REPO / "missions" / "clv2s1_l730.toml"
    result = invoke("info", str(other), "-o", str(out), "--quiet")
    assert result.exit_code == 2
    assert "Traceback" not in result.output
    assert invoke("info", str(other), "-o", str(out), "--quiet", "--force").exit_code == 0


def test_staged_mission_names_its_files(tmp_path: Path):
    out = tmp_path / "dart"
    result = invoke("info", str(REPO / "missions" / "camdart.toml"), "-o", str(out), "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    names = [c["name"] for c in doc["configurations"]]
    assert len(names) >= 2
    for cfg in doc["configurations"]:
        assert cfg["cd_buildup"]["total"] > 0
    produced = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
    assert len([p for p in produced if p.startswith("aero_") and p.endswith(".csv")]) == len(names)
    assert not (out / "aero.csv").exists()
