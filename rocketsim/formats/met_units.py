"""Meteorological units → SI, in one table (STYLE §4), and FROM-direction winds.

Used by the F214 and University of Wyoming sounding readers. Exact factors:
1 ft = 0.3048 m (international foot, 1959); 1 kt = 1852/3600 m/s (international nautical
mile, 1929) — *not* the 0.447 m/s of one mile per hour, the toolbox's f214read fault
(``../reference/crs/history/README.md``); °C → K adds 273.15; 1 hPa = 100 Pa.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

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


def wind_from(speed_mps: ArrayLike, from_deg: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The air's velocity (east, north) in m/s for a wind of ``speed_mps`` blowing FROM
    bearing ``from_deg`` (degrees clockwise from true north): the air moves toward
    from + 180°, so east = −V sin θ, north = −V cos θ (FORMATS.md §4.4: 270°/25 kt →
    east +12.861 m/s; 045°/10 kt → east = north = −3.638 m/s)."""
    v = np.asarray(speed_mps, dtype=float)
    rad = np.radians(np.asarray(from_deg, dtype=float))
    return -v * np.sin(rad), -v * np.cos(rad)
