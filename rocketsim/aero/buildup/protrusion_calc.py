"""Calculators for launch lugs, rail buttons and tube fins (SI units, A_ref coefficients).

**Launch lug** (Niskanen 2009 §3.4.6, from Hoerner 1965 pp. 5-8 and 3-11): a tube of
length l and outer diameter d parallel to the flow drags like a blunt face,
C = max(1.3 − 0.3 l/d, 1)·0.85 q_stag/q, on A = π(r_o² − r_i² max(1 − l/d, 0)) — a short
ring lets the air through (a wire loop, C ≈ 1.1 on its own area), a lug longer than its
diameter is as good as solid. Plus friction on its outer surface on its own length.

**Rail button**: a pin protruding from the wall, C_D = 0.80 on its side area d·h (Hoerner
1965 p. 5-8), taken as Niskanen's lug of length = diameter: 1.0·0.85 q_stag/q on d·h.

**Tube fins** (OpenRocket's TubeFinSetCalc approach, Niskanen/OpenRocket developers):
* normal force of each tube from Ribner's ring-wing lift (H. S. Ribner, "The ring
  airfoil in nonaxial flow", J. Aeronaut. Sci. 14, 1947, eq. 5):
  CNα·A_ref = 2 (A′/(1 + A′)) π² r_i c, A = 2r_i/c, A′ = 2A/π; CP at the quarter chord
  moving aft with Mach as a fin's (AR = A);
* friction on the tube's outside that the air reaches, at the rocket's Reynolds number as
  a fin's (rocketsim.aero.buildup.fin_calc.fin_friction_cf) (not the arc facing the body inside
  the two tangents from the body axis), less the body surface the tube hides;
* pressure inside: Darcy–Weisbach pipe friction f l/d on the bore (f the larger of the
  laminar 64/Re_d and Swamee & Jain's 1976 explicit Colebrook fit
  0.25/log₁₀²(ε/(3.7d) + 5.74/Re_d^0.9)); the wall's front edge as a blunt face and its
  aft edge as a base; the interstice between tube, body and the tangents as a blunt face
  with a base behind it.
All protrusion pressure drag is *parasitic* in the breakdown; lugs and tubes' outer
friction is *friction*.
"""

from __future__ import annotations

import math

import numpy as np

import rocketsim.aero.buildup.fin_aero as fin_aero
from rocketsim.aero.buildup.calc import ComponentAero, Grid, Reference, no_normal_force
from rocketsim.aero.buildup.fin_calc import fin_friction_cf
from rocketsim.aero.buildup.flow import base_cd, stagnation_cd
from rocketsim.values.parts import LaunchLug, RailButton, TubeFins


def lug_cd_area(length: float, outer_d: float, inner_d: float) -> tuple[float, float]:
    """(C multiplier of 0.85 q_stag/q, reference area m²) of one launch lug."""
    ratio = length / outer_d if outer_d > 0 else 0.0
    mult = max(1.3 - 0.3 * ratio, 1.0)
    area = math.pi * (outer_d**2 - inner_d**2 * max(1.0 - ratio, 0.0)) / 4.0
    return mult, area


def launch_lug_aero(lug: LaunchLug, roughness: float, grid: Grid, ref: Reference) -> ComponentAero:
    """A launch lug (``count`` of them)."""
    count = int(lug.count)
    length, d_o, d_i = float(lug.length), float(lug.outer_diameter), float(lug.inner_diameter)
    mult, area = lug_cd_area(length, d_o, d_i)
    parasitic = grid.full(count * mult * stagnation_cd(grid.mach) * area / ref.area)
    cf = grid.plate_cf(roughness, length)
    friction = grid.full(count * cf * math.pi * d_o * length / ref.area)
    cna, xcp = no_normal_force(grid, float(lug.position) + 0.5 * length)
    zero = grid.zeros()
    return ComponentAero("launch_lug", lug.name, friction, zero, zero, parasitic, cna, xcp)


def rail_button_aero(button: RailButton, grid: Grid, ref: Reference) -> ComponentAero:
    """``count`` rail buttons of ``diameter`` × ``height``."""
    count = int(button.count)
    area = float(button.diameter) * float(button.height)
    parasitic = grid.full(count * stagnation_cd(grid.mach) * area / ref.area)
    cna, xcp = no_normal_force(grid, float(button.position))
    zero = grid.zeros()
    return ComponentAero("rail_button", button.name, zero, zero, zero, parasitic, cna, xcp)


def interstice(body_r: float, tube_r: float) -> tuple[float, float, float]:
    """(exposed outer arc angle of the tube, body arc angle hidden, interstice area m²)
    for a tube of radius ``tube_r`` touching a body of radius ``body_r``."""
    dist = body_r + tube_r
    theta_tube = math.acos(tube_r / dist)  # from the line of centres to the tangent point
    theta_body = 0.5 * math.pi - theta_tube
    kite = math.sqrt(dist**2 - tube_r**2) * tube_r
    area = kite - theta_tube * tube_r**2 - theta_body * body_r**2
    return 2.0 * (math.pi - theta_tube), 2.0 * theta_body, max(area, 0.0)


def pipe_friction_factor(re_d: np.ndarray, roughness: float, bore: float) -> np.ndarray:
    """Darcy friction factor: max(64/Re, Swamee–Jain) (see the module docstring)."""
    re = np.maximum(np.asarray(re_d, dtype=float), 1.0)
    swamee = 0.25 / np.log10(roughness / (3.7 * bore) + 5.74 / re**0.9) ** 2
    return np.maximum(64.0 / re, swamee)


def tube_fins_aero(tubes: TubeFins, body_radius: float, roughness: float, grid: Grid,
                   ref: Reference) -> ComponentAero:
    """``count`` tube fins of ``length`` (chord), ``outer_diameter``, ``inner_diameter``."""
    n, c = int(tubes.count), float(tubes.length)
    r_o, r_i = 0.5 * float(tubes.outer_diameter), 0.5 * float(tubes.inner_diameter)
    arc_out, arc_body, gap = interstice(body_radius, r_o)
    wet = max(c * (arc_out * r_o - arc_body * body_radius), 0.0)
    cf = fin_friction_cf(grid, roughness, ref)
    friction = grid.full(n * cf * wet / ref.area)
    inner = math.pi * r_i**2
    wall = math.pi * (r_o**2 - r_i**2)
    f = pipe_friction_factor(grid.re_per_m * 2.0 * r_i, roughness, 2.0 * r_i) if r_i > 0 else 0.0 * grid.re_per_m
    bore = f * c / (2.0 * r_i) * inner if r_i > 0 else 0.0 * f
    faces = (stagnation_cd(grid.mach) + base_cd(grid.mach))[:, None] * (wall + gap)
    parasitic = grid.full(n * (bore + faces) / ref.area)
    aspect = 2.0 * r_i / c
    a_prime = 2.0 * aspect / math.pi
    cna_one = 2.0 * a_prime / (1.0 + a_prime) * math.pi**2 * r_i * c / ref.area
    cna = np.full(grid.mach.size, n * cna_one)
    xcp = float(tubes.position) + fin_aero.cp_fraction(grid.mach, aspect) * c
    zero = grid.zeros()
    return ComponentAero("tube_fins", tubes.name, friction, zero, zero, parasitic, cna, xcp)
