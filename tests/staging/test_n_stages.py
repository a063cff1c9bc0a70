"""Any number of stages, clusters, air-starts and ejection deployment.

Independent checks:
* masses: every separation splits the stack's mass into the pieces' exactly (1e-12), and
  Newton (separation forces are internal) keeps Σ momentum (1e-9), per separation;
* Tsiolkovsky: with drag and gravity off, each stage's burnout speed is
  Σ v_e,i ln(m0,i / m1,i) over the burns so far, v_e = I_total / m_propellant — exact for the
  manual §10 mass rule (propellant leaves in proportion to impulse: m dU/dt = F and
  dm = −(m_p/I) F dt give ΔU = (I/m_p) ln(m0/m1));
* a cluster of three equals one motor with three times the curve and masses (vertical,
  still air: attitude never moves, so the cluster's extra roll inertia plays no part);
* an air-start's delay moves its burnout by the delay; an ejection charge fires the motor's
  delay after burnout.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import rocketsim.flight.inputs as kernel_inputs_module
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.legs import mass_at
from rocketsim.mission.loader import load_mission, parse_mission

REPO = Path(__file__).resolve().parents[2]
THREE = REPO / "missions" / "three_stage.toml"


@pytest.fixture(scope="module")
def three():
    mission = load_mission(THREE)
    return mission, fly(mission)


def test_three_stages_fly_separate_and_land(three) -> None:
    mission, result = three
    assert [leg.name for leg in result.legs] == ["sustainer+middle+booster", "sustainer+middle", "sustainer",
                                                 "middle", "booster"]
    assert result.abort is None
    apogees = [result.leg(n).event(EventKind.APOGEE).position[2] for n in ("booster", "middle", "sustainer")]
    assert apogees[0] < apogees[1] < apogees[2]  # each stage adds its burn to the speed below
    for name in result.stage_names:
        assert result.leg(name).event(EventKind.GROUND).position[2] == pytest.approx(0.0, abs=1e-6)
    # Separations on burnout + 0.1 s (the mission's events), booster first.
    full, upper_stack = result.leg("sustainer+middle+booster"), result.leg("sustainer+middle")
    burn1 = full.event(EventKind.BURNOUT).time_s
    assert full.event(EventKind.SEPARATION).time_s == pytest.approx(burn1 + 0.1, abs=1e-9)
    # The middle motor lights 0.5 s after that separation and burns its own curve's length.
    burn2 = upper_stack.event(EventKind.BURNOUT).time_s
    k660 = mission.stages[1].motors[0].motor
    assert burn2 == pytest.approx(burn1 + 0.1 + 0.5 + k660.burn_time_s, abs=1e-9)
    assert upper_stack.event(EventKind.SEPARATION).time_s == pytest.approx(burn2 + 0.1, abs=1e-9)


@pytest.mark.parametrize("stack, lower, upper", [
    ("sustainer+middle+booster", "booster", "sustainer+middle"),
    ("sustainer+middle", "middle", "sustainer"),
])
def test_mass_and_momentum_split_at_each_separation(three, stack: str, lower: str, upper: str) -> None:
    _, result = three
    stack_leg = result.leg(stack)
    t, y = stack_leg.segments[-1].t_end, stack_leg.segments[-1].y_end
    lower_leg = result.leg(lower)
    upper_leg = result.leg(upper)
    m_stack = mass_at(stack_leg.config, t)
    m_lower, m_upper = mass_at(lower_leg.config, t), mass_at(upper_leg.config, t)
    assert m_lower + m_upper == pytest.approx(m_stack, rel=1e-12)
    p_pieces = lower_leg.segments[0].y[0, 7:10] + upper_leg.segments[0].y[0, 7:10]
    np.testing.assert_allclose(p_pieces, y[7:10], rtol=1e-9, atol=1e-9 * np.linalg.norm(y[7:10]))


def _vacuum_atmosphere() -> AtmosphereTable:
    """Air of negligible density (no drag, no normal force) up to 200 km."""
    alt = np.array([-1000.0, 200_000.0])
    zero = np.zeros(2)
    return AtmosphereTable(alt, zero, zero, zero, np.full(2, 1e-12), np.full(2, 288.15))


def test_burnout_speeds_follow_tsiolkovsky(monkeypatch) -> None:
    monkeypatch.setattr(kernel_inputs_module, "G0", 0.0)  # gravity off
    mission = load_mission(THREE)
    prepared = prepare(mission)
    result = fly(prepared, atmosphere=_vacuum_atmosphere())
    # Each burn: the configuration that burns it, from its ignition to its burnout.
    burns = [("sustainer+middle+booster", 2), ("sustainer+middle", 1), ("sustainer", 0)]
    expected = 0.0
    for leg_name, stage in burns:
        leg = result.leg(leg_name)
        motor = mission.stages[stage].motors[0].motor
        v_e = motor.total_impulse_ns / motor.propellant_mass_kg
        t_burnout = leg.event(EventKind.BURNOUT).time_s
        t_ignition = t_burnout - motor.burn_time_s
        m0, m1 = mass_at(leg.config, t_ignition), mass_at(leg.config, t_burnout)
        assert m0 - m1 == pytest.approx(motor.propellant_mass_kg, rel=1e-9)
        expected += v_e * math.log(m0 / m1)
        speed = float(np.linalg.norm(leg.event(EventKind.BURNOUT).velocity))
        assert speed == pytest.approx(expected, rel=1e-3), leg_name


# --- clusters and air-starts ---------------------------------------------------------------

ENG = """; test motor: 100 N for 1 s, down to 0 at 1.5 s (125 N·s)
T100 29 200 5-7 {prop:.4f} {total:.4f} test
0.0 {f0:.3f}
1.0 {f0:.3f}
1.5 0.0
"""

BODY = """
[launch]
rail_length = 3.0
declination = 0.0
[atmosphere]
source = "isa"
[rocket]
parts = [
  {{ type = "nose", shape = "ogive", length = 0.3, diameter = 0.1, mass = 0.2, position = 0.0 }},
  {{ type = "tube", length = 1.2, inner_diameter = 0.097, outer_diameter = 0.1, mass = 0.6, position = 0.3 }},
  {{ type = "finset", count = 3, root_chord = 0.15, tip_chord = 0.07, sweep = 0.08, span = 0.08, thickness = 0.004, mass = 0.1, position = 1.35 }},
  {{ type = "parachute", cd = 1.2, area = 0.5, mass = 0.05, position = 0.4 }},
]
{motors}
"""


def _motor_file(folder: Path, name: str, scale: float) -> Path:
    path = folder / name
    path.write_text(ENG.format(prop=0.06 * scale, total=0.12 * scale, f0=100.0 * scale))
    return path


def test_cluster_of_three_equals_one_motor_three_times_as_big(tmp_path: Path) -> None:
    _motor_file(tmp_path, "one.eng", 1.0)
    _motor_file(tmp_path, "three.eng", 3.0)
    # The toolbox's aerodynamics: the build-up's power-on base drag (rightly) sees three
    # nozzles where the big motor has one; thrust and mass are what is compared here.
    datcom = '\naero = { model = "datcom" }'
    cluster = parse_mission(BODY.format(motors='motors = [ { file = "one.eng", position = 1.3, count = 3, radial_position = 0.02 } ]' + datcom),
                            "cluster.toml", tmp_path)
    single = parse_mission(BODY.format(motors='motor = { file = "three.eng", position = 1.3 }' + datcom), "single.toml", tmp_path)
    a = fly(cluster).legs[0].event(EventKind.APOGEE).position[2]
    b = fly(single).legs[0].event(EventKind.APOGEE).position[2]
    assert a == pytest.approx(b, rel=1e-9)
    assert a > 100.0


def test_air_start_delay_moves_its_burnout(tmp_path: Path) -> None:
    _motor_file(tmp_path, "one.eng", 1.0)
    motors = ('motors = [ {{ file = "one.eng", position = 1.3 }}, '
              '{{ file = "one.eng", position = 1.3, count = 2, radial_position = 0.03, '
              'ignition = {{ event = "burnout", delay = {delay} }} }} ]')
    times = []
    for delay in (0.0, 1.0):
        mission = parse_mission(BODY.format(motors=motors.format(delay=delay)), "air.toml", tmp_path)
        leg = fly(mission).legs[0]
        times.append([e.time_s for e in leg.events if e.kind == EventKind.BURNOUT])
    # Core burns out at 1.5 s; the two outboard motors light then (+ delay) and burn 1.5 s.
    assert times[0] == pytest.approx([1.5, 3.0], abs=1e-9)
    assert times[1][-1] - times[0][-1] == pytest.approx(1.0, abs=1e-9)


def test_uneven_cluster_gives_a_thrust_moment(tmp_path: Path) -> None:
    """One of a pair of outboard motors fails: the other pushes 0.03 m off the axis, a
    moment T·r about the CG (r × F, body axes) — the time table carries it."""
    from rocketsim.rocket.ignition import lit_motors
    from rocketsim.body.timetable import merged_time_table

    _motor_file(tmp_path, "one.eng", 1.0)
    mission = parse_mission(BODY.format(motors='motors = [ { file = "one.eng", position = 1.3, count = 2, radial_position = 0.03 } ]'),
                            "pair.toml", tmp_path)
    config = prepare(mission).configurations["main"]
    both = config.timetable
    assert np.allclose(both.thrust_moment_x, 0.0, atol=1e-12) and np.allclose(both.thrust_moment_y, 0.0, atol=1e-12)
    one = merged_time_table(config.airframe, lit_motors(mission, {}, [0], unlit={(0, 0, 1)}))
    # Motor 0 sits on the body's +x axis: r × F = (0, −r·F, 0).
    i = int(np.argmax(one.thrust_n))
    assert one.thrust_n[i] == pytest.approx(100.0)
    assert one.thrust_moment_y[i] == pytest.approx(-0.03 * 100.0)
    assert one.thrust_moment_x[i] == pytest.approx(0.0, abs=1e-12)


# --- ejection deployment --------------------------------------------------------------------

MODEL_ROCKET = """
[launch]
rail_length = 1.0
declination = 0.0
[atmosphere]
source = "isa"
[rocket]
parts = [
  { type = "nose", shape = "ogive", length = 0.1, diameter = 0.025, mass = 0.008, position = 0.0 },
  { type = "tube", length = 0.3, inner_diameter = 0.024, outer_diameter = 0.025, mass = 0.012, position = 0.1 },
  { type = "finset", count = 3, root_chord = 0.05, tip_chord = 0.03, sweep = 0.02, span = 0.03, thickness = 0.002, mass = 0.004, position = 0.35 },
  { type = "parachute", cd = 0.8, area = 0.07, mass = 0.005, position = 0.12, deploy = { event = "ejection" } },
]
motor = { name = "Estes C6", position = 0.33, delay = 5.0 }
"""


def test_ejection_charge_opens_the_canopy_five_seconds_after_burnout() -> None:
    mission = parse_mission(MODEL_ROCKET, "model.toml", REPO)
    result = fly(mission)
    leg = result.legs[0]
    burnout = leg.event(EventKind.BURNOUT).time_s
    motor = mission.stages[0].motors[0].motor
    assert burnout == pytest.approx(motor.burn_time_s, abs=1e-9)
    (deployment,) = leg.deployments
    assert deployment.event == "ejection"
    assert deployment.time_s == pytest.approx(burnout + 5.0, abs=1e-9)
    assert deployment.speed_mps > 0.0
    # The summary reports it (docs/outputs.md, ``deployments[]``).
    from rocketsim.flight.summary import flight_summary

    (entry,) = flight_summary(result)["deployments"]
    assert entry["event"] == "ejection" and entry["time_s"] == pytest.approx(burnout + 5.0, abs=1e-3)
    assert entry["speed_mps"] == pytest.approx(deployment.speed_mps, abs=1e-3)


def test_ejection_needs_the_motor_delay() -> None:
    from rocketsim.errors import InputError

    with pytest.raises(InputError) as info:
        parse_mission(MODEL_ROCKET.replace(", delay = 5.0", ""), "model.toml", REPO)
    assert [p.where for p in info.value.problems] == ["rocket.motor.delay"]


def test_a_delay_the_motor_does_not_come_with_is_reported() -> None:
    """An Estes C6 comes as C6-0, -3, -5, -7 (its file lists them): 4 s is a warning."""
    odd = parse_mission(MODEL_ROCKET.replace("delay = 5.0", "delay = 4.0"), "model.toml", REPO)
    (note,) = odd.notes
    assert note.code == "ejection_delay" and "4 s" in note.message and "5" in note.message
    assert parse_mission(MODEL_ROCKET, "model.toml", REPO).notes == ()
