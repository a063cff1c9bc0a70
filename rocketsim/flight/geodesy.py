"""Latitude/longitude of a target → metres east and north of the pad, and back.

The local tangent plane at the pad (ENU): both points are converted to Earth-centred,
Earth-fixed coordinates on the WGS-84 ellipsoid, and their difference is rotated into the
pad's east, north, up axes; the up part (the Earth's curvature, about d²/2R: 0.8 m at
3 km) is dropped, as the target is a point on the ground. Both points are taken at the
pad's altitude.
:func:`local_to_latlon` inverts the same map (the Monte Carlo's ``landing.kml`` uses it),
so a point taken to latitude/longitude and back lands where it started.
"""

from __future__ import annotations

import math

import numpy as np

#: WGS-84 semi-major axis, m, and flattening (NIMA TR8350.2, table 3.1).
WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
_E2 = WGS84_F * (2.0 - WGS84_F)


def geodetic_to_ecef(latitude_deg: float, longitude_deg: float, altitude_m: float = 0.0) -> np.ndarray:
    """ECEF position (m) of a geodetic latitude, longitude (degrees) and ellipsoidal height (m)."""
    lat, lon = math.radians(latitude_deg), math.radians(longitude_deg)
    n = WGS84_A / math.sqrt(1.0 - _E2 * math.sin(lat) ** 2)  # prime-vertical radius of curvature
    return np.array([
        (n + altitude_m) * math.cos(lat) * math.cos(lon),
        (n + altitude_m) * math.cos(lat) * math.sin(lon),
        (n * (1.0 - _E2) + altitude_m) * math.sin(lat),
    ])


def latlon_to_local(latitude_deg: float, longitude_deg: float, site_latitude_deg: float,
                    site_longitude_deg: float, site_altitude_m: float = 0.0) -> tuple[float, float]:
    """(east, north) in m of a point (degrees) in the tangent plane at the site (degrees)."""
    if not (-90.0 <= latitude_deg <= 90.0) or not (-90.0 <= site_latitude_deg <= 90.0):
        raise ValueError("latitude must lie in [-90, 90] degrees")
    d = geodetic_to_ecef(latitude_deg, longitude_deg, site_altitude_m) - geodetic_to_ecef(
        site_latitude_deg, site_longitude_deg, site_altitude_m)
    lat, lon = math.radians(site_latitude_deg), math.radians(site_longitude_deg)
    east = -math.sin(lon) * d[0] + math.cos(lon) * d[1]
    north = -math.sin(lat) * math.cos(lon) * d[0] - math.sin(lat) * math.sin(lon) * d[1] + math.cos(lat) * d[2]
    return float(east), float(north)


def _local_arrays(lat_deg: np.ndarray, lon_deg: np.ndarray, site_lat_deg: float, site_lon_deg: float,
                  h: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`latlon_to_local` over arrays of points (same formulas, numpy)."""
    lat, lon = np.radians(lat_deg), np.radians(lon_deg)
    n = WGS84_A / np.sqrt(1.0 - _E2 * np.sin(lat) ** 2)
    d = np.stack([(n + h) * np.cos(lat) * np.cos(lon), (n + h) * np.cos(lat) * np.sin(lon),
                  (n * (1.0 - _E2) + h) * np.sin(lat)]) - geodetic_to_ecef(site_lat_deg, site_lon_deg, h)[:, None]
    lat0, lon0 = math.radians(site_lat_deg), math.radians(site_lon_deg)
    east = -math.sin(lon0) * d[0] + math.cos(lon0) * d[1]
    north = -math.sin(lat0) * math.cos(lon0) * d[0] - math.sin(lat0) * math.sin(lon0) * d[1] + math.cos(lat0) * d[2]
    return east, north


def local_to_latlon(east_m, north_m, site_latitude_deg: float, site_longitude_deg: float,
                    site_altitude_m: float = 0.0, tolerance_m: float = 1e-7) -> tuple[np.ndarray, np.ndarray]:
    """The inverse of :func:`latlon_to_local`: latitude and longitude (degrees, arrays) of
    points ``east_m``, ``north_m`` (m, arrays or scalars) in the tangent plane at the site.

    Newton's method on the forward map, with the site's meridian and prime-vertical radii
    of curvature (M + h, (N + h)·cos φ₀) as the Jacobian: the error shrinks by about d/R
    per step (10⁻³ at 6 km), so a few steps reach ``tolerance_m``. Longitudes in [−180, 180).
    """
    if not (-90.0 < site_latitude_deg < 90.0):
        raise ValueError("the site latitude must lie strictly between -90 and 90 degrees (east is undefined at a pole)")
    east = np.asarray(east_m, dtype=float)
    north = np.asarray(north_m, dtype=float)
    h = site_altitude_m
    s = math.sin(math.radians(site_latitude_deg))
    m_h = WGS84_A * (1.0 - _E2) / (1.0 - _E2 * s * s) ** 1.5 + h  # meridian radius of curvature + h
    n_h = (WGS84_A / math.sqrt(1.0 - _E2 * s * s) + h) * math.cos(math.radians(site_latitude_deg))
    lat = site_latitude_deg + np.degrees(north / m_h)
    lon = site_longitude_deg + np.degrees(east / n_h)
    for _ in range(50):
        e, n = _local_arrays(lat, lon, site_latitude_deg, site_longitude_deg, h)
        de, dn = east - e, north - n
        lat = lat + np.degrees(dn / m_h)
        lon = lon + np.degrees(de / n_h)
        if de.size == 0 or max(float(np.max(np.abs(de))), float(np.max(np.abs(dn)))) < tolerance_m:
            break
    return lat, (lon + 180.0) % 360.0 - 180.0
