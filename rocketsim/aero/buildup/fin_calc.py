"""Calculator for a fin set: friction, edge pressure drag, junction interference, CNα, CP.

* **Friction** on both sides of every fin, 2N·A, times the section form factor
  1 + 2t/c̄ + 60(t/c̄)⁴ (Hoerner 1965 p. 6-6), at the rocket's Reynolds number and relative
  roughness k/L on the rocket's length (:func:`fin_friction_cf`; OpenRocket technical
  documentation, §3.4.2: "the coefficient is a function of the rocket's Reynolds number").
  A fin's boundary layer does start at its own leading edge, but the finish classes
  (60 µm "regular paint") are OpenRocket's roughness heights, calibrated with the whole-
  rocket rule; taken on a 0.1 m chord the fully-rough 0.032(k/c̄)^0.2 raised fin friction
  by 60–70 % and put every OpenRocket reference design 1–8 % low in apogee (median −4.2 %,
  29 of 29 low; docs/validation.md). With the rocket's length the median is 1.2 %.
* **Edge pressure drag** by profile on the frontal area N·t·s
  (:func:`rocketsim.aero.buildup.fin_aero.edge_pressure_cd`).
* **Fin–body junction interference drag**, Hoerner 1965 ch. 8 (p. 8-10, strut–wall
  junction in a turbulent boundary layer): ΔC_D = 0.75 t/c − 0.0003/(t/c)² per junction on
  t²·q, with the root chord; it vanishes below t/c ≈ 0.074, so ordinary fins (t/c of 2–5 %)
  have none. Parasitic drag.
* **Normal force**: (N/2)(CNα)₁ × fin–fin factor × K_T(B) at the MAC leading edge plus the
  Mach-dependent CP fraction of the MAC (rocketsim.aero.buildup.fin_aero).
"""

from __future__ import annotations

import numpy as np

import rocketsim.aero.buildup.fin_aero as fin_aero
from rocketsim.aero.buildup.calc import ComponentAero, Grid, Reference
from rocketsim.aero.buildup.fin_geometry import Planform, fin_outline, planform
from rocketsim.aero.buildup.friction import fin_form_factor
from rocketsim.values.parts import FinSet

_JUNCTION_A, _JUNCTION_B = 0.75, 0.0003


def junction_interference_cd(thickness: float, root_chord: float) -> float:
    """Hoerner's junction interference ΔC_D on t² (≥ 0) of one fin root."""
    if root_chord <= 0.0 or thickness <= 0.0:
        return 0.0
    tc = thickness / root_chord
    return max(_JUNCTION_A * tc - _JUNCTION_B / tc**2, 0.0)


def fin_friction_cf(grid: Grid, roughness: float, ref: Reference) -> np.ndarray:
    """Mean C_f of a fin's surface, (n_M, n_R): the flat-plate value at the rocket's
    Reynolds number with relative roughness ``roughness``/L, L = the configuration's length
    ``ref.length`` m (OpenRocket technical documentation, §3.4.2; see the module docstring).
    Read-only: the grid's own (:meth:`~rocketsim.aero.buildup.calc.Grid.plate_cf`)."""
    return grid.plate_cf(roughness, ref.length)


def finset_aero(fin: FinSet, body_radius: float, roughness: float, profile: str,
                grid: Grid, ref: Reference, parallel_fins: int | None = None) -> ComponentAero:
    """One fin set's :class:`ComponentAero` (``body_radius`` m at the root, ``roughness`` m;
    ``parallel_fins``: N_tot, the fins of every set overlapping this one, for the fin–fin
    interference factor, :func:`~rocketsim.aero.buildup.fin_aero.fin_count_factor`)."""
    pf: Planform = planform(fin_outline(fin))
    count = int(fin.count)
    thickness = float(fin.thickness)
    cf = fin_friction_cf(grid, roughness, ref)
    wet = 2.0 * count * pf.area * fin_form_factor(thickness, pf.mac)
    friction = grid.full(cf * wet / ref.area)
    frontal = count * thickness * pf.span
    pressure = grid.full(fin_aero.edge_pressure_cd(grid.mach, profile, pf.cos_leading) * frontal / ref.area)
    junction = count * junction_interference_cd(thickness, pf.root_chord) * thickness**2 / ref.area
    k_tb = fin_aero.body_interference(body_radius, pf.span)
    cna = fin_aero.fin_count_factor(count, parallel_fins) * k_tb * fin_aero.single_fin_cna(grid.mach, pf, ref.area)
    xcp = float(fin.position) + pf.mac_x + fin_aero.cp_fraction(grid.mach, pf.aspect_ratio) * pf.mac
    return ComponentAero(
        kind="finset",
        name=fin.name,
        friction=friction,
        pressure=pressure,
        base=grid.zeros(),
        parasitic=grid.full(junction) if junction else grid.zeros(),
        cna=cna,
        xcp=xcp,
        is_fin=True,
    )
