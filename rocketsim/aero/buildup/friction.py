"""Skin friction: the mean friction coefficient of a surface of running length L (numpy).

:func:`plate_cf` is the mean skin-friction coefficient C_f of a flat plate of length L at
Reynolds number Re_L = V L/ν, relative roughness k/L and Mach number M, as the larger of

* **smooth**: laminar (Blasius) 1.328/√Re below the transition Reynolds number
  Re_tr = 5·10⁵, mixed laminar–turbulent above, 0.455/(log₁₀ Re)^2.58 − A/Re (Prandtl–
  Schlichting; Schlichting, *Boundary-Layer Theory*, 7th ed. 1979, eqs. 21.16 and 21.18),
  with A chosen so that C_f is continuous at Re_tr (A = 1 614 for 5·10⁵, Schlichting's
  rounded value is 1 700); the Reynolds number is held at ≥ 10⁴ (Niskanen 2009 §3.4.2:
  the fits hold above about 10⁴, met only below ~1 m/s);
* **roughness-limited** (fully rough): 0.032 (k/L)^0.2, independent of Re (Niskanen 2009
  eq. 3.82, from Hoerner 1965 ch. 5: above Re_crit = 51 (k/L)^−1.039 the sand-grain
  roughness k sets the friction).

Taking the larger one is OpenRocket's rule (Niskanen 2009 §3.4.2: the roughness-limited
value is used where it exceeds the smooth turbulent one); a laminar run on a polished
surface thus survives until the roughness limit is reached.

Compressibility (Niskanen 2009 §3.4.2): both values × (1 − 0.1 M²) up to M 0.9; above
M 1.1 the smooth value ÷ (1 + 0.15 M²)^0.58 and the rough one ÷ (1 + 0.18 M²); linear in M
between 0.9 and 1.1 (the two sides differ by 2 % at M = 1: the blend only removes the
step).

A surface whose boundary layer starts at x₀ and which ends at x₁ (a body section behind
the nose tip) carries the plate drag between the two stations, D ∝ x₁ C_f(x₁) − x₀ C_f(x₀)
(:func:`segment_cf`); fins take the plate value on the rocket's length (rocketsim.aero.buildup.fin_calc).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

RE_TRANSITION = 5.0e5  # smooth flat-plate transition (Schlichting 1979 ch. 21)
RE_MIN = 1.0e4  # the fits hold above ~1e4 (Niskanen 2009 §3.4.2)
_SUB_END, _SUP_START = 0.9, 1.1


def _turbulent(re: np.ndarray) -> np.ndarray:
    return 0.455 / np.log10(re) ** 2.58


_MIXED_A = RE_TRANSITION * (float(_turbulent(np.array(RE_TRANSITION))) - 1.328 / np.sqrt(RE_TRANSITION))


def smooth_cf(re: np.ndarray) -> np.ndarray:
    """Incompressible smooth-plate mean C_f at Reynolds number ``re`` (laminar → mixed)."""
    r = np.maximum(np.asarray(re, dtype=float), RE_MIN)
    laminar = 1.328 / np.sqrt(r)
    mixed = _turbulent(r) - _MIXED_A / r
    return np.where(r < RE_TRANSITION, laminar, mixed)


def rough_cf(relative_roughness: np.ndarray) -> np.ndarray:
    """Incompressible fully-rough mean C_f, 0.032 (k/L)^0.2 (0 for a perfectly smooth surface)."""
    k = np.maximum(np.asarray(relative_roughness, dtype=float), 0.0)
    return 0.032 * k**0.2


def _blend(mach: np.ndarray, sub: np.ndarray, sup: np.ndarray) -> np.ndarray:
    w = np.clip((mach - _SUB_END) / (_SUP_START - _SUB_END), 0.0, 1.0)
    return (1.0 - w) * sub + w * sup


def compressibility_factors(mach: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(smooth, rough) multipliers of C_f at Mach ``mach`` (see the module docstring)."""
    m = np.abs(np.asarray(mach, dtype=float))
    sub = 1.0 - 0.1 * np.minimum(m, _SUB_END) ** 2
    ms = np.maximum(m, _SUP_START)
    smooth_sup = (1.0 + 0.15 * ms**2) ** -0.58
    rough_sup = 1.0 / (1.0 + 0.18 * ms**2)
    sub_at = np.where(m <= _SUB_END, sub, 1.0 - 0.1 * _SUB_END**2)
    smooth = np.where(m <= _SUB_END, sub, _blend(m, sub_at, smooth_sup))
    rough = np.where(m <= _SUB_END, sub, _blend(m, sub_at, rough_sup))
    return smooth, rough


def plate_cf(re: np.ndarray, roughness_m: float, length_m: float, mach: np.ndarray,
             factors: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """Mean C_f of a plate of ``length_m`` with roughness height ``roughness_m`` (m) at
    Reynolds number ``re`` (on that length) and Mach ``mach`` (broadcast together).

    ``factors``: :func:`compressibility_factors` of ``mach`` when the caller already has
    them (a table's every surface shares one Mach axis), else computed here."""
    smooth_k, rough_k = compressibility_factors(mach) if factors is None else factors
    smooth = smooth_cf(re) * smooth_k
    rough = rough_cf(roughness_m / length_m) * rough_k if length_m > 0.0 else 0.0 * smooth
    if isinstance(smooth, np.ndarray):  # a fresh array already of the broadcast shape
        return np.maximum(smooth, rough, out=smooth)  # in place: a table-sized temporary fewer
    return np.maximum(smooth, rough)


def segment_cf(re_per_m: np.ndarray, roughness_m: float, x0: float, x1: float, mach: np.ndarray,
               factors: tuple[np.ndarray, np.ndarray] | None = None,
               plate: Callable[[float], np.ndarray] | None = None) -> np.ndarray:
    """Mean C_f over stations x0 … x1 m of a boundary layer that starts at x = 0.

    ``re_per_m`` is V/ν (1/m). The drag of a plate of length x is ∝ x C_f(x), so the
    stretch [x0, x1] carries (x1 C_f(x1) − x0 C_f(x0))/(x1 − x0). ``factors`` as in
    :func:`plate_cf`; ``plate``, when given, is C_f(x) for these arguments already
    (a table grid's :meth:`~rocketsim.aero.buildup.calc.Grid.plate_cf`, found once per station).
    """
    if x1 <= x0:
        return 0.0 * np.asarray(re_per_m) * np.asarray(mach)
    if plate is None:
        if factors is None:
            factors = compressibility_factors(mach)
        plate = lambda x: plate_cf(re_per_m * x, roughness_m, x, mach, factors)  # noqa: E731
    far = plate(x1) * x1  # a new array (a plate's may be shared), then in place
    if x0 <= 0.0:
        far /= x1
        return far
    far -= plate(x0) * x0
    far /= x1 - x0
    return far


def body_form_factor(length_m: float, diameter_m: float) -> float:
    """Friction-to-profile-drag factor of a streamlined body, 1 + 1.5 (d/l)^1.5 + 7 (d/l)³
    (Hoerner 1965 p. 6-16, eq. 30): the pressure drag that the boundary layer's
    displacement adds to the friction of a body of fineness l/d."""
    if length_m <= 0.0 or diameter_m <= 0.0:
        return 1.0
    r = diameter_m / length_m
    return 1.0 + 1.5 * r**1.5 + 7.0 * r**3


def fin_form_factor(thickness_m: float, chord_m: float) -> float:
    """Friction-to-profile-drag factor of a fin section, 1 + 2 t/c + 60 (t/c)⁴
    (Hoerner 1965 p. 6-6, eq. 6; its first-order term is Niskanen's 1 + 2t/c̄)."""
    if chord_m <= 0.0:
        return 1.0
    r = thickness_m / chord_m
    return 1.0 + 2.0 * r + 60.0 * r**4
