"""fly's headline figures: the static margin that flies (the stack on the rail
for a staged rocket; each stage's own once alone), ``info`` and ``fly`` agreeing on the
stability warnings, thrust-to-weight, margin at rail exit, apogee above sea level, every
motor listed with its delay, landing latitude/longitude and ``flight.kml``.

Independent checks: the static margin (x_cp − x_cg)/d from the configuration's own CP, CG
and diameter (Barrowman 1967); the K660's published total impulse (2437 N·s: the number in
its designation ``2437K660``, Cesaroni's catalogue); WGS-84 radii of curvature for small
offsets (Δφ = y/M, Δλ = x/(N cos φ); NIMA TR8350.2 §3 parameters a = 6378137 m,
1/f = 298.257223563).
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.flight.fly import fly
from rocketsim.flight.summary import flight_summary
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.output.result_rows import flight_table
from rocketsim.rocket.description import configuration_report, mission_configurations

REPO = Path(__file__).resolve().parents[2]
CAMDART = REPO / "missions" / "camdart.toml"
CLV2 = (REPO / "missions" / "clv2s1_k660.toml").read_text()


def _rows(summary) -> dict[str, list[str]]:
    return {r.label: [c.text for c in r.cells] for r in flight_table(summary).rows}


@pytest.fixture(scope="module")
def camdart():
    mission = load_mission(CAMDART)
    result = fly(mission)
    return mission, result, flight_summary(result)


def test_staged_lift_off_margin_is_the_stack_on_the_rail(camdart) -> None:
    mission, result, summary = camdart
    stack = result.legs[0].config  # dart+booster, on the rail
    hand = (stack.xcp - float(stack.timetable.cg_m[0])) / stack.reference_diameter
    assert summary["static_margin_cal"] == pytest.approx(hand, abs=1e-3)
    assert hand == pytest.approx(1.51, abs=0.01)  # `rocketsim info`'s dart+booster lift-off figure
    info = {c["name"]: c for c in (configuration_report(c) for c in mission_configurations(mission))}
    assert summary["static_margin_cal"] == pytest.approx(info[stack.name]["static_margin_liftoff_cal"], abs=1e-3)
    for stage in summary["stages"].values():  # every column: the configuration that lifts off
        assert stage["static_margin_cal"] == summary["static_margin_cal"]
    # Each stage's own margin from the moment it flies alone: its CG at separation.
    booster = result.leg("booster")
    t_sep = booster.segments[0].t[0]
    tt = booster.config.timetable
    import numpy as np

    cg = float(np.interp(t_sep - booster.config.ignition_time, tt.time_s, tt.cg_m))
    alone = (booster.config.xcp - cg) / booster.config.reference_diameter
    assert summary["stages"]["booster"]["static_margin_alone_cal"] == pytest.approx(alone, abs=1e-3)
    rows = _rows(summary)
    assert rows["static margin at lift-off"] == ["1.51 cal", "1.51 cal"]  # not the booster's 0.70 alone
    assert "static margin flying alone" in rows


def test_info_and_fly_agree_on_stability(camdart) -> None:
    from rocketsim.rocket.stability_notes import stability_notes

    mission, result, summary = camdart
    reports = [configuration_report(c) for c in mission_configurations(mission)]
    # The booster with a loaded motor (0.70 cal) never flies alone: no warning from either.
    assert stability_notes(mission, reports) == [[] for _ in reports]
    assert not {"low_stability", "unstable"} & {w["code"] for w in summary["warnings"]}
    # A 1.8 cal limit: the stack is under it at lift-off (1.51) and at rail exit (1.71).
    strict = parse_mission(CAMDART.read_text() + "\n[safety]\nmin_static_margin = 1.8\n", "c.toml", REPO / "missions")
    notes = stability_notes(strict, reports)
    assert notes[0] and notes[0][0].startswith("low_stability: dart+booster") and not any(notes[1:])
    flown = [w for w in fly(strict).warnings if w.code == "low_stability"]
    assert len(flown) == 1 and flown[0].message.startswith("dart+booster")
    assert summary["rail_exit"]["static_margin_cal"] == pytest.approx(1.71, abs=0.01)


def test_thrust_to_weight_and_headline_rows() -> None:
    result = fly(parse_mission(CLV2, "m.toml", REPO / "missions"))
    summary = flight_summary(result)
    config = result.legs[0].config
    motor = config.mounts[0].motor
    # Initial thrust (ThrustCurve.org: the mean thrust over the first 0.5 s) by a fine
    # trapezoid of the curve, over the lift-off weight m0·g0.
    t = np.linspace(0.0, 0.5, 200001)
    f = np.interp(t, motor.time_s, motor.thrust_n)
    initial = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)) / 0.5)
    hand = initial / (config.liftoff_mass * 9.80665)
    assert summary["thrust_to_weight"] == pytest.approx(hand, rel=2e-3)
    # the K660 starts on a spike: its lift-off push is well above the average thrust's
    assert summary["thrust_to_weight"] > 1.2 * 2437.0 / motor.burn_time_s / (config.liftoff_mass * 9.80665)
    rows = _rows(summary)
    assert rows["thrust-to-weight at lift-off"] == [f"{summary['thrust_to_weight']:.1f}"]
    assert rows["static margin at rail exit"] == [f"{summary['rail_exit']['static_margin_cal']:.2f} cal"]
    assert rows["motor"] == ["Cesaroni K660"]
    assert rows["optimum delay"] == [f"{summary['motors'][0]['optimum_delay_s']:.1f} s"]
    assert "apogee above mean sea level" not in rows  # the pad is at sea level
    high = flight_summary(fly(parse_mission(CLV2.replace("altitude = 0.0 }", "altitude = 250.0 }"), "m.toml",
                                            REPO / "missions")))
    asl = _rows(high)["apogee above mean sea level"]
    assert asl == [f"{high['apogee']['altitude_m'] + 250.0:,.1f} m"]


def test_every_motor_is_listed() -> None:
    summary = flight_summary(fly(load_mission(REPO / "missions" / "blackstreak.toml")))
    assert [(m["designation"], m["stage"], m["count"]) for m in summary["motors"]] == [
        ("AeroTech N2000W", "sustainer", 1), ("AeroTech N2000W", "booster", 1)]
    rows = _rows(summary)
    assert rows["motors"] == ["AeroTech N2000W", "AeroTech N2000W"]
    # Each optimum delay: that stage's apogee less its own motor's burnout (the last burnout
    # along its path: the sustainer rode the stack through the booster's).
    for m in summary["motors"]:
        stage = summary["stages"][m["stage"]]
        burnout = [e["time_s"] for e in stage["events"] if e["event"] == "burnout"][-1]
        assert m["optimum_delay_s"] == pytest.approx(stage["apogee"]["time_s"] - burnout, abs=0.02)


def test_landing_latitude_longitude_and_flight_kml(tmp_path: Path) -> None:
    res = CliRunner().invoke(app, ["fly", str(REPO / "missions" / "clv2s1_k660.toml"), "-o", str(tmp_path), "--quiet"])
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    landing = summary["landing"]
    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2.0 - f)
    phi = math.radians(52.175)
    n = a / math.sqrt(1.0 - e2 * math.sin(phi) ** 2)
    m = a * (1.0 - e2) / (1.0 - e2 * math.sin(phi) ** 2) ** 1.5
    assert landing["lat_deg"] == pytest.approx(52.175 + math.degrees(landing["y_m"] / m), abs=1e-6)
    assert landing["lon_deg"] == pytest.approx(0.043 + math.degrees(landing["x_m"] / (n * math.cos(phi))), abs=1e-6)
    kml = ET.parse(tmp_path / "flight.kml").getroot()
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    marks = {pm.findtext("k:name", namespaces=ns): pm for pm in kml.iter("{http://www.opengis.net/kml/2.2}Placemark")}
    lon, lat, _ = (float(v) for v in marks["landing"].findtext("k:Point/k:coordinates", namespaces=ns).split(","))
    assert (lat, lon) == pytest.approx((landing["lat_deg"], landing["lon_deg"]), abs=1e-7)
    path = marks["flight path"].findtext("k:LineString/k:coordinates", namespaces=ns).split()
    top = max(float(p.split(",")[2]) for p in path)
    assert top == pytest.approx(summary["apogee"]["altitude_asl_m"], abs=2.0)


def test_no_kml_without_a_position(tmp_path: Path) -> None:
    text = CLV2.replace("site = { latitude = 52.175, longitude = 0.043, altitude = 0.0 }", "site = { altitude = 0.0 }")
    mission = tmp_path / "m.toml"
    mission.write_text(text)
    res = CliRunner().invoke(app, ["fly", str(mission), "-o", str(tmp_path / "out"), "--quiet"])
    assert res.exit_code == 0, res.output
    assert not (tmp_path / "out" / "flight.kml").exists()
    assert "lat_deg" not in json.loads((tmp_path / "out" / "summary.json").read_text())["landing"]
