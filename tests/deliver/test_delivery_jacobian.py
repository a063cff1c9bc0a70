"""The first finite-difference Jacobian divides by the tilt really flown.

On the edge of the allowed disk a ±2° step across the bearing leaves the disk and is
clipped back onto it; dividing the landing change by the unclipped step then mixes the
two axes. With an exactly linear landing map L = A·u (a stand-in for the real flights,
whose landing is a smooth function of the tilt u), the estimate must equal A.
"""

from __future__ import annotations

import numpy as np

from rocketsim.deliver.linear import clip_to_disk
from rocketsim.deliver.solver import _initial_jacobian, _Sample

A = np.array([[80.0, 15.0], [-10.0, 95.0]])  # m of landing per degree of tilt


class _LinearSearch:
    """The parts of the solver's search that ``_initial_jacobian`` uses."""

    def __init__(self, max_dec: float) -> None:
        self.max_dec = max_dec
        self.history: list = []

    def fly(self, tilt: np.ndarray) -> _Sample:
        tilt = clip_to_disk(np.asarray(tilt, dtype=float), self.max_dec)
        self.history.append(tilt)
        landing = A @ tilt
        return _Sample(tilt, landing, float(np.linalg.norm(landing - 1e6)), None)


def test_jacobian_on_the_disk_edge_is_exact_for_a_linear_map() -> None:
    search = _LinearSearch(max_dec=20.0)
    start = search.fly(np.array([20.0, 0.0]))  # on the edge: the step along y gets clipped
    jac = _initial_jacobian(search, start, tol=1.0, max_iter=10)
    assert np.linalg.norm(search.history[2]) <= 20.0 + 1e-12  # the probe stayed inside
    np.testing.assert_allclose(jac, A, rtol=1e-9)


def test_jacobian_inside_the_disk_is_exact_too() -> None:
    search = _LinearSearch(max_dec=20.0)
    start = search.fly(np.array([3.0, -4.0]))
    np.testing.assert_allclose(_initial_jacobian(search, start, tol=1.0, max_iter=10), A, rtol=1e-9)
