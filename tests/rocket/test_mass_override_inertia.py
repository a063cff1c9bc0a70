"""Mass overrides and degenerate mass distributions (found in review).

* ``overrides = { mass = M }`` alone keeps the parts' mass distribution, so the inertias
  scale by M / Σm (a uniform rod of mass m has I = mL²/12: I ∝ m at fixed shape).
* A design whose only mass is a point on the axis has zero inertia in the part model; the
  kernel divides by inertia, so the airframe gets the thin-tube estimate instead.
"""

from __future__ import annotations

import pytest

from rocketsim.values.mission import MassOverrides
from rocketsim.body.mass import airframe_mass_properties
from rocketsim.values.parts import Nose, PointMass, Tube


PARTS = (
    Nose("ogive", 0.3, 0.1, 0.4, 0.0),
    Tube(1.2, 0.096, 0.1, 1.1, 0.3),
    PointMass(2.0, 0.8),
)


def test_mass_override_scales_inertia() -> None:
    plain = airframe_mass_properties(PARTS, None)
    heavy = airframe_mass_properties(PARTS, MassOverrides(mass=4.0 * plain.mass))
    assert heavy.mass == pytest.approx(4.0 * plain.mass)
    assert heavy.cg == pytest.approx(plain.cg)
    assert heavy.ixx == pytest.approx(4.0 * plain.ixx, rel=1e-12)
    assert heavy.izz == pytest.approx(4.0 * plain.izz, rel=1e-12)


def test_given_inertia_wins_over_scaling() -> None:
    given = airframe_mass_properties(PARTS, MassOverrides(mass=10.0, ixx=3.0))
    assert given.ixx == 3.0


def test_point_mass_only_design_has_nonzero_inertia() -> None:
    parts = (Nose("ogive", 0.3, 0.1, 0.0, 0.0), Tube(1.2, 0.096, 0.1, 0.0, 0.3), PointMass(2.0, 0.8))
    props = airframe_mass_properties(parts, None)
    # The thin-walled tube of the body's length (nose 0.3 + tube 1.2 = 1.5 m) and largest
    # radius R = 0.05 m with the 2 kg: roll m R² = 0.005, pitch m(R²/2 + L²/12) =
    # 2(0.00125 + 0.1875) = 0.3775 kg·m² (thin cylindrical shell, any mechanics text).
    assert props.ixx == pytest.approx(0.3775, rel=1e-9)
    assert props.izz == pytest.approx(0.005, rel=1e-9)
