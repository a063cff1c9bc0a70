"""Vertical flight in still air against an independent 1-D point-mass integration.

With the rail vertical and no wind the 6-DOF flight is exactly one-dimensional: the axis
stays vertical, the angle of attack is 0, so there is no normal force and the axial drag
is the whole drag. The truth here is integrated with scipy from the same inputs, each
recomputed in this file (conftest): the .eng points, the manual §10 mass rule, a
constant Cd, A = π d²/4, USSA-1976 density from ``isa()`` and g(h) = g0·(R/(R+h))².

Rocket equation: the kernel's state is the momentum P = m U with Ṗ = F + ṁ U
(dynamics.py). Expanding Ṗ = ṁ U + m U̇ gives m U̇ = F: the thrust alone carries the
exhaust's momentum and the mass loss does not by itself change the velocity (the
standard rocket equation, e.g. Sutton & Biblarz, *Rocket Propulsion Elements*, §4.1).
So the 1-D equation is  m(t)·dv/dt = T(t) − ½ρ(z) v|v| Cd A − m(t) g(z).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flight_kit import AIRFRAME_MASS, CURVE_F, CURVE_T, gravity, motor_mass_table, reference_area, thrust, total_mass
from rocketsim.atmosphere.isa import isa
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.flight.summary import flight_summary

CD = 0.45


def point_mass_truth(cd: float, site_altitude: float) -> dict[str, float]:
    """Apogee (m above the pad), its time and the peak speed of the 1-D model above."""
    area = reference_area()

    def rhs(t, s):
        z, v = s
        h = z + site_altitude
        rho = float(isa(h)[2])
        m = total_mass(t)
        force = thrust(t) - 0.5 * rho * v * abs(v) * cd * area - m * gravity(h)
        if v <= 0.0 and force <= 0.0:
            # the pad holds the rocket until the thrust beats its weight (docs/architecture.md)
            return [0.0, 0.0]
        return [v, force / m]

    def apogee(t, s):
        return s[1]

    apogee.terminal, apogee.direction = True, -1
    # Integrate piece by piece between the curve points: T(t) and m(t) have kinks there.
    bounds = list(CURVE_T) + [120.0]
    state = [0.0, 0.0]
    v_max = 0.0
    for a, b in zip(bounds[:-1], bounds[1:]):
        sol = solve_ivp(rhs, (a, b), state, method="DOP853", rtol=1e-12, atol=1e-10, dense_output=True,
                        events=apogee if a >= CURVE_T[-1] else None)
        fine = sol.sol(np.linspace(a, sol.t[-1], 2001))
        v_max = max(v_max, float(np.max(fine[1])))
        state = sol.y[:, -1]
        if sol.t_events is not None and len(sol.t_events[0]):
            return {"apogee": float(sol.y_events[0][0][0]), "time": float(sol.t_events[0][0]), "v_max": v_max}
    raise AssertionError("the 1-D model never reached apogee")


@pytest.mark.parametrize("site_altitude", [0.0, 1400.0])
def test_vertical_flight_matches_point_mass(make_mission, site_altitude):
    mission = make_mission(aero=f"cd = {CD}", rail_length=3.0, declination=0.0, site_altitude=site_altitude)
    result = fly(mission)
    leg = result.legs[0]
    assert leg.abort is None
    apogee = leg.event(EventKind.APOGEE)
    truth = point_mass_truth(CD, site_altitude)

    # Issue "rocketsim fly", Done-when: within 0.3 % of the 1-D integration.
    assert apogee.position[2] == pytest.approx(truth["apogee"], rel=3e-3)
    assert apogee.time_s == pytest.approx(truth["time"], rel=3e-3)
    assert flight_summary(result)["max_speed_mps"] == pytest.approx(truth["v_max"], rel=3e-3)
    # Still air, vertical rail: nothing may push the rocket sideways.
    assert np.hypot(*apogee.position[:2]) < 1e-6


def test_point_mass_model_is_sensible():
    """Guards the truth model itself: with Cd = 0 at sea level the burnout speed must be
    the Tsiolkovsky value minus gravity loss, Δv = ∫T/m dt − ∫g dt (hand check, g ≈ g0
    over the ~300 m of the burn: error < 1e-4)."""
    t = np.linspace(0.0, CURVE_T[-1], 200_001)
    mass = AIRFRAME_MASS + np.interp(t, CURVE_T, motor_mass_table())
    accel = np.interp(t, CURVE_T, CURVE_F) / mass
    lifting = accel > 9.80665  # the pad holds until T > m g
    dv = np.trapezoid(np.where(lifting, accel - 9.80665, 0.0), t)
    truth = point_mass_truth(0.0, 0.0)
    assert truth["v_max"] == pytest.approx(dv, rel=2e-4)
