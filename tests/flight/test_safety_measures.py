"""The safety checks measure the right quantity:

* ``hard_landing`` — the vertical descent rate at the ground, not the ground speed (a wind
  drift does not count);
* ``fast_deployment`` — the airspeed at the opening (speed relative to the air);
* ``early_deployment`` — a canopy opening before apogee while still climbing;
* ``motor_overhang`` and ``ejection_delay`` are notes, never a ``--strict`` failure.

The independent numbers are hand calculations written out in each test: the terminal sink
rate under canopy from the force balance m·g = ½·ρ·v²·ΣCd·S, ISA densities (ICAO Doc 7488,
troposphere: ρ = ρ₀(1 − L·h/T₀)^(g·M/(R·L) − 1)), and the wind's velocity for a wind from
270° (blowing toward the east, +x).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.flight.safety import SAFETY_CODES
from rocketsim.flight.summary import flight_summary
from rocketsim.mission.loader import parse_mission

REPO = Path(__file__).resolve().parents[2]
CLV2 = (REPO / "missions" / "clv2s1_k660.toml").read_text()
WINDY = CLV2.replace('source = "isa"', 'source = "isa"\nwind = { speed = 8.0, from = 270.0 }')
G0 = 9.80665
# CLV2's canopies (missions/clv2s1_k660.toml): drogue Cd 0.6 × 0.1447 m², main Cd 1.2 × 1.766 m².
CDS_DROGUE = 0.6 * 0.1447
CDS_MAIN = 1.2 * 1.766

sys.path.insert(0, str(REPO / "tests" / "staging"))
from test_n_stages import MODEL_ROCKET  # noqa: E402  (a 29 g model rocket on an Estes C6)


def _mission(text: str, name: str = "m.toml"):
    return parse_mission(text, name, REPO / "missions")


def codes(result) -> list[str]:
    return [w.code for w in result.warnings]


def isa_density(h: float) -> float:
    """ISA troposphere density (kg/m³) at h m: T = 288.15 − 0.0065 h, exponent 4.2559."""
    return 1.225 * (1.0 - 0.0065 * h / 288.15) ** 4.2559


@pytest.fixture(scope="module")
def windy():
    return fly(_mission(WINDY))


@pytest.fixture(scope="module")
def still():
    return fly(_mission(CLV2))


def test_a_wind_drift_is_no_hard_landing(windy) -> None:
    leg = windy.legs[0]
    ground = leg.event(EventKind.GROUND)
    # Under both canopies at the pad (ISA sea level), terminal sink m·g = ½ρv²(CdS_d + CdS_m):
    m = leg.config.burnout_mass
    sink = math.sqrt(2.0 * m * G0 / (isa_density(0.0) * (CDS_DROGUE + CDS_MAIN)))  # ≈ 5.73 m/s
    assert -ground.velocity[2] == pytest.approx(sink, rel=0.01)
    # The canopy drifts with the air: 8 m/s east; the ground speed sqrt(5.73² + 8²) ≈ 9.8 m/s
    # is above the 9 m/s threshold, the vertical rate is not.
    assert ground.velocity[0] == pytest.approx(8.0, abs=0.05)
    assert np.linalg.norm(ground.velocity) > 9.0
    assert "hard_landing" not in codes(windy)
    summary = flight_summary(windy)
    assert summary["landing"]["vertical_speed_mps"] == pytest.approx(sink, rel=0.01)


def test_hard_landing_is_the_vertical_rate() -> None:
    # Threshold just under the hand-computed sink rate: now it is a hard landing, and the
    # message gives the vertical rate.
    m_text = WINDY + "\n[safety]\nmax_landing_speed = 5.5\n"
    result = fly(_mission(m_text))
    (w,) = [w for w in result.warnings if w.code == "hard_landing"]
    assert "5.7 m/s vertical" in w.message and "8.0 m/s drift" in w.message


def test_opening_airspeed_is_relative_to_the_air(windy, still) -> None:
    (main,) = [d for d in windy.legs[0].deployments if d.event == "altitude"]
    leg = windy.legs[0]
    opening = leg.event(EventKind.MAIN)
    # Hand: airspeed = |v − w|, the wind w = (8, 0, 0) m/s at every altitude (a constant wind
    # from 270°, blowing east).
    assert main.airspeed_mps == pytest.approx(float(np.linalg.norm(opening.velocity - [8.0, 0.0, 0.0])), rel=1e-9)
    # Falling under the drogue alone at 300 m, the stage is at its terminal airspeed
    # m·g = ½ρ(300 m)v²·CdS_d (the canopy model has no other drag):
    v_term = math.sqrt(2.0 * leg.config.burnout_mass * G0 / (isa_density(300.0) * CDS_DROGUE))  # ≈ 29.3 m/s
    assert main.airspeed_mps == pytest.approx(v_term, rel=0.01)
    assert main.speed_mps == pytest.approx(math.hypot(v_term, 8.0), rel=0.01)  # the ground speed ≈ 30.4 m/s
    # A uniform wind changes nothing relative to the air: the still-air flight's opening speed.
    (calm,) = [d for d in still.legs[0].deployments if d.event == "altitude"]
    assert main.airspeed_mps == pytest.approx(calm.airspeed_mps, rel=1e-3)
    assert calm.airspeed_mps == pytest.approx(calm.speed_mps, rel=1e-9)
    # 29.4 m/s airspeed is under the 30 m/s threshold, though the ground speed is above it.
    assert main.airspeed_mps < 30.0 < main.speed_mps
    assert "fast_deployment" not in codes(windy)
    (dep,) = [d for d in flight_summary(windy)["deployments"] if d["event"] == "altitude"]
    assert dep["airspeed_mps"] == pytest.approx(main.airspeed_mps, abs=1e-3)
    assert dep["speed_mps"] == pytest.approx(main.speed_mps, abs=1e-3)


def test_fast_deployment_threshold_is_on_the_airspeed(windy) -> None:
    (main,) = [d for d in windy.legs[0].deployments if d.event == "altitude"]
    below = fly(_mission(WINDY + f"\n[safety]\nmax_deployment_speed = {main.airspeed_mps - 0.2}\n"))
    (w,) = [w for w in below.warnings if w.code == "fast_deployment"]
    assert f"{main.airspeed_mps:.1f} m/s airspeed" in w.message


def test_a_short_ejection_delay_is_an_early_deployment() -> None:
    # The C6 model rocket: apogee about 5.8 s after burnout. A 3 s delay fires the charge
    # still climbing fast; 7 s after apogee, falling.
    short = fly(parse_mission(MODEL_ROCKET.replace("delay = 5.0", "delay = 3.0"), "m.toml", REPO))
    late = fly(parse_mission(MODEL_ROCKET.replace("delay = 5.0", "delay = 7.0"), "m.toml", REPO))
    (dep,) = short.legs[0].deployments
    burnout = short.legs[0].event(EventKind.BURNOUT).time_s
    assert dep.time_s == pytest.approx(burnout + 3.0, abs=1e-9)
    assert dep.vertical_mps > 5.0 and "early_deployment" in codes(short)
    assert late.legs[0].deployments[0].vertical_mps < 0.0 and "early_deployment" not in codes(late)
    (w,) = [w for w in short.warnings if w.code == "early_deployment"]
    assert f"{dep.vertical_mps:.1f} m/s" in w.message
    # The threshold comes from [safety]: moved either side of the flown climb rate.
    above = MODEL_ROCKET.replace("delay = 5.0", "delay = 3.0") + f"\n[safety]\nmax_deployment_climb = {dep.vertical_mps + 0.5}\n"
    assert "early_deployment" not in codes(fly(parse_mission(above, "m.toml", REPO)))


def test_a_timed_main_in_the_climb_is_early() -> None:
    timed = CLV2.replace('role = "main", cd = 1.2', 'role = "main", deploy = { event = "time", delay = 5.0 }, cd = 1.2')
    assert "early_deployment" in codes(fly(_mission(timed)))


def test_the_optimum_delay_is_the_coast_to_apogee() -> None:
    late = fly(parse_mission(MODEL_ROCKET.replace("delay = 5.0", "delay = 7.0"), "m.toml", REPO))
    summary = flight_summary(late)
    (motor,) = summary["motors"]
    c6 = late.legs[0].config.mounts[0].motor
    # Burnout to apogee: the apogee time less the motor's burn time (lit at 0 s).
    assert motor["optimum_delay_s"] == pytest.approx(summary["apogee"]["time_s"] - c6.burn_time_s, abs=0.01)
    assert motor == {"designation": "Estes C6", "stage": "main", "count": 1, "delay_s": 7.0,
                     "optimum_delay_s": motor["optimum_delay_s"]}
    # A charge set to the optimum fires at apogee: the vertical speed there is ~0.
    opt = fly(parse_mission(MODEL_ROCKET.replace("delay = 5.0", f"delay = {motor['optimum_delay_s']}"), "m.toml", REPO))
    assert abs(opt.legs[0].deployments[0].vertical_mps) < 0.5
    # A canopy opened early stops the climb, but the optimum is the coast the rocket would
    # have flown: the same as the late-delay flight's.
    early = flight_summary(fly(parse_mission(MODEL_ROCKET.replace("delay = 5.0", "delay = 3.0"), "m.toml", REPO)))
    assert early["motors"][0]["optimum_delay_s"] == pytest.approx(motor["optimum_delay_s"], abs=0.02)


def test_motor_overhang_and_ejection_delay_are_notes() -> None:
    from rocketsim.cli.common import strict_exit

    assert {"early_deployment", "suspect_input", "hard_landing", "fast_deployment"} <= set(SAFETY_CODES)
    assert "motor_overhang" not in SAFETY_CODES and "ejection_delay" not in SAFETY_CODES
    # An Estes C6 (70 mm) 8 mm out of the aft end (0.40 m): 0.40 − 0.070 + 0.008 = 0.338 m.
    text = MODEL_ROCKET.replace("position = 0.33, delay = 5.0", "position = 0.338, delay = 7.0")
    result = fly(parse_mission(text + "\n[safety]\nmax_landing_speed = 50.0\n", "m.toml", REPO))
    (w,) = [w for w in result.warnings if w.code == "motor_overhang"]
    assert "8 mm" in w.message
    strict_exit(flight_summary(result)["warnings"])  # no exit 5
    # 19 s on a K660, whose file gives its adjustable delay's range 7-17 s: a note; 14 s is
    # a setting inside the range, no note.
    k660 = fly(_mission(CLV2.replace("position = 1.548 }", "position = 1.548, delay = 19.0 }")))
    (note,) = [w for w in k660.warnings if w.code == "ejection_delay"]
    assert "19 s is outside the range" in note.message and "adjustable 7–17 s" in note.message
    strict_exit(flight_summary(k660)["warnings"])
    inside = _mission(CLV2.replace("position = 1.548 }", "position = 1.548, delay = 14.0 }"))
    assert [w for w in inside.notes if w.code == "ejection_delay"] == []


#: OpenRocket's stored ``optimumdelay`` (s) of its C6 simulations 3 and 5 of each example
#: (the <flightdata optimumdelay> each .ork file stores for those simulations; both up to date).
OPENROCKET_OPTIMUM = {"simple_model_rocket": (5.985, 5.995), "clustered_motors": (5.573, 5.6)}


@pytest.mark.parametrize("design", ["simple_model_rocket", "clustered_motors"])
def test_openrocket_too_short_delay_is_early(reference: Path, design: str) -> None:
    """OpenRocket's own example simulation 3, "too short delay" (C6-3): its stored events put
    the deployment 0.6–0.8 s before apogee; simulation 5 (C6-7) opens after apogee. The
    optimum delay we report agrees with OpenRocket's stored one within 0.4 s (7 %: the two
    drag models differ by a few per cent)."""
    from rocketsim.importers.design import import_openrocket

    ork = reference / "openrocket" / f"{design}.ork"
    short = fly(parse_mission(import_openrocket(ork, simulation=3).toml_text, "short.toml", REPO))
    late = fly(parse_mission(import_openrocket(ork, simulation=5).toml_text, "late.toml", REPO))
    assert "early_deployment" in codes(short) and "early_deployment" not in codes(late)
    (dep, *_) = short.legs[0].deployments
    assert dep.vertical_mps > 5.0
    assert "early_deployment" not in {w["code"] for w in flight_summary(late)["warnings"]}
    for result, stored in zip((short, late), OPENROCKET_OPTIMUM[design]):
        (motor,) = flight_summary(result)["motors"]
        assert motor["optimum_delay_s"] == pytest.approx(stored, abs=0.4)
    assert flight_summary(late)["motors"][0]["delay_s"] == 7.0


#: The codes each OpenRocket example (default simulation) raises, and why the design
#: deserves them; OpenRocket's own results stored in the .ork files (<flightdata>, <event>) agree
#: where they say: a rod exit below 15 m/s (14.8 m/s parallel boosters, 11.2 m/s three
#: stages), the canopy opening before apogee (C6-5: 0.41 s before; three stages' A8-5: 0.2 s).
OPENROCKET_EXPECTED = {
    "base_drag_hack_short_wide": set(),
    "clustered_motors": {"motor_overhang"},
    "dual_parachute_deployment": {"motor_overhang"},
    "parallel_booster_staging": {"low_rail_exit_speed", "motor_overhang"},
    "rasaero_01_one_stage": {"motor_overhang"},
    "simple_model_rocket": {"early_deployment", "motor_overhang"},
    "simplerocket": {"motor_overhang"},
    # the two boosters have no recovery (they tumble in) and hit at 14-19 m/s vertical
    "three_stage_low_power_rocket": {"low_rail_exit_speed", "early_deployment", "hard_landing"},
    "tube_fin_rocket": {"motor_overhang"},
    "two_stage_high_power_rocket": set(),
}


@pytest.mark.parametrize("design", sorted(OPENROCKET_EXPECTED))
def test_openrocket_examples_warn_as_they_deserve(reference: Path, design: str) -> None:
    from rocketsim.cli.common import strict_exit
    from rocketsim.importers.design import import_openrocket

    text = import_openrocket(reference / "openrocket" / f"{design}.ork").toml_text
    result = fly(parse_mission(text, f"{design}.toml", REPO))
    found = set(codes(result))
    assert found == OPENROCKET_EXPECTED[design]
    if not found & set(SAFETY_CODES):
        strict_exit(flight_summary(result)["warnings"])  # motor_overhang alone: --strict passes
