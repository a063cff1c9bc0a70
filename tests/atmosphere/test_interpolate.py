"""Shared interpolation helpers of the weather readers (rocketsim.atmosphere.interpolate),
against values worked by hand; and the one FROM-direction wind formula (FORMATS §4.4)."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import numpy as np
import pytest

from rocketsim.atmosphere.interpolate import bracket, time_weights, utc_naive
from rocketsim.atmosphere.table import AtmosphereTable, wind_from, with_constant_wind
from rocketsim.formats import met_units


@pytest.mark.parametrize(
    ("axis", "value", "expected"),
    [
        ([0.0, 10.0, 20.0], 15.0, (1, 0.5)),  # ascending: 15 = 10 + 0.5·(20 − 10)
        ([20.0, 10.0, 0.0], 15.0, (0, 0.5)),  # descending: 15 = 20 + 0.5·(10 − 20)
        ([20.0, 10.0, 0.0], 2.5, (1, 0.75)),
        ([0.0, 10.0, 20.0], 20.0, (1, 1.0)),  # the end point is inside
        ([0.0, 10.0, 20.0], 20.5, None),  # outside
        ([0.0, 10.0, 5.0], 2.0, None),  # not monotonic
        ([0.0, np.nan], 0.0, None),
        ([3.0], 3.0, None),  # one point: nothing to bracket
    ],
)
def test_bracket(axis: list[float], value: float, expected: tuple[int, float] | None) -> None:
    found = bracket(np.array(axis), value)
    if expected is None:
        assert found is None
    else:
        assert found is not None and found[0] == expected[0] and found[1] == pytest.approx(expected[1])


@pytest.mark.parametrize(
    ("times", "target", "tolerance", "expected"),
    [
        ([0.0, 6.0, 12.0], 3.0, 0.0, [(0, 0.5), (1, 0.5)]),
        ([12.0, 0.0, 6.0], 9.0, 0.0, [(2, 0.5), (0, 0.5)]),  # unsorted: indices into the input
        ([0.0, 6.0, 12.0], 6.0, 0.0, [(1, 1.0)]),  # exactly on a time
        ([0.0, 6.0, 12.0], 12.0, 0.0, [(2, 1.0)]),  # the last time
        ([0.0, 6.0], 6.5, 1.0, [(1, 1.0)]),  # past the end within the tolerance
        ([0.0, 6.0], -0.5, 1.0, [(0, 1.0)]),  # before the start within the tolerance
        ([0.0, 6.0], 0.5, 1.0, [(0, 1.0)]),  # snapped to the time just before
        ([0.0, 6.0], 6.5, 0.0, None),
        ([5.0], 5.0, 0.0, [(0, 1.0)]),
    ],
)
def test_time_weights(times: list[float], target: float, tolerance: float,
                      expected: list[tuple[int, float]] | None) -> None:
    found = time_weights(np.array(times), target, tolerance)
    if expected is None:
        assert found is None
    else:
        assert found is not None and [i for i, _ in found] == [i for i, _ in expected]
        assert [w for _, w in found] == pytest.approx([w for _, w in expected])


def test_utc_naive() -> None:
    aware = datetime(2020, 1, 1, 12, tzinfo=timezone(timedelta(hours=2)))
    assert utc_naive(aware) == datetime(2020, 1, 1, 10)
    assert utc_naive(datetime(2020, 1, 1, 12)) == datetime(2020, 1, 1, 12)


def test_one_wind_formula() -> None:
    # FORMATS §4.4: 270°/25 kt → east +12.861 m/s; 045°/10 kt → east = north = −3.638 m/s
    kt = 1852.0 / 3600.0
    east, north = wind_from(np.array([25.0 * kt, 10.0 * kt]), np.array([270.0, 45.0]))
    np.testing.assert_allclose(east, [12.861, -3.638], atol=1e-3)
    np.testing.assert_allclose(north, [0.0, -3.638], atol=1e-3)
    assert met_units.wind_from is wind_from
    calm = AtmosphereTable(*(np.array([0.0, 1000.0]) if i == 0 else np.ones(2) for i in range(6)))
    windy = with_constant_wind(calm, 25.0 * kt, 270.0)
    np.testing.assert_allclose(windy.wind_east_mps, 1.0 + 12.861, atol=1e-3)
