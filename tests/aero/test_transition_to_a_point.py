"""A boattail that closes to a point (downstream diameter 0) is valid input and must not
divide by zero. Barrowman's transition CP, X = (L/3)[1 + (1 − r)/(1 − r²)] with
r = d_u/d_d, tends to L/3 as d_d → 0 (r → ∞); its CNa is 2[(0)² − (d_u/d)²] = −2(d_u/d)².
"""

from __future__ import annotations

import pytest

from rocketsim.aero.barrowman import transition_cna_xcp


def test_transition_closing_to_a_point() -> None:
    cna, xcp = transition_cna_xcp(0.075, 0.0, 0.2, 0.075)
    assert cna == pytest.approx(-2.0)
    assert xcp == pytest.approx(0.2 / 3.0)


def test_limit_is_continuous() -> None:
    _, near = transition_cna_xcp(0.075, 1e-9, 0.2, 0.075)
    assert near == pytest.approx(0.2 / 3.0, rel=1e-6)
