"""The kernel's compiled look-ups agree with the plain-numpy ones of the table owners.

``zero_and_alpha`` (drag) against ``DragTable.at`` (rocketsim.aero.datcom: bilinear in α
and log10 Re, held at the edges), ``atmosphere_at`` against ``AtmosphereTable.sample``.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.aero.datcom import drag_table
from rocketsim.atmosphere.isa import isa_table
from rocketsim.atmosphere.table import with_constant_wind
from rocketsim.flight.tables import atmosphere_at, zero_and_alpha
from rocketsim.values.parts import FinSet, Nose, Tube

PARTS = (Nose("ogive", 0.3, 0.08, 0.2, 0.0), Tube(1.2, 0.076, 0.08, 0.9, 0.3),
         FinSet(3, 0.15, 0.07, 0.06, 0.07, 0.004, 0.1, 1.35))
TABLE = drag_table(PARTS)
AXIS_A = np.ascontiguousarray(TABLE.alpha_rad)
AXIS_RE = np.ascontiguousarray(np.log10(TABLE.reynolds))
GRID = np.ascontiguousarray(TABLE.cd)
ATMOS = with_constant_wind(isa_table(top_m=20000.0), 7.0, 250.0)
MATRIX = np.ascontiguousarray(ATMOS.as_matrix())


@settings(max_examples=200, deadline=None)
@given(st.floats(-0.1, 2.0), st.floats(0.0, 10.0))
def test_drag_lookup_matches_the_table(alpha: float, log_re: float) -> None:
    cd0, cd = zero_and_alpha(AXIS_A, AXIS_RE, GRID, alpha, log_re)
    assert np.isclose(cd0, float(TABLE.at(0.0, 10.0**log_re)), rtol=1e-12)
    assert np.isclose(cd, float(TABLE.at(alpha, 10.0**log_re)), rtol=1e-12)


@settings(max_examples=200, deadline=None)
@given(st.floats(-500.0, 25000.0))
def test_atmosphere_lookup_matches_the_table(altitude: float) -> None:
    np.testing.assert_allclose(atmosphere_at(MATRIX, altitude), ATMOS.sample(altitude), rtol=1e-12, atol=1e-12)
