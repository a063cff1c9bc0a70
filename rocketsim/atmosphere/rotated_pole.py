"""Rotated-pole grids of the Met Office Unified Model (manual §11; the relations of the UM's
EQTOLL/LLTOEQ and W_COEFF routines, pole in header words BPLAT/BPLON of UM Documentation
Paper F3).

The UM runs its limited-area models on a latitude/longitude grid whose north pole has
been moved to the *true* position (``pole_lat``, ``pole_lon``), so that the model domain
sits near the rotated equator. All angles here are degrees; latitudes are geodetic
(spherical Earth), longitudes east-positive.

Naming follows the toolbox manual §11, where ``lltoeq(phi, lambda, polelat, polelong)``
takes *rotated* coordinates and returns *true* ones. (The UM's own Fortran routines use the
opposite names: its LLTOEQ goes from true to "equatorial" = rotated.) To avoid any doubt,
the explicit names :func:`rotated_to_true` and :func:`true_to_rotated` are the same
functions.

Winds: UM u/v on a rotated grid are *grid-relative* (toward rotated east/north).
:func:`rotate_winds_to_true` turns them into true east/north components at a point.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "lltoeq",
    "eqtoll",
    "rotated_to_true",
    "true_to_rotated",
    "wind_rotation_coefficients",
    "rotate_winds_to_true",
    "is_unrotated",
]


def _wrap180(angle_deg: np.ndarray) -> np.ndarray:
    """Wrap angles (degrees) into [-180, 180)."""
    return (np.asarray(angle_deg, dtype=float) + 180.0) % 360.0 - 180.0


def _pole_terms(pole_lat: float, pole_lon: float) -> tuple[float, float, float]:
    """(λ0, sin φp, cos φp) for a rotated pole at true (φp, λp); λ0 = λp + 180°."""
    phi_p = np.radians(float(pole_lat))
    return float(pole_lon) + 180.0, float(np.sin(phi_p)), float(np.cos(phi_p))


def is_unrotated(pole_lat: float, pole_lon: float) -> bool:
    """True when the pole is the true north pole (BPLAT = 90 with BPLON 0 or 180, as iris does)."""
    return abs(float(pole_lat) - 90.0) < 1e-9 and (
        abs(_wrap180(np.array(float(pole_lon)))) < 1e-9 or abs(abs(_wrap180(np.array(float(pole_lon)))) - 180.0) < 1e-9
    )


def lltoeq(
    lat_rot: ArrayLike, lon_rot: ArrayLike, pole_lat: float, pole_lon: float
) -> tuple[np.ndarray, np.ndarray]:
    """Rotated (φr, λr) → true (φ, λ) in degrees, for the grid pole at true (pole_lat, pole_lon).

    Manual §11 semantics (the UM calls this direction EQTOLL):
    sin φ = cp·cos φr·cos λr + sp·sin φr and cos φ·cos Δ = sp·cos φr·cos λr − cp·sin φr,
    with cos φ·sin Δ = cos φr·sin λr, λ = Δ + λ0. Evaluated as a rotation of unit vectors
    with arctan2 (no arccos/arcsin), so it stays accurate next to both poles. Returned
    longitudes are in [-180, 180). Works element-wise on arrays (broadcast).
    """
    lam0, sp, cp = _pole_terms(pole_lat, pole_lon)
    phr = np.radians(np.asarray(lat_rot, dtype=float))
    lamr = np.radians(np.asarray(lon_rot, dtype=float))
    xr, yr, zr = np.cos(phr) * np.cos(lamr), np.cos(phr) * np.sin(lamr), np.sin(phr)
    x, z = sp * xr - cp * zr, cp * xr + sp * zr
    lat = np.degrees(np.arctan2(z, np.hypot(x, yr)))
    lon = _wrap180(np.degrees(np.arctan2(yr, x)) + lam0)
    return lat, lon


def eqtoll(
    lat_true: ArrayLike, lon_true: ArrayLike, pole_lat: float, pole_lon: float
) -> tuple[np.ndarray, np.ndarray]:
    """True (φ, λ) → rotated (φr, λr) in degrees; the inverse of :func:`lltoeq`.

    With Δ = λ − λ0: sin φr = −cp·cos φ·cos Δ + sp·sin φ and
    cos φr·cos λr = cp·sin φ + sp·cos φ·cos Δ, with cos φr·sin λr = cos φ·sin Δ (λr takes
    the sign of Δ). Rotated longitudes are returned in [-180, 180); shift them by multiples
    of 360° into a grid's own range before searching it.
    """
    lam0, sp, cp = _pole_terms(pole_lat, pole_lon)
    phi = np.radians(np.asarray(lat_true, dtype=float))
    delta = np.radians(np.asarray(lon_true, dtype=float) - lam0)
    x, y, z = np.cos(phi) * np.cos(delta), np.cos(phi) * np.sin(delta), np.sin(phi)
    xr, zr = sp * x + cp * z, -cp * x + sp * z
    lat_r = np.degrees(np.arctan2(zr, np.hypot(xr, y)))
    lon_r = _wrap180(np.degrees(np.arctan2(y, xr)))
    return lat_r, lon_r


#: Explicit aliases (no naming ambiguity between the manual and the UM).
rotated_to_true = lltoeq
true_to_rotated = eqtoll


def wind_rotation_coefficients(
    lat_rot: ArrayLike, lon_rot: ArrayLike, pole_lat: float, pole_lon: float
) -> tuple[np.ndarray, np.ndarray]:
    """Coefficients (c1, c2) turning grid-relative winds into true ones at rotated (φr, λr).

    With Δ = λ − λ0 (true longitude offset), λr and true latitude φ,
    c1 = cos Δ·cos λr + sin Δ·sin λr·sp and c2 = −cp·sin λr / cos φ (c1² + c2² = 1).
    For an unrotated pole this returns (1, 0).
    """
    lat_t, lon_t = lltoeq(lat_rot, lon_rot, pole_lat, pole_lon)
    lam0, sp, cp = _pole_terms(pole_lat, pole_lon)
    delta = np.radians(_wrap180(lon_t - lam0))
    lamr = np.radians(np.asarray(lon_rot, dtype=float))
    cos_phi = np.cos(np.radians(lat_t))
    c1 = np.cos(delta) * np.cos(lamr) + np.sin(delta) * np.sin(lamr) * sp
    with np.errstate(divide="ignore", invalid="ignore"):
        c2 = np.where(cos_phi > 1e-12, -cp * np.sin(lamr) / np.where(cos_phi > 1e-12, cos_phi, 1.0), 0.0)
    # Renormalise against rounding so that the rotation preserves wind speed exactly.
    norm = np.hypot(c1, c2)
    norm = np.where(norm > 0.0, norm, 1.0)
    return c1 / norm, c2 / norm


def rotate_winds_to_true(
    u_grid: ArrayLike,
    v_grid: ArrayLike,
    lat_rot: ArrayLike,
    lon_rot: ArrayLike,
    pole_lat: float,
    pole_lon: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Grid-relative (u, v) in m/s at rotated (φr, λr) → true (east, north) in m/s.

    u_east = c1·u − c2·v and v_north = c1·v + c2·u (as the UM's W_COEFF /
    W_EQTOLL pair). Arrays broadcast, so a whole column of levels can be rotated at once.
    """
    if is_unrotated(pole_lat, pole_lon):
        return np.asarray(u_grid, dtype=float), np.asarray(v_grid, dtype=float)
    c1, c2 = wind_rotation_coefficients(lat_rot, lon_rot, pole_lat, pole_lon)
    u = np.asarray(u_grid, dtype=float)
    v = np.asarray(v_grid, dtype=float)
    return c1 * u - c2 * v, c1 * v + c2 * u
