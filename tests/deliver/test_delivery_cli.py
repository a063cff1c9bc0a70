"""``rocketsim deliver`` through typer's CliRunner: outputs, summary keys, exit codes."""

from __future__ import annotations

import json
import math

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.flight.geodesy import latlon_to_local
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission

ENV = {"COLUMNS": "200", "NO_COLOR": "1"}


def run(*args: str):
    return CliRunner().invoke(app, ["deliver", *args], env=ENV)


def test_cli_delivers_and_writes_the_fly_outputs(windy_clv2_path, tmp_path) -> None:
    out = tmp_path / "out"
    res = run(str(windy_clv2_path), "--target", "300,-120", "-o", str(out))
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    for key in ("declination_deg", "bearing_deg", "iterations", "miss_distance_m", "apogee", "landing"):
        assert key in summary
    assert summary["miss_distance_m"] <= 10.0 and 1 <= summary["iterations"] <= 6
    assert math.hypot(summary["landing"]["x_m"] - 300.0, summary["landing"]["y_m"] + 120.0) <= 10.0
    # Each flight is shown as it happens, then the final setting.
    assert res.output.count("flight ") >= summary["iterations"]
    assert f"declination {summary['declination_deg']:.2f}°" in res.output
    for name in ("ascent.csv", "descent.csv", "flight_variables.csv", "trajectory.png"):
        assert (out / name).is_file(), name


def test_cli_accepts_a_negative_first_coordinate(windy_clv2_path, tmp_path) -> None:
    res = run(str(windy_clv2_path), "--target", "-500,500", "-o", str(tmp_path))
    assert res.exit_code == 0, res.output
    assert json.loads((tmp_path / "summary.json").read_text())["miss_distance_m"] <= 10.0


def test_cli_target_latlon_is_converted_on_the_tangent_plane(windy_clv2_path, tmp_path) -> None:
    res = run(str(windy_clv2_path), "--target-latlon", "52.170,0.050", "-o", str(tmp_path))
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    east, north = latlon_to_local(52.170, 0.050, 52.175, 0.043)
    flight = fly(load_mission(windy_clv2_path), declination_deg=summary["declination_deg"],
                 bearing_deg=summary["bearing_deg"])
    ground = flight.legs[0].event(EventKind.GROUND).position
    assert math.hypot(ground[0] - east, ground[1] - north) <= 10.0


def test_cli_unreachable_target_exits_4_with_the_closest_point(windy_clv2_path, tmp_path) -> None:
    res = run(str(windy_clv2_path), "--target", "5000,-3000", "--max-iter", "12", "-o", str(tmp_path))
    assert res.exit_code == 4, res.output
    assert "out of reach" in res.output and "closest landing found" in res.output
    assert "declination 20.00°" in res.output
    flights = [line for line in res.output.splitlines() if line.startswith("flight ")]
    assert 1 <= len(flights) <= 12
    assert not (tmp_path / "summary.json").exists()


@pytest.mark.parametrize("args", [["--target", "abc"], ["--target", "1,2,3"], [],
                                  ["--target", "1,2", "--target-latlon", "52,0"], ["--target", "1,2", "--tolerance", "0"]],
                         ids=["not-numbers", "three-numbers", "no-target", "both-targets", "zero-tolerance"])
def test_cli_bad_targets_exit_2(windy_clv2_path, args) -> None:
    res = run(str(windy_clv2_path), *args)
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output


def test_cli_target_latlon_needs_site_coordinates(windy_clv2_no_latlon_path) -> None:
    res = run(str(windy_clv2_no_latlon_path), "--target-latlon", "52.17,0.05")
    assert res.exit_code == 2, res.output
    assert "launch.site" in res.output and "latitude and longitude" in res.output
