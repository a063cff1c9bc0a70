"""DATCOM drag build-up Cd(α, Re) for a simple rocket (manual §9; its INTAB2, manual Table 7).

Method of Mandell, Caporaso & Bengen, *Topics in Advanced Model Rocketry* (1973), after the
USAF DATCOM. Incompressible; multiply by :func:`rocketsim.aero.compressibility.drag_compressibility`.
Cd is referred to the reference area π d²/4 (d the largest body diameter) and is the drag
at incidence α (rad) including the α² terms of the normal force's induced drag.
``reynolds`` is the rocket's Reynolds number on its total length L_T.

Decisions (where this differs from CRS):

* **No 0.9 cap.** CRS clips every entry at 0.9, which flattens the α rows (a slender rocket
  reaches Cd ≈ 0.9 near α = 0.2 rad) and hides the low-Re blow-up it was meant to stop.
  Instead each component's skin-friction Reynolds number is held at ≥ 1e4
  (:data:`MIN_COMPONENT_RE`): Blasius' 1.328/√Re is a boundary-layer result for Re ≫ 1, and
  below that the dynamic pressure is tiny anyway (lift-off).
* **α beyond the DATCOM range.** The α² and α³ terms are small-angle forms of sin²α and
  sin³α crossflow terms (Allen & Perkins, NACA TR-1048, 1951). Up to α_D = 0.18 rad they
  are used as published; above, α is replaced by α_D·sin α / sin α_D, which is continuous at
  α_D and grows like the crossflow drag up to α = π/2 (Cd of several at 90°, the order of
  1.2·(side area)/(reference area)). The default grid runs to π/2; the table holds its last
  row beyond. CRS jumps to Cd = 1.0 above 0.18 rad (a discontinuity, a fault).
* The fineness ratio S = L_B/d in the η and δ curve fits is held at ≤ 30, the range of
  ordinary rockets; the cubic fit for δ grows without bound beyond.
* Fin drag terms are referred to the reference diameter d; the body diameter at the fins
  d_f enters only the fin planform extended to the axis (A_fp) and the interference factors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketsim.aero.barrowman import fin_body_diameter
from rocketsim.body import geometry
from rocketsim.values.parts import Part

CRITICAL_RE = 5.0e5  # laminar → turbulent transition on a flat plate (Mandell 1973)
MIN_COMPONENT_RE = 1.0e4
DATCOM_ALPHA_MAX = 0.18  # rad, the CRS / Mandell range
MAX_FINENESS = 30.0


def default_alphas() -> np.ndarray:
    """α grid in rad: 0, 0.02, …, 0.18 (CRS), then 0.25, 0.35, 0.5, 0.7, 1.0, 1.3, π/2."""
    return np.concatenate((np.round(np.arange(10) * 0.02, 12), [0.25, 0.35, 0.5, 0.7, 1.0, 1.3, math.pi / 2.0]))


def default_reynolds() -> np.ndarray:
    """Re grid: 1, ×10^0.5 up to 1e5, then ×10^(1/6) up to 1e9 (CRS stops at 1e7)."""
    low = 10.0 ** (np.arange(11) * 0.5)
    high = 10.0 ** (5.0 + np.arange(1, 25) / 6.0)
    return np.concatenate((low, high))


@dataclass(frozen=True)
class BodyDragGeometry:
    """Body dimensions in m: nose length, body length, boattail length, max and base diameter,
    and the total length L_T (fins included) used as the Reynolds length."""

    nose_length: float
    body_length: float
    boattail_length: float
    diameter: float
    base_diameter: float
    total_length: float


@dataclass(frozen=True)
class FinDragGeometry:
    """One fin set (m): count, root and tip chord, sweep, span, thickness, body Ø at the fins."""

    count: int
    root_chord: float
    tip_chord: float
    sweep: float
    span: float
    thickness: float
    body_diameter: float


@dataclass(frozen=True)
class DragGeometry:
    """Everything the DATCOM build-up needs."""

    body: BodyDragGeometry
    fins: tuple[FinDragGeometry, ...]


@dataclass(frozen=True, eq=False)
class DragTable:
    """Cd table (manual Table 7): ``cd[i, j]`` at ``alpha_rad[i]`` and ``reynolds[j]``."""

    alpha_rad: np.ndarray
    reynolds: np.ndarray
    cd: np.ndarray

    def at(self, alpha: float | np.ndarray, reynolds: float | np.ndarray) -> np.ndarray:
        """Bilinear lookup, linear in α and in log10 Re, held at the table's edges."""
        a = np.clip(np.asarray(alpha, dtype=float), self.alpha_rad[0], self.alpha_rad[-1])
        lre = np.log10(np.clip(np.asarray(reynolds, dtype=float), self.reynolds[0], self.reynolds[-1]))
        grid = np.log10(self.reynolds)
        i = np.clip(np.searchsorted(self.alpha_rad, a, side="right") - 1, 0, len(self.alpha_rad) - 2)
        j = np.clip(np.searchsorted(grid, lre, side="right") - 1, 0, len(grid) - 2)
        u = (a - self.alpha_rad[i]) / (self.alpha_rad[i + 1] - self.alpha_rad[i])
        v = (lre - grid[j]) / (grid[j + 1] - grid[j])
        c = self.cd
        return (1 - u) * (1 - v) * c[i, j] + u * (1 - v) * c[i + 1, j] + (1 - u) * v * c[i, j + 1] + u * v * c[i + 1, j + 1]


def drag_geometry(parts: tuple[Part, ...] | list[Part]) -> DragGeometry:
    """Collect the DATCOM inputs from a stage's parts (see :mod:`rocketsim.body.geometry`)."""
    bt = geometry.boattail(parts)
    body = BodyDragGeometry(
        nose_length=geometry.nose_length(parts),
        body_length=geometry.body_length(parts),
        boattail_length=bt.length if bt else 0.0,
        diameter=geometry.max_diameter(parts),
        base_diameter=geometry.base_diameter(parts),
        total_length=geometry.total_length(parts),
    )
    fins = tuple(
        FinDragGeometry(f.count, f.root_chord, f.tip_chord, f.sweep, f.span, f.thickness, fin_body_diameter(parts, f))
        for f in geometry.fin_sets(parts)
    )
    return DragGeometry(body, fins)


def skin_friction(reynolds: float, critical_re: float = CRITICAL_RE) -> float:
    """Flat-plate skin-friction coefficient (Mandell 1973; Schlichting's mixed-flow form).

    Laminar (Blasius) 1.328/√Re up to ``critical_re``; above, turbulent 0.074 Re^−0.2 − B/Re
    with B = R_c (0.074 R_c^−0.2 − 1.328 R_c^−0.5), continuous at R_c (B ≈ 1740 for 5e5).
    The Reynolds number is held at ≥ :data:`MIN_COMPONENT_RE`.
    """
    re = max(reynolds, MIN_COMPONENT_RE)
    if re <= critical_re:
        return 1.328 / math.sqrt(re)
    b = critical_re * (0.074 * critical_re**-0.2 - 1.328 / math.sqrt(critical_re))
    return 0.074 * re**-0.2 - b / re


def _fin_areas(fin: FinDragGeometry) -> tuple[float, float]:
    """Exposed planform of one fin A_fe, and A_fp = A_fe + ½ d_f c_r (extended to the axis)."""
    a_fe = 0.5 * (fin.root_chord + fin.tip_chord) * fin.span
    return a_fe, a_fe + 0.5 * fin.body_diameter * fin.root_chord


def zero_alpha_drag(geom: DragGeometry, reynolds: float, critical_re: float = CRITICAL_RE) -> float:
    """C_D0: body friction + base + fins + fin-body interference (Mandell 1973)."""
    b = geom.body
    d, lt = b.diameter, b.total_length
    l_cyl = b.body_length - b.nose_length - b.boattail_length  # cylindrical length
    cf_body = skin_friction(reynolds * b.body_length / lt, critical_re)
    # Body friction and pressure drag (Mandell 1973, body drag build-up)
    c_dfb = (
        (1.0 + 60.0 / (lt / d) ** 3 + 0.0025 * l_cyl / d)
        * (2.7 * b.nose_length / d + 4.0 * l_cyl / d + 2.0 * (1.0 - b.base_diameter / d) * b.boattail_length / d)
        * cf_body
    )
    # Base drag: 0.029 (d_b/d)³ / √C_Dfb
    c_db = 0.029 * (b.base_diameter / d) ** 3 / math.sqrt(c_dfb) if c_dfb > 0.0 else 0.0
    c_dfins = 0.0
    for fin in geom.fins:
        c_mean = 0.5 * (fin.root_chord + fin.tip_chord)
        cf_fin = skin_friction(reynolds * c_mean / lt, critical_re)
        a_fe, a_fp = _fin_areas(fin)
        k = 2.0 * cf_fin * (1.0 + 2.0 * fin.thickness / c_mean) * 4.0 * fin.count / (math.pi * d**2)
        c_dfins += k * a_fp + k * (a_fp - a_fe)  # fin friction + fin-body interference
    return c_dfb + c_db + c_dfins


def _alpha_effective(alpha: float) -> float:
    """α as published up to α_D; α_D sin α / sin α_D above (see the module docstring)."""
    a = min(abs(alpha), math.pi / 2.0)
    if a <= DATCOM_ALPHA_MAX:
        return a
    return DATCOM_ALPHA_MAX * math.sin(a) / math.sin(DATCOM_ALPHA_MAX)


def alpha_drag(geom: DragGeometry, alpha: float) -> float:
    """The α-dependent part C_D(α) − C_D0 (Mandell 1973; the α rows of INTAB2)."""
    b = geom.body
    d = b.diameter
    a = _alpha_effective(alpha)
    s = min(b.body_length / d, MAX_FINENESS)
    eta = -0.0002 * s**2 + 0.0174 * s + 0.5332
    delta = 0.0001 * s**3 - 0.005 * s**2 + 0.0815 * s + 0.5298
    body = 2.0 * delta * a**2 + 3.6 * eta * (1.36 * b.body_length - 0.55 * b.nose_length) / (math.pi * d) * a**3
    fins = 0.0
    for fin in geom.fins:
        a_fe, a_fp = _fin_areas(fin)
        r_s = fin.body_diameter / (2.0 * fin.span + fin.body_diameter)
        k_fb = 0.8065 * r_s**2 + 1.1553 * r_s
        k_bf = 0.1935 * r_s**2 + 0.8174 * r_s + 1.0
        ref = math.pi * d**2
        fins += a**2 * (4.8 * fin.count * a_fp / ref + 3.12 * (k_fb + k_bf - 1.0) * 4.0 * fin.count * a_fe / ref)
    return body + fins


def drag_coefficient(geom: DragGeometry, reynolds: float, alpha: float, critical_re: float = CRITICAL_RE) -> float:
    """Incompressible Cd at Reynolds number ``reynolds`` (on L_T) and incidence ``alpha`` rad."""
    return zero_alpha_drag(geom, reynolds, critical_re) + alpha_drag(geom, alpha)


def drag_table(
    parts: tuple[Part, ...] | list[Part],
    alphas: np.ndarray | None = None,
    reynolds: np.ndarray | None = None,
    critical_re: float = CRITICAL_RE,
) -> DragTable:
    """INTAB2: Cd on an (α, Re) grid (defaults :func:`default_alphas`, :func:`default_reynolds`)."""
    a = default_alphas() if alphas is None else np.asarray(alphas, dtype=float)
    re = default_reynolds() if reynolds is None else np.asarray(reynolds, dtype=float)
    geom = drag_geometry(parts)
    cd0 = np.array([zero_alpha_drag(geom, float(r), critical_re) for r in re])
    extra = np.array([alpha_drag(geom, float(x)) for x in a])
    return DragTable(alpha_rad=a, reynolds=re, cd=extra[:, None] + cd0[None, :])
