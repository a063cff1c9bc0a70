"""Pressure (and wave) drag of noses and shoulders by shape, against Mach (numpy).

Coefficients are on the component's own frontal area (a nose's base area, a shoulder's
annulus π(R₂² − R₁²)); ``fineness`` f = L/Δd (a nose's length over its base diameter).

**Subsonic, low Mach**: C₀ = 0.8 sin²φ, φ the joint angle between the profile and the
body behind it (Hoerner 1965 p. 3-12; Niskanen 2009 eq. 3.86): zero for a nose that meets
the body tangentially. It is not Prandtl–Glauert scaled (it is separation, not a
potential-flow pressure).

**Transonic and supersonic, by shape** (Niskanen 2009 §3.4.3 and appendix B):

* *conical*: at M = 1, C = sin ε (ε the half-apex angle, tan ε = 1/(2f)), approached
  from below with slope dC/dM = 4/(γ + 1)·(1 − C/2) (Hoerner 1965 pp. 16-18…16-20); for
  M ≥ 1.3 the surface pressure of the cone in conical flow, by Rasmussen's similarity
  solution (M. L. Rasmussen, "On hypersonic flow past an unyawed cone", AIAA J. 5, 1967,
  p. 1495): C = ε² [1 + ((γ+1)K² + 2)/((γ−1)K² + 2) · ln((γ+1)/2 + 1/K²)], K = M ε;
  between Mach 1 and 1.3 a cubic from Hoerner's sonic value (zero slope: the peak) to the
  conical-flow value and slope. *Departures from OpenRocket*: (1) above 1.3 it uses
  Hoerner's 2.1 sin²ε + 0.5 sin ε/√(M² − 1), which against the exact Taylor–Maccoll cone
  solution is 24 % high for a 4.6° cone at Mach 2 (43 % at 1.5), Rasmussen's within 4 %
  (tests/aero/test_buildup_wave_drag.py); (2) it carries Hoerner's sonic slope on through
  the cubic, which overshoots to a peak 35 % above Hoerner's own sonic value near Mach 1.07
  (0.22 for a fineness-3 cone, where every measured fineness-3 shape of Stoney's peaks
  at 0.06–0.13).
* *ogive* (tangent): the measured Von Kármán curve below. Stoney has no ogives; the
  tangent ogive is the measured shape's near twin — both meet the body tangentially and
  their profiles differ by at most 0.05–0.06 R at fineness 2–5, against 0.25 R from the
  cone. Niskanen 2009 app. B.4 instead takes the cone of the same length (the *Handbook of
  Supersonic Aerodynamics*, NAVORD 1153, p. 239: "approximately the same" supersonic
  drag); through the transonic range that would start the drag rise of a smooth nose at
  Mach 0.8 with a cone's sharp-joint peak, where every measured smooth shape stays at zero
  to Mach 0.9. At Mach 2 and fineness 3 the two differ by 5 % (0.091 against 0.095).
  *Departure from OpenRocket*, whose code evaluates the cone at the tangent joint angle
  (0) and so gives a tangent ogive no wave drag at any Mach number.
* *elliptical*, *parabolic* (the ½-power paraboloid of :func:`rocketsim.body.geometry.
  nose_profile_radius`), *power* (n interpolated between the ¼, ½, ¾ curves, the blunt
  cylinder at n = 0 and the cone at n = 1), *von_karman*, *haack* (LV-Haack): the measured
  curves at fineness 3 of W. E. Stoney, *Collection of zero-lift drag data on bodies of
  revolution from free-flight investigations*, NASA TR R-100 (1961), p. 16 (as tabulated by
  Niskanen 2009 app. B.3), carried to other fineness ratios by
  C(f) = C_blunt (C₃/C_blunt)^log₄(f + 1), C_blunt the blunt cylinder's 0.85 q_stag/q (exact
  at f = 0 and 3; Niskanen 2009 eq. B.7).

**High subsonic**: between M = 0 and the first transonic point M_s the curve is
C₀ + a M^b with a, b set to meet the transonic value and slope at M_s (Niskanen 2009
eq. 3.87); where the transonic curve starts from zero, C₀ holds up to it. The result is
non-decreasing below M_s, follows each shape's own transonic rise (no fixed hump) and is
capped at the blunt face's 0.85 q_stag/q.
"""

from __future__ import annotations

import math

import numpy as np

from rocketsim.aero.buildup.flow import GAMMA_AIR, hermite, stagnation_cd

_CONE_SONIC = 1.0
_CONE_SUPERSONIC = 1.3

#: NASA TR R-100 (Stoney 1961) p. 16, fineness 3: (Mach, pressure-drag coefficient) points.
STONEY_F3: dict[str, tuple[tuple[float, ...], tuple[float, ...]]] = {
    "ellipsoid": ((1.2, 1.25, 1.3, 1.4, 1.6, 2.0, 2.4), (0.110, 0.128, 0.140, 0.148, 0.152, 0.159, 0.162)),
    "power_1/4": ((1.2, 1.3, 1.4, 1.6, 1.8, 2.2, 2.6, 3.0, 3.6),
                  (0.140, 0.156, 0.169, 0.192, 0.206, 0.227, 0.241, 0.249, 0.252)),
    "power_1/2": ((0.925, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.7, 2.0),
                  (0.0, 0.014, 0.050, 0.060, 0.059, 0.081, 0.084, 0.085, 0.078)),
    "power_3/4": ((0.8, 0.9, 1.0, 1.06, 1.2, 1.4, 1.6, 2.0, 2.8, 3.4),
                  (0.0, 0.015, 0.078, 0.121, 0.110, 0.098, 0.090, 0.084, 0.078, 0.074)),
    "von_karman": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0, 3.0),
                   (0.0, 0.010, 0.027, 0.055, 0.070, 0.081, 0.095, 0.097, 0.091, 0.083)),
    "lv_haack": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0),
                 (0.0, 0.010, 0.024, 0.066, 0.084, 0.100, 0.114, 0.117, 0.113)),
}


def cone_surface_cp(mach: np.ndarray, half_angle: float) -> np.ndarray:
    """Rasmussen's cone surface pressure coefficient (= wave drag on the base area)."""
    m = np.maximum(np.asarray(mach, dtype=float), 1.0)
    k2 = (m * half_angle) ** 2
    g = GAMMA_AIR
    return half_angle**2 * (1.0 + ((g + 1.0) * k2 + 2.0) / ((g - 1.0) * k2 + 2.0) * np.log((g + 1.0) / 2.0 + 1.0 / k2))


def _subsonic_fill(mach: np.ndarray, c0: float, m_s: float, c_s: float, slope_s: float) -> np.ndarray:
    """C₀ + a M^b meeting (c_s, slope_s) at m_s; C₀ alone where that cannot rise to c_s."""
    rise = c_s - c0
    if rise <= 1e-6 or slope_s <= 0.0:
        return np.full_like(mach, c0)
    b = max(m_s * slope_s / rise, 1.0)
    return c0 + rise * (np.clip(mach, 0.0, m_s) / m_s) ** b


def conical_cd(mach: np.ndarray, fineness: float, c0: float) -> np.ndarray:
    """Pressure drag of a cone of fineness L/d (see the module docstring), all Mach."""
    m = np.asarray(mach, dtype=float)
    eps = math.atan(0.5 / fineness)
    c1 = math.sin(eps)
    d1 = 4.0 / (GAMMA_AIR + 1.0) * (1.0 - 0.5 * c1)
    c13 = float(cone_surface_cp(np.array(_CONE_SUPERSONIC), eps))
    h = 1e-4
    d13 = float((cone_surface_cp(np.array(_CONE_SUPERSONIC + h), eps) - c13) / h)
    trans = hermite(m, _CONE_SONIC, _CONE_SUPERSONIC, c1, c13, 0.0, d13)
    sup = cone_surface_cp(m, eps)
    out = np.where(m >= _CONE_SUPERSONIC, sup, trans)
    return np.where(m < _CONE_SONIC, _subsonic_fill(m, c0, _CONE_SONIC, c1, d1), np.maximum(out, c0))


def _data_cd(name: str, mach: np.ndarray, fineness: float, c0: float) -> np.ndarray:
    """A Stoney curve carried to ``fineness``, with the subsonic fill below its start."""
    ms, cs = (np.asarray(v, dtype=float) for v in STONEY_F3[name])
    blunt = stagnation_cd(ms)
    exponent = math.log(fineness + 1.0) / math.log(4.0)
    scaled = blunt * (np.maximum(cs, 0.0) / blunt) ** exponent
    m = np.asarray(mach, dtype=float)
    curve = np.interp(m, ms, scaled)  # held beyond the last point
    slope = (scaled[1] - scaled[0]) / (ms[1] - ms[0])
    below = _subsonic_fill(m, c0, float(ms[0]), float(scaled[0]), float(slope))
    return np.where(m < ms[0], below, np.maximum(curve, c0))


def _power_cd(n: float, mach: np.ndarray, fineness: float, c0: float) -> np.ndarray:
    """Power series r ∝ ξⁿ: linear in n between the neighbouring measured shapes."""
    n = min(max(n, 0.0), 1.0)
    anchors = [(0.0, None), (0.25, "power_1/4"), (0.5, "power_1/2"), (0.75, "power_3/4"), (1.0, "cone")]
    for (n_lo, lo), (n_hi, hi) in zip(anchors, anchors[1:]):
        if n <= n_hi:
            p = (n - n_lo) / (n_hi - n_lo)
            return (1.0 - p) * _anchor(lo, mach, fineness, c0) + p * _anchor(hi, mach, fineness, c0)
    return _anchor("cone", mach, fineness, c0)


def _anchor(name: str | None, mach: np.ndarray, fineness: float, c0: float) -> np.ndarray:
    if name is None:
        return stagnation_cd(mach)
    if name == "cone":
        return conical_cd(mach, fineness, c0)
    return _data_cd(name, mach, fineness, c0)


def nose_pressure_cd(shape: str, exponent: float | None, fineness: float, sin_joint: float,
                     mach: np.ndarray) -> np.ndarray:
    """Pressure drag coefficient on the frontal area of a nose (or shoulder) of ``shape``,
    fineness L/Δd, joint-angle sine ``sin_joint``, at each Mach number."""
    m = np.abs(np.asarray(mach, dtype=float))
    f = max(float(fineness), 1e-6)
    c0 = 0.8 * sin_joint**2
    if shape == "conical":
        cd = conical_cd(m, f, c0)
    elif shape == "ogive":
        cd = _data_cd("von_karman", m, f, c0)
    elif shape == "elliptical":
        cd = _data_cd("ellipsoid", m, f, c0)
    elif shape == "parabolic":
        cd = _data_cd("power_1/2", m, f, c0)
    elif shape == "power":
        cd = _power_cd(0.5 if exponent is None else float(exponent), m, f, c0)
    elif shape == "von_karman":
        cd = _data_cd("von_karman", m, f, c0)
    elif shape == "haack":
        cd = _data_cd("lv_haack", m, f, c0)
    else:
        raise ValueError(f"unknown nose shape {shape!r}")
    return np.minimum(cd, stagnation_cd(m))
