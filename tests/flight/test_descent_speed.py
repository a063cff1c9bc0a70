"""Descent under a canopy tends to the terminal speed v_t = √(2 m g / (ρ Cd S)).

Derivation: under canopy the kernel's 3-DOF point mass feels gravity and the drag
−½ρ Cd S |V| V (PHYSICS §5); the vertical speed settles where the two balance, m g =
½ ρ Cd S v². The relaxation time is v_t/g ≈ 0.6 s here, far shorter than the descent,
and ρ changes slowly on the way down (the quasi-steady lag is ≈ v_t²/(2 g H) ≈ 2e-4
relative, H ≈ 8.4 km the density scale height), so at touchdown the speed equals v_t
with ρ and g at the pad's altitude to well under 0.1 %.
"""

from __future__ import annotations

import tomllib

import numpy as np
import pytest

from flight_kit import AIRFRAME_MASS, MAIN_AREA, MAIN_CD, MOTOR_PROPELLANT, MOTOR_TOTAL, gravity
from rocketsim.atmosphere.isa import isa, isa_table
from rocketsim.flight import layout
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.flight.phases import descent_inputs, under_canopy


def terminal_speed(mass: float, cd_s: float, altitude_asl: float) -> float:
    """√(2 m g / (ρ Cd S)) with USSA-1976 density and inverse-square g at that altitude."""
    rho = float(isa(altitude_asl)[2])
    return float(np.sqrt(2.0 * mass * gravity(altitude_asl) / (rho * cd_s)))


@pytest.mark.parametrize("site_altitude", [0.0, 1400.0])
def test_main_canopy_lands_at_terminal_speed(make_mission, site_altitude):
    """Main only (no drogue): the rocket falls free to main_altitude, then the main opens."""
    result = fly(make_mission(aero="cd = 0.45", main_altitude=200.0, site_altitude=site_altitude))
    leg = result.legs[0]
    assert leg.abort is None
    ground = leg.event(EventKind.GROUND)
    burnt_out = AIRFRAME_MASS + MOTOR_TOTAL - MOTOR_PROPELLANT  # the stage under canopy (PHYSICS §5)
    v_t = terminal_speed(burnt_out, MAIN_CD * MAIN_AREA, site_altitude)
    assert -ground.velocity[2] == pytest.approx(v_t, rel=1e-3)
    assert np.hypot(*ground.velocity[:2]) < 1e-6  # still air


def test_speed_follows_local_terminal_speed_from_high_up():
    """A long canopy descent from 3 km with the lower-level API: after the opening
    transient the sink rate tracks v_t(z) with the local ρ(z) and g(z) all the way down."""
    mass, cd_s = 4.0, 2.0
    inputs = descent_inputs(isa_table(), 0.0, mass)
    y0 = np.array([0.0, 0.0, 3000.0, 0.0, 0.0, -mass * 30.0])  # opening at 30 m/s downward
    seg = under_canopy("main", inputs, np.array([[0.0, 0.0, cd_s]]), 0.0, y0, 3600.0,
                       [(layout.EVENT_ALTITUDE, 0.0, -1)])
    assert seg.status == layout.STATUS_EVENT
    settled = seg.t > seg.t[0] + 20.0  # 20 s ≫ the v_t/g ≈ 0.5 s transient
    z = seg.y[settled, 2]
    sink = -seg.y[settled, 5] / mass
    expected = np.array([terminal_speed(mass, cd_s, h) for h in z])
    assert np.max(np.abs(sink / expected - 1.0)) < 1e-3
    assert seg.y[-1, 2] == pytest.approx(0.0, abs=1e-6)


def test_dual_deploy_sums_drogue_and_main(clv2, repo):
    """CLV2 dual deploy: after the main opens the drogue stays attached, so the active
    Cd·S is the sum (PHYSICS §5: "the sum of CdA_i over all chutes"): 0.6·0.1447 + 1.2·1.766."""
    result = fly(clv2)
    leg = result.legs[0]
    ground = leg.event(EventKind.GROUND)
    # Airframe = the sum of the part masses in missions/clv2s1_k660.toml; the burnt K660 is
    # its .eng header's total − propellant mass, 1.949 − 1.177 kg (reference/motors/README.md).
    parts = tomllib.loads((repo / "missions" / "clv2s1_k660.toml").read_text())["rocket"]["parts"]
    burnt_out = sum(p["mass"] for p in parts) + (1.949 - 1.177)
    v_t = terminal_speed(burnt_out, 0.6 * 0.1447 + 1.2 * 1.766, 0.0)
    assert -ground.velocity[2] == pytest.approx(v_t, rel=1e-3)
