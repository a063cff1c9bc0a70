"""DATCOM drag build-up: hand calculations, continuity and property tests."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.aero.datcom import (
    alpha_drag,
    default_alphas,
    default_reynolds,
    drag_coefficient,
    drag_geometry,
    drag_table,
    skin_friction,
    zero_alpha_drag,
)
from rocketsim.values.parts import FinSet, Nose, Tube

# Cone L_N 0.3 Ø 0.1, tube to L_B = 1.3 m, 4 fins ending flush with the tail (L_T = 1.3).
PARTS = (
    Nose("conical", 0.3, 0.1, 0.1),
    Tube(1.0, 0.098, 0.1, 0.5, 0.3),
    FinSet(4, 0.15, 0.05, 0.1, 0.07, 0.003, 0.1, 1.15),
)


def test_skin_friction_by_hand() -> None:
    # Laminar: 1.328/√1e5 = 1.328/316.228 = 0.0041995
    assert skin_friction(1e5) == pytest.approx(0.0041995, rel=1e-4)
    # Turbulent at 1e6: 0.074 × 1e6^−0.2 = 0.0046691; B = 5e5 (0.074 × 0.072478 − 1.328/707.107)
    #   = 5e5 × (0.0053634 − 0.0018781) = 1742.6; C_f = 0.0046691 − 0.0017426 = 0.0029265
    assert skin_friction(1e6) == pytest.approx(0.0029265, rel=2e-4)
    # Schlichting's B ≈ 1700 form is continuous at the transition Reynolds number:
    assert skin_friction(5e5 * (1 + 1e-9)) == pytest.approx(skin_friction(5e5), rel=1e-6)


def test_zero_alpha_drag_by_hand() -> None:
    # Re = 1e7 on L_T = 1.3 m.  Body: Re_B = 1e7, C_f = 0.074·1e7^−0.2 − 1742.6/1e7 = 0.0027717
    #   [1 + 60/13³ + 0.0025·10] = 1.052310;  [2.7·3 + 4·10 + 0] = 48.1
    #   C_Dfb = 1.052310 × 48.1 × 0.0027717 = 0.140294
    # Base (d_b = d): 0.029/√0.140294 = 0.077424
    # Fins: c̄ = 0.1, Re = 1e7·0.1/1.3 = 7.692e5, C_f = 0.0026552
    #   A_fe = 0.007, A_fp = 0.007 + ½·0.1·0.15 = 0.0145
    #   2 C_f (1 + 0.06) · 16/(π·0.01) = 2.86682; × A_fp = 0.041569; × (A_fp − A_fe) = 0.021501
    # Total 0.140294 + 0.077424 + 0.041569 + 0.021501 = 0.280789
    geom = drag_geometry(PARTS)
    assert zero_alpha_drag(geom, 1e7) == pytest.approx(0.280789, rel=1e-5)


def test_alpha_terms_by_hand() -> None:
    # α = 0.1, S = 13: η = 0.7256, δ = 0.9640
    #   2δα² = 0.019280; 3.6 η (1.36·1.3 − 0.55·0.3)/(π·0.1) α³ = 3.6·0.7256·5.10240·1e-3 = 0.013328
    # Fins: R_s = 0.1/0.24 = 0.416667, k_fb = 0.621404, k_bf = 1.374179
    #   α²[4.8·4·0.0145/(π·0.01) + 3.12·0.995583·16·0.007/(π·0.01)] = 0.01 (8.86170 + 11.07437) = 0.199361
    # Sum 0.231969
    assert alpha_drag(drag_geometry(PARTS), 0.1) == pytest.approx(0.231969, rel=1e-4)


def test_table_grid_and_shape() -> None:
    table = drag_table(PARTS)
    assert table.cd.shape == (len(default_alphas()), len(default_reynolds()))
    np.testing.assert_allclose(table.alpha_rad[:10], np.arange(10) * 0.02, atol=1e-12)
    # CRS's Re columns: 1, ×10^0.5 to 1e5, ×10^(1/6) to 1e7 (23 columns) are all in the grid.
    crs = np.concatenate((10.0 ** (np.arange(11) * 0.5), 1e5 * 10.0 ** (np.arange(1, 13) / 6)))
    np.testing.assert_allclose(table.reynolds[:23], crs, rtol=1e-12)
    assert table.reynolds[-1] == pytest.approx(1e9)
    assert np.all(np.isfinite(table.cd)) and np.all(table.cd > 0)


def test_table_lookup_is_bilinear_and_held() -> None:
    table = drag_table(PARTS)
    assert table.at(0.04, table.reynolds[15]) == pytest.approx(table.cd[2, 15])
    mid = table.at(0.05, table.reynolds[15])
    assert mid == pytest.approx(0.5 * (table.cd[2, 15] + table.cd[3, 15]))
    assert table.at(10.0, 1e12) == pytest.approx(table.cd[-1, -1])
    assert table.at(0.0, 0.0) == pytest.approx(table.cd[0, 0])


def test_no_jump_past_the_datcom_range() -> None:
    # CRS jumps to Cd = 1.0 above 0.18 rad; here Cd is continuous there.
    geom = drag_geometry(PARTS)
    below, above = drag_coefficient(geom, 1e6, 0.18 - 1e-9), drag_coefficient(geom, 1e6, 0.18 + 1e-9)
    assert above == pytest.approx(below, rel=1e-6)


def test_broadside_drag_is_crossflow_sized() -> None:
    # At α = 90° the drag should be of the order of the crossflow drag, Cd_c ≈ 1.2 on the
    # side area (Hoerner 1965, circular cylinder / flat plate broadside):
    #   body 1.2 × (0.015 + 0.1) = 0.138 m²; fins 1.2 × 0.028 × 2/π = 0.0214 m²
    #   → 0.1594/(π·0.01/4) = 20.3.  The sine extension of the DATCOM α² fin term gives
    #   more (≈ 35.6: the linear fin normal force does not saturate), so allow a factor 2.
    geom = drag_geometry(PARTS)
    extra = drag_coefficient(geom, 1e6, math.pi / 2) - zero_alpha_drag(geom, 1e6)
    assert 20.3 / 2 < extra < 20.3 * 2


@settings(max_examples=50, deadline=None)
@given(a=st.floats(0.0, math.pi / 2), da=st.floats(1e-4, 0.5), re=st.floats(1.0, 1e9))
def test_cd_rises_with_alpha(a: float, da: float, re: float) -> None:
    geom = drag_geometry(PARTS)
    hi = min(a + da, math.pi / 2)
    assert drag_coefficient(geom, re, hi) >= drag_coefficient(geom, re, a) - 1e-12


def test_friction_falls_with_reynolds() -> None:
    # Laminar (Blasius) falls everywhere; the mixed laminar/turbulent form rises just after
    # transition (the turbulent part grows along the plate) and falls once
    # 0.0148 Re^−1.2 > B/Re², i.e. Re > (1742.6/0.0148)^1.25 ≈ 2.1e6.
    lam = np.logspace(4, np.log10(5e5), 30)
    turb = np.logspace(6.4, 9, 30)
    assert np.all(np.diff([skin_friction(r) for r in lam]) < 0)
    assert np.all(np.diff([skin_friction(r) for r in turb]) < 0)
    geom = drag_geometry(PARTS)
    assert zero_alpha_drag(geom, 1e9) < zero_alpha_drag(geom, 1e6) < zero_alpha_drag(geom, 1e5)
