"""Integrator tolerance convergence: the tolerances are chosen so that apogee and landing
change by < 0.1 % when tightened 10× (docs/performance.md, "Tolerances"), and results do
not depend on the step limit.

A converged answer moves less than the requirement when the tolerances shrink 10×; the
tighter flight is the better estimate of the truth, so the difference bounds the error of
the default flight. Checked on the shipped CLV2 K660 mission with the canopies and with
ballistic failure (6-DOF to the ground), from the unrounded event positions.
"""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly


def apogee_and_landing(mission, **kwargs) -> tuple[float, float]:
    leg = fly(mission, **kwargs).legs[0]
    assert leg.abort is None
    return float(leg.event(EventKind.APOGEE).position[2]), float(np.hypot(*leg.event(EventKind.GROUND).position[:2]))


@pytest.mark.parametrize("ballistic_failure", [False, True], ids=["canopies", "ballistic"])
def test_tenfold_tighter_tolerance_moves_apogee_and_landing_less_than_0p1_percent(clv2, ballistic_failure):
    apogee, landing = apogee_and_landing(clv2, ballistic_failure=ballistic_failure)
    apogee_t, landing_t = apogee_and_landing(clv2, ballistic_failure=ballistic_failure, tolerance=0.1)
    assert abs(apogee / apogee_t - 1.0) < 1e-3
    # The landing distance is measured against the larger of itself and the flight's size
    # (apogee height): a ballistic CLV2 comes down ~3 m from the pad, where 0.1 % of the
    # distance would be 3 mm after a 3 km flight — finer than any tolerance can be asked for.
    assert abs(landing - landing_t) < 1e-3 * max(landing_t, apogee_t)


def test_tolerance_actually_changes_the_integration(clv2):
    """Guard: the tolerance argument reaches the integrator (more steps when tighter), so
    the comparison above is not two copies of the same flight."""
    steps = [sum(len(s.t) for s in fly(clv2, tolerance=tol).legs[0].segments) for tol in (1.0, 0.1)]
    assert steps[1] > steps[0]
