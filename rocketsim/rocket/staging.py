"""The three configurations of a two-stage rocket (manual §1.2.2), derived, never typed.

From ``[[stages]]`` (top first; positions from the nose tip of the stacked rocket):

* ``combined`` — every part of both stages; the booster motor burns; the upper motor is
  carried as an inert cylinder of its loaded mass and real size (manual §1.2.2). Upper-
  stage skin that the booster's body covers (a dart's boattail inside the interstage)
  is not outer surface while stacked, and the packed canopies are plain mass.
* ``upper`` — the upper stage as given; its motor lights ``ignition_delay`` s after
  separation (no motor: a boosted dart).
* ``booster`` — the booster's parts and its motor (lit at lift-off, so burnt out by any
  separation after burnout — the manual's dry-mass cylinder — and still burning if the
  stages part earlier), re-referenced so that the booster's own front is at 0.

Airframe mass properties are computed per stage (honouring each stage's overrides) and the
combined airframe is their parallel-axis sum, so the three configurations always add up.
"""

from __future__ import annotations

from dataclasses import replace

from rocketsim.errors import InputError
from rocketsim.mission.model import AeroOverrides, MassOverrides, Mission, Recovery
from rocketsim.rocket import geometry
from rocketsim.rocket.configuration import Configuration, build_configuration
from rocketsim.rocket.mass import MassProperties, airframe_mass_properties, part_inertia
from rocketsim.rocket.motor import MotorMount
from rocketsim.rocket.parts import Cylinder, FinSet, Parachute, Part, PointMass

_COVER_TOLERANCE_M = 1e-6


def motor_as_cylinder(mount: MotorMount, loaded: bool) -> Cylinder:
    """The motor of ``mount`` as an inert solid cylinder (loaded or burnt-out mass)."""
    motor = mount.motor
    mass = motor.loaded_mass_kg if loaded else motor.dry_mass_kg
    label = "loaded" if loaded else "burnt-out"
    return Cylinder(motor.length_m, motor.diameter_m, mass, mount.position, surface=False,
                    name=f"{motor.code} motor ({label}, inert)")


def _covered(part: Part, front: float, end: float) -> bool:
    length = part.root_chord if isinstance(part, FinSet) else getattr(part, "length", 0.0)
    return part.position >= front - _COVER_TOLERANCE_M and part.position + length <= end + _COVER_TOLERANCE_M


def _hide_covered(parts: tuple[Part, ...], cover: tuple[Part, ...]) -> tuple[Part, ...]:
    """Upper-stage surface parts that lie inside the booster's body become internal."""
    front, end = geometry.body_front(cover), geometry.body_end(cover)
    out = []
    for q in parts:
        if getattr(q, "surface", False) and not isinstance(q, FinSet) and _covered(q, front, end):
            q = replace(q, surface=False)
        out.append(q)
    return tuple(out)


def _as_mass(parts: tuple[Part, ...]) -> tuple[Part, ...]:
    """Packed canopies ride the stack as mass only (the stack itself never recovers)."""
    return tuple(PointMass(q.mass, q.position, name=q.name) if isinstance(q, Parachute) else q for q in parts)


def _shift(parts: tuple[Part, ...], dx: float) -> tuple[Part, ...]:
    return tuple(replace(q, position=q.position - dx) for q in parts)


def combine_mass(a: MassProperties, b: MassProperties) -> MassProperties:
    """Mass, CG and inertias of two bodies on one axis (parallel-axis theorem)."""
    mass = a.mass + b.mass
    cg = (a.mass * a.cg + b.mass * b.cg) / mass
    ixx = a.ixx + a.mass * (a.cg - cg) ** 2 + b.ixx + b.mass * (b.cg - cg) ** 2
    return MassProperties(mass, cg, ixx, a.izz + b.izz)


def _as_overrides(props: MassProperties) -> MassOverrides:
    return MassOverrides(props.mass, props.cg, props.ixx, props.izz)


def _cylinder_mass(cylinder: Cylinder) -> MassProperties:
    item = part_inertia(cylinder, (cylinder,))
    return MassProperties(item.mass, item.cg, item.i_pitch, item.i_roll)


def staged_configurations(mission: Mission) -> dict[str, Configuration]:
    """``{"combined": …, "upper": …, "booster": …}`` for a two-stage mission.

    Each stage's airframe (its parts with its own overrides, motor excluded) is computed
    once; the stack's airframe is their sum plus the upper motor carried loaded. The
    booster keeps its motor (lit at lift-off), so a separation before burnout hands the
    booster its remaining propellant and thrust, and its masses always add up.
    """
    if len(mission.stages) != 2 or mission.staging is None:
        raise InputError.single(
            mission.source_label, "stages",
            f"rocketsim flies two-stage rockets from a mission file, got {len(mission.stages)} stages; "
            "chain the library's phases for more (see examples/three_stage.py)",
        )
    upper, booster = mission.stages
    staging = mission.staging
    if booster.motor is None:
        raise InputError.single(mission.source_label, "stages[1].motor", "the booster needs a motor")
    upper_air = airframe_mass_properties(upper.parts, upper.overrides)
    booster_air = airframe_mass_properties(booster.parts, booster.overrides)
    stack_air = combine_mass(upper_air, booster_air)
    carried: tuple[Part, ...] = ()
    if upper.motor is not None:
        carried = (motor_as_cylinder(upper.motor, loaded=True),)
        stack_air = combine_mass(stack_air, _cylinder_mass(carried[0]))
    combined_parts = _as_mass(_hide_covered(upper.parts + carried, booster.parts) + booster.parts)
    combined = build_configuration(
        "combined", combined_parts, booster.motor, AeroOverrides(), _as_overrides(stack_air), Recovery(0.0),
    )
    upper_config = build_configuration(
        upper.name, upper.parts, upper.motor, upper.aero, upper.overrides, upper.recovery,
        ignition_time=staging.separation_time + staging.ignition_delay,
    )
    front = geometry.body_front(booster.parts)
    booster_overrides = booster.overrides
    if booster_overrides is not None and booster_overrides.cg is not None:
        booster_overrides = replace(booster_overrides, cg=booster_overrides.cg - front)
    booster_config = build_configuration(
        booster.name, _shift(booster.parts, front), MotorMount(booster.motor.motor, booster.motor.position - front),
        booster.aero, booster_overrides, booster.recovery,
    )
    return {"combined": combined, "upper": upper_config, "booster": booster_config}


def booster_front(mission: Mission) -> float:
    """Distance from the stacked nose tip to the booster's front, m."""
    return geometry.body_front(mission.stages[1].parts)
