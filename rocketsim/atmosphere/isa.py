"""US Standard Atmosphere 1976 up to 86 km geometric altitude (source ``"isa"``;
docs/atmosphere.md).

The standard is defined in *geopotential* altitude H. The functions here take
*geometric* altitude z (metres above mean sea level, what every rocketsim table uses)
unless the name says otherwise, and convert with H = r0·z/(r0 + z) (USSA-1976 eq. 18,
r0 = 6 356 766 m). Published USSA-1976 tables list both; the layer bases of Table 4 are
geopotential.

Constants are those of the standard: R* = 8.31432 J/(mol·K), M0 = 0.0289644 kg/mol,
g0 = 9.80665 m/s², hence R = R*/M0 = 287.0531 J/(kg·K) (287.05287 is also quoted,
a relative difference below 1e-6); γ = 1.4; Sutherland constants β = 1.458e-6
kg/(m·s·K^½) and S = 110.4 K (USSA-1976 eq. 51).

Above 80 km the standard's kinetic temperature differs from the molecular-scale
temperature by up to 0.04 % (M/M0 < 1); this module returns the molecular-scale
temperature throughout, which is what the pressure and density formulas use.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rocketsim.atmosphere.table import AtmosphereTable

#: Universal gas constant of USSA-1976, J/(mol·K).
R_STAR = 8.31432
#: Sea-level mean molar mass of air, kg/mol.
M0 = 0.0289644
#: Specific gas constant of dry air, J/(kg·K) (= 287.0531).
R_AIR = R_STAR / M0
#: Standard gravity, m/s².
G0 = 9.80665
#: Effective Earth radius for the geopotential conversion, m (USSA-1976 eq. 18).
R0_EARTH = 6_356_766.0
#: Ratio of specific heats of air.
GAMMA = 1.4
#: Top of the model, geometric altitude in m (84 852 m geopotential).
TOP_GEOMETRIC_M = 86_000.0

# USSA-1976 Table 4: base geopotential altitude (m) and molecular-scale temperature lapse
# rate (K/m) of the seven layers below 84.852 km geopotential.
_BASE_H = np.array([0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0])
_LAPSE = np.array([-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002])
_T0 = 288.15  # K at H = 0
_P0 = 101_325.0  # Pa at H = 0


def _layer_bases() -> tuple[np.ndarray, np.ndarray]:
    """Base temperature (K) and pressure (Pa) of each layer, derived from T0, P0 and the
    lapse rates exactly as the standard does (so the published p_b values are reproduced:
    22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420 Pa)."""
    t_b = np.empty(len(_BASE_H))
    p_b = np.empty(len(_BASE_H))
    t_b[0], p_b[0] = _T0, _P0
    for i in range(1, len(_BASE_H)):
        dh = _BASE_H[i] - _BASE_H[i - 1]
        t_b[i] = t_b[i - 1] + _LAPSE[i - 1] * dh
        p_b[i] = _layer_pressure(p_b[i - 1], t_b[i - 1], _LAPSE[i - 1], dh)
    return t_b, p_b


def _layer_pressure(p_b: ArrayLike, t_b: ArrayLike, lapse: ArrayLike, dh: ArrayLike) -> np.ndarray:
    """Pressure dh metres (geopotential) above a layer base (USSA-1976 eqs. 33a/33b)."""
    p_b, t_b, lapse, dh = (np.asarray(a, dtype=float) for a in (p_b, t_b, lapse, dh))
    with np.errstate(divide="ignore", invalid="ignore"):
        gradient = p_b * (t_b / (t_b + lapse * dh)) ** (G0 / (R_AIR * np.where(lapse == 0, 1.0, lapse)))
    isothermal = p_b * np.exp(-G0 * dh / (R_AIR * t_b))
    return np.where(lapse == 0.0, isothermal, gradient)


_T_BASE, _P_BASE = _layer_bases()


def geopotential_altitude(geometric_m: ArrayLike) -> np.ndarray:
    """Geopotential altitude H (m') from geometric altitude z (m): H = r0·z/(r0 + z)."""
    z = np.asarray(geometric_m, dtype=float)
    return R0_EARTH * z / (R0_EARTH + z)


def geometric_altitude(geopotential_m: ArrayLike) -> np.ndarray:
    """Geometric altitude z (m) from geopotential altitude H (m'): z = r0·H/(r0 − H)."""
    h = np.asarray(geopotential_m, dtype=float)
    return R0_EARTH * h / (R0_EARTH - h)


def isa_geopotential(geopotential_m: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """USSA-1976 temperature (K), pressure (Pa) and density (kg/m³) at geopotential H (m').

    Vectorised. Below H = 0 the first layer is continued; above 84 852 m' the last layer is
    continued (beyond the standard's validity; callers stop at 86 km geometric).
    """
    h = np.asarray(geopotential_m, dtype=float)
    i = np.clip(np.searchsorted(_BASE_H, h, side="right") - 1, 0, len(_BASE_H) - 1)
    dh = h - _BASE_H[i]
    temperature = _T_BASE[i] + _LAPSE[i] * dh
    pressure = _layer_pressure(_P_BASE[i], _T_BASE[i], _LAPSE[i], dh)
    density = pressure / (R_AIR * temperature)
    return temperature, pressure, density


def isa(altitude_m: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """USSA-1976 ``(temperature_K, pressure_Pa, density_kgm3)`` at geometric altitude ASL (m).

    Vectorised over ``altitude_m``; scalars give 0-d arrays (use ``float()``).
    """
    return isa_geopotential(geopotential_altitude(altitude_m))


def speed_of_sound(temperature_K: ArrayLike) -> np.ndarray:
    """Speed of sound in m/s, a = sqrt(γ R T) (USSA-1976 eq. 50)."""
    return np.sqrt(GAMMA * R_AIR * np.asarray(temperature_K, dtype=float))


def dynamic_viscosity(temperature_K: ArrayLike) -> np.ndarray:
    """Dynamic viscosity of air in Pa·s by Sutherland's law, μ = β T^1.5 / (T + S)
    (USSA-1976 eq. 51; 1.7894e-5 Pa·s at 288.15 K)."""
    t = np.asarray(temperature_K, dtype=float)
    return 1.458e-6 * t**1.5 / (t + 110.4)


def isa_table(bottom_m: float = 0.0, top_m: float = TOP_GEOMETRIC_M, step_m: float = 100.0) -> AtmosphereTable:
    """Still-air ISA table from ``bottom_m`` to ``top_m`` (geometric, ASL) every ``step_m``.

    The last row is exactly ``top_m``. With 100 m steps, linear interpolation of density
    between rows errs by < 3e-5 relative (scale height ≥ 6 km).
    """
    if not top_m > bottom_m or not step_m > 0:
        raise ValueError(f"need top_m > bottom_m and step_m > 0, got {bottom_m}, {top_m}, {step_m}")
    n = int(np.ceil((top_m - bottom_m) / step_m))
    z = bottom_m + step_m * np.arange(n)
    z = np.append(z[z < top_m - 1e-6 * step_m], top_m)  # no near-duplicate last row
    temperature, _, density = isa(z)
    zeros = np.zeros_like(z)
    return AtmosphereTable(z, zeros, zeros.copy(), zeros.copy(), density, temperature, source="isa")
