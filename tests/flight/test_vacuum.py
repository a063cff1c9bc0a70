"""Ballistic flight without air against closed forms.

Drag and normal force are switched off with ``vacuum_like`` (Cd = 0, CNa = 0), so after
burnout the only force is the kernel's flat-Earth gravity −m·g0·(R/(R+z))² ẑ. That field
has the potential Φ(z) = −g0 R²/(R+z) (−dΦ/dz = −g0 R²/(R+z)²), so per unit mass

    E = ½|v|² + g0·R·z/(R+z)        (= ½v² + Φ(z) − Φ(0))

is conserved, the horizontal momentum is constant (x and y are linear in t), and the arc's
top is where ½v_h² + g0 R z/(R+z) = E. Classical mechanics (Goldstein §3.1); the field is
the inverse-square law of rocketsim.flight.dynamics.gravity evaluated along the vertical.
"""

from __future__ import annotations

import numpy as np
import pytest

from flight_kit import CURVE_T, G0, R_EARTH, total_mass
from rocketsim.atmosphere.isa import isa_table
from rocketsim.flight import layout
from rocketsim.flight.frames import launch_quaternion, quaternion_to_matrix, rail_direction
from rocketsim.flight.inputs import kernel_inputs, vacuum_like
from rocketsim.flight.legs import initial_state
from rocketsim.flight.phases import rigid_body
from rocketsim.rocket.staging import stage_configuration

DECLINATION, BEARING = 30.0, 60.0


def specific_energy(y: np.ndarray, mass: float) -> np.ndarray:
    """½|P/m|² + g0 R z/(R+z) for 6-DOF states y (n, 13)."""
    v = y[:, 7:10] / mass
    z = y[:, 2]
    return 0.5 * np.sum(v * v, axis=1) + G0 * R_EARTH * z / (R_EARTH + z)


@pytest.fixture
def vacuum_arc(make_mission):
    """A powered then coasting flight in vacuum, off the vertical, to the top of its arc."""
    mission = make_mission(rail_length=0.0, declination=DECLINATION, bearing=BEARING)
    config = stage_configuration(mission, 0)
    inputs = vacuum_like(kernel_inputs(config, isa_table(), 0.0, 0.0, rail_direction(DECLINATION, BEARING)))
    y0 = initial_state(launch_quaternion(DECLINATION, BEARING))
    y0[2] = 10.0  # start 10 m up: with no rail or pad, the rocket sags until T > m g
    seg = rigid_body("vacuum", inputs, 0.0, y0, 200.0, [(layout.EVENT_VERTICAL_MOMENTUM, 0.0, -1)],
                     stops=(CURVE_T[-1],))
    assert seg.status == layout.STATUS_EVENT
    return seg


def test_energy_is_conserved_after_burnout(vacuum_arc):
    seg = vacuum_arc
    coast = seg.t >= CURVE_T[-1]
    mass = total_mass(CURVE_T[-1])  # burnt-out mass, from the .eng header and overrides
    e = specific_energy(seg.y[coast], mass)
    assert coast.sum() > 10
    assert np.max(np.abs(e - e[0])) / e[0] < 1e-6


def test_horizontal_motion_is_uniform_and_the_top_is_where_energy_says(vacuum_arc):
    seg = vacuum_arc
    coast = seg.t >= CURVE_T[-1]
    t, y = seg.t[coast], seg.y[coast]
    mass = total_mass(CURVE_T[-1])
    # x(t) = x_b + u_b (t − t_b): no horizontal force at all after burnout.
    u_b = y[0, 7:9] / mass
    predicted = y[0, 0:2] + np.outer(t - t[0], u_b)
    assert np.max(np.abs(y[:, 0:2] - predicted)) < 1e-6 * np.max(np.abs(y[:, 0:2]))
    # The arc's top: v_z = 0, so ½|u_b|² + g0 R z/(R+z) = E, solved for z.
    e = specific_energy(y[:1], mass)[0]
    k = e - 0.5 * float(u_b @ u_b)  # = g0 R z/(R+z)
    z_top = k * R_EARTH / (G0 * R_EARTH - k)
    assert y[-1, 2] == pytest.approx(z_top, rel=1e-6)
    # Cross-check with constant-g kinematics from burnout (v_z²/2g), which the inverse
    # square law beats by ≈ (climb)/R relative: ~1e-3 of the climb for these few km.
    climb_flat = (y[0, 9] / mass) ** 2 / (2 * G0 * (R_EARTH / (R_EARTH + y[0, 2])) ** 2)
    assert y[-1, 2] - y[0, 2] == pytest.approx(climb_flat, rel=3e-3)


def test_thrust_keeps_the_axis_and_the_attitude_is_frozen(vacuum_arc):
    """No torque at all in vacuum with ω = 0 (no aero, jet damping ∝ ω): the attitude
    stays the launch attitude, and during the burn the thrust pushes along that axis, so
    the horizontal velocity points to the launch bearing (60° from north)."""
    seg = vacuum_arc
    axis0 = quaternion_to_matrix(launch_quaternion(DECLINATION, BEARING))[:, 2]
    axes = np.array([quaternion_to_matrix(q)[:, 2] for q in seg.y[:, 3:7]])
    assert np.max(np.abs(axes - axis0)) < 1e-12
    p = seg.y[-1, 7:9]
    assert np.degrees(np.arctan2(p[0], p[1])) == pytest.approx(BEARING, abs=1e-9)
