"""Mass properties: textbook inertia formulas, parallel axis, overrides."""

from __future__ import annotations

import math

import pytest

from rocketsim.values.mission import MassOverrides
from rocketsim.body.mass import (
    PartInertia,
    airframe_mass_properties,
    axi_com,
    fin_set_inertia,
    part_inertia,
    roc_mom_inert,
)
from rocketsim.values.parts import ConeTransition, Cylinder, FinSet, Nose, Parachute, PointMass, Tube


def test_axi_com_by_hand() -> None:
    # (1 kg at 0.5 m, 3 kg at 1.5 m): (0.5 + 4.5)/4 = 1.25 m
    assert axi_com([1.0, 3.0], [0.5, 1.5]) == pytest.approx(1.25)
    with pytest.raises(ValueError):
        axi_com([0.0], [1.0])


def test_uniform_rod_and_cylinder() -> None:
    # Uniform rod, 2 kg, 1.2 m: m L²/12 = 0.24 kg·m² about its middle (any mechanics text).
    rod = part_inertia(Cylinder(1.2, 1e-9, 2.0, 0.3), ())
    assert rod.cg == pytest.approx(0.9)
    assert rod.i_pitch == pytest.approx(0.24, rel=1e-9)
    # Solid cylinder 3 kg, R 0.05, L 0.2: roll mR²/2 = 0.00375; pitch m(3R² + L²)/12 = 0.011875
    cyl = part_inertia(Cylinder(0.2, 0.1, 3.0, 0.0), ())
    assert (cyl.i_roll, cyl.i_pitch) == pytest.approx((0.00375, 0.011875))


def test_tube() -> None:
    # 1 kg tube, R_i 0.04, R_o 0.05, L 1: roll m(R_i² + R_o²)/2 = 0.00205;
    # pitch m(3·0.0041 + 1)/12 = 0.0843583
    t = part_inertia(Tube(1.0, 0.08, 0.1, 1.0, 0.5), ())
    assert t.cg == pytest.approx(1.0)
    assert (t.i_roll, t.i_pitch) == pytest.approx((0.00205, 0.0843583), rel=1e-5)


def test_conical_nose_is_a_thin_shell() -> None:
    # Thin conical shell, m 0.2, L 0.4, R 0.05: CG 2L/3 = 0.26667 m from the tip;
    # roll mR²/2 = 2.5e-4; pitch about CG m(R²/4 + L²/18) = 0.2(6.25e-4 + 8.8889e-3) = 1.90278e-3
    n = part_inertia(Nose("conical", 0.4, 0.1, 0.2, 0.0), ())
    assert n.cg == pytest.approx(0.4 * 2 / 3, rel=1e-4)
    assert n.i_roll == pytest.approx(2.5e-4, rel=1e-3)
    assert n.i_pitch == pytest.approx(1.90278e-3, rel=1e-3)


def test_transition_shell_of_a_cylinder() -> None:
    # A "transition" with equal diameters is a thin cylindrical shell: roll mR², pitch m(R²/2 + L²/12)
    t = part_inertia(ConeTransition(0.1, 0.1, 0.3, 0.5, 1.0), ())
    assert t.cg == pytest.approx(1.15)
    assert (t.i_roll, t.i_pitch) == pytest.approx((0.5 * 0.0025, 0.5 * (0.00125 + 0.0075)), rel=1e-6)


def test_rectangular_fins_as_plates() -> None:
    # 4 rectangular fins (c 0.1, s 0.06, no sweep), 0.4 kg, on a Ø 0.1 body, at x = 1.0:
    #   CG at 1.05; axial spread c²/12 = 8.3333e-4 m²;
    #   ⟨r²⟩ = R² + R s + s²/3 = 0.0025 + 0.003 + 0.0012 = 0.0067 m²
    #   roll m⟨r²⟩ = 0.00268; pitch m(c²/12 + ⟨r²⟩/2) = 0.4(8.3333e-4 + 0.00335) = 0.00167333
    f = fin_set_inertia(FinSet(4, 0.1, 0.1, 0.0, 0.06, 0.003, 0.4, 1.0), 0.1)
    assert f.cg == pytest.approx(1.05)
    assert f.i_roll == pytest.approx(0.00268, rel=1e-9)
    assert f.i_pitch == pytest.approx(0.00167333, rel=1e-5)


def test_point_masses_and_parallel_axis() -> None:
    # Two 1 kg points at 0 and 2 m: CG 1 m, I = 2 × 1 × 1² = 2 kg·m² (parallel axis).
    items = [part_inertia(PointMass(1.0, 0.0), ()), part_inertia(PointMass(1.0, 2.0), ())]
    assert roc_mom_inert(items) == pytest.approx((2.0, 2.0, 0.0))
    # Off-axis 2 kg at r = 0.1: roll m r² = 0.02, pitch (axisymmetric average) m r²/2 = 0.01
    p = part_inertia(PointMass(2.0, 1.0, radial_position=0.1), ())
    assert (p.i_roll, p.i_pitch) == pytest.approx((0.02, 0.01))
    # Rod of 0.24 kg·m² own inertia, 2 kg, shifted 0.5 m: 0.24 + 2 × 0.25 = 0.74
    assert roc_mom_inert([PartInertia(2.0, 1.5, 0.24, 0.0)], cg=1.0)[0] == pytest.approx(0.74)


PARTS = (
    Nose("conical", 0.3, 0.1, 0.1),
    Tube(1.0, 0.098, 0.1, 0.5, 0.3),
    PointMass(1.0, 0.6),
    Parachute(1.0, 0.2, 0.5, "main"),
)


def test_airframe_sum() -> None:
    mp = airframe_mass_properties(PARTS)
    # CG: (0.1·0.2 + 0.5·0.8 + 1·0.6 + 0.2·0.5)/1.8 = 1.12/1.8 = 0.62222 (nose shell CG 2L/3 = 0.2)
    assert mp.mass == pytest.approx(1.8)
    assert mp.cg == pytest.approx(1.12 / 1.8, rel=1e-4)
    # Pitch inertia about that CG, each part's own (textbook) plus m d² (parallel axis):
    #   nose shell m(R²/4 + L²/18) = 0.1(6.25e-4 + 5e-3) = 5.625e-4;   0.1(0.2 − 0.62222)² = 0.0178272
    #   tube m((R_i² + R_o²)/4 + L²/12) = 0.5(1.22525e-3 + 0.0833333) = 0.0422793;
    #        0.5(0.8 − 0.62222)² = 0.0158025
    #   point 1.0(0.6 − 0.62222)² = 4.938e-4;  parachute (a point) 0.2(0.5 − 0.62222)² = 2.9877e-3
    #   → 0.079953 kg·m²
    # Roll: nose shell mR²/2 = 1.25e-4; tube m(R_i² + R_o²)/2 = 1.22525e-3 → 1.35025e-3 kg·m²
    assert mp.ixx == pytest.approx(0.079953, rel=1e-4)
    assert mp.izz == pytest.approx(1.35025e-3, rel=1e-4)


def test_overrides_replace_each_value() -> None:
    base = airframe_mass_properties(PARTS)
    assert airframe_mass_properties(PARTS, MassOverrides(mass=4.0)).mass == 4.0
    assert airframe_mass_properties(PARTS, MassOverrides(izz=0.5)).izz == 0.5
    full = airframe_mass_properties(PARTS, MassOverrides(mass=4.0, cg=0.9, ixx=0.6, izz=0.01))
    assert (full.mass, full.cg, full.ixx, full.izz) == (4.0, 0.9, 0.6, 0.01)
    # A CG override alone: the parts' pitch inertia about that CG, I + m d² (parallel axis).
    moved = airframe_mass_properties(PARTS, MassOverrides(cg=base.cg + 0.1))
    assert moved.ixx == pytest.approx(base.ixx + 1.8 * 0.01, rel=1e-9)


def test_massless_parts_with_overridden_mass_get_an_inertia() -> None:
    parts = (Nose("ogive", 0.3, 0.1, 0.0), Tube(1.7, 0.098, 0.1, 0.0, 0.3))
    mp = airframe_mass_properties(parts, MassOverrides(mass=2.0, cg=1.0))
    # Thin tube of the body: m(6R² + L²)/12 = 2(0.015 + 4)/12 = 0.669167; roll mR² = 0.005
    assert mp.ixx == pytest.approx(0.669167, rel=1e-5)
    assert mp.izz == pytest.approx(0.005)
    assert math.isfinite(mp.cg)
