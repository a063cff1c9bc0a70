"""Weathercocking: the build-up's body lift is the one term that differs from Barrowman's.

In a crosswind the build-up drifts less than Barrowman's normal force (the simple K660
rocket in 5 m/s with Cd fixed: about 6 % less upwind displacement at apogee here). The
build-up's CNα and CP at low Mach are Barrowman's (tests/aero/test_buildup_normal_force.py);
its CNα rises with Mach by Diederich's β (a few per cent below Mach 0.5); and it adds the
body's crossflow lift C_N = K (A_plan/A_ref) sin²α, K = 1.1, at the planform centroid
(OpenRocket technical documentation, §3.2.1 "Effect of body lift", after Galejs and Hoerner
1965 p. 3-11). Barrowman (1967) and RocketPy have no such term.

* Hand calculation: the crossflow term of the simple K660 rocket from its planform,
  integrated here from the tangent-ogive profile (independently of the shapes module).
* The flight: with the body lift removed the build-up's apogee position equals the
  Barrowman path's to 1 %; with it, the rocket turns less into the wind (the lift acts ahead
  of the CG and adds a downwind push), so the apogee lies less far upwind.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from buildup_rockets import simple_k660
from rocketsim.aero.buildup import aero_tables

A_REF = math.pi * 0.102**2 / 4.0


def _ogive_radius(x: np.ndarray, length: float, radius: float) -> np.ndarray:
    """Tangent ogive: arc radius ρ = (R² + L²)/(2R), r(x) = √(ρ² − (L − x)²) + R − ρ."""
    rho = (radius**2 + length**2) / (2.0 * radius)
    return np.sqrt(rho**2 - (length - x) ** 2) + radius - rho


def test_body_lift_of_the_simple_k660_by_hand():
    """A_plan = ∫ 2r dx: nose (trapezoid rule on 20 001 points) + tube 0.102 × 1.20;
    C_N/sin²α = 1.1 A_plan/A_ref, at the centroid ∫ x·2r dx / A_plan."""
    x = np.linspace(0.0, 0.30, 20001)
    r = _ogive_radius(x, 0.30, 0.051)
    nose_area = np.trapezoid(2.0 * r, x)
    nose_moment = np.trapezoid(2.0 * r * x, x)
    tube_area, tube_moment = 0.102 * 1.20, 0.102 * 1.20 * (0.30 + 0.60)
    plan = nose_area + tube_area
    tables = aero_tables(simple_k660())
    assert tables.crossflow_cn == pytest.approx(1.1 * plan / A_REF, rel=1e-4)
    assert tables.crossflow_x == pytest.approx((nose_moment + tube_moment) / plan, rel=1e-4)
    # its size against the linear term at a rail-exit angle of attack of 9.5°
    # (5 m/s across 30 m/s): K·A_plan/A_ref·sin²α over CNα·sin α is about a quarter
    alpha = math.radians(9.5)
    ratio = tables.crossflow_cn * math.sin(alpha) ** 2 / (float(tables.cna[0]) * math.sin(alpha))
    assert 0.2 < ratio < 0.35


MISSION = """
[mission]
name = "simple K660 in a crosswind"
[launch]
rail_length = 3.0
declination = 0.0
bearing = 0.0
site = { latitude = 0.0, longitude = 0.0, altitude = 0.0 }
[atmosphere]
source = "isa"
[rocket]
parts = [
  { type = "nose", shape = "ogive", length = 0.30, diameter = 0.102, mass = 0.3, position = 0.0 },
  { type = "tube", surface = true, length = 1.20, inner_diameter = 0.098, outer_diameter = 0.102, mass = 1.0, position = 0.30 },
  { type = "finset", count = 4, root_chord = 0.20, tip_chord = 0.10, sweep = 0.10, span = 0.10, thickness = 0.004, mass = 0.3, position = 1.30 },
  { type = "point_mass", mass = 1.5, position = 0.6 },
]
motor = { name = "K660", position = 1.05 }
aero = { cd = 0.5 MODEL }
"""


def _upwind_at_apogee(model: str, monkeypatch, drop_body_lift: bool = False) -> float:
    import rocketsim.aero.buildup_model as buildup
    from rocketsim.atmosphere.isa import isa_table
    from rocketsim.atmosphere.table import with_constant_wind
    from rocketsim.flight.events import EventKind
    from rocketsim.flight.fly import fly
    from rocketsim.mission.loader import parse_mission

    if drop_body_lift:
        original = buildup.aero_tables
        monkeypatch.setattr(buildup, "aero_tables",
                            lambda *a, **k: dataclasses.replace(original(*a, **k), crossflow_cn=0.0))
    mission = parse_mission(MISSION.replace("MODEL", model), source="k660.toml")
    leg = fly(mission, atmosphere=with_constant_wind(isa_table(), 5.0, 270.0), safety_checks=False).legs[0]
    monkeypatch.undo()
    # wind from the west (270°): weathercocking carries the apogee west, x < 0
    return -float(leg.event(EventKind.APOGEE).position[0])


def test_the_body_lift_is_the_whole_weathercocking_difference(monkeypatch):
    barrowman = _upwind_at_apogee(', model = "datcom"', monkeypatch)
    buildup = _upwind_at_apogee("", monkeypatch)
    no_lift = _upwind_at_apogee("", monkeypatch, drop_body_lift=True)
    assert barrowman > 100.0
    assert no_lift == pytest.approx(barrowman, rel=0.01)
    assert 0.02 < 1.0 - buildup / barrowman < 0.12
