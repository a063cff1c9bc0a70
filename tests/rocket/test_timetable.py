"""INTAB1 time table: hand-made motor, jet damping, interpolation, properties."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.body.mass import MassProperties
from rocketsim.values.motor import Motor, MotorMount, impulse_and_mass
from rocketsim.body.timetable import COLUMNS, mass_flow, time_table

AIRFRAME = MassProperties(mass=2.0, cg=0.8, ixx=0.5, izz=0.002)


def _motor(t: list[float], f: list[float], loaded: float = 1.0, prop: float = 0.5) -> Motor:
    t_arr, f_arr = np.array(t), np.array(f)
    remaining, _ = impulse_and_mass(t_arr, f_arr, prop)
    return Motor("T100", "test", 0.04, 0.3, loaded, prop, t_arr, f_arr, loaded - prop + remaining)


def test_no_motor_is_one_row() -> None:
    tt = time_table(AIRFRAME, None)
    assert tt.as_matrix().shape == (1, 13)
    np.testing.assert_allclose(tt.as_matrix()[0], [0, 0, 2.0, 0.5, 0.5, 0.002, 0, 0, 0, 0.8, 0, 0, 0])


def test_hand_made_motor() -> None:
    # 100 N for 1 s, then down to 0 at 2 s: I = 100 + 50 = 150 N·s; 0.5 kg propellant.
    mount = MotorMount(_motor([0.0, 1.0, 2.0], [100.0, 100.0, 0.0]), position=1.2)
    tt = time_table(AIRFRAME, mount)
    # t = 0: motor 1 kg at 1.2 + 0.15 = 1.35 m; m = 3 kg; CG = (1.6 + 1.35)/3 = 0.983333 m
    assert tt.mass_kg[0] == pytest.approx(3.0)
    assert tt.cg_m[0] == pytest.approx(2.95 / 3)
    # Ixx = 0.5 + 2(0.8 − 0.98333)² + 1·(3·0.02² + 0.3²)/12 + 1·(1.35 − 0.98333)²
    #     = 0.5 + 0.067222 + 0.0076 + 0.134444 = 0.709267
    assert tt.ixx[0] == pytest.approx(0.709267, rel=1e-5)
    assert tt.izz[0] == pytest.approx(0.002 + 1.0 * 0.02**2 / 2)
    # ṁ(0) = 0.5 × 100/150 = 0.333333 kg/s; nozzle at 1.5 m: C_jd = 0.33333 (1.5 − 0.98333)² = 0.088981
    assert tt.jet_damping[0] == pytest.approx(0.088981, rel=1e-4)
    # Burnout: motor 0.5 kg; ṁ = 0 in the last row, held afterwards.
    assert tt.mass_kg[-1] == pytest.approx(2.5) and tt.jet_damping[-1] == 0.0
    assert tt.at(50.0)[COLUMNS.index("jet_damping")] == 0.0


def test_at_interpolates_and_holds() -> None:
    tt = time_table(AIRFRAME, MotorMount(_motor([0.0, 1.0, 2.0], [100.0, 100.0, 0.0]), 1.2))
    rows = tt.at(np.array([-1.0, 0.5, 3.0]))
    assert rows.shape == (3, 13)
    m = tt.mass_kg
    assert rows[:, 2] == pytest.approx([m[0], 0.5 * (m[0] + m[1]), m[-1]])
    assert rows[:, 0] == pytest.approx([-1.0, 0.5, 3.0])
    assert tt.at(0.5).shape == (13,)
    np.testing.assert_array_equal(tt.as_matrix()[:, COLUMNS.index("cg_m")], tt.cg_m)


def test_mass_flow_falls_back_to_differences() -> None:
    # A mass curve that is not impulse-proportional (linear in t): ṁ = its slope, 0.25 kg/s.
    t, f = np.array([0.0, 1.0, 2.0]), np.array([50.0, 100.0, 0.0])
    motor = Motor("X", "test", 0.04, 0.3, 1.0, 0.5, t, f, np.array([1.0, 0.75, 0.5]))
    assert mass_flow(motor) == pytest.approx([0.25, 0.25, 0.0])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0.0, 2000.0), min_size=2, max_size=20))
def test_mass_never_rises_during_burn(thrust: list[float]) -> None:
    f = [0.0] + thrust + [0.0]
    t = list(np.cumsum(np.full(len(f), 0.1)) - 0.1)
    tt = time_table(AIRFRAME, MotorMount(_motor(t, f), 1.2))
    assert np.all(np.diff(tt.mass_kg) <= 1e-12)
    assert np.all(tt.jet_damping >= 0) and np.all(np.isfinite(tt.as_matrix()))
