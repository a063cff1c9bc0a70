"""Hydrostatic pressure through a temperature profile (the hypsometric equation).

Used by the F214 reader (pressure up from a surface pressure) and by the ISA continuation
of ``rocketsim.mission.atmosphere``. Integration runs in geopotential altitude H (m', see
``rocketsim.atmosphere.isa``) so that gravity is the constant g0 (USSA-1976 eq. 31):
dp/p = −g0 dH / (R T). Between two rows the temperature is taken linear in H, which
integrates exactly: ∫dH/T = ΔH·ln(T2/T1)/(T2 − T1) (→ ΔH/T when T2 = T1). With an ISA
temperature profile this reproduces USSA-1976 pressures exactly.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rocketsim.atmosphere.isa import G0, R_AIR, geopotential_altitude


def _inverse_mean_temperature(t1: np.ndarray, t2: np.ndarray) -> np.ndarray:
    """Mean of 1/T over a segment where T varies linearly between t1 and t2 (K)."""
    dt = t2 - t1
    same = np.abs(dt) < 1e-9 * t1
    with np.errstate(divide="ignore", invalid="ignore"):
        log_mean = np.log(t2 / t1) / np.where(same, 1.0, dt)
    return np.where(same, 2.0 / (t1 + t2), log_mean)


def hydrostatic_pressure(
    altitude_m: ArrayLike, temperature_K: ArrayLike, reference_index: int, reference_pressure_Pa: float
) -> np.ndarray:
    """Pressure (Pa) at each geometric altitude ASL of a sorted profile.

    ``altitude_m`` must be strictly increasing, ``temperature_K`` positive and of the same
    length. The row ``reference_index`` has pressure ``reference_pressure_Pa``; the others
    follow from integrating upward and downward from it.
    """
    z = np.asarray(altitude_m, dtype=float)
    t = np.asarray(temperature_K, dtype=float)
    h = geopotential_altitude(z)
    # ln p step between successive rows: −g0 ΔH <1/T> / R
    dlnp = -G0 * np.diff(h) * _inverse_mean_temperature(t[:-1], t[1:]) / R_AIR
    lnp = np.concatenate([[0.0], np.cumsum(dlnp)])
    return reference_pressure_Pa * np.exp(lnp - lnp[reference_index])
