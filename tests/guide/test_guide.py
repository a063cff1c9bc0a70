"""The motor guide library (rocketsim.guide): a row is the flight ``fly`` gives the mission
written with that motor; the fit rule; the sort orders; the figures checked by hand.

Sources of the independent numbers:
* the lift-off mass is the sum of the part masses typed in missions/clv2s1_k660.toml plus the
  K660's loaded mass from its RASP header (1.949 kg);
* ThrustCurve.org, "Motor Statistics": initial thrust = mean thrust over the first 0.5 s;
* the static margin (x_cp − x_cg)/d at rail exit from the configuration's own CP model
  at the rail-exit Mach number (v / a, ISA sea-level speed of sound 340.29 m/s).
"""

from __future__ import annotations

import csv
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from rocketsim.errors import InputError
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.guide import Selection, find_mount, run_guide
from rocketsim.guide.rows import G0, nearest_delay
from rocketsim.values.motor import initial_thrust_n
from rocketsim.mission.loader import load_mission
from rocketsim.motors.library import catalogue, find_entry, load_entry

REPO = Path(__file__).resolve().parents[2]
MISSION = REPO / "missions" / "clv2s1_k660.toml"
#: Part masses of missions/clv2s1_k660.toml (kg), typed from the file.
PART_MASSES = (0.025537, 0.074224, 0.0161, 0.01, 0.007446, 0.473499, 0.936699, 1.0, 0.75, 0.46, 0.0, 0.0)
K660_LOADED_KG = 1.949


@pytest.fixture(scope="module")
def mission():
    return load_mission(MISSION)


@pytest.fixture(scope="module")
def entries():
    return catalogue().entries


def _three(entries):
    """The K660, a longer motor (AeroTech L1000, 727 mm) and a shorter one (AMW 1025J475-P)."""
    names = ("K660", "AeroTech L1000", "AMW 1025J475-P")
    files = {find_entry(n).file for n in names}
    return [e for e in entries if e.file in files]


@pytest.fixture(scope="module")
def three(mission, entries):
    return run_guide(mission, _three(entries), jobs=1)


def test_each_row_equals_fly_of_the_mission_written_with_that_motor(three, tmp_path: Path) -> None:
    text = MISSION.read_text(encoding="utf-8")
    assert len(three.rows) == 3
    for row in three.rows:
        assert row.status == "ok", row.reason
        stem = row.file.rsplit(".", 1)[0]
        written = text.replace('motor = { name = "K660", position = 1.548 }',
                               f'motor = {{ name = "{stem}", position = {row.position_m!r} }}')
        path = tmp_path / f"{stem}.toml"
        path.write_text(written, encoding="utf-8")
        result = fly(prepare(load_mission(path)))  # the normal path: TOML → loader → prepare → fly
        leg = result.legs[0]
        assert leg.config.mounts[0].motor.code == row.code
        assert row.apogee_m == pytest.approx(float(leg.event(EventKind.APOGEE).position[2]), abs=1e-9)
        rail = leg.event(EventKind.RAIL_EXIT)
        assert row.rail_exit_speed_mps == pytest.approx(float(np.linalg.norm(rail.velocity)), abs=1e-9)
        ground = leg.event(EventKind.GROUND)
        assert row.landing_distance_m == pytest.approx(math.hypot(*ground.position[:2]), abs=1e-9)
        fly_codes = sorted(w.code for w in result.warnings)
        row_codes = sorted([w.code for w in row.warnings] + [n.code for n in row.notes if "ahead of its mount" not in n.message])
        assert row_codes == fly_codes


def test_the_missions_own_motor_sits_where_the_mission_puts_it(three) -> None:
    k660 = next(r for r in three.rows if r.code == "K660")
    assert k660.position_m == pytest.approx(1.548, abs=1e-12)


def test_every_motor_ends_where_the_missions_motor_ends(three) -> None:
    # missions/clv2s1_k660.toml: the K660 (0.572 m) mounted flush with the aft end at 2.120 m.
    for row in three.rows:
        assert row.position_m + row.length_mm / 1000.0 == pytest.approx(2.120, abs=1e-9)


def test_thrust_to_weight_by_hand(three) -> None:
    k660 = next(r for r in three.rows if r.code == "K660")
    motor = load_entry(find_entry("K660"))
    # Mean thrust over [0, 0.5 s] by a fine trapezoid of the curve (independent of the exact
    # piecewise integral the library uses), over the lift-off weight summed from the file.
    t = np.linspace(0.0, 0.5, 200001)
    f = np.interp(t, motor.time_s, motor.thrust_n)
    initial = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)) / 0.5)
    weight = (sum(PART_MASSES) + K660_LOADED_KG) * 9.80665
    assert initial_thrust_n(motor.time_s, motor.thrust_n) == pytest.approx(initial, rel=1e-6)
    assert k660.thrust_to_weight == pytest.approx(initial / weight, rel=2e-3)  # fly's figure, to 3 decimals
    assert G0 == 9.80665


def test_optimum_delay_is_burnout_to_apogee(mission) -> None:
    result = fly(prepare(mission))
    leg = result.legs[0]
    row = run_guide(mission, [find_entry("K660")], jobs=1).rows[0]
    burnout = leg.event(EventKind.BURNOUT)
    apogee = leg.event(EventKind.APOGEE)
    assert burnout.time_s == pytest.approx(3.69, abs=1e-9)  # the K660's last curve point
    assert row.optimum_delay_s == pytest.approx(apogee.time_s - burnout.time_s, abs=1e-9)
    # The K660 is sold with 7 and 17 s (its header's delays "7-17"): 17 is the nearer.
    assert row.delays == "7-17" and row.delay_s == 17.0


def test_nearest_delay_rules() -> None:
    motor = replace(load_entry(find_entry("K660")), delays="6-10-14-P")
    assert nearest_delay(motor, 11.0) == 10.0
    assert nearest_delay(motor, 12.0) == 10.0  # a tie goes to the shorter delay (ejects before apogee, not after)
    assert nearest_delay(motor, 30.0) == 14.0
    assert nearest_delay(replace(motor, delays="P"), 11.0) is None
    assert nearest_delay(motor, None) is None


def test_rail_exit_margin_is_the_static_margin_at_rail_exit(mission, three) -> None:
    result = fly(prepare(mission))
    leg = result.legs[0]
    config = leg.config
    rail = leg.event(EventKind.RAIL_EXIT)
    cg = float(np.interp(rail.time_s, config.timetable.time_s, config.timetable.cg_m))
    mach = float(np.linalg.norm(rail.velocity)) / 340.29  # ~6 m above a sea-level pad
    k660 = next(r for r in three.rows if r.code == "K660")
    assert k660.rail_exit_margin_cal == pytest.approx(config.static_margin(cg, mach), abs=1e-3)


def test_a_54_mm_mount_lists_no_38_mm_motor_and_diameter_38_does(mission, entries) -> None:
    mount = find_mount(mission)
    assert mount.inner_diameter_m == pytest.approx(0.054) and mount.name == "B2 motor mount"
    with open(REPO / "rocketsim" / "data" / "motors" / "index.csv", newline="", encoding="utf-8") as f:
        index = [r for r in csv.DictReader(f) if r["chosen"] == "true"]
    n38 = sum(abs(float(r["diameter_mm"]) - 38.0) <= 1.0 for r in index)
    from rocketsim.guide import candidates

    fit54 = candidates(entries, mount, Selection())
    assert fit54 and all(abs(e.diameter_mm - 54.0) <= 1.0 for e in fit54)
    assert not any(abs(e.diameter_mm - 38.0) <= 1.0 for e in fit54)
    fit38 = candidates(entries, find_mount(mission, 38.0), Selection())
    assert len(fit38) == n38 > 0
    assert all(abs(e.diameter_mm - 38.0) <= 1.0 for e in fit38)


def test_rows_sort_by_apogee_or_by_closeness_to_the_target(mission, entries) -> None:
    by_apogee = run_guide(mission, entries, selection=Selection(impulse_class="L"), jobs=1)
    apogees = [r.apogee_m for r in by_apogee.rows]
    assert apogees == sorted(apogees)
    target = 3300.0
    ranked = run_guide(mission, entries, selection=Selection(impulse_class="L"), target_apogee_m=target, jobs=2)
    misses = [abs(r.apogee_m - target) for r in ranked.rows]
    assert misses == sorted(misses)
    best = min(by_apogee.rows, key=lambda r: abs(r.apogee_m - target))
    assert ranked.rows[0].file == best.file
    # the same flights whatever the order and the number of processes
    assert {r.file: r.apogee_m for r in ranked.rows} == {r.file: r.apogee_m for r in by_apogee.rows}


def _no_mount_mission(tmp_path: Path) -> Path:
    """clv2s1 with a solid body (a surface cylinder) instead of its body tube, and no motor tube."""
    lines = []
    for line in MISSION.read_text(encoding="utf-8").splitlines():
        if "B2 motor mount" in line:
            continue
        if "B1 body tube" in line:
            line = ('  { type = "cylinder", surface = true, length = 1.65, diameter = 0.075, mass = 0.074224, '
                    'position = 0.47, name = "B1 body" },')
        lines.append(line)
    path = tmp_path / "no_mount.toml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_a_mission_with_no_mount_needs_a_diameter(tmp_path: Path, entries) -> None:
    mission = load_mission(_no_mount_mission(tmp_path))
    with pytest.raises(InputError, match="--diameter"):
        find_mount(mission)
    mount = find_mount(mission, 54.0)
    assert mount.index is None and mount.aft_m == pytest.approx(2.120)
    result = run_guide(mission, _three(entries), selection=Selection(diameter_mm=54.0), jobs=1)
    assert [r.status for r in result.rows] == ["ok"] * 3
    assert not any(n.code == "motor_overhang" for r in result.rows for n in r.notes)  # no tube to be longer than


def test_a_staged_rocket_varies_its_bottom_motor_and_equals_fly(tmp_path: Path, entries) -> None:
    # missions/camdart.toml: a boosted dart; the booster's Cesaroni L1115 sits flush with the
    # aft end in the booster's 76 mm body tube. Rows: the top stage's (the dart's) apogee.
    path = REPO / "missions" / "camdart.toml"
    mission = load_mission(path)
    mount = find_mount(mission)
    assert mount.name == "B4_TR" and mount.diameter_mm == 76.0
    files = {find_entry(n).file for n in ("Cesaroni L1115", "AeroTech L1150R")}
    result = run_guide(mission, [e for e in entries if e.file in files], jobs=1)
    text = path.read_text(encoding="utf-8")
    for row in result.rows:
        assert row.status == "ok", row.reason
        stem = row.file.rsplit(".", 1)[0]
        written = tmp_path / f"{stem}.toml"
        written.write_text(text.replace('motor = { name = "L1115", position = 2.02 }',
                                        f'motor = {{ name = "{stem}", position = {row.position_m!r} }}'), encoding="utf-8")
        flown = fly(prepare(load_mission(written)))
        dart = flown.stage_path(flown.stage_names[0])
        apogee = next(e for leg in dart for e in leg.events if e.kind == EventKind.APOGEE)
        assert row.apogee_m == pytest.approx(float(apogee.position[2]), abs=1e-9)
        assert sorted(w.code for w in row.warnings) == sorted(w.code for w in flown.warnings
                                                              if w.code not in ("motor_overhang", "ejection_delay"))
        # the optimum delay is the booster's burnout to the booster's own apogee
        booster = flown.stage_path(flown.stage_names[-1])
        top = next(e for leg in booster for e in leg.events if e.kind == EventKind.APOGEE)
        assert row.optimum_delay_s == pytest.approx(top.time_s - find_entry(row.file).burn_time_s, abs=1e-6)


def test_a_cluster_is_refused_clearly(tmp_path: Path) -> None:
    text = "\n".join(ln for ln in MISSION.read_text(encoding="utf-8").splitlines() if "B2 motor mount" not in ln)
    text = text.replace('motor = { name = "K660", position = 1.548 }',
                        'motors = [ { name = "G80", position = 1.95, count = 3, radial_position = 0.02 } ]')
    path = tmp_path / "cluster.toml"
    path.write_text(text + "\n", encoding="utf-8")
    with pytest.raises(InputError, match="cluster"):
        find_mount(load_mission(path))


def test_a_motor_that_cannot_lift_the_rocket_is_a_failed_row(tmp_path: Path, entries) -> None:
    text = MISSION.read_text(encoding="utf-8").replace(
        '  { type = "point_mass", mass = 0.46, position = 1.372, name = "Pm5" },',
        '  { type = "point_mass", mass = 0.46, position = 1.372, name = "Pm5" },\n'
        '  { type = "point_mass", mass = 20.0, position = 1.0, name = "ballast" },')
    path = tmp_path / "heavy.toml"
    path.write_text(text, encoding="utf-8")
    mission = load_mission(path)
    result = run_guide(mission, entries, selection=Selection(impulse_class="I"), jobs=2)
    dry_weight = (sum(PART_MASSES) + 20.0) * 9.80665  # without the motor: a lower bound of the weight
    weak = [r for r in result.rows if find_entry(r.file).peak_thrust_n < dry_weight]
    assert weak, "the ballast should leave some I motors unable to lift the rocket"
    for row in weak:  # peak thrust below the weight: the pad holds the rocket
        assert row.status == "failed" and "never leaves" in row.reason and row.apogee_m is None
        assert not row.safe
    without_apogee = [r.apogee_m is None for r in result.rows]
    assert without_apogee == sorted(without_apogee)  # the rows without an apogee come last


def test_the_rows_do_not_depend_on_the_missions_own_motor(entries) -> None:
    # clv2s1_l730.toml is the same airframe with its L730 flush with the same aft end
    # (2.120 m): every motor then sits in the same place, so the two guides fly the same
    # rockets and must agree to the last bit.
    k660 = run_guide(load_mission(MISSION), entries, selection=Selection(impulse_class="L"), jobs=1)
    l730 = run_guide(load_mission(REPO / "missions" / "clv2s1_l730.toml"), entries,
                     selection=Selection(impulse_class="L"), jobs=1)
    assert [(r.file, r.apogee_m, r.position_m) for r in k660.rows] == [(r.file, r.apogee_m, r.position_m) for r in l730.rows]
