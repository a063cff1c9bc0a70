"""Latitude/longitude of a target → metres east and north of the pad.

The local tangent plane at the pad (ENU): both points are converted to Earth-centred,
Earth-fixed coordinates on the WGS-84 ellipsoid, and their difference is rotated into the
pad's east, north, up axes; the up part (the Earth's curvature, about d²/2R: 0.8 m at
3 km) is dropped, as the target is a point on the ground. Both points are taken at the
pad's altitude.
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
