"""Missions name library motors as a flyer would: "Estes C6", "AeroTech H128W", "Cesaroni K660".

Each is loaded from mission text (a rocket sized for its motor) and must carry exactly the
library's curve; only the smallest, the Estes C6 model rocket, is flown, and its apogee is
held to the no-drag vacuum bound worked out below.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.errors import InputError
from rocketsim.mission.loader import parse_mission
from rocketsim.motors.library import MOTOR_PATH_ENV, find_motor

G0 = 9.80665  # m/s², standard gravity

MISSION = """
[mission]
name = "{name} test rocket"
[launch]
rail_length = 1.5
declination = 0.0
bearing = 0.0
[atmosphere]
source = "isa"
[rocket]
parts = [
  {{ type = "nose", shape = "ogive", length = {nose}, diameter = {d}, mass = {m_nose}, position = 0.0 }},
  {{ type = "tube", surface = true, length = {tube}, inner_diameter = {d_in}, outer_diameter = {d}, mass = {m_tube}, position = {nose} }},
  {{ type = "finset", count = 3, root_chord = {root}, tip_chord = {tip}, sweep = {tip}, span = {span}, thickness = 0.002, mass = {m_fins}, position = {fins_at} }},
  {{ type = "parachute", role = "main", cd = 1.2, area = {chute}, mass = 0.0, position = {nose} }},
]
motor = {{ name = "{name}", position = {motor_at} }}
[recovery]
main_altitude = 0.0
"""


def mission_text(name: str, diameter_m: float, length_m: float) -> str:
    """A three-fin rocket about 12 calibres long whose motor sits flush with the aft end."""
    d = max(diameter_m + 0.004, 0.025)
    nose, tube = 4 * d, max(8 * d, length_m + 2 * d)
    end = nose + tube
    scale = (d / 0.025) ** 2
    return MISSION.format(name=name, d=d, d_in=d - 0.001, nose=nose, tube=tube, m_nose=0.01 * scale,
                          m_tube=0.03 * scale, m_fins=0.008 * scale, root=2.4 * d, tip=1.2 * d, span=1.6 * d,
                          fins_at=end - 2.4 * d, chute=0.05 * scale, motor_at=end - length_m)


@pytest.fixture(autouse=True)
def _no_motor_path(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MOTOR_PATH_ENV, raising=False)


@pytest.mark.parametrize(("name", "code", "diameter_mm"),
                         [("Estes C6", "C6", 18), ("AeroTech H128W", "H128W", 29), ("Cesaroni K660", "K660", 54)])
def test_missions_find_motors_by_packet_name(name: str, code: str, diameter_mm: float, tmp_path: Path) -> None:
    library = find_motor(name)
    assert (library.code, round(library.diameter_m * 1000)) == (code, diameter_mm)
    mission = parse_mission(mission_text(name, library.diameter_m, library.length_m), "m.toml", tmp_path)
    motor = mission.stages[0].motors[0].motor
    assert (motor.code, motor.manufacturer) == (library.code, library.manufacturer)
    for attr in ("time_s", "thrust_n", "mass_kg"):
        np.testing.assert_array_equal(getattr(motor, attr), getattr(library, attr))


def test_an_unknown_or_ambiguous_motor_is_an_error_at_its_key(tmp_path: Path) -> None:
    for name, fragment in (("Estes C66", "unknown motor 'Estes C66'"), ("C6", "motor 'C6' is ambiguous")):
        with pytest.raises(InputError) as info:
            parse_mission(mission_text(name, 0.018, 0.07), "m.toml", tmp_path)
        (problem,) = [p for p in info.value.problems if "motor" in p.message]
        assert problem.where == "rocket.motor.name" and fragment in problem.message


def test_a_broken_motor_file_beside_the_mission_is_named(tmp_path: Path) -> None:
    # the mission's own motors/ folder holds a K660 that cannot be read: say so, do not fly
    # the shipped K660 instead
    (tmp_path / "motors").mkdir()
    (tmp_path / "motors" / "K660.eng").write_text("K660 54 572 0 1.0 2.0 CTI\n0.5 abc\n1 0\n", encoding="utf-8")
    with pytest.raises(InputError) as info:
        parse_mission(mission_text("K660", 0.054, 0.572), "m.toml", tmp_path)
    text = "\n".join(p.message for p in info.value.problems)
    assert "K660.eng cannot be read" in text and "K660.eng: line 2: thrust must be a number" in text


def test_estes_c6_model_rocket_flies_below_its_vacuum_bound(tmp_path: Path) -> None:
    from rocketsim import flight_summary, fly

    mission = parse_mission(mission_text("Estes C6", 0.018, 0.07), "c6.toml", tmp_path)
    motor = mission.stages[0].motors[0].motor
    airframe = sum(p.mass for p in mission.stages[0].parts)
    burnout = airframe + motor.dry_mass_kg
    # No drag, no gravity loss during the burn, all propellant burnt at once at the pad: the
    # speed is at most I/m_b and the height at most (I/m_b)²/(2 g0).
    # C6: I = 8.82 N·s; m_b = 0.048 kg airframe + 0.0123 kg spent motor: I/m_b = 146 m/s, 1090 m.
    v_max = motor.total_impulse_ns / burnout
    summary = flight_summary(fly(mission))
    assert summary["motors"] and "C6" in summary["motors"][0]["designation"]
    assert 0.0 < summary["max_speed_mps"] < v_max
    assert 0.0 < summary["apogee"]["altitude_m"] < v_max ** 2 / (2 * G0)


def test_a_motor_error_is_not_followed_by_its_consequences(tmp_path: Path) -> None:
    # An ejection-deployed chute needs a motor in its stage; with the motor's name wrong that
    # check would fire too and point at the chute: only the motor's line is reported.
    text = mission_text("K660W", 0.054, 0.572).replace('mass = 0.0, position', 'mass = 0.0, deploy = { event = "ejection" }, position')
    assert 'event = "ejection"' in text
    with pytest.raises(InputError) as info:
        parse_mission(text, "m.toml", tmp_path)
    (problem,) = info.value.problems
    assert problem.where == "rocket.motor.name"
    assert problem.message.startswith("unknown motor 'K660W'; did you mean Cesaroni K660")
    # with the right name the mission loads (the check itself is not what was removed)
    good = text.replace("K660W", "K660").replace('deploy = { event = "ejection" }', 'deploy = { event = "apogee" }')
    parse_mission(good, "m.toml", tmp_path)
