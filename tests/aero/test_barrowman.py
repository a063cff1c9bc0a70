"""Barrowman CNa and Xcp against hand calculations and slender-body theory."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.aero.barrowman import barrowman, fin_cna_xcp, nose_cp_fraction, transition_cna_xcp
from rocketsim.body.geometry import nose_profile_radius
from rocketsim.values.parts import FinSet, Nose, Tube


def test_simple_rocket_by_hand() -> None:
    # Ogive nose L 0.3 Ø 0.1, tube to 1.3 m, 4 fins c_r 0.15, c_t 0.05, m 0.1, s 0.07 at 1.15.
    parts = (
        Nose("ogive", 0.3, 0.1, 0.1),
        Tube(1.0, 0.098, 0.1, 0.5, 0.3),
        FinSet(4, 0.15, 0.05, 0.1, 0.07, 0.003, 0.1, 1.15),
    )
    # Nose: CNa 2, Xcp 0.466 × 0.3 = 0.1398 m.
    # Fins: l_m = √((0.1 + 0.025 − 0.075)² + 0.07²) = √(0.0025 + 0.0049) = 0.086023
    #   2 l_m/(c_r + c_t) = 0.86023; √(1 + 0.74000) = 1.31909; 1 + that = 2.31909
    #   4n(s/d)² = 16 × 0.49 = 7.84 → 7.84/2.31909 = 3.38064
    #   K = 1 + 0.05/(0.07 + 0.05) = 1.416667 → CNa_F = 4.78924
    #   X_F = 0.1(0.15 + 0.1)/(3 × 0.2) + (0.2 − 0.0075/0.2)/6 = 0.041667 + 0.027083 = 0.068750
    #   → 1.15 + 0.06875 = 1.21875 m
    # Total CNa = 6.78924; Xcp = (2 × 0.1398 + 4.78924 × 1.21875)/6.78924 = 0.90092 m
    res = barrowman(parts)
    fins = [c for c in res.components if c.kind == "finset"][0]
    assert fins.cna == pytest.approx(4.78924, rel=1e-5)
    assert fins.xcp == pytest.approx(1.21875, rel=1e-9)
    assert res.cna == pytest.approx(6.78924, rel=1e-5)
    assert res.xcp == pytest.approx(0.90092, rel=1e-4)


def test_transition_by_hand() -> None:
    # Boattail 0.1 → 0.08 over 0.1 m, d_ref 0.1: CNa = 2(0.64 − 1) = −0.72;
    # X = (0.1/3)[1 + (1 − 1.25)/(1 − 1.5625)] = (0.1/3)(1 + 0.444444) = 0.048148 m
    cna, x = transition_cna_xcp(0.1, 0.08, 0.1, 0.1)
    assert cna == pytest.approx(-0.72)
    assert x == pytest.approx(0.048148, rel=1e-4)
    # A "transition" from 0 is a cone: Barrowman's 2L/3 and CNa 2.
    cna, x = transition_cna_xcp(0.0, 0.1, 0.3, 0.1)
    assert (cna, x) == pytest.approx((2.0, 0.2))


def test_nose_smaller_than_body_is_rescaled() -> None:
    parts = (Nose("conical", 0.3, 0.05, 0.1), Tube(1.0, 0.09, 0.1, 0.5, 0.3))
    assert barrowman(parts).cna == pytest.approx(2 * 0.25)  # 2 (d_n/d_ref)²


@pytest.mark.parametrize(
    ("shape", "exponent", "published"),
    [
        ("conical", None, 2 / 3),  # Barrowman 1966
        ("ogive", None, 0.466),  # Barrowman 1966
        ("parabolic", None, 0.5),  # Barrowman 1966
        ("elliptical", None, 1 / 3),
        ("von_karman", None, 0.5),
        ("haack", None, 7 / 16),
        ("power", 0.75, 0.6),
    ],
)
def test_nose_cp_matches_slender_body_volume(shape: str, exponent: float | None, published: float) -> None:
    # X_N/L = 1 − V/(A_base L), with V integrated numerically from the profile. The tangent
    # ogive is checked at fineness 20, where it approaches its slender limit 7/15 = 0.4667.
    length, radius = 2.0, 0.05
    xi = np.linspace(0.0, 1.0, 200001)
    r = nose_profile_radius(shape, length, radius, xi, exponent)
    vol_fraction = np.trapezoid(r**2, xi) / radius**2
    assert nose_cp_fraction(shape, exponent) == pytest.approx(published, rel=1e-12)
    assert 1.0 - vol_fraction == pytest.approx(published, abs=2e-3)


@settings(max_examples=60, deadline=None)
@given(
    span=st.floats(0.02, 0.3),
    extra=st.floats(0.001, 0.2),
    root=st.floats(0.05, 0.4),
    tip=st.floats(0.0, 0.3),
    sweep=st.floats(0.0, 0.3),
)
def test_fin_cna_grows_with_span(span: float, extra: float, root: float, tip: float, sweep: float) -> None:
    a, _ = fin_cna_xcp(3, root, tip, sweep, span, 0.1, 0.1)
    b, _ = fin_cna_xcp(3, root, tip, sweep, span + extra, 0.1, 0.1)
    assert b > a > 0.0


def test_no_lifting_parts_gives_zero() -> None:
    res = barrowman((Tube(1.0, 0.09, 0.1, 0.5, 0.0),))
    assert res.cna == 0.0 and math.isfinite(res.xcp)
