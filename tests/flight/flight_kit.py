"""Shared pieces of the flight tests (fixtures in conftest.py): a hand-made rocket, its
hand-made motor, and the independent formulas the tests compare the kernel with.

The rocket ("TR1") is a plain 75 mm airframe whose mass, CG and inertia are given as
``overrides`` (docs/mission.md), so every number a test needs is typed here rather than read
back from rocketsim. The motor is a hand-written RASP ``.eng`` (format:
``../shared/reference/motors/README.md``): a fast rise, a flat 400 N for 2.48 s and a
1 ms tail-off, 0.6 kg propellant in a 1.2 kg motor.
"""

from __future__ import annotations

import math

import numpy as np

#: Standard gravity and mean Earth radius the issue fixes for g(h) = G0·(R/(R+h))².
G0 = 9.80665  # m/s² (USSA 1976 / CGPM 1901)
R_EARTH = 6_371_008.8  # m (IUGG mean radius R1)

#: The hand-made motor, RASP .eng: name, Ø mm, length mm, delays, propellant kg, total kg, maker.
ENG_TEXT = """; hand-made test motor for tests/flight (not a real motor)
TST400 54 500 0 0.6 1.2 Test
0.02 400.0
2.50 400.0
2.501 0.0
"""
#: The same curve as (t, F) points, with the implicit (0, 0) start of the format.
CURVE_T = np.array([0.0, 0.02, 2.50, 2.501])
CURVE_F = np.array([0.0, 400.0, 400.0, 0.0])
MOTOR_PROPELLANT = 0.6  # kg
MOTOR_TOTAL = 1.2  # kg
MOTOR_LENGTH = 0.5  # m
MOTOR_POSITION = 1.0  # m, nose tip to the motor's forward end

#: Airframe without motor (overrides): kg, m from the nose tip, kg·m².
AIRFRAME_MASS = 3.0
AIRFRAME_CG = 0.9
AIRFRAME_IXX = 0.8
AIRFRAME_IZZ = 0.005
BODY_DIAMETER = 0.075  # m, the largest diameter (nose base and body tube)
MAIN_CD, MAIN_AREA = 1.2, 1.5  # main canopy Cd and area, m²


def motor_mass_table() -> np.ndarray:
    """Motor mass at each curve point by the manual §10 rule, recomputed here: propellant
    is burnt in proportion to the impulse delivered (trapezoid rule between points)."""
    impulse = np.concatenate(([0.0], np.cumsum(0.5 * (CURVE_F[1:] + CURVE_F[:-1]) * np.diff(CURVE_T))))
    dry = MOTOR_TOTAL - MOTOR_PROPELLANT
    return dry + MOTOR_PROPELLANT * (1.0 - impulse / impulse[-1])


def total_mass(t: float) -> float:
    """Rocket mass at time t (s after ignition): airframe + motor, linear between the
    curve points (INTAB1 is linear in t, PHYSICS §2), held outside."""
    return AIRFRAME_MASS + float(np.interp(t, CURVE_T, motor_mass_table()))


def thrust(t: float) -> float:
    """Thrust at time t, N: the .eng points joined by straight lines, 0 after the curve."""
    return float(np.interp(t, CURVE_T, CURVE_F, right=0.0))


def gravity(h: float) -> float:
    """g(h) = G0·(R/(R+h))², h above mean sea level (inverse square, flat Earth)."""
    return G0 * (R_EARTH / (R_EARTH + h)) ** 2


def reference_area() -> float:
    """π d²/4 of the largest body diameter (PHYSICS §2, LengthAndArea)."""
    return math.pi * BODY_DIAMETER**2 / 4.0


def mission_toml(
    *,
    rail_length: float = 3.0,
    declination: float = 0.0,
    bearing: float = 0.0,
    aero: str = "",
    main_altitude: float = 200.0,
    wind: str = "",
    site_altitude: float = 0.0,
) -> str:
    """TOML text of the TR1 mission (format: docs/mission.md). ``aero`` is the inline table's
    inside, e.g. ``"cd = 0.45"``; ``wind`` likewise, e.g. ``"speed = 5.0, from = 270.0"``."""
    aero_line = f"aero = {{ {aero} }}\n" if aero else ""
    wind_line = f"wind = {{ {wind} }}\n" if wind else ""
    return f"""
[mission]
name = "TR1 test rocket"

[launch]
rail_length = {rail_length}
declination = {declination}
bearing = {bearing}
site = {{ altitude = {site_altitude} }}

[atmosphere]
source = "isa"
{wind_line}
[rocket]
parts = [
  {{ type = "nose", shape = "conical", length = 0.3, diameter = {BODY_DIAMETER}, mass = 0.1, position = 0.0 }},
  {{ type = "tube", surface = true, length = 1.2, inner_diameter = 0.073, outer_diameter = {BODY_DIAMETER}, mass = 0.3, position = 0.3 }},
  {{ type = "finset", count = 3, root_chord = 0.14, tip_chord = 0.07, sweep = 0.04, span = 0.08, thickness = 0.004, mass = 0.05, position = 1.35 }},
  {{ type = "parachute", role = "main", cd = {MAIN_CD}, area = {MAIN_AREA}, mass = 0.0, position = 0.5 }},
]
motor = {{ file = "tst400.eng", position = {MOTOR_POSITION} }}
overrides = {{ mass = {AIRFRAME_MASS}, cg = {AIRFRAME_CG}, ixx = {AIRFRAME_IXX}, izz = {AIRFRAME_IZZ} }}
{aero_line}
[recovery]
main_altitude = {main_altitude}
"""
