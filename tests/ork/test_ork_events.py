"""Configurations, motors, events and launch settings of imported OpenRocket designs.

Oracles: the designs' own stored settings as the README tables list them (motors per
configuration with delays, ignition and separation events per configuration, deployment
events and altitudes, rod length/angle/direction, wind speed and direction), and
OpenRocket's rules for them (SCHEMA.md §7–§11): an ``automatic`` upper motor lights at the
ejection charge of the stage below (burnout + that motor's delay); ``ejection`` separation
is burnout + the stage's own delay; the wind direction is stored in radians, blowing FROM.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from ork_docs import document, inner_tube, mount, nose, simple, simulation, tube
from rocketsim.errors import InputError
from rocketsim.importers.ork import parse_ork_bytes
from rocketsim.importers.ork_mission import build_mission
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.writer import mission_toml


def _data(path: Path, **kw) -> dict:
    return tomllib.loads(import_openrocket(path, **kw).toml_text)


def _text_data(text: str, **kw) -> tuple[dict, tuple[str, ...]]:
    plan = build_mission(parse_ork_bytes(text.encode(), "t.ork"), **kw).plan
    return tomllib.loads(mission_toml(plan)), plan.warnings


def test_configurations_by_default_name_id_and_number(ork_dir: Path) -> None:
    path = ork_dir / "simple_model_rocket.ork"
    # default: e1dc7488 (C6, 5 s; README "default yes"); by id prefix, full id and number
    assert _data(path)["rocket"]["motors"][0] | {"position": 0} == {"name": "Estes C6", "position": 0, "delay": 5.0,
                                                                    "ignition": {"event": "launch"}}
    assert _data(path, config="da326836")["rocket"]["motors"][0]["name"] == "Estes A8"
    assert _data(path, config="05896b5a-71a7-48ac-b7ae-eadeb267975b")["rocket"]["motors"][0]["delay"] == 4.0
    assert _data(path, config="3")["rocket"]["motors"][0]["delay"] == 3.0  # b13e8ca2: C6, 3 s
    with pytest.raises(InputError) as info:
        import_openrocket(path, config="nope")
    assert "no motor configuration 'nope'" in str(info.value) and "e1dc7488" in str(info.value)
    # a named configuration: two_stage's "[I59WN-P; I357T-14]"
    named = _data(ork_dir / "two_stage_high_power_rocket.ork", config="[I59WN-P; I357T-14]")
    assert [m["name"] for s in named["stages"] for m in s["motors"]] == ["AeroTech I59WN", "AeroTech I357T"]


def test_a_simulation_brings_its_configuration_and_launch_settings(ork_dir: Path) -> None:
    data = _data(ork_dir / "dual_parachute_deployment.ork", simulation=3)  # J570W, 10 ft rod
    assert data["rocket"]["motors"][0] == {"name": "AeroTech J570W", "position": pytest.approx(data["rocket"]["motors"][0]["position"]),
                                           "delay": "plugged", "ignition": {"event": "launch"}}
    launch = data["launch"]
    assert (launch["rail_length"], launch["declination"]) == (3.048, 0.0)
    assert launch["site"] == {"latitude": 28.61, "longitude": -80.6, "altitude": 0.0}
    # 2 m/s stored with direction π/2 rad: from the east (README: 1.5707963… → 90.0)
    assert data["atmosphere"] == {"source": "isa", "wind": {"speed": 2.0, "from": pytest.approx(90.0)}}


def test_dual_deploy_events(ork_dir: Path) -> None:
    # Drogue at apogee, main at 152.4 m (500 ft) descending; plugged motors (README).
    parts = _data(ork_dir / "dual_parachute_deployment.ork")["rocket"]["parts"]
    chutes = {p["name"]: p for p in parts if p["type"] == "parachute"}
    assert chutes['Apex 12" Drouge Parachute']["deploy"] == {"event": "apogee"}
    assert chutes['Apex 12" Drouge Parachute']["role"] == "drogue"
    assert chutes['Elliptical 12-Gore 42" Parachute']["deploy"] == {"event": "altitude", "altitude": 152.4}
    # Cd 1.5 on π·1.0668²/4 m² (the design's own Cd; "auto" would be 0.8)
    main = chutes['Elliptical 12-Gore 42" Parachute']
    assert (main["cd"], main["area"]) == (1.5, pytest.approx(math.pi * 1.0668**2 / 4))


def test_two_stage_events_per_configuration(ork_dir: Path) -> None:
    path = ork_dir / "two_stage_high_power_rocket.ork"
    one = _data(path)  # cf7a0b8c: H148R-0 + H148R-0; booster separates at burnout; sustainer lights at burnout
    sustainer, booster = one["stages"]
    assert booster["separation"] == {"event": "burnout"}
    assert sustainer["motors"][0]["ignition"] == {"event": "burnout"} and sustainer["motors"][0]["delay"] == 0.0
    assert booster["motors"][0]["ignition"] == {"event": "launch"}
    deploys = {p["name"]: p["deploy"] for s in one["stages"] for p in s["parts"] if p["type"] == "parachute"}
    # the default is "ejection" but both configurations override: drogue/booster at apogee, main at 152.4 m
    assert deploys == {"Sustainer Main": {"event": "altitude", "altitude": 152.4}, "Sustainer Drogue": {"event": "apogee"},
                       "Booster Chute": {"event": "apogee"}}
    two = _data(path, config="fadeeef3")  # I59WN plugged + I357T-14, separation at the sustainer's ignition
    assert two["stages"][0]["motors"][0]["delay"] == "plugged" and two["stages"][1]["motors"][0]["delay"] == 14.0
    # the sustainer lights at the booster's burnout (mount default "burnout"), so separation
    # "upperignition" is that same burnout
    assert two["stages"][1]["separation"] == {"event": "burnout"}


def test_three_stages_light_at_the_ejection_charge_below(ork_dir: Path) -> None:
    data = _data(ork_dir / "three_stage_low_power_rocket.ork", config="b13e8ca2")  # C6-7 + C6-0 + C6-0
    names = [s["name"] for s in data["stages"]]
    assert len(set(names)) == 3 and names[0] == "Sustainer"  # the two "Booster stage"s get distinct names
    top, middle, bottom = data["stages"]
    # automatic: at the ejection charge of the stage below = its burnout + its delay (0 s)
    assert top["motors"][0]["ignition"] == {"event": "burnout"} and middle["motors"][0]["ignition"] == {"event": "burnout"}
    assert bottom["motors"][0]["ignition"] == {"event": "launch"}
    assert middle["separation"] == bottom["separation"] == {"event": "burnout"}  # upperignition = that burnout
    assert top["motors"][0]["delay"] == 7.0
    chute = next(p for p in top["parts"] if p["type"] == "parachute")
    assert chute["deploy"] == {"event": "ejection"}  # the sustainer's own C6-7 charge


def test_an_automatic_motor_above_a_delayed_charge_waits_for_it() -> None:
    # stage 1 lights "automatic": at the ejection charge of stage 2, whose motor has a 2 s
    # delay → 2 s after that stage's burnout; stage 2 separates on "ejection" → the same.
    configs = ('<motorconfiguration configid="c" default="true"><stage number="0" active="true"/>'
               '<stage number="1" active="true"/></motorconfiguration>')
    upper = f"<subcomponents>{nose()}{tube(children=inner_tube(extra=mount('c', delay='6')))}</subcomponents>"
    lower = (f"<separationevent>ejection</separationevent><separationdelay>0.5</separationdelay>"
             f"<subcomponents>{tube(name='Booster', children=inner_tube(extra=mount('c', 'D12', delay='2')))}</subcomponents>")
    data, _ = _text_data(document(stages=[upper, lower], configs=configs))
    assert data["stages"][0]["motors"][0]["ignition"] == {"event": "burnout", "delay": 2.0}
    assert data["stages"][1]["separation"] == {"event": "burnout", "delay": 2.5}


def test_launch_settings_conversions() -> None:
    # into_wind false: the rod leans toward its own direction (30°); 5° from vertical; wind
    # 3 m/s from π/4 rad = 45°; site 120 m ASL at 52.1° N, 0.5° W.
    data, _ = _text_data(simple().replace("<simulations></simulations>", f"<simulations>{simulation('cfg-1')}</simulations>"))
    assert data["launch"] == {"rail_length": 1.5, "declination": 5.0, "bearing": 30.0,
                              "site": {"latitude": 52.1, "longitude": -0.5, "altitude": 120.0}}
    assert data["atmosphere"]["wind"] == {"speed": 3.0, "from": pytest.approx(45.0)}
    into, _ = _text_data(simple().replace("<simulations></simulations>",
                                          f"<simulations>{simulation('cfg-1', into_wind='true')}</simulations>"))
    assert into["launch"]["bearing"] == pytest.approx(45.0)  # turned into the wind (SimulationOptions)
    lean, _ = _text_data(simple().replace("<simulations></simulations>",
                                          f"<simulations>{simulation('cfg-1', angle=-4.0, direction=10.0)}</simulations>"))
    assert (lean["launch"]["declination"], lean["launch"]["bearing"]) == (4.0, 190.0)


def test_no_simulation_means_default_launch_settings_and_a_warning() -> None:
    data, warnings = _text_data(simple())
    assert data["launch"]["rail_length"] == 1.0 and any("stores no simulation" in w for w in warnings)


def test_parallel_boosters_become_the_bottom_stage(ork_dir: Path) -> None:
    path = ork_dir / "parallel_booster_staging.ork"
    with_boosters = import_openrocket(path, config="6e2539fb")
    data = tomllib.loads(with_boosters.toml_text)
    core, boosters = data["stages"]
    # two E12-0 side by side, 24 mm tubes touching the 57.4 mm core: axes R_core + R_booster off
    axis = pytest.approx(0.028702 + 0.0168275)
    assert boosters["motors"] == [{"name": "Estes E12", "position": pytest.approx(boosters["motors"][0]["position"]),
                                   "count": 2, "radial_position": axis,
                                   "delay": 0.0, "ignition": {"event": "launch"}}]
    assert boosters["separation"] == {"event": "burnout"}  # "ejection" with a 0 s delay
    # a side-booster stage: one booster's parts on its own axis, two of them at the radius
    assert boosters["radial_position"] == axis and boosters["count"] == 2
    kinds = [p["type"] for p in boosters["parts"]]
    assert {"nose", "tube", "finset"} <= set(kinds)
    assert core["motors"][0]["ignition"] == {"event": "launch"} and core["motors"][0]["name"] == "AeroTech I115W"
    assert any("side boosters" in w for w in with_boosters.warnings)
    without = tomllib.loads(import_openrocket(path).toml_text)  # 61807321: no booster motors, never separates
    core, boosters = without["stages"]
    assert "separation" not in boosters and boosters["count"] == 2  # stays attached: pods


def test_unknown_motor_is_a_placeholder_in_valid_toml(tmp_path: Path) -> None:
    text = simple(designation="Q9999", maker="Nobody")
    data, warnings = _text_data(text)
    assert data["rocket"]["motors"][0]["name"] == "Nobody Q9999"
    assert any("not in rocketsim's motor library" in w and "placeholder" in w for w in warnings)
    assert "PLACEHOLDER" in mission_toml(build_mission(parse_ork_bytes(text.encode(), "t.ork")).plan)
    from rocketsim.mission.loader import parse_mission

    with pytest.raises(InputError) as info:  # the loader then names the motor to fix
        parse_mission(mission_toml(build_mission(parse_ork_bytes(text.encode(), "t.ork")).plan), base_dir=tmp_path)
    assert any("motors[0].name" in p.where or "motor.name" in p.where for p in info.value.problems)


def test_inactive_stage_is_left_out(ork_dir: Path) -> None:
    # A configuration without stage 1: only the top stage flies.
    configs = ('<motorconfiguration configid="c" default="true"><stage number="0" active="true"/>'
               '<stage number="1" active="false"/></motorconfiguration>')
    upper = f"<subcomponents>{nose()}{tube(children=inner_tube(extra=mount('c')))}</subcomponents>"
    lower = f"<subcomponents>{tube(name='Booster', children=inner_tube(extra=mount('c', 'D12')))}</subcomponents>"
    data, warnings = _text_data(document(stages=[upper, lower], configs=configs))
    assert "rocket" in data and [m["name"] for m in data["rocket"]["motors"]] == ["Estes C6"]
    assert any("not active" in w for w in warnings)
