"""The two curves a comparison needs: the simulated flight and the measured vertical speed.

* :func:`simulated_curve`: altitude above the pad, vertical speed and Mach number of the
  flight the altimeter rode in (the top stage's path for a staged rocket: the stacks it
  flew in, then its own leg), against time since the simulated lift-off (the first sample
  at which the rocket has left its rest position). Between the integrator's stored samples
  the altitude is a cubic Hermite interpolant of altitude and vertical speed, exact to
  third order where both are known.
* :func:`measured_speed`: a barometric log has no velocity; it is the derivative of the
  altitude by a Savitzky–Golay filter (Savitzky & Golay 1964, Anal. Chem. 36, 1627: a
  local quadratic least-squares fit over :data:`SPEED_WINDOW_S`) on the samples resampled
  to their median step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicHermiteSpline
from scipy.signal import savgol_filter

from rocketsim.flight import layout as d

#: Height (m) the simulated rocket must rise before it counts as lifted off.
SIM_LIFTOFF_M = 1e-3
#: Width of the measured speed's smoothing window (s).
SPEED_WINDOW_S = 0.5


@dataclass(frozen=True, eq=False)
class SimCurve:
    """A simulated flight: ``time_s`` since lift-off (s), ``altitude_m`` above the pad,
    ``vz_mps`` vertical speed (m/s, + up), ``mach`` (NaN under a canopy);
    ``liftoff_time_s`` the flight time of lift-off (s after ignition)."""

    time_s: np.ndarray
    altitude_m: np.ndarray
    vz_mps: np.ndarray
    mach: np.ndarray
    liftoff_time_s: float

    def altitude_at(self, t: np.ndarray) -> np.ndarray:
        """Altitude above the pad (m) at times since lift-off ``t``; NaN outside the flight."""
        spline = CubicHermiteSpline(self.time_s, self.altitude_m, self.vz_mps, extrapolate=False)
        out = spline(np.asarray(t, dtype=float))
        return np.where(np.asarray(t) < 0.0, 0.0, out)

    @property
    def apogee_index(self) -> int:
        return int(np.argmax(self.altitude_m))

    @property
    def apogee_m(self) -> float:
        return float(self.altitude_m[self.apogee_index])

    @property
    def apogee_time_s(self) -> float:
        """Time since lift-off of the highest point (s), from the interpolant's zero of vz."""
        i = self.apogee_index
        t, v = self.time_s, self.vz_mps
        if 0 < i < len(t) - 1:
            j = i if v[i] > 0 else i - 1  # v changes sign between j and j+1
            if v[j] > 0 >= v[j + 1]:
                return float(t[j] + (t[j + 1] - t[j]) * v[j] / (v[j] - v[j + 1]))
        return float(t[i])

    def max_mach(self, until_s: float | None = None) -> float:
        """Largest Mach number up to ``until_s`` s after lift-off (the whole flight: None)."""
        keep = np.isfinite(self.mach) if until_s is None else np.isfinite(self.mach) & (self.time_s <= until_s)
        return float(np.max(self.mach[keep])) if np.any(keep) else 0.0

    def mach_at(self, t: np.ndarray) -> np.ndarray:
        keep = np.isfinite(self.mach)
        return np.interp(t, self.time_s[keep], self.mach[keep])


def simulated_curve(result) -> SimCurve:
    """The altimeter's flight out of a :class:`~rocketsim.flight.fly.FlightResult`."""
    legs = result.stage_path(result.stage_names[0]) if result.is_staged else [result.legs[0]]
    t_parts, z_parts, v_parts, m_parts = [], [], [], []
    for leg in legs:
        for seg in leg.segments:
            if not len(seg.t):
                continue
            t_parts.append(np.asarray(seg.t, dtype=float))
            z_parts.append(np.asarray(seg.y[:, 2], dtype=float))
            v_parts.append(np.asarray(seg.velocity()[:, 2], dtype=float))
            if seg.kind == d.RIGID_BODY:
                m_parts.append(np.asarray(seg.diagnostics()[1][:, d.D_MACH], dtype=float))
            else:
                m_parts.append(np.full(len(seg.t), np.nan))
    t, z, v, m = (np.concatenate(p) for p in (t_parts, z_parts, v_parts, m_parts))
    keep = np.concatenate(([True], np.diff(t) > 0))  # segment boundaries repeat a time
    t, z, v, m = t[keep], z[keep], v[keep], m[keep]
    moved = np.flatnonzero(z > SIM_LIFTOFF_M)
    k = max(int(moved[0]) - 1, 0) if len(moved) else 0
    t_lift = float(t[k])
    return SimCurve(t[k:] - t_lift, z[k:], v[k:], m[k:], t_lift)


def measured_speed(t: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(time, vertical speed m/s) of a measured altitude log (module docstring)."""
    step = float(np.median(np.diff(t)))
    grid = np.arange(t[0], t[-1] + 0.5 * step, step)
    zi = np.interp(grid, t, z)
    window = int(round(SPEED_WINDOW_S / step)) | 1
    window = max(window, 5)
    if len(grid) < window:
        return grid, np.gradient(zi, step) if len(grid) > 1 else np.zeros_like(grid)
    return grid, savgol_filter(zi, window, 2, deriv=1, delta=step)
