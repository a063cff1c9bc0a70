"""``rocketsim guide``: exit codes, the --json document, --quiet, --strict, the output folder.

The flights themselves are checked in test_guide.py; here the command's behaviour
(docs/commands.md: one JSON document alone on stdout, nothing with --quiet, exit 2 on bad input
with one line, 5 with --strict when no motor is safe, each command its own folder).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.guide.files import CSV_COLUMNS

REPO = Path(__file__).resolve().parents[2]
MISSION = REPO / "missions" / "clv2s1_k660.toml"
ENV = {"COLUMNS": "200", "NO_COLOR": "1"}


def _run(*args: object):
    return CliRunner().invoke(app, [str(a) for a in args], env=ENV)


def test_json_is_one_document_with_one_row_per_motor(tmp_path: Path) -> None:
    res = _run("guide", MISSION, "--class", "L", "-o", tmp_path, "--json", "-j", "2")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)  # the whole of stdout
    assert doc["mount"]["part"] == "B2 motor mount" and doc["mount"]["inner_diameter_mm"] == 54.0
    assert doc["selection"] == {"impulse_class": "L", "maker": None, "diameter_mm": 54.0}
    assert doc["sorted_by"] == "apogee" and doc["target_apogee_m"] is None
    rows = doc["rows"]
    assert doc["n_motors"] == len(rows) > 0
    assert doc["n_safe"] == sum(r["safe"] for r in rows)
    assert [r["rank"] for r in rows] == list(range(1, len(rows) + 1))
    assert all(r["impulse_class"] == "L" and abs(r["diameter_mm"] - 54.0) <= 1.0 for r in rows)
    for key in ("apogee_m", "max_speed_mps", "max_mach", "rail_exit_speed_mps", "thrust_to_weight",
                "rail_exit_margin_cal", "optimum_delay_s", "delay_s", "landing_distance_m", "warnings", "notes"):
        assert key in rows[0]
    # guide.csv holds the same rows in the same order
    with open(tmp_path / "guide.csv", newline="", encoding="utf-8") as f:
        table = list(csv.DictReader(f))
    assert tuple(table[0]) == CSV_COLUMNS
    assert [r["file"] for r in table] == [r["file"] for r in rows]
    assert [float(r["apogee_m"]) for r in table] == [r["apogee_m"] for r in rows]
    marker = json.loads((tmp_path / ".rocketsim.json").read_text(encoding="utf-8"))
    assert marker["command"] == "guide" and sorted(marker["files"]) == ["guide.csv", "guide.png"]
    assert (tmp_path / "guide.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_quiet_prints_nothing_and_writes_the_files(tmp_path: Path) -> None:
    res = _run("guide", MISSION, "--class", "L", "--maker", "AeroTech", "-o", tmp_path, "--quiet")
    assert res.exit_code == 0 and res.stdout == ""
    assert (tmp_path / "guide.csv").is_file() and (tmp_path / "guide.png").is_file()


def test_the_table_ranks_by_the_target_apogee(tmp_path: Path) -> None:
    res = _run("guide", MISSION, "--class", "L", "--apogee", "3300", "-o", tmp_path, "--json")
    doc = json.loads(res.stdout)
    misses = [abs(r["apogee_m"] - 3300.0) for r in doc["rows"]]
    assert misses == sorted(misses) and doc["target_apogee_m"] == 3300.0
    res = _run("guide", MISSION, "--class", "L", "--apogee", "3300", "-o", tmp_path)
    assert res.exit_code == 0 and "ranked by closeness to 3,300 m" in res.stdout


def test_the_default_folder_is_out_stem_guide(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    res = _run("guide", MISSION, "--class", "L", "--maker", "AeroTech", "-q")
    assert res.exit_code == 0
    assert (tmp_path / "out" / "clv2s1_k660-guide" / "guide.csv").is_file()


def test_strict_exits_5_when_no_motor_is_safe(tmp_path: Path) -> None:
    mission = tmp_path / "strict.toml"
    # Every motor leaves a 6 m rail below 500 m/s: low_rail_exit_speed on every row.
    mission.write_text(MISSION.read_text(encoding="utf-8") + "\n[safety]\nmin_rail_exit_speed = 500.0\n", encoding="utf-8")
    res = _run("guide", mission, "--class", "L", "-o", tmp_path / "out", "--strict", "--json")
    assert res.exit_code == 5
    doc = json.loads(res.stdout)
    assert doc["n_safe"] == 0 and all("low_rail_exit_speed" in {w["code"] for w in r["warnings"]} for r in doc["rows"])
    assert "--strict" in res.stderr and (tmp_path / "out" / "guide.csv").is_file()
    assert _run("guide", mission, "--class", "L", "-o", tmp_path / "out", "-q").exit_code == 0  # not strict: 0
    assert _run("guide", MISSION, "--class", "L", "-o", tmp_path / "ok", "-q", "--strict").exit_code == 0


def test_bad_input_is_one_line_and_exit_2(tmp_path: Path) -> None:
    cases = [
        (["--class", "Q"], "--class"),
        (["--maker", "Nobody"], "--maker"),
        (["--diameter", "-5"], "--diameter"),
        (["--apogee", "nan"], "--apogee"),
        (["--jobs", "0"], "--jobs"),
        (["--diameter", "500"], "no library motor fits"),
    ]
    for extra, word in cases:
        res = _run("guide", MISSION, "-o", tmp_path / "out", *extra)
        assert res.exit_code == 2, (extra, res.output)
        assert word in res.stderr and len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr


def test_a_mission_with_no_mount_says_to_give_a_diameter(tmp_path: Path) -> None:
    lines = [ln for ln in MISSION.read_text(encoding="utf-8").splitlines() if "B2 motor mount" not in ln]
    text = "\n".join(lines).replace(
        '{ type = "tube", surface = true, length = 1.65, inner_diameter = 0.073, outer_diameter = 0.075, mass = 0.074224,',
        '{ type = "cylinder", surface = true, length = 1.65, diameter = 0.075, mass = 0.074224,')
    mission = tmp_path / "solid.toml"
    mission.write_text(text + "\n", encoding="utf-8")
    res = _run("guide", mission, "-o", tmp_path / "out")
    assert res.exit_code == 2 and "--diameter" in res.stderr and "solid.toml: rocket.parts" in res.stderr
    assert not (tmp_path / "out" / "guide.csv").exists()
    res = _run("guide", mission, "--diameter", "54", "--class", "L", "--maker", "AeroTech", "-o", tmp_path / "out", "-q")
    assert res.exit_code == 0


def test_every_flight_failing_is_exit_3(tmp_path: Path) -> None:
    mission = tmp_path / "heavy.toml"
    text = MISSION.read_text(encoding="utf-8").replace(
        '{ type = "point_mass", mass = 0.46,', '{ type = "point_mass", mass = 400.0,')
    mission.write_text(text, encoding="utf-8")
    res = _run("guide", mission, "--class", "I", "-o", tmp_path / "out", "--json")
    assert res.exit_code == 3 and "every motor" in res.stderr
    assert all(r["status"] == "failed" for r in json.loads(res.stdout)["rows"])


def test_it_does_not_write_over_another_commands_results(tmp_path: Path) -> None:
    assert _run("fly", MISSION, "-o", tmp_path, "-q").exit_code == 0
    res = _run("guide", MISSION, "--class", "L", "--maker", "AeroTech", "-o", tmp_path, "-q")
    assert res.exit_code == 2 and "rocketsim fly" in res.stderr and "--force" in res.stderr
    res = _run("guide", MISSION, "--class", "L", "--maker", "AeroTech", "-o", tmp_path, "-q", "--force")
    assert res.exit_code == 0 and (tmp_path / "guide.csv").is_file() and not (tmp_path / "summary.json").exists()


def test_the_k660_row_is_what_rocketsim_fly_reports(tmp_path: Path) -> None:
    assert _run("fly", MISSION, "-o", tmp_path / "fly", "-q").exit_code == 0
    summary = json.loads((tmp_path / "fly" / "summary.json").read_text(encoding="utf-8"))
    doc = json.loads(_run("guide", MISSION, "--class", "K", "--maker", "Cesaroni", "-o", tmp_path / "guide",
                          "--json").stdout)
    row = next(r for r in doc["rows"] if r["code"] == "K660")
    # summary.json rounds to the centimetre (apogee, landing) and the millimetre per second
    assert round(row["apogee_m"], 2) == summary["apogee"]["altitude_m"]
    assert round(row["rail_exit_speed_mps"], 3) == summary["rail_exit"]["speed_mps"]
    assert round(row["landing_distance_m"], 2) == summary["landing"]["distance_m"]
    assert row["max_mach"] == summary["max_mach"]
    assert [w["code"] for w in row["warnings"]] == [w["code"] for w in summary["warnings"]]  # none
