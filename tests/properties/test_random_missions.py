"""Property: any mission the loader accepts either flies to a result or fails cleanly.

Hypothesis draws single-stage rockets across a wide range of sizes, masses, fins, motors,
rails and winds (including unstable and absurd-but-valid ones). For each, ``fly`` must
return a FlightResult whose numbers are finite, or an abort cause in words — never raise
anything but the library's own InputError (the range-safety officer's script must not
see a traceback). Landed flights also obey two bounds a hand argument gives: the rocket
comes down at the pad's altitude, and its apogee is below the vacuum apogee of its
total impulse, h ≤ (I/m_burnout)²/(2g).
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import parse_mission

MOTORS = ["H153", "I540", "K445", "K660", "L1115", "M795"]


@st.composite
def missions(draw) -> str:
    d = draw(st.floats(0.03, 0.16))
    nose = draw(st.floats(2.0, 6.0)) * d
    body = draw(st.floats(6.0, 25.0)) * d
    root = draw(st.floats(0.8, 3.0)) * d
    span = draw(st.floats(0.3, 2.0)) * d
    tip = draw(st.floats(0.0, 1.0)) * root
    sweep = draw(st.floats(0.0, 1.0)) * root
    length = nose + body
    payload = draw(st.floats(0.0, 20.0))
    payload_at = draw(st.floats(0.05, 0.95)) * length
    motor = draw(st.sampled_from(MOTORS))
    motor_at = draw(st.floats(0.3, 0.95)) * length
    xcp = draw(st.one_of(st.none(), st.floats(0.05, 0.95).map(lambda f: f * length)))
    rail = draw(st.floats(0.0, 8.0))
    declination = draw(st.floats(0.0, 30.0))
    wind = draw(st.floats(0.0, 15.0))
    main_alt = draw(st.floats(0.0, 500.0))
    aero = f"aero = {{ xcp = {xcp} }}" if xcp is not None else ""
    return f"""
[launch]
rail_length = {rail}
declination = {declination}
bearing = 45.0
[atmosphere]
source = "isa"
wind = {{ speed = {wind}, from = 270.0 }}
[rocket]
parts = [
  {{ type = "nose", shape = "ogive", length = {nose}, diameter = {d}, mass = {0.3 * d * nose * 100}, position = 0.0 }},
  {{ type = "tube", length = {body}, inner_diameter = {0.95 * d}, outer_diameter = {d}, mass = {2.0 * d * body * 10}, position = {nose} }},
  {{ type = "finset", count = 3, root_chord = {root}, tip_chord = {tip}, sweep = {sweep}, span = {span}, thickness = 0.004, mass = 0.1, position = {length - root} }},
  {{ type = "point_mass", mass = {payload}, position = {payload_at} }},
  {{ type = "parachute", role = "drogue", cd = 0.8, area = 0.2, position = {nose} }},
  {{ type = "parachute", role = "main", cd = 1.5, area = 2.0, position = {nose} }},
]
motor = {{ name = "{motor}", position = {motor_at} }}
{aero}
[recovery]
main_altitude = {main_alt}
"""


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(missions(), st.booleans())
def test_any_accepted_mission_flies_or_fails_cleanly(text: str, ballistic: bool) -> None:
    try:
        mission = parse_mission(text, "random.toml")
    except InputError:
        return  # e.g. the motor would stick out of the aft end: a clean refusal is fine
    result = fly(mission, ballistic_failure=ballistic)
    leg = result.legs[0]
    for seg in leg.segments:
        assert np.all(np.isfinite(seg.y)), "non-finite state stored"
    if result.abort is not None:
        assert isinstance(result.abort, str) and result.abort
        return
    ground = leg.event(EventKind.GROUND)
    assert ground is not None and abs(ground.position[2]) < 1e-6
    apogee = leg.event(EventKind.APOGEE)
    if apogee is not None:
        motor = mission.stages[0].motors[0].motor
        m_dry = leg.config.burnout_mass
        vacuum = (motor.total_impulse_ns / m_dry) ** 2 / (2 * 9.80665)
        assert apogee.position[2] <= vacuum * (1 + 1e-6) + 10.0
        assert math.isfinite(apogee.time_s)
