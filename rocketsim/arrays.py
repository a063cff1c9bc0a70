"""Small array helpers shared by the flight's set-up and its outputs."""

from __future__ import annotations

import numpy as np


def sorted_unique(values: np.ndarray) -> np.ndarray:
    """The distinct values of ``values`` (finite numbers, any shape), sorted ascending, as
    a 1-D array: what ``np.unique`` returns for them. ``np.unique`` is not used on the
    ``fly`` path because numpy 2 imports all of ``numpy.ma`` (about 10 ms) on its first
    call, which a ``fly`` process would pay before its flight."""
    ordered = np.sort(np.asarray(values).ravel())
    if ordered.size == 0:
        return ordered
    keep = np.empty(ordered.size, dtype=bool)
    keep[0] = True
    np.not_equal(ordered[1:], ordered[:-1], out=keep[1:])
    return ordered[keep]
