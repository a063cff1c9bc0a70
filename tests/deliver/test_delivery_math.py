"""The solver's 2×2 algebra and the lat/lon → local conversion, against hand results."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rocketsim.flight.geodesy import WGS84_A, WGS84_F, latlon_to_local
from rocketsim.deliver.linear import broyden_update, clip_to_disk, constrained_solve, rail_setting, tilt_vector


@pytest.mark.parametrize("dec,bea", [(0.0, 0.0), (2.0, 90.0), (11.5, 197.8), (20.0, 359.0), (5.0, 0.0)])
def test_tilt_vector_round_trip(dec, bea) -> None:
    d, b = rail_setting(tilt_vector(dec, bea))
    assert d == pytest.approx(dec, abs=1e-12)
    if dec > 0:
        assert b == pytest.approx(bea, abs=1e-9)


def test_tilt_vector_points_where_the_rail_leans() -> None:
    # 10° toward the east: tilt (10, 0); toward the south: (0, -10).
    assert tilt_vector(10.0, 90.0) == pytest.approx([10.0, 0.0])
    assert tilt_vector(10.0, 180.0) == pytest.approx([0.0, -10.0], abs=1e-12)


def test_rail_setting_clips_rounding_above_the_limit() -> None:
    assert rail_setting(np.array([20.0 + 1e-12, 0.0]), 20.0)[0] == 20.0
    assert clip_to_disk(np.array([30.0, 40.0]), 10.0) == pytest.approx([6.0, 8.0])


def test_constrained_solve_inside_is_the_newton_solution() -> None:
    J = np.array([[100.0, 10.0], [-5.0, 120.0]])
    u_true = np.array([3.0, -4.0])
    u, pinned = constrained_solve(J, J @ u_true, 20.0)
    assert not pinned and u == pytest.approx(u_true)


def test_constrained_solve_identity_projects_radially() -> None:
    # With J = I the nearest point of the disk to rhs is rhs scaled onto the circle.
    u, pinned = constrained_solve(np.eye(2), np.array([30.0, 40.0]), 10.0)
    assert pinned and u == pytest.approx([6.0, 8.0])


def test_constrained_solve_edge_is_the_minimum_on_the_circle() -> None:
    # An anisotropic J: the edge minimiser is not the radial projection; compare with a
    # brute-force sweep of the circle.
    J = np.array([[120.0, 40.0], [0.0, 30.0]])
    rhs = np.array([5000.0, -3000.0])
    u, pinned = constrained_solve(J, rhs, 20.0)
    assert pinned and float(np.linalg.norm(u)) == pytest.approx(20.0)
    angles = np.linspace(0.0, 2.0 * math.pi, 200001)
    circle = 20.0 * np.stack([np.cos(angles), np.sin(angles)])
    best = float(np.min(np.linalg.norm(J @ circle - rhs[:, None], axis=0)))
    assert float(np.linalg.norm(J @ u - rhs)) == pytest.approx(best, rel=1e-7)


def test_broyden_update_satisfies_the_secant_and_keeps_the_orthogonal_part() -> None:
    J = np.array([[100.0, 0.0], [0.0, 100.0]])
    du, dl = np.array([1.0, 1.0]), np.array([90.0, 120.0])
    J1 = broyden_update(J, du, dl)
    assert J1 @ du == pytest.approx(dl)
    ortho = np.array([1.0, -1.0])
    assert J1 @ ortho == pytest.approx(J @ ortho)
    assert broyden_update(J, np.zeros(2), dl) == pytest.approx(J)


def test_latlon_small_offsets_match_the_ellipsoid_radii() -> None:
    # Hand formulas: a step dφ north spans M dφ with M = a(1−e²)/(1−e² sin²φ)^1.5 (meridian
    # radius); a step dλ east spans N cosφ dλ with N = a/√(1−e² sin²φ) (prime vertical).
    lat0, lon0 = 52.175, 0.043
    e2 = WGS84_F * (2 - WGS84_F)
    s2 = math.sin(math.radians(lat0)) ** 2
    M = WGS84_A * (1 - e2) / (1 - e2 * s2) ** 1.5
    N = WGS84_A / math.sqrt(1 - e2 * s2)
    d = 1e-4  # degrees: ~11 m, where the tangent plane and the arc agree to ~1e-9
    east, north = latlon_to_local(lat0 + d, lon0, lat0, lon0)
    assert north == pytest.approx(M * math.radians(d), rel=1e-6) and abs(east) < 1e-6
    east, north = latlon_to_local(lat0, lon0 + d, lat0, lon0)
    assert east == pytest.approx(N * math.cos(math.radians(lat0)) * math.radians(d), rel=1e-6)
    assert abs(north) < 1e-3


def test_latlon_of_the_site_is_the_pad_and_signs_follow_the_frame() -> None:
    assert latlon_to_local(52.175, 0.043, 52.175, 0.043) == pytest.approx((0.0, 0.0), abs=1e-9)
    east, north = latlon_to_local(52.170, 0.050, 52.175, 0.043)  # south-east of the pad
    assert east > 0 and north < 0
    # By hand with the WGS-84 radii at φ0 = 52.175° (formulas in the test above):
    #   north = M·dφ = 6 375 340 m · radians(−0.005) = −556.35 m
    #   east  = N·cos φ0·dλ = 6 391 499 m · 0.613 25 · radians(0.007) = 478.87 m
    # A tangent plane departs from these arc lengths by terms of order d²/R ≈ 0.05 m here.
    lat0 = math.radians(52.175)
    e2 = WGS84_F * (2 - WGS84_F)
    m_radius = WGS84_A * (1 - e2) / (1 - e2 * math.sin(lat0) ** 2) ** 1.5
    n_radius = WGS84_A / math.sqrt(1 - e2 * math.sin(lat0) ** 2)
    assert north == pytest.approx(m_radius * math.radians(-0.005), abs=0.1)
    assert north == pytest.approx(-556.35, abs=0.1)
    assert east == pytest.approx(n_radius * math.cos(lat0) * math.radians(0.007), abs=0.1)
    assert east == pytest.approx(478.87, abs=0.1)
