"""The one frame convention of rocketsim, defined here and nowhere else.

* World frame: origin at the launch pad, x east, y north, z up, metres. Altitudes in the
  world frame are above the pad; the atmosphere is looked up at ``z + site altitude``.
* Body frame: z_b along the rocket axis toward the nose; x_b and y_b complete a
  right-handed set (the rocket is axisymmetric, so their roll angle is arbitrary).
* Attitude: unit quaternion ``q = (q0, q1, q2, q3)``, scalar first, rotating body vectors
  into the world frame: ``v_world = R(q) v_body``.
* Bearings are degrees clockwise from true north; a horizontal unit vector of bearing b is
  ``(sin b, cos b, 0)``. Declination is the rail's angle from the vertical.

The functions here are plain numpy for the Python layer; the compiled kernel has its own
``numba`` copy of the rotation it needs (``rocketsim.flight.dynamics``), checked
against these by the tests.
"""

from __future__ import annotations

import math

import numpy as np


def quaternion_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix R (3×3) of the scalar-first unit quaternion ``q`` (manual §12).

    ``R @ v_body`` gives the world-frame vector. ``q`` is normalised first.
    """
    q = np.asarray(q, dtype=float)
    s, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)],
            [2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)],
            [2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def axis_angle_quaternion(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Quaternion of a right-handed rotation by ``angle_rad`` about unit ``axis``."""
    axis = np.asarray(axis, dtype=float)
    n = np.linalg.norm(axis)
    if n == 0.0 or angle_rad == 0.0:
        return np.array([1.0, 0.0, 0.0, 0.0])
    half = 0.5 * angle_rad
    return np.concatenate(([math.cos(half)], math.sin(half) * axis / n))


def bearing_to_vector(bearing_deg: float) -> np.ndarray:
    """Horizontal unit vector (east, north, 0) of a bearing clockwise from north (manual §7)."""
    b = math.radians(bearing_deg)
    return np.array([math.sin(b), math.cos(b), 0.0])


def vector_to_bearing(vector: np.ndarray) -> tuple[float, float]:
    """Bearing in degrees [0, 360) of a vector's horizontal part, and its horizontal length (manual §14)."""
    east, north = float(vector[0]), float(vector[1])
    return math.degrees(math.atan2(east, north)) % 360.0, math.hypot(east, north)


def launch_quaternion(declination_deg: float, bearing_deg: float) -> np.ndarray:
    """Attitude on the rail: the nose tilted ``declination_deg`` from the vertical toward
    ``bearing_deg``.

    Rotating the body z axis (0, 0, 1) toward the horizontal direction h = (sin b, cos b, 0)
    is a rotation about ẑ × h = (−cos b, sin b, 0).
    """
    b = math.radians(bearing_deg)
    axis = np.array([-math.cos(b), math.sin(b), 0.0])
    return axis_angle_quaternion(axis, math.radians(declination_deg))


def rail_direction(declination_deg: float, bearing_deg: float) -> np.ndarray:
    """Unit vector along the rail toward its top (world frame)."""
    d = math.radians(declination_deg)
    return math.sin(d) * bearing_to_vector(bearing_deg) + np.array([0.0, 0.0, math.cos(d)])
