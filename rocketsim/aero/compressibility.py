"""Mach-number corrections for drag and normal force: multiply the incompressible values.

Both factors are continuous in Mach, finite and bounded on [0, ∞), equal 1 at M = 0, and
are plain float code: Python calls them as they are, and the flight kernel compiles them in
(:data:`KERNEL_FUNCTIONS`, registered with numba by :mod:`rocketsim.flight.dynamics`), so
this module imports no numba.

**Drag** (:func:`drag_compressibility`), multiplying the DATCOM Cd (manual §9):

* M ≤ 0.8: Prandtl–Glauert 1/√(1 − M²) (manual §9, Glauert 1928). The manual and CRS
  start it at M = 0.4 and leave Cd unchanged below, a 9 % jump at 0.4; applied from M = 0 it
  is continuous, differs by < 5 % below M = 0.3, and equals the manual's rule on 0.4–0.8.
* 0.8 < M < 1.2: transonic drag rise, two cubic Hermite pieces: from the Prandtl–Glauert
  value and slope at 0.8 (1.667) up to a peak of 2.0 at M = 1.05 (zero slope), then down
  to the supersonic branch at 1.2 with matching value and slope. A factor of about 2 at
  M ≈ 1.05 is the typical size of the transonic drag rise of slender finned rockets (the
  transonic chapters of Hoerner, *Fluid-Dynamic Drag*, 1965; the Cd(M) curves in Niskanen,
  *Development of an open source model rocket simulation software*, 2009, ch. 3); it is a
  representative shape, not a fit to a particular rocket.
* M ≥ 1.2: 1 + K/√(M² − 1), a Mach-independent part (friction and base drag, which change
  slowly) plus a wave-drag part decaying like Ackeret's linearised supersonic theory; K is
  set so that the factor is 1.85 at M = 1.2. It tends to 1 as M → ∞.

  CRS instead holds 1/√(1 − 0.8²) = 1.667 at all M ≥ 0.8 (no transonic rise, a fault).

**Normal force** (:func:`normal_force_compressibility`), multiplying Barrowman's CNa:

* M ≤ 0.8: Prandtl–Glauert 1/√(1 − M²) (the manual applies it to CNa too).
* M ≥ 1.2: Ackeret's 1/√(M² − 1) (as the CRT_mod Octave copy), combined in quadrature with
  a floor of 0.5: √(1/(M² − 1) + 0.25). Slender-body theory gives a nose CNa of 2 at any
  Mach number, so a rocket's CNa never collapses to 0 as 1/√(M² − 1) alone would.
* 0.8 < M < 1.2: one cubic Hermite piece matching value and slope at both ends (peak ≈ 2.0
  near M = 1), bounded where both linear theories diverge.
"""

from __future__ import annotations

import math

import numpy as np

_M_SUB = 0.8  # end of the Prandtl–Glauert range
_M_SUP = 1.2  # start of the supersonic branch
_DRAG_PEAK_MACH = 1.05
_DRAG_PEAK = 2.0
_DRAG_AT_M_SUP = 1.85
_DRAG_WAVE_K = (_DRAG_AT_M_SUP - 1.0) * math.sqrt(_M_SUP * _M_SUP - 1.0)
_CNA_FLOOR_SQ = 0.25


def _hermite(x: float, x0: float, x1: float, y0: float, y1: float, d0: float, d1: float) -> float:
    """Cubic Hermite interpolation on [x0, x1] with end values y and end slopes d."""
    h = x1 - x0
    s = (x - x0) / h
    s2 = s * s
    s3 = s2 * s
    return (
        (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * h * d0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * h * d1
    )


def _prandtl_glauert(mach: float) -> float:
    return 1.0 / math.sqrt(1.0 - mach * mach)


def _prandtl_glauert_slope(mach: float) -> float:
    return mach / (1.0 - mach * mach) ** 1.5


def drag_compressibility(mach: float) -> float:
    """Factor (≥ 1, ≤ 2) multiplying the incompressible drag coefficient at Mach ``mach``."""
    m = abs(mach)
    if m <= _M_SUB:
        return _prandtl_glauert(m)
    if m >= _M_SUP:
        return 1.0 + _DRAG_WAVE_K / math.sqrt(m * m - 1.0)
    if m <= _DRAG_PEAK_MACH:
        return _hermite(m, _M_SUB, _DRAG_PEAK_MACH, _prandtl_glauert(_M_SUB), _DRAG_PEAK, _prandtl_glauert_slope(_M_SUB), 0.0)
    slope_sup = -_DRAG_WAVE_K * _M_SUP / (_M_SUP * _M_SUP - 1.0) ** 1.5
    return _hermite(m, _DRAG_PEAK_MACH, _M_SUP, _DRAG_PEAK, _DRAG_AT_M_SUP, 0.0, slope_sup)


def _cna_supersonic(m: float) -> float:
    return math.sqrt(1.0 / (m * m - 1.0) + _CNA_FLOOR_SQ)


def normal_force_compressibility(mach: float) -> float:
    """Factor (> 0.5, bounded) multiplying the incompressible CNa at Mach ``mach``."""
    m = abs(mach)
    if m <= _M_SUB:
        return _prandtl_glauert(m)
    if m >= _M_SUP:
        return _cna_supersonic(m)
    b = _M_SUP * _M_SUP - 1.0
    slope_sup = -_M_SUP / (b * b * _cna_supersonic(_M_SUP))
    return _hermite(m, _M_SUB, _M_SUP, _prandtl_glauert(_M_SUB), _cna_supersonic(_M_SUP), _prandtl_glauert_slope(_M_SUB), slope_sup)


#: The functions the flight kernel compiles (callees first).
KERNEL_FUNCTIONS = (_hermite, _prandtl_glauert, _prandtl_glauert_slope, _cna_supersonic, drag_compressibility,
                    normal_force_compressibility)


def compressibility_factor(mach: float | np.ndarray) -> float | np.ndarray:
    """Drag compressibility factor for a scalar or an array of Mach numbers (numpy)."""
    if np.ndim(mach) == 0:
        return float(drag_compressibility(float(mach)))
    arr = np.asarray(mach, dtype=float)
    return np.array([drag_compressibility(float(m)) for m in arr.ravel()]).reshape(arr.shape)


def normal_force_factor(mach: float | np.ndarray) -> float | np.ndarray:
    """Normal-force (CNa) compressibility factor for a scalar or an array of Mach numbers."""
    if np.ndim(mach) == 0:
        return float(normal_force_compressibility(float(mach)))
    arr = np.asarray(mach, dtype=float)
    return np.array([normal_force_compressibility(float(m)) for m in arr.ravel()]).reshape(arr.shape)
