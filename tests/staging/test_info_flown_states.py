"""``rocketsim info`` and the report's rocket table show a staged rocket's configurations in
the states they really fly in: the stack on the rail and at burnout, each separated one at
its separation (a booster with its spent motor, an upper stage with its motor still loaded
when it lights after separation) and at its own burnout — never at a "lift-off" it does not
make.

Independent checks:
* masses by hand: the stage's part masses plus its motor's loaded or burnt-out mass from the
  motor file (the L1115 4.400/2.010 kg, K660 1.949/0.772 kg, K570 1.685/0.695 kg);
* times by hand from the separation plan: camdart's [staging] separation_time 4.49 s;
  three_stage's booster L1115 burns 4.48 s + 0.1 s → 4.58 s, the K660 lights 0.5 s later and
  burns 3.69 s, + 0.1 s → 8.87 s, the K570 lights 0.5 s later and burns 3.59 s → 12.96 s;
* CG by hand: the moment sum of the parts (shell frustum, trapezoid-fin and tube centroids)
  and the motor at its mid-length;
* the margin at separation against the one ``fly`` reports for the stage flying alone
  (summary.json ``stages.<name>.static_margin_alone_cal``), an independent path through the
  flight's own legs, to 0.01 cal.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.output.result_rows import rocket_table
from rocketsim.rocket.flown_states import assumed_plan
from rocketsim.rocket.description import configuration_report, configuration_spans, mission_configurations

REPO = Path(__file__).resolve().parents[2]
CAMDART = REPO / "missions" / "camdart.toml"
THREE = REPO / "missions" / "three_stage.toml"
ENV = {"COLUMNS": "200"}
#: camdart's booster parts: 0.25 + 0.979 + 0.2339 + 0.098 + 0.0393 + 0.2 + 2 × 0.02449 + 0.0314 kg.
BOOSTER_PARTS_KG = 1.88058
LIFTOFF_KEYS = ("mass_liftoff_kg", "cg_liftoff_m", "static_margin_liftoff_cal", "ixx_liftoff_kgm2")


def _info(mission: Path, *extra: str):
    result = CliRunner().invoke(app, ["info", str(mission), *extra], env=ENV)
    assert result.exit_code == 0, result.output
    return result.output


def _reports(mission) -> list[dict]:
    """``rocketsim info``'s report of each configuration of a loaded mission (the library)."""
    return [configuration_report(c, span) for c, span in zip(mission_configurations(mission),
                                                             configuration_spans(mission))]


def _configs(mission: Path) -> dict[str, dict]:
    return {c["name"]: c for c in json.loads(_info(mission, "--json"))["configurations"]}


@pytest.fixture(scope="module")
def camdart_summary(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("camdart") / "out"
    result = CliRunner().invoke(app, ["fly", str(CAMDART), "-o", str(out), "--quiet"], env=ENV)
    assert result.exit_code == 0, result.output
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def three_summary(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("three") / "out"
    result = CliRunner().invoke(app, ["fly", str(THREE), "-o", str(out), "--quiet"], env=ENV)
    assert result.exit_code == 0, result.output
    return json.loads((out / "summary.json").read_text())


def test_camdart_booster_at_separation_is_spent_and_matches_fly(camdart_summary) -> None:
    cfgs = _configs(CAMDART)
    stack, dart, booster = cfgs["dart+booster"], cfgs["dart"], cfgs["booster"]
    # the stack keeps its keys, and is the configuration summary.json judges at lift-off
    assert stack["flies_from"] == "rail" and stack["static_margin_liftoff_cal"] == pytest.approx(
        camdart_summary["static_margin_cal"], abs=0.01)
    assert stack["bottom_separation_time_s"] == pytest.approx(4.49)
    # booster alone: parts by hand + the L1115's burnt-out 2.010 kg (it burns 4.48 s < 4.49 s)
    parts = {"C2": (0.25, 1.07 + 0.08 * (0.021 + 2 * 0.0395) / (3 * (0.021 + 0.0395))),  # frustum shell
             "B4": (0.979, 1.15 + 1.49 / 2),
             # trapezoid centroid: [s(cr + 2ct) + cr² + cr·ct + ct²] / 3(cr + ct) aft of the root LE
             "F2": (0.2339, 2.42 + (0.12 * (0.2 + 0.12) + 0.04 + 0.012 + 0.0036) / (3 * 0.26)),
             "B6": (0.098, 1.58), "B7": (0.0393, 1.92), "Pm2": (0.2, 1.58), "CY3": (0.02449, 1.4785),
             "CY4": (0.02449, 1.6785), "P3": (0.0314, 1.73), "motor": (2.010, 2.02 + 0.621 / 2)}
    mass = sum(m for m, _ in parts.values())
    cg = sum(m * x for m, x in parts.values()) / mass - 1.07  # the booster's own front is 1.07 m
    assert booster["flies_from"] == "separation" and booster["separation_time_s"] == pytest.approx(4.49)
    assert booster["motor_spent_at_separation"] is True and booster["motor_burnout_time_s"] == pytest.approx(4.48)
    assert booster["mass_separation_kg"] == pytest.approx(mass, abs=1e-3)
    assert booster["cg_separation_m"] == pytest.approx(cg, abs=1e-3)
    assert [s["state"] for s in booster["states"]] == ["separation"]  # spent: no burnout of its own
    alone = camdart_summary["stages"]["booster"]["static_margin_alone_cal"]
    assert booster["static_margin_separation_cal"] == pytest.approx(alone, abs=0.01)
    # the 0.70 cal of the booster with its loaded motor is a state that never flies
    assert booster["static_margin_separation_cal"] > 1.5
    assert dart["static_margin_separation_cal"] == pytest.approx(
        camdart_summary["stages"]["dart"]["static_margin_alone_cal"], abs=0.01)
    for cfg in (dart, booster):
        assert not any(k in cfg for k in LIFTOFF_KEYS)


def test_three_stage_states_by_hand_and_against_fly(three_summary) -> None:
    cfgs = _configs(THREE)
    upper, sustainer = cfgs["sustainer+middle"], cfgs["sustainer"]
    middle, booster = cfgs["middle"], cfgs["booster"]
    sus_parts, mid_parts, boo_parts = 1.75, 1.07, 1.02  # sums of each stage's part masses
    assert [s["state"] for s in upper["states"]] == ["separation", "burnout"]
    assert upper["separation_time_s"] == pytest.approx(4.58) and upper["burnout_time_s"] == pytest.approx(8.77)
    # both upper motors loaded at 4.58 s (the K660 lights 0.5 s later); the K660 spent at 8.77 s
    assert upper["mass_separation_kg"] == pytest.approx(sus_parts + 1.685 + mid_parts + 1.949, abs=1e-3)
    assert upper["mass_burnout_kg"] == pytest.approx(sus_parts + 1.685 + mid_parts + 0.772, abs=1e-3)
    assert upper["bottom_separation_time_s"] == pytest.approx(8.87)
    # the sustainer separates loaded (its K570 lights 0.5 s later) and burns out alone
    assert sustainer["separation_time_s"] == pytest.approx(8.87)
    assert sustainer["mass_separation_kg"] == pytest.approx(sus_parts + 1.685, abs=1e-3)
    assert sustainer["burnout_time_s"] == pytest.approx(12.96)
    assert sustainer["mass_burnout_kg"] == pytest.approx(sus_parts + 0.695, abs=1e-3)
    # the lower stages separate 0.1 s after their burnout: spent
    assert middle["mass_separation_kg"] == pytest.approx(mid_parts + 0.772, abs=1e-3)
    assert booster["mass_separation_kg"] == pytest.approx(boo_parts + 2.010, abs=1e-3)
    assert booster["separation_time_s"] == pytest.approx(4.58)
    for name in ("sustainer", "middle", "booster"):
        assert cfgs[name]["static_margin_separation_cal"] == pytest.approx(
            three_summary["stages"][name]["static_margin_alone_cal"], abs=0.01), name
    for name, cfg in cfgs.items():
        if name != "sustainer+middle+booster":
            assert not any(k in cfg for k in LIFTOFF_KEYS), name
    assert cfgs["sustainer+middle+booster"]["static_margin_liftoff_cal"] == pytest.approx(
        three_summary["static_margin_cal"], abs=0.01)


@pytest.mark.parametrize("mission", [CAMDART, THREE])
def test_no_liftoff_label_for_a_separated_configuration(mission: Path) -> None:
    text = _info(mission)
    tables = text.split("static margin (cal)")
    assert "on the rail" in tables[0] and "lift-off" not in text
    assert text.count("at separation (") == len(_configs(mission)) - 1
    rows = rocket_table(_reports(load_mission(mission)))
    labels = " ".join([r.label for r in rows.rows] + [c.text for r in rows.rows for c in r.cells])
    assert "lift-off" not in labels and "at separation" in labels


def test_single_stage_keeps_lift_off_and_burnout() -> None:
    text = _info(REPO / "missions" / "clv2s1_k660.toml")
    assert "lift-off" in text and "on the rail" not in text and "at separation" not in text
    cfg = json.loads(_info(REPO / "missions" / "clv2s1_k660.toml", "--json"))["configurations"][0]
    assert "states" not in cfg and "mass_liftoff_kg" in cfg


def test_report_rocket_table_from_the_flight_labels_states(tmp_path: Path, camdart_summary) -> None:
    from rocketsim.flight.fly import fly
    from rocketsim.output.report import configuration_reports

    configs = configuration_reports(fly(load_mission(CAMDART)))
    table = rocket_table(configs)
    row = {r.label: [c.text for c in r.cells] for r in table.rows}
    assert "lift-off mass" not in row and row["states flown"][0].startswith("on the rail")
    booster = table.columns.index("booster") - 1
    assert row["states flown"][booster] == "at separation 4.49 s"
    alone = camdart_summary["stages"]["booster"]["static_margin_alone_cal"]
    assert float(row["static margin"][booster].split()[0]) == pytest.approx(alone, abs=0.01)


SIDE = (REPO / "tests" / "staging" / "data" / "side_boosters.toml.in").read_text().replace(
    "{separation}", "separation = SEPARATION")  # the side-booster mission of test_side_boosters.py


def test_side_boosters_separate_spent_and_the_core_flies_on_burning() -> None:
    mission = parse_mission(SIDE.replace("SEPARATION", '{ event = "burnout", delay = 0.1 }'), "side.toml",
                            REPO / "missions")
    cfgs = {c["name"]: c for c in _reports(mission)}
    boosters, core = cfgs["boosters"], cfgs["core"]
    # K660 burns 3.69 s; the set separates 0.1 s later with its two burnt-out motors
    assert boosters["separation_time_s"] == pytest.approx(3.79) and boosters["motor_spent_at_separation"]
    assert boosters["mass_separation_kg"] == pytest.approx(2 * (0.05 + 0.25 + 0.04 + 0.772), abs=1e-3)
    # the core's own K660 lit at launch is spent too: it coasts from separation
    assert core["mass_separation_kg"] == pytest.approx(0.3 + 0.9 + 0.15 + 0.1 + 0.772, abs=1e-3)
    assert not any(k in boosters or k in core for k in LIFTOFF_KEYS)


def test_an_altitude_separation_is_assumed_at_burnout_and_said() -> None:
    mission = parse_mission(SIDE.replace("SEPARATION", '{ event = "altitude", altitude = 300.0, delay = 0.2 }'),
                            "side.toml", REPO / "missions")
    plan, notes = assumed_plan(mission)
    assert plan[1] == pytest.approx(3.69 + 0.2) and "altitude" in notes[1] and "assumed" in notes[1]
    cfgs = {c["name"]: c for c in _reports(mission)}
    assert cfgs["boosters"]["separation_time_s"] == pytest.approx(3.89)
    assert "assumed" in cfgs["boosters"]["assumption"] and "assumed" in cfgs["core"]["assumption"]


def test_a_booster_that_parts_while_burning_separates_with_its_propellant(tmp_path: Path) -> None:
    """camdart with separation_time = 2.0 s, inside the L1115's 4.48 s burn: the booster
    separates still burning (mass by the manual §10 rule: propellant spent in proportion to
    impulse, from the motor file's thrust curve), then burns out alone; the stack's second
    state is that separation, not a burnout it never reaches."""
    import numpy as np

    mission_file = tmp_path / "early.toml"
    mission_file.write_text(CAMDART.read_text().replace("separation_time = 4.49 ", "separation_time = 2.0 "))
    cfgs = _configs(mission_file)
    stack, booster = cfgs["dart+booster"], cfgs["booster"]
    assert [s["state"] for s in stack["states"]] == ["liftoff", "end_separation"]
    assert stack["end_separation_time_s"] == pytest.approx(2.0)
    motor = load_mission(mission_file).stages[1].motors[0].motor
    t, f = np.asarray(motor.time_s, float), np.asarray(motor.thrust_n, float)
    grid = np.linspace(0.0, 2.0, 20001)
    spent = np.trapezoid(np.interp(grid, t, f), grid) / np.trapezoid(f, t)
    motor_mass = motor.loaded_mass_kg - spent * (motor.loaded_mass_kg - motor.dry_mass_kg)
    assert booster["mass_separation_kg"] == pytest.approx(BOOSTER_PARTS_KG + motor_mass, abs=5e-3)
    assert "motor_spent_at_separation" not in booster
    assert booster["burnout_time_s"] == pytest.approx(4.48)
    assert booster["mass_burnout_kg"] == pytest.approx(BOOSTER_PARTS_KG + motor.dry_mass_kg, abs=1e-3)
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["fly", str(mission_file), "-o", str(out), "--quiet"], env=ENV)
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert booster["static_margin_separation_cal"] == pytest.approx(
        summary["stages"]["booster"]["static_margin_alone_cal"], abs=0.01)
