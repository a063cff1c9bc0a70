"""Rigid-body rotation: quaternion norm, and the torque-free axisymmetric top.

Torque-free motion (Goldstein, *Classical Mechanics*, 3rd ed., §5.6; Landau & Lifshitz
*Mechanics* §33): with no torque L is constant in the world frame, and so is the kinetic
energy T = ½ ω·L. For a body with I_x = I_y = I_t ≠ I_z:

* the symmetry axis â keeps a fixed angle θ with L (cos θ = I_z ω_z / |L|) and turns
  about L at the rate Ω = |L| / I_t (Landau & Lifshitz eq. 33.5);
* in the body frame, ω_z is constant and (ω_x, ω_y) turns at λ = (I_t − I_z) ω_z / I_t,
  i.e. ω_x + i ω_y = (ω_x + i ω_y)₀ e^{−iλt} (Euler's equations, Goldstein eq. 5.55).

The body is the test rocket's airframe without its motor (a one-row time table: no
thrust, no mass flow) in air of zero density, with ``vacuum_like`` on top: nothing but
gravity at the CG, which exerts no moment.
"""

from __future__ import annotations

import numpy as np
import pytest

from flight_kit import ENG_TEXT, mission_toml
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight import layout
from rocketsim.flight.fly import fly
from rocketsim.flight.frames import axis_angle_quaternion, quaternion_to_matrix
from rocketsim.flight.inputs import kernel_inputs, vacuum_like
from rocketsim.flight.phases import rigid_body
from rocketsim.mission.loader import parse_mission
from rocketsim.values.mission import AeroOverrides, MassOverrides, Recovery
from rocketsim.rocket.configuration import build_configuration

I_T, I_Z = 0.8, 0.3  # kg·m², transverse and roll inertia (overrides)
OMEGA_BODY = np.array([1.5, -0.7, 4.0])  # rad/s, body frame: mostly spin, well off-axis
DURATION = 10.0  # s
TIGHT = 1e-4  # tolerance factor for the closed-form checks (RTOL 1e-10)


def airless() -> AtmosphereTable:
    z = np.array([-1000.0, 100_000.0])
    zero = np.zeros(2)
    return AtmosphereTable(z, zero, zero.copy(), zero.copy(), zero.copy(), np.full(2, 288.15), source="vacuum")


@pytest.fixture(scope="module")
def spinning_top(tmp_path_factory):
    folder = tmp_path_factory.mktemp("top")
    (folder / "tst400.eng").write_text(ENG_TEXT)
    parts = parse_mission(mission_toml(), base_dir=folder).stages[0].parts
    config = build_configuration("top", parts, None, AeroOverrides(), MassOverrides(3.0, 0.9, I_T, I_Z), Recovery(0.0))
    assert config.timetable.time_s.shape == (1,)  # motorless: one row, no thrust
    inputs = vacuum_like(kernel_inputs(config, airless(), 0.0, 0.0, np.array([0.0, 0.0, 1.0])))
    q0 = axis_angle_quaternion(np.array([0.3, -1.0, 0.4]), 0.9)
    r0 = quaternion_to_matrix(q0)
    y0 = np.zeros(13)
    y0[2] = 5000.0
    y0[3:7] = q0
    y0[10:13] = r0 @ (np.array([I_T, I_T, I_Z]) * OMEGA_BODY)  # L = R I_b ω_b
    # Tolerances 10 000× tighter than the flight default: the closed forms below are checked
    # to 1e-8, below the default's global error (see test_default_tolerance_error_shrinks...).
    seg = rigid_body("top", inputs, 0.0, y0, DURATION, [], tolerance=TIGHT)
    assert seg.status == layout.STATUS_T_END
    return seg, y0


def rotational_energy(seg) -> np.ndarray:
    """½ ω·L at each sample (ω from the state: R I_b⁻¹ Rᵀ L)."""
    w = np.array([quaternion_to_matrix(q) @ wb for q, wb in zip(seg.y[:, 3:7], body_omega(seg))])
    return 0.5 * np.sum(w * seg.y[:, 10:13], axis=1)


def body_omega(seg) -> np.ndarray:
    """ω in body axes, I_b⁻¹ Rᵀ L, at each sample."""
    return np.array([(quaternion_to_matrix(q).T @ l) / np.array([I_T, I_T, I_Z])
                     for q, l in zip(seg.y[:, 3:7], seg.y[:, 10:13])])


def test_angular_momentum_is_exactly_constant(spinning_top):
    seg, y0 = spinning_top
    assert len(seg.t) > 20
    assert np.array_equal(seg.y[:, 10:13], np.tile(y0[10:13], (len(seg.t), 1)))  # dL/dt = 0 exactly


def test_rotational_energy_is_conserved(spinning_top):
    seg, y0 = spinning_top
    energy = rotational_energy(seg)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-8


def test_default_tolerance_error_shrinks_with_the_tolerance(spinning_top):
    """The energy drift is integration error, not a modelling fault: at the flight's default
    tolerance it is ~2.3e-5 over these 10 s (3.6 precession turns; 1.6e-6 at the former
    default, 10× tighter); 10 000× tighter tolerances cut it by ≥ 300× (measured: → 1.0e-9)."""
    tight, y0 = spinning_top
    default = rigid_body("top", tight.inputs, 0.0, y0, DURATION, [])
    drift = {name: float(np.max(np.abs(rotational_energy(s) / rotational_energy(s)[0] - 1.0)))
             for name, s in (("default", default), ("tight", tight))}
    assert drift["default"] < 1e-4
    assert drift["tight"] < drift["default"] / 300.0


def test_symmetry_axis_precesses_about_l_at_l_over_it(spinning_top):
    seg, y0 = spinning_top
    l_vec = y0[10:13]
    l_hat = l_vec / np.linalg.norm(l_vec)
    e1 = np.cross(l_hat, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(l_hat, e1)
    axes = np.array([quaternion_to_matrix(q)[:, 2] for q in seg.y[:, 3:7]])
    # fixed cone angle: cos θ = I_z ω_z / |L|
    assert np.max(np.abs(axes @ l_hat - I_Z * OMEGA_BODY[2] / np.linalg.norm(l_vec))) < 1e-7
    phi = np.unwrap(np.arctan2(axes @ e2, axes @ e1))
    rate = np.linalg.norm(l_vec) / I_T
    assert abs(phi[-1] - phi[0]) > 2 * np.pi  # several turns, so the rate is really measured
    assert np.max(np.abs((phi - phi[0]) - rate * (seg.t - seg.t[0]))) < 1e-6 * rate * DURATION


def test_body_frame_omega_turns_at_the_euler_rate(spinning_top):
    seg, _ = spinning_top
    wb = body_omega(seg)
    assert np.max(np.abs(wb[:, 2] - OMEGA_BODY[2])) < 1e-7 * OMEGA_BODY[2]
    lam = (I_T - I_Z) * OMEGA_BODY[2] / I_T
    expected = (OMEGA_BODY[0] + 1j * OMEGA_BODY[1]) * np.exp(-1j * lam * seg.t)
    assert np.max(np.abs(wb[:, 0] + 1j * wb[:, 1] - expected)) < 1e-6 * abs(expected[0])


def test_quaternion_stays_unit_over_a_flight(clv2):
    """Every stored attitude of the CLV2 flight (ascent and, with ballistic failure, the
    tumbling fall) is a unit quaternion to 1e-9, and R(q) is orthonormal."""
    for failure in (False, True):
        for seg in fly(clv2, ballistic_failure=failure).legs[0].segments:
            if seg.kind != 6:
                continue
            q = seg.y[:, 3:7]
            assert np.max(np.abs(np.linalg.norm(q, axis=1) - 1.0)) < 1e-9
            r = quaternion_to_matrix(q[len(q) // 2])
            assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)
