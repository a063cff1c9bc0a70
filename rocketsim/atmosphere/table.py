"""The atmosphere table (manual INTAB4; docs/atmosphere.md).

Rows are altitudes above mean sea level, strictly increasing. Wind is the *air's
velocity* in m/s toward east, north and up (never CRS's inverted sign). Outside the
table, consumers hold the first/last row; builders therefore make tables that span every
altitude a flight can reach (ISA is appended above a weather source's top, see
``rocketsim.mission.atmosphere``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

#: CSV header of the atmosphere table, in column order.
COLUMNS: tuple[str, ...] = (
    "altitude_m",
    "wind_east_mps",
    "wind_north_mps",
    "wind_up_mps",
    "density_kgm3",
    "temperature_K",
)


@dataclass(frozen=True, eq=False)
class AtmosphereTable:
    """Wind, density and temperature against altitude ASL (arrays of equal length)."""

    altitude_m: np.ndarray
    wind_east_mps: np.ndarray
    wind_north_mps: np.ndarray
    wind_up_mps: np.ndarray
    density_kgm3: np.ndarray
    temperature_K: np.ndarray
    source: str = ""
    #: (lowest, highest) altitude ASL in m of the source's own data; outside it the table
    #: is an extrapolation (ISA continuation, held wind). None: a model valid everywhere.
    data_range_m: tuple[float, float] | None = None

    def as_matrix(self) -> np.ndarray:
        """The table as an (n, 6) float array in :data:`COLUMNS` order (what the kernel reads)."""
        return np.column_stack(
            [
                self.altitude_m,
                self.wind_east_mps,
                self.wind_north_mps,
                self.wind_up_mps,
                self.density_kgm3,
                self.temperature_K,
            ]
        ).astype(float)

    @classmethod
    def from_matrix(cls, matrix: np.ndarray, source: str = "") -> "AtmosphereTable":
        """Build a table from an (n, 6) array in :data:`COLUMNS` order."""
        m = np.asarray(matrix, dtype=float)
        return cls(*(m[:, i].copy() for i in range(6)), source=source)

    def sample(self, altitude_m: float) -> tuple[float, float, float, float, float]:
        """Linear interpolation at one altitude ASL, rows held outside the table.

        Returns ``(wind_east, wind_north, wind_up, density, temperature)``.
        """
        z = self.altitude_m
        return tuple(
            float(np.interp(altitude_m, z, col))
            for col in (self.wind_east_mps, self.wind_north_mps, self.wind_up_mps, self.density_kgm3, self.temperature_K)
        )  # type: ignore[return-value]


def wind_from(speed_mps: ArrayLike, from_deg: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The air's velocity (east, north) in m/s for a wind of ``speed_mps`` blowing FROM
    bearing ``from_deg`` (degrees clockwise from true north): the air moves toward
    from + 180°, so east = −V sin θ, north = −V cos θ (270°/25 kt →
    east +12.861 m/s; 045°/10 kt → east = north = −3.638 m/s)."""
    v = np.asarray(speed_mps, dtype=float)
    rad = np.radians(np.asarray(from_deg, dtype=float))
    return -v * np.sin(rad), -v * np.cos(rad)


def with_constant_wind(table: AtmosphereTable, speed_mps: float, from_deg: float) -> AtmosphereTable:
    """Add a constant horizontal wind of ``speed_mps`` blowing FROM bearing ``from_deg``
    (components from :func:`wind_from`)."""
    east, north = wind_from(speed_mps, from_deg)
    return AtmosphereTable(
        table.altitude_m,
        table.wind_east_mps + east,
        table.wind_north_mps + north,
        table.wind_up_mps,
        table.density_kgm3,
        table.temperature_K,
        source=table.source,
        data_range_m=table.data_range_m,
    )
