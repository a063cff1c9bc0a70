"""`rocketsim fly`: every output file, the summary keys of docs/outputs.md, exit codes."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
SINGLE_KEYS = {
    "apogee": {"time_s", "x_m", "y_m", "altitude_m", "altitude_asl_m"},
    "landing": {"time_s", "x_m", "y_m", "distance_m", "bearing_deg"},
    "rail_exit": {"time_s", "speed_mps"},
}
SCALAR_KEYS = {"max_speed_mps", "max_mach", "max_acceleration_mps2", "static_margin_cal", "ballistic_failure"}


def run(*args: str):
    return CliRunner().invoke(app, list(args), env={"COLUMNS": "120"})


def _check_keys(summary: dict) -> None:
    for key, sub in SINGLE_KEYS.items():
        assert sub <= set(summary[key]), key
    assert SCALAR_KEYS <= set(summary)


@pytest.mark.parametrize("ballistic", [False, True])
def test_fly_writes_every_file(tmp_path: Path, ballistic: bool) -> None:
    args = ["fly", str(REPO / "missions" / "clv2s1_k660.toml"), "-o", str(tmp_path)]
    result = run(*args, *(["--ballistic-failure"] if ballistic else []))
    assert result.exit_code == 0, result.output
    assert "apogee" in result.output
    for name in ("ascent.csv", "descent.csv", "flight_variables.csv", "summary.json", "trajectory.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    summary = json.loads((tmp_path / "summary.json").read_text())
    _check_keys(summary)
    assert summary["ballistic_failure"] is ballistic
    with open(tmp_path / "ascent.csv") as f:
        header = next(csv.reader(f))
    assert len(header) == 14 and header[0] == "time_s"
    with open(tmp_path / "descent.csv") as f:
        assert len(next(csv.reader(f))) == 7
    with open(tmp_path / "flight_variables.csv") as f:
        assert len(next(csv.reader(f))) == 39
    if ballistic:
        # No canopy: the rocket comes down much faster than under the 5.7 m/s main.
        assert summary["landing"]["speed_mps"] > 30.0


def test_fly_json_and_quiet(tmp_path: Path) -> None:
    mission = str(REPO / "missions" / "clv2s1_k660.toml")
    result = run("fly", mission, "-o", str(tmp_path / "a"), "--json")
    assert result.exit_code == 0
    printed = json.loads(result.stdout)
    assert printed == json.loads((tmp_path / "a" / "summary.json").read_text())
    quiet = run("fly", mission, "-o", str(tmp_path / "b"), "--quiet")
    assert quiet.exit_code == 0 and quiet.stdout.strip() == ""


def test_fly_staged_writes_per_configuration_files(tmp_path: Path) -> None:
    result = run("fly", str(REPO / "missions" / "camdart.toml"), "-o", str(tmp_path))
    assert result.exit_code == 0, result.output
    # camdart names its stages "dart" and "booster": files and summary keys carry those
    # names (docs/outputs.md); the stack is "dart+booster".
    for name in ("ascent_dart+booster.csv", "ascent_booster.csv", "ascent_dart.csv", "descent_booster.csv",
                 "descent_dart.csv", "flight_variables_dart+booster.csv", "flight_variables_dart.csv",
                 "flight_variables_booster.csv", "summary.json", "trajectory.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert not (tmp_path / "ascent_upper.csv").exists()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert list(summary["stages"]) == ["dart", "booster"]
    for stage in ("dart", "booster"):
        _check_keys(summary["stages"][stage])
        assert summary["stages"][stage]["name"] == stage


def test_missing_mission_is_exit_2(tmp_path: Path) -> None:
    result = run("fly", str(tmp_path / "nope.toml"), "-o", str(tmp_path))
    assert result.exit_code == 2
    assert "nope.toml" in result.output and "Traceback" not in result.output


def test_rocket_that_never_leaves_the_rail_is_exit_3(tmp_path: Path) -> None:
    text = (REPO / "missions" / "clv2s1_k660.toml").read_text()
    # 120 kg of ballast: a weight of ~1230 N, more than the K660's peak thrust of 1079 N
    # (../shared/reference/motors/README.md), so the pad never lets go.
    text = text.replace('{ type = "point_mass", mass = 1.0, position = 1.835, name = "Pm3" }',
                        '{ type = "point_mass", mass = 120.0, position = 1.835, name = "Pm3" }')
    mission = tmp_path / "heavy.toml"
    mission.write_text(text)
    result = run("fly", str(mission), "-o", str(tmp_path / "out"))
    assert result.exit_code == 3, result.output
    assert "rail" in result.output
