"""Rocket parts: the eight part types of the toolbox manual §1.2.1, as frozen dataclasses.

Conventions, used everywhere in rocketsim:

* SI units only: metres, kilograms, seconds.
* ``position`` is the distance from the nose tip of the complete (stacked) rocket to the
  foremost point of the part, measured aft along the rocket axis (manual §1.2.1).
* ``surface`` says whether a part's outer surface is part of the airframe's outer skin (it
  then enters the body geometry for drag and Barrowman); inner parts carry mass only.
* ``name`` is free text (Rocksim part names, comments); it never affects the physics.

The motor is not a part here: it is a :class:`~rocketsim.rocket.motor.MotorMount` on a
stage, because its mass and inertia vary in time.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Literal, Union

NoseShape = Literal["conical", "ogive", "parabolic", "elliptical", "von_karman", "haack", "power"]

ParachuteRole = Literal["drogue", "main"]


@dataclass(frozen=True)
class Nose:
    """Nose cone. ``diameter`` is the base diameter; ``exponent`` only for ``shape="power"``."""

    shape: NoseShape
    length: float
    diameter: float
    mass: float
    position: float = 0.0
    exponent: float | None = None
    name: str = ""
    type: ClassVar[str] = "nose"


@dataclass(frozen=True)
class Cylinder:
    """Solid cylinder (a bulkhead, a payload, an inert motor)."""

    length: float
    diameter: float
    mass: float
    position: float
    surface: bool = False
    name: str = ""
    type: ClassVar[str] = "cylinder"


@dataclass(frozen=True)
class Tube:
    """Thin- or thick-walled tube (body tube, motor mount, coupler)."""

    length: float
    inner_diameter: float
    outer_diameter: float
    mass: float
    position: float
    surface: bool = True
    name: str = ""
    type: ClassVar[str] = "tube"


@dataclass(frozen=True)
class ConeTransition:
    """Conical shoulder or boattail between two body diameters (upstream = forward)."""

    upstream_diameter: float
    downstream_diameter: float
    length: float
    mass: float
    position: float
    surface: bool = True
    name: str = ""
    type: ClassVar[str] = "cone_transition"


@dataclass(frozen=True)
class PointMass:
    """A mass at ``radial_position`` m from the axis and ``position`` m from the nose tip."""

    mass: float
    position: float
    radial_position: float = 0.0
    name: str = ""
    type: ClassVar[str] = "point_mass"


@dataclass(frozen=True)
class Parachute:
    """A canopy (or streamer): drag area ``cd_s`` = Cd·S in m².

    ``role`` is ``"drogue"`` (opens at apogee) or ``"main"`` (opens at the stage's
    ``main_altitude``). ``lag`` is the time in s from trigger to full drag. ``cd`` and
    ``area`` are kept when the user gave them, for display only.
    """

    cd_s: float
    mass: float
    position: float
    role: ParachuteRole
    lag: float = 0.0
    cd: float | None = None
    area: float | None = None
    name: str = ""
    type: ClassVar[str] = "parachute"


@dataclass(frozen=True)
class FinSet:
    """Set of ``count`` trapezoidal fins (manual §1.2.1 ``finset``).

    ``sweep`` is the axial distance from the root leading edge to the tip leading edge.
    The body diameter at the fins is derived from the body geometry, never typed in.
    """

    count: int
    root_chord: float
    tip_chord: float
    sweep: float
    span: float
    thickness: float
    mass: float
    position: float
    name: str = ""
    type: ClassVar[str] = "finset"


Part = Union[Nose, Cylinder, Tube, ConeTransition, PointMass, Parachute, FinSet]

#: TOML ``type`` string → part class; a literal registry, no reflection (STYLE §8).
PART_TYPES: dict[str, type] = {
    "nose": Nose,
    "cylinder": Cylinder,
    "tube": Tube,
    "cone_transition": ConeTransition,
    "point_mass": PointMass,
    "parachute": Parachute,
    "finset": FinSet,
}

