"""Meteorological units → SI, in one table, and FROM-direction winds.

Used by the F214 and University of Wyoming sounding readers. :func:`wind_from` is
:func:`rocketsim.atmosphere.table.wind_from`, re-exported here for them. Exact factors:
1 ft = 0.3048 m (international foot, 1959); 1 kt = 1852/3600 m/s (international nautical
mile, 1929) — *not* the 0.447 m/s of one mile per hour, the toolbox's f214read fault;
°C → K adds 273.15; 1 hPa = 100 Pa.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rocketsim.atmosphere.table import wind_from

__all__ = ["TO_SI", "to_si", "wind_from"]

#: Unit name → (factor, offset): SI value = factor · value + offset.
TO_SI: dict[str, tuple[float, float]] = {
    "ft": (0.3048, 0.0),  # → m
    "kt": (1852.0 / 3600.0, 0.0),  # → m/s
    "m/s": (1.0, 0.0),
    "m": (1.0, 0.0),
    "degC": (1.0, 273.15),  # → K
    "K": (1.0, 0.0),
    "hPa": (100.0, 0.0),  # → Pa
    "deg": (1.0, 0.0),
}


def to_si(value: ArrayLike, unit: str) -> np.ndarray:
    """Convert ``value`` in ``unit`` (a key of :data:`TO_SI`) to SI."""
    factor, offset = TO_SI[unit]
    return factor * np.asarray(value, dtype=float) + offset

