"""Fin aerodynamics against Mach: normal-force slope, CP, edge pressure drag (numpy).

All coefficients on the reference area A_ref; ``pf`` is a
:class:`~rocketsim.aero.buildup.fin_geometry.Planform` (one fin, one side).

**Normal force of one fin**, (CNα)₁, the fin alone with the flow at α to its surface:

* subsonic (M ≤ 0.9), Diederich's planform correlation as reduced by Barrowman (1967)
  and Niskanen 2009 eq. 3.31:  (CNα)₁ = 2π (s²/A_ref) / (1 + √(1 + (β s²/(A cos Γ_c))²)),
  β = √(1 − M²). At M = 0 it is Barrowman's 1966 fin formula (rocketsim.aero.barrowman).
* supersonic (M ≥ 1.5), linear (Ackeret) strip theory on both surfaces: the lift of a flat
  strip is (C_p,lower − C_p,upper) = 2·(2/β)α, so (CNα)₁ = (4/β)(A_eff/A_ref), β = √(M² − 1)
  (Barrowman 1967's supersonic strip method to first order). A streamwise tip loses half
  the strip lift inside its Mach cone, A_eff = A − c_t²/(4β) (the rectangular-wing result
  C_Lα = (4/β)(1 − 1/(2βAR)); e.g. Ashley & Landahl, *Aerodynamics of Wings and Bodies*,
  1965, ch. 7), held at ≥ A/2. *Departure from OpenRocket*, whose code (and Niskanen 2009
  eq. 3.36) takes only one surface, (2/β)(A/A_ref): half the linear-theory slope, which the
  techdoc itself reports as "notably lower than the experimental values" (its ch. 5.4,
  Arcas Robin wind-tunnel data).
* transonic (0.9 < M < 1.5): a cubic matching value and slope of both ends (Niskanen 2009
  §3.2.2 blends likewise).

**Several fins** (Niskanen 2009 §3.2.2): N fins spaced evenly carry (N/2)(CNα)₁ for N ≥ 3
(Σ sin²Λ = N/2), ×0.948, 0.913, 0.854, 0.810, 0.75 for 5, 6, 7, 8, > 8 fins (fin–fin
interference, MIL-HDBK-762 p. 5-24); one fin 0 on average over roll, two fins N/2 too.
**Fin–body interference**: × K_T(B) = 1 + r_t/(s + r_t) (Barrowman 1966; Niskanen eq. 3.40).

**CP**: at the quarter MAC up to Mach 0.5; above Mach 2 at X/c̄ = (ARβ − 0.67)/(2ARβ − 1)
(Fleeman 2001 p. 33; Niskanen eq. 3.29), AR = 2s²/A; between, the fifth-order polynomial
p(M) with p(0.5) = 0.25, p′(0.5) = 0, and value, slope and zero second and third
derivatives at M = 2 (Niskanen 2009 eq. 3.30). The fraction is held in [0.25, 0.5]: the
formula is singular at ARβ = ½ and tends to the 2-D supersonic mid-chord.

**Edge pressure drag** on the fins' frontal area N·t·s (Niskanen 2009 §3.4.4, after
Barrowman 1967 pp. 48–57): leading edge × cos²Γ_L — rounded (and airfoil)
(1 − M²)^−0.417 − 1 below M 0.9, 1 − 1.785(M − 0.9) to M 1, 1.214 − 0.502/M² + 0.1095/M⁴
above; square: the blunt face's 0.85 q_stag/q — plus trailing edge: square the full base
drag, rounded half of it, airfoil (tapered) none.
"""

from __future__ import annotations

import math

import numpy as np

from rocketsim.aero.buildup.fin_geometry import Planform
from rocketsim.aero.buildup.flow import base_cd, hermite, stagnation_cd

CNA_SUBSONIC = 0.9
CNA_SUPERSONIC = 1.5
CP_SUBSONIC = 0.5
CP_SUPERSONIC = 2.0
PROFILES = ("square", "rounded", "airfoil")

#: Fin–fin interference factor by total fin count (MIL-HDBK-762 p. 5-24 via Niskanen 2009).
_FIN_COUNT_FACTOR = {5: 0.948, 6: 0.913, 7: 0.854, 8: 0.810}


def _diederich(mach: np.ndarray, pf: Planform, a_ref: float) -> np.ndarray:
    beta = np.sqrt(np.maximum(1.0 - np.asarray(mach, dtype=float) ** 2, 0.0))
    k = pf.span**2 / (pf.area * pf.cos_midchord)
    return 2.0 * math.pi * pf.span**2 / a_ref / (1.0 + np.sqrt(1.0 + (beta * k) ** 2))


def _linear_theory(mach: np.ndarray, pf: Planform, a_ref: float) -> np.ndarray:
    beta = np.sqrt(np.maximum(np.asarray(mach, dtype=float) ** 2 - 1.0, 1e-12))
    effective = np.maximum(pf.area - pf.tip_chord**2 / (4.0 * beta), 0.5 * pf.area)
    return 4.0 / beta * effective / a_ref


def single_fin_cna(mach: np.ndarray, pf: Planform, a_ref: float) -> np.ndarray:
    """(CNα)₁ of one fin against Mach (1/rad, on ``a_ref``); see the module docstring."""
    m = np.abs(np.asarray(mach, dtype=float))
    if pf.area <= 0.0 or pf.span <= 0.0 or pf.cos_midchord <= 0.0:
        return np.zeros_like(m)
    h = 1e-5
    sub_v = float(_diederich(np.array(CNA_SUBSONIC), pf, a_ref))
    sub_d = float((sub_v - _diederich(np.array(CNA_SUBSONIC - h), pf, a_ref)) / h)
    sup_v = float(_linear_theory(np.array(CNA_SUPERSONIC), pf, a_ref))
    sup_d = float((_linear_theory(np.array(CNA_SUPERSONIC + h), pf, a_ref) - sup_v) / h)
    blend = hermite(m, CNA_SUBSONIC, CNA_SUPERSONIC, sub_v, sup_v, sub_d, sup_d)
    return np.where(m <= CNA_SUBSONIC, _diederich(m, pf, a_ref),
                    np.where(m >= CNA_SUPERSONIC, _linear_theory(m, pf, a_ref), blend))


def fin_count_factor(count: int, parallel: int | None = None) -> float:
    """Σ sin²Λ_k over an even spacing times the fin–fin interference factor of ``parallel``
    fins (default ``count``): N_tot, every fin of the sets whose roots overlap this set's
    (Niskanen 2009 §3.2.2, "Multiple fin CNα": the factor takes the total number of
    parallel fins that interfere, e.g. through-the-wall fins beside contre-fins)."""
    if count <= 0:
        return 0.0
    total = max(count, parallel or count)
    factor = _FIN_COUNT_FACTOR.get(total, 1.0 if total <= 4 else 0.75)
    if count == 1:
        return 0.5 * factor  # one fin: sin²Λ averaged over the roll angle
    return 0.5 * count * factor


#: Fin sets interfere when their roots overlap by more than this at each end, m, and a
#: root shorter than the minimum counts only its own fins (OpenRocket's parallel-fin rule,
#: ``FinSetCalc``; the technical documentation leaves "parallel" to the implementation).
PARALLEL_OVERLAP_M, PARALLEL_MIN_ROOT_M = 0.005, 0.007


def parallel_fin_count(fin: object, fins: tuple) -> int:
    """N_tot of ``fin`` among the fin sets ``fins`` on the same body (it included): the fins
    of every set whose root [x, x + c_r] overlaps its own (:data:`PARALLEL_OVERLAP_M`)."""
    lead = float(fin.position)
    trail = lead + float(fin.root_chord)
    if trail - lead < PARALLEL_MIN_ROOT_M:
        return int(fin.count)
    total = 0
    for other in fins:
        o_lead = float(other.position)
        o_trail = o_lead + float(other.root_chord)
        if o_lead < trail - PARALLEL_OVERLAP_M and o_trail > lead + PARALLEL_OVERLAP_M:
            total += int(other.count)
    return max(total, int(fin.count))


def body_interference(body_radius: float, span: float) -> float:
    """K_T(B) = 1 + r_t/(s + r_t) (Barrowman 1966)."""
    return 1.0 + body_radius / (span + body_radius) if span + body_radius > 0 else 1.0


def _cp_supersonic(mach: np.ndarray, ar: float) -> np.ndarray:
    beta = np.sqrt(np.maximum(np.asarray(mach, dtype=float) ** 2 - 1.0, 0.0))
    arb = ar * beta
    return (arb - 0.67) / (2.0 * arb - 1.0)


def _polynomial_row(m: float, derivative: int) -> list[float]:
    """d^derivative/dM^derivative of (1, M, M², …, M⁵) at ``m``."""
    out = []
    for k in range(6):
        if k < derivative:
            out.append(0.0)
        else:
            out.append(math.factorial(k) / math.factorial(k - derivative) * m ** (k - derivative))
    return out


#: The conditions the CP blend meets, (Mach, derivative): value and slope at CP_SUBSONIC;
#: value, slope and zero second and third derivatives at CP_SUPERSONIC (module docstring).
_CP_CONDITIONS = ((CP_SUBSONIC, 0), (CP_SUBSONIC, 1), (CP_SUPERSONIC, 0), (CP_SUPERSONIC, 1),
                  (CP_SUPERSONIC, 2), (CP_SUPERSONIC, 3))
#: Their matrix: it depends on the two Mach numbers only, so it is built once.
_CP_MATRIX = np.array([_polynomial_row(m, d) for m, d in _CP_CONDITIONS])
_CP_MATRIX.flags.writeable = False


def _cp_polynomial(ar: float) -> np.ndarray:
    """Coefficients (low order first) of the fifth-order CP blend (module docstring)."""
    m2, h = CP_SUPERSONIC, 1e-4
    f = lambda m: float(_cp_supersonic(np.array(m), ar))  # noqa: E731 - a local shorthand
    f0, f1 = f(m2), (f(m2 + h) - f(m2 - h)) / (2 * h)
    return np.linalg.solve(_CP_MATRIX, np.array([0.25, 0.0, f0, f1, 0.0, 0.0]))


def cp_fraction(mach: np.ndarray, ar: float) -> np.ndarray:
    """Fin CP aft of the MAC leading edge as a fraction of the MAC, against Mach."""
    m = np.abs(np.asarray(mach, dtype=float))
    if ar <= 0.0:
        return np.full_like(m, 0.25)
    poly = np.polynomial.polynomial.polyval(m, _cp_polynomial(ar))
    sup = _cp_supersonic(np.maximum(m, CP_SUPERSONIC), ar)
    out = np.where(m <= CP_SUBSONIC, 0.25, np.where(m >= CP_SUPERSONIC, sup, poly))
    return np.clip(out, 0.25, 0.5)


def rounded_le_cd(mach: np.ndarray) -> np.ndarray:
    """Barrowman's rounded leading-edge drag on the edge's frontal area (flow square to it)."""
    m = np.abs(np.asarray(mach, dtype=float))
    low = (1.0 - np.minimum(m, 0.9) ** 2) ** -0.417 - 1.0
    mid = 1.0 - 1.785 * (m - 0.9)
    ms = np.maximum(m, 1.0)
    high = 1.214 - 0.502 / ms**2 + 0.1095 / ms**4
    return np.where(m < 0.9, low, np.where(m < 1.0, mid, high))


def edge_pressure_cd(mach: np.ndarray, profile: str, cos_leading: float) -> np.ndarray:
    """Leading- plus trailing-edge pressure drag on the fins' frontal area N·t·s."""
    if profile not in PROFILES:
        raise ValueError(f"unknown fin profile {profile!r}")
    m = np.abs(np.asarray(mach, dtype=float))
    le = stagnation_cd(m) if profile == "square" else rounded_le_cd(m)
    te = {"square": 1.0, "rounded": 0.5, "airfoil": 0.0}[profile] * base_cd(m)
    return le * cos_leading**2 + te
