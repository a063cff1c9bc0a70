"""Compressibility factors: Prandtl–Glauert where it holds, bounded and continuous elsewhere."""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.aero.compressibility import (
    compressibility_factor,
    drag_compressibility,
    normal_force_compressibility,
    normal_force_factor,
)


@pytest.mark.parametrize("mach", [0.0, 0.2, 0.4, 0.6, 0.79])
def test_prandtl_glauert_subsonic(mach: float) -> None:
    # Manual §9: divide by √(1 − M²) (e.g. M 0.6 → 1/0.8 = 1.25).
    expected = 1.0 / math.sqrt(1.0 - mach**2)
    assert drag_compressibility(mach) == pytest.approx(expected, rel=1e-12)
    assert normal_force_compressibility(mach) == pytest.approx(expected, rel=1e-12)


def test_supersonic_branches() -> None:
    # Drag: 1 + K/√(M² − 1), K = 0.85 √0.44 = 0.563826; at M = 2: 1 + 0.563826/√3 = 1.325525
    assert drag_compressibility(2.0) == pytest.approx(1.325525, rel=1e-6)
    # 1.85 at M 1.2 and 2.0 at M 1.05 are the model's chosen anchors (compressibility.py
    # docstring: a representative transonic rise of about 2×, Hoerner 1965 / Niskanen 2009,
    # not a fit): these two lines pin the definition; K above follows from the first,
    # 0.85·√(1.2² − 1) = 0.85·√0.44.
    assert drag_compressibility(1.2) == pytest.approx(1.85, rel=1e-12)
    # CNa: √(1/(M² − 1) + 0.25); M = 2: √(1/3 + 1/4) = 0.763763 (Ackeret 1/√3 = 0.577 with the floor)
    assert normal_force_compressibility(2.0) == pytest.approx(0.763763, rel=1e-6)
    assert drag_compressibility(1.05) == pytest.approx(2.0)


def test_not_crs_constant() -> None:
    # CRS holds 1.667 for every M ≥ 0.8; the transonic rise and supersonic decay differ.
    assert drag_compressibility(1.05) > 1.9 and drag_compressibility(3.0) < 1.3


def test_continuous_and_bounded_on_0_to_5() -> None:
    m = np.linspace(0.0, 5.0, 50001)
    for f, hi, lo in ((compressibility_factor(m), 2.0 + 1e-12, 1.0), (normal_force_factor(m), 2.1, 0.5)):
        assert np.all(np.isfinite(f)) and f.max() <= hi and f.min() >= lo
        # |Δf| per ΔM = 1e-4 stays below the largest slope (≈ 4.1, Prandtl–Glauert at 0.8 and the
        # supersonic side at 1.2) times ΔM: no jumps.
        assert np.max(np.abs(np.diff(f))) < 5.0 * 1e-4


@settings(max_examples=200, deadline=None)
@given(st.floats(0.0, 5.0))
def test_finite_everywhere(mach: float) -> None:
    assert math.isfinite(drag_compressibility(mach)) and math.isfinite(normal_force_compressibility(mach))


@pytest.mark.parametrize("edge", [0.8, 1.05, 1.2])
def test_value_and_slope_match_at_the_joins(edge: float) -> None:
    for f in (drag_compressibility, normal_force_compressibility):
        h = 1e-7
        assert f(edge - h) == pytest.approx(f(edge + h), abs=1e-5)
        left = (f(edge - h) - f(edge - 2 * h)) / h
        right = (f(edge + 2 * h) - f(edge + h)) / h
        assert left == pytest.approx(right, rel=1e-3, abs=1e-3)


def test_callable_from_njit() -> None:
    @numba.njit
    def both(m: float) -> float:
        return drag_compressibility(m) * normal_force_compressibility(m)

    assert both(0.6) == pytest.approx(1.25**2)
