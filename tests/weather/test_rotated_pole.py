"""Rotated-pole transforms and wind rotation (FORMATS.md §3.1, check values in weather/README.md)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.atmosphere.rotated_pole import (
    eqtoll,
    is_unrotated,
    lltoeq,
    rotate_winds_to_true,
    rotated_to_true,
    true_to_rotated,
    wind_rotation_coefficients,
)

UK_POLE = (37.5, 177.5)


def test_rotated_origin_is_52_5_n_2_5_w() -> None:
    lat, lon = lltoeq(0.0, 0.0, *UK_POLE)
    assert lat == pytest.approx(52.5, abs=1e-9)
    assert lon == pytest.approx(-2.5, abs=1e-9)


def test_uk_hires_corner_matches_iris() -> None:
    lat, lon = lltoeq(0.1443, 357.494, *UK_POLE)
    assert lat == pytest.approx(52.57271, abs=1e-5)
    assert lon == pytest.approx(-6.62561, abs=1e-5)


def test_machrihanish_to_rotated() -> None:
    lat_r, lon_r = eqtoll(55.44, -5.70, *UK_POLE)
    assert lat_r == pytest.approx(2.98026, abs=1e-5)
    assert lon_r == pytest.approx(-1.81708, abs=1e-5)


def test_aliases_and_vectorised() -> None:
    assert rotated_to_true is lltoeq and true_to_rotated is eqtoll
    lat, lon = lltoeq(np.array([[0.0, 0.1443]]), np.array([[0.0, 357.494]]), *UK_POLE)
    assert lat.shape == (1, 2)
    np.testing.assert_allclose(lat[0], [52.5, 52.57271], atol=1e-5)
    np.testing.assert_allclose(lon[0], [-2.5, -6.62561], atol=1e-5)


def test_wind_rotation_check_values() -> None:
    c1, c2 = wind_rotation_coefficients(0.1443, 357.494, *UK_POLE)
    assert c1 == pytest.approx(0.9983698, abs=1e-7)
    assert c2 == pytest.approx(0.0570767, abs=1e-7)
    u, v = rotate_winds_to_true(7.0, -3.0, 0.1443, 357.494, *UK_POLE)
    assert u == pytest.approx(7.15982, abs=1e-5)
    assert v == pytest.approx(-2.59557, abs=1e-5)


def test_unrotated_pole_leaves_winds_alone() -> None:
    assert is_unrotated(90.0, 0.0) and is_unrotated(90.0, 180.0) and not is_unrotated(*UK_POLE)
    u, v = rotate_winds_to_true(np.array([1.0, 2.0]), np.array([3.0, 4.0]), 10.0, 20.0, 90.0, 0.0)
    np.testing.assert_array_equal(u, [1.0, 2.0])
    np.testing.assert_array_equal(v, [3.0, 4.0])


def _angle_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs((np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0)


poles = st.tuples(st.floats(-89.0, 89.0), st.floats(-360.0, 360.0))
points = st.tuples(st.floats(-85.0, 85.0), st.floats(-540.0, 540.0))


@settings(max_examples=200, deadline=None)
@given(pole=poles, point=points)
def test_round_trip_true_rotated_true(pole: tuple[float, float], point: tuple[float, float]) -> None:
    lat_r, lon_r = eqtoll(point[0], point[1], *pole)
    if abs(lat_r) > 89.0:  # near the rotated pole, longitude is ill-conditioned
        return
    lat, lon = lltoeq(lat_r, lon_r, *pole)
    assert lat == pytest.approx(point[0], abs=1e-6)
    assert _angle_diff(lon, point[1]) < 1e-6


@settings(max_examples=200, deadline=None)
@given(pole=poles, point=points)
def test_round_trip_rotated_true_rotated(pole: tuple[float, float], point: tuple[float, float]) -> None:
    lat, lon = lltoeq(point[0], point[1], *pole)
    if abs(lat) > 89.0:
        return
    lat_r, lon_r = eqtoll(lat, lon, *pole)
    assert lat_r == pytest.approx(point[0], abs=1e-6)
    assert _angle_diff(lon_r, point[1]) < 1e-6


@settings(max_examples=200, deadline=None)
@given(pole=poles, point=st.tuples(st.floats(-80.0, 80.0), st.floats(-180.0, 180.0)),
       wind=st.tuples(st.floats(-50, 50), st.floats(-50, 50)))
def test_wind_rotation_preserves_speed(pole: tuple[float, float], point: tuple[float, float],
                                       wind: tuple[float, float]) -> None:
    lat_t, _ = lltoeq(point[0], point[1], *pole)
    if abs(lat_t) > 85.0:
        return
    c1, c2 = wind_rotation_coefficients(point[0], point[1], *pole)
    assert c1**2 + c2**2 == pytest.approx(1.0, abs=1e-12)
    u, v = rotate_winds_to_true(wind[0], wind[1], point[0], point[1], *pole)
    assert np.hypot(u, v) == pytest.approx(np.hypot(*wind), abs=1e-9)


def test_wind_rotation_matches_finite_difference_of_grid_east() -> None:
    """A grid-east wind points along the rotated parallel: compare with the true bearing of
    a small step in rotated longitude (independent check of c1/c2)."""
    for pole in (UK_POLE, (45.0, 248.0)):
        for lat_r, lon_r in ((0.0, 0.0), (2.0, -5.0), (-10.0, 15.0)):
            eps = 1e-5
            la0, lo0 = lltoeq(lat_r, lon_r, *pole)
            la1, lo1 = lltoeq(lat_r, lon_r + eps, *pole)
            de = np.radians(_signed(lo1 - lo0)) * np.cos(np.radians(la0))
            dn = np.radians(la1 - la0)
            u, v = rotate_winds_to_true(1.0, 0.0, lat_r, lon_r, *pole)
            np.testing.assert_allclose([u, v], np.array([de, dn]) / np.hypot(de, dn), atol=1e-5)


def _signed(d: np.ndarray) -> np.ndarray:
    return (d + 180.0) % 360.0 - 180.0
