"""Average thrust as ThrustCurve.org states it (thrustcurve.org/info/motorstats.html: the
total impulse over the burn time between the moments the thrust crosses 5 % of its peak,
NFPA 1125's threshold), checked by hand and against the published average thrust in the
designations of the whole library (NFPA 1125: the number after the class letter is the
certified average thrust in N)."""

from __future__ import annotations

import re

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
import pytest

from rocketsim.values.motor import Motor, impulse_and_mass, standard_burn_window
from rocketsim.motors.library import catalogue, find_motor, load_entry


def _motor(t: list[float], f: list[float]) -> Motor:
    time, thrust = np.array(t), np.array(f)
    remaining, _ = impulse_and_mass(time, thrust, 0.1)
    return Motor("X1", "test", 0.029, 0.1, 0.2, 0.1, time, thrust, remaining + 0.1)


def test_a_triangle_by_hand() -> None:
    # Rise 0 -> 100 N over 1 s, fall to 0 over 1 s: I = 100 N·s. 5 % of peak = 5 N is
    # crossed at 0.05 s and 1.95 s, so the burn is 1.9 s and the average 100/1.9 N.
    m = _motor([0.0, 1.0, 2.0], [0.0, 100.0, 0.0])
    assert standard_burn_window(m.time_s, m.thrust_n) == pytest.approx((0.05, 1.95))
    assert m.average_thrust_n == pytest.approx(100.0 / 1.9)
    assert m.burn_time_s == 2.0  # the curve still burns to its last point


def test_the_k261_shows_its_designations_261_n() -> None:
    # Cesaroni_K261.eng (2021K261-P): I = 2029.18 N·s, peak 359.348 N, 5 % = 17.967 N;
    # rise from (0, 0) to (0.035 s, 283.061 N) crosses it at 0.035·17.967/283.061 = 0.00222 s;
    # the fall from (7.694, 20.577) to (8.129, 9.536) at 7.694 + 0.435·2.610/11.041 = 7.7968 s.
    # 2029.18 / 7.7946 = 260.3 N (the designation says 261); over the whole 8.979 s: 226 N.
    m = find_motor("Cesaroni 2021-K261-WH_LB-P")
    assert m.standard_burn_time_s == pytest.approx(7.7946, abs=2e-4)
    assert m.average_thrust_n == pytest.approx(260.3, abs=0.1)
    assert m.total_impulse_ns / m.burn_time_s == pytest.approx(226.0, abs=0.1)


def test_the_library_agrees_with_the_published_averages() -> None:
    new, old = [], []
    for e in catalogue().entries:
        match = re.search(r"(?<![A-Z])[A-O]([0-9]+(?:\.[0-9]+)?)", e.designation.upper()) if e.chosen else None
        if match is None:
            continue
        published = float(match[1])
        motor = load_entry(e)
        new.append(abs(motor.average_thrust_n / published - 1.0))
        old.append(abs(motor.total_impulse_ns / motor.burn_time_s / published - 1.0))
    new_a, old_a = np.array(new), np.array(old)
    assert len(new_a) > 800
    assert np.median(new_a) < 0.03 and np.median(new_a) < 0.75 * np.median(old_a)
    assert np.mean(new_a < 0.10) > 0.82 and np.mean(new_a < 0.05) > np.mean(old_a < 0.05) + 0.05
    assert e.average_thrust_n == pytest.approx(motor.average_thrust_n, rel=1e-4)  # the index says the same


@given(st.lists(st.floats(0.0, 5000.0), min_size=1, max_size=40), st.floats(0.001, 0.5))
@settings(max_examples=200, deadline=None)
def test_the_standard_burn_lies_within_the_curve(thrusts: list[float], step: float) -> None:
    # Any curve from (0, 0): 0 <= start <= end <= last time, and the average over the
    # standard burn is at least the impulse over the whole curve's duration.
    t = [0.0] + [step * (i + 1) for i in range(len(thrusts))] + [step * (len(thrusts) + 1)]
    f = [0.0] + thrusts + [0.0]
    start, end = standard_burn_window(np.array(t), np.array(f))
    assert 0.0 <= start <= end <= t[-1] + 1e-12
    m = _motor(t, f)
    if m.total_impulse_ns > 0 and end > start:
        assert m.average_thrust_n >= m.total_impulse_ns / t[-1] * (1 - 1e-9)
