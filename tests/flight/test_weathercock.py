"""A crosswind: the rocket weathercocks into it, the canopy drifts with it.

* Weathercocking (Barrowman/Box stability argument, manual §6; PHYSICS §3.10): off the
  rail the air-relative velocity V = U − W has a component against the wind, the normal
  force acts at the CP behind the CG and turns the nose into the relative wind, i.e.
  upwind. With a vertical rail the flight stays in the vertical plane of the wind, so the
  apogee lies upwind of the pad: on the bearing the wind blows FROM.
* Drift: under canopy the horizontal drag −½ρ Cd S |V| V_h relaxes the horizontal ground
  velocity to the wind's in a time τ = v_t/g (the linearised drag rate is g/v_t at
  terminal sink speed v_t), ≈ 0.6 s for this main. So the landing lies downwind of the
  apogee by W·T_descent, short by only ≈ (W − u_apogee)·τ, well under 1 % here.
"""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.atmosphere.isa import isa_table
from rocketsim.atmosphere.table import with_constant_wind
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.flight.frames import bearing_to_vector, vector_to_bearing

WIND = 5.0  # m/s


@pytest.mark.parametrize("from_deg", [270.0, 30.0])
def test_weathercock_upwind_then_drift_downwind(make_mission, from_deg):
    # main_altitude above any apogee: the single main opens at apogee (recovery rules: flight/recovery.py).
    mission = make_mission(rail_length=3.0, declination=0.0, main_altitude=5000.0)
    air = with_constant_wind(isa_table(), WIND, from_deg)
    leg = fly(mission, atmosphere=air).legs[0]
    assert leg.abort is None
    apogee, ground = leg.event(EventKind.APOGEE), leg.event(EventKind.GROUND)

    # Weathercocking: apogee upwind, on the bearing the wind comes from.
    bearing, distance = vector_to_bearing(apogee.position)
    assert distance > 20.0
    assert (bearing - from_deg + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=1e-6)

    # Drift: landing − apogee ≈ W·T along the wind (toward from + 180°), within 2 %.
    drift = ground.position[:2] - apogee.position[:2]
    descent_time = ground.time_s - apogee.time_s
    downwind = bearing_to_vector(from_deg + 180.0)[:2]
    assert drift @ downwind == pytest.approx(WIND * descent_time, rel=0.02)
    assert abs(drift[0] * downwind[1] - drift[1] * downwind[0]) < 1e-6 * np.linalg.norm(drift)
    # and the canopy ends up moving with the air
    assert ground.velocity[:2] @ downwind == pytest.approx(WIND, rel=1e-4)


def test_no_wind_no_drift(make_mission):
    """Control: the same flight in still air stays over the pad (to rounding)."""
    leg = fly(make_mission(rail_length=3.0, declination=0.0, main_altitude=5000.0)).legs[0]
    assert np.hypot(*leg.event(EventKind.GROUND).position[:2]) < 1e-6
