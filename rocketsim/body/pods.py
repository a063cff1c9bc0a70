"""Bodies beside the rocket's axis: side boosters and pods (sets of identical bodies).

A set is ``count`` copies of one body's parts (the body on its own axis, positions from the
rocket's nose tip) whose axes lie ``radial`` m from the rocket's, evenly spaced. Its mass
properties (:func:`set_mass`): ``count`` × the body's airframe; each body adds m r² in roll
and m r²/2 in pitch (the roll average of the parallel-axis terms — exact for ≥ 3 evenly
spaced bodies, the mean of pitch and yaw for 2); the CG stays on the rocket's axis. Its
aerodynamics are added by the build-up (``rocketsim.aero.buildup.side_bodies``).
"""

from __future__ import annotations

from rocketsim.body.mass import MassProperties, airframe_mass_properties


def set_mass(parts, overrides, count: int, radial: float) -> MassProperties:
    """Mass (kg), CG (m from the nose tip) and inertias (kg·m² about the CG) of a set of
    ``count`` bodies of ``parts`` at ``radial`` m from the axis (module docstring)."""
    one = airframe_mass_properties(parts, overrides)
    r2 = radial * radial
    return MassProperties(count * one.mass, one.cg, count * (one.ixx + one.mass * r2 / 2.0),
                          count * (one.izz + one.mass * r2))


def with_pods(airframe: MassProperties, pods) -> MassProperties:
    """``airframe`` with the stage's pods (``Stage.pods``) added (parallel-axis sum)."""
    for pod in pods:
        airframe = combine_mass(airframe, set_mass(pod.parts, pod.overrides, pod.count, pod.radial_position))
    return airframe


def pod_bodies(pods) -> tuple:
    """The pods as side bodies: (one body's parts, count, finish, radial position m)."""
    return tuple((pod.parts, pod.count, pod.finish, pod.radial_position) for pod in pods)


def combine_mass(a: MassProperties, b: MassProperties) -> MassProperties:
    """Mass, CG and inertias of two bodies on one axis (parallel-axis theorem)."""
    mass = a.mass + b.mass
    cg = (a.mass * a.cg + b.mass * b.cg) / mass
    ixx = a.ixx + a.mass * (a.cg - cg) ** 2 + b.ixx + b.mass * (b.cg - cg) ** 2
    return MassProperties(mass, cg, ixx, a.izz + b.izz)
