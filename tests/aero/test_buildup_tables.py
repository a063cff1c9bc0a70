"""The build-up's tables as the kernel reads them: axes, sums, limits, speed, incidence.

The contract is rocketsim.aero.buildup.tables.AeroTables's docstring; the numbers checked
here are properties any table must have (finite, non-negative, power-on ≤ power-off, the
groups adding up), the axial-drag factor's defining points (Niskanen 2009 §3.4.7: 1 at 0°,
1.3 at 17°, 0 at 90°, flat at all three), and build time (< 30 ms a configuration).
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.aero.buildup import Nozzle, aero_tables, axial_drag_factor
from rocketsim.body import geometry
from buildup_rockets import FinSet, LaunchLug, Nose, RailButton, Transition, Tube, clv2_openrocket, simple_k660


def test_axes_and_shapes():
    tables = aero_tables(clv2_openrocket(), nozzles=(Nozzle(0.054, 2.12),))
    m = tables.mach
    assert m[0] == 0.0 and m[-1] >= 5.0 and np.all(np.diff(m) > 0)
    transonic = (m >= 0.7 - 1e-9) & (m <= 1.3 + 1e-9)
    assert np.max(np.diff(m[transonic])) <= 0.02 + 1e-9
    assert np.all(np.diff(tables.log10_re) > 0) and tables.log10_re[0] <= 4.0 and tables.log10_re[-1] >= 9.0
    n = (m.size, tables.log10_re.size)
    for grid in (tables.cd_power_off, tables.cd_power_on, *tables.groups.values()):
        assert grid.shape == n and grid.flags.c_contiguous and np.all(np.isfinite(grid))
    for line in (tables.cna, tables.xcp, tables.cna_spread):
        assert line.shape == (m.size,) and np.all(np.isfinite(line))
    assert tables.reference_length == pytest.approx(geometry.total_length(clv2_openrocket()))
    assert tables.reference_area == pytest.approx(geometry.reference_area(clv2_openrocket()))


def test_groups_add_up_and_fins_are_a_share():
    tables = aero_tables(simple_k660(), nozzles=(Nozzle(0.054, 1.5),))
    g = tables.groups
    assert tables.cd_power_off == pytest.approx(g["friction"] + g["pressure"] + g["base"] + g["parasitic"])
    assert tables.cd_power_on == pytest.approx(g["friction"] + g["pressure"] + g["base_on"] + g["parasitic"])
    assert np.all(g["fins"] <= g["friction"] + g["pressure"] + g["parasitic"] + 1e-12)
    b = tables.breakdown(0.5, 1e7)
    assert b["total"] == pytest.approx(tables.cd(0.5, 1e7))


def test_lookup_is_bilinear_and_held_at_the_edges():
    tables = aero_tables(simple_k660())
    i, j = 10, 20
    m0, m1 = tables.mach[i], tables.mach[i + 1]
    r0, r1 = tables.log10_re[j], tables.log10_re[j + 1]
    g = tables.cd_power_off
    mid = 0.25 * (g[i, j] + g[i + 1, j] + g[i, j + 1] + g[i + 1, j + 1])
    assert tables.cd(0.5 * (m0 + m1), 10 ** (0.5 * (r0 + r1))) == pytest.approx(mid, rel=1e-12)
    assert tables.cd(9.0, 1e12) == pytest.approx(g[-1, -1])
    assert tables.cd(0.0, 0.0) == pytest.approx(g[0, 0])


def test_build_time_is_small():
    parts = clv2_openrocket() + [LaunchLug(0.05, 0.012, 0.01, 0.0, 1.0), RailButton(2, 0.011, 0.008, 0.0, 1.2)]
    aero_tables(parts)  # warm the imports
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        aero_tables(parts, nozzles=(Nozzle(0.054, 2.12),))
        times.append(time.perf_counter() - t0)
    assert min(times) < 0.030


def test_axial_drag_factor_defining_points():
    deg = math.pi / 180.0
    assert axial_drag_factor(0.0, 0.5) == pytest.approx(1.0)
    assert axial_drag_factor(17 * deg, 0.5) == pytest.approx(1.3)
    assert axial_drag_factor(90 * deg, 0.5) == pytest.approx(0.0, abs=1e-12)
    h = 1e-6
    for a in (0.0, 17 * deg, 90 * deg):
        slope = (axial_drag_factor(a + h, 0.5) - axial_drag_factor(max(a - h, 0.0), 0.5)) / (2 * h if a > 0 else h)
        assert abs(slope) < 1e-4
    # folded: negative α, tail first (π − α), and beyond 2π
    for a in (0.1, 0.5, 1.2):
        f = axial_drag_factor(a, 0.3)
        assert axial_drag_factor(-a, 0.3) == pytest.approx(f)
        assert axial_drag_factor(math.pi - a, 0.3) == pytest.approx(f)
        assert axial_drag_factor(a + 2 * math.pi, 0.3) == pytest.approx(f)
    values = [axial_drag_factor(a * deg, 1.0) for a in range(0, 91)]
    assert max(values) == pytest.approx(1.3) and min(values) >= 0.0


@st.composite
def rockets(draw):
    d = draw(st.floats(0.03, 0.3))
    nose_len = d * draw(st.floats(0.5, 8.0))
    shape = draw(st.sampled_from(["conical", "ogive", "parabolic", "elliptical", "von_karman", "haack", "power"]))
    exponent = draw(st.floats(0.1, 1.0)) if shape == "power" else None
    tube_len = d * draw(st.floats(2.0, 30.0))
    parts = [Nose(shape, nose_len, d, 0.0, 0.0, exponent=exponent), Tube(tube_len, 0.95 * d, d, 0.0, nose_len)]
    end = nose_len + tube_len
    if draw(st.booleans()):
        d2 = d * draw(st.floats(0.4, 0.99))
        length = d * draw(st.floats(0.05, 3.0))
        parts.append(Transition(d, d2, length, 0.0, end, shape=draw(st.sampled_from(["conical", "ogive", "von_karman"]))))
        end += length
    root = d * draw(st.floats(0.3, 4.0))
    parts.append(FinSet(draw(st.integers(1, 9)), root, root * draw(st.floats(0.0, 1.0)), root * draw(st.floats(0.0, 1.5)),
                        d * draw(st.floats(0.1, 3.0)), d * draw(st.floats(0.01, 0.1)), 0.0,
                        max(nose_len, end - root - d * draw(st.floats(0.0, 2.0))),
                        profile=draw(st.sampled_from(["square", "rounded", "airfoil"]))))
    if draw(st.booleans()):
        parts.append(LaunchLug(d * draw(st.floats(0.1, 5.0)), 0.2 * d, 0.15 * d, 0.0, nose_len + 0.5 * tube_len))
    return parts, draw(st.sampled_from([2e-6, 20e-6, 60e-6, 150e-6, 500e-6]))


@settings(max_examples=60, deadline=None)
@given(rockets())
def test_any_rocket_gives_finite_sensible_tables(case):
    parts, finish = case
    tables = aero_tables(parts, finish_m=finish, nozzles=(Nozzle(0.5 * geometry.max_diameter(parts), 0.0),))
    for grid in (tables.cd_power_off, tables.cd_power_on, *tables.groups.values()):
        assert np.all(np.isfinite(grid))
    for name in ("friction", "pressure", "base", "base_on", "parasitic", "fins"):
        assert np.all(tables.groups[name] >= -1e-12), name
    assert np.all(tables.cd_power_on <= tables.cd_power_off + 1e-12)
    assert np.all(tables.cd_power_off > 0)
    assert np.all(np.isfinite(tables.cna)) and np.all(np.isfinite(tables.xcp))
    # the damping split: CNα (Xcp − x)² + spread = Σ CNα_i (x_i − x)² about any point x (the
    # spread alone may be negative: a boattail's CNα is)
    cna_i = np.array([c.cna for c in tables.components])
    x_i = np.array([c.xcp for c in tables.components])
    about = 0.3 * tables.reference_length
    whole = (cna_i * (x_i - about) ** 2).sum(axis=0)
    assert tables.cna * (tables.xcp - about) ** 2 + tables.cna_spread == pytest.approx(whole, rel=1e-9, abs=1e-12)
    assert tables.cna[0] > 0  # a nose and fins always lift
    assert tables.crossflow_cn > 0
