"""Rocket parts as frozen dataclasses: the eight part types of the toolbox manual §1.2.1,
and the design details (shaped transitions, fin shapes and profiles, launch lugs, rail
buttons, tube fins, streamers) that drive the aerodynamic build-up.

These dataclasses are the one definition of a part: their fields are the part keys of
the mission file (docs/mission.md), whose pydantic schema, the mission writer's keys and
the reference docs are all made from them (:func:`file_keys`; what each key means is
:data:`~rocketsim.values.part_keys.PART_KEY_INFO`).

Conventions, used everywhere in rocketsim:

* SI units only: metres, kilograms, seconds.
* ``position`` is the distance from the nose tip of the complete (stacked) rocket to the
  foremost point of the part, measured aft along the rocket axis (manual §1.2.1).
* ``surface`` says whether a part's outer surface is part of the airframe's outer skin (it
  then enters the body geometry for drag and Barrowman); inner parts carry mass only.
* ``name`` is free text (Rocksim part names, comments); it never affects the physics.
* ``finish`` is a surface roughness height in m (None: the stage's own finish).
* ``cd_override`` (parts with an outer surface) replaces the part's own computed drag —
  its friction, pressure drag and the base or step at its aft end — by this coefficient
  on the rocket's reference area (OpenRocket's component CD override); its normal force
  is kept. The build-up aerodynamics honour it; the toolbox's DATCOM table does not.

The motor is not a part here: it is a :class:`~rocketsim.values.motor.MotorMount` on a
stage, because its mass and inertia vary in time.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from typing import Any, ClassVar, Literal, Union

from rocketsim.values.part_keys import FILE_DEFAULT, IN_FILE, NOT_IN_FILE, PART_KEY_INFO, KeyInfo, file_default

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
    finish: float | None = None
    cd_override: float | None = None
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
    finish: float | None = None
    cd_override: float | None = None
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
    finish: float | None = None
    cd_override: float | None = None
    type: ClassVar[str] = "tube"


@dataclass(frozen=True)
class Transition:
    """A shoulder or boattail between two body diameters (upstream = forward), anywhere
    along the body. ``shape`` is the profile between the two diameters, as
    the nose shapes (``exponent`` only for ``"power"``); ``"conical"`` is the toolbox's
    cone transition. ``finish`` is the roughness height in m (None: the stage's)."""

    upstream_diameter: float
    downstream_diameter: float
    length: float
    mass: float
    position: float
    surface: bool = True
    name: str = ""
    shape: NoseShape = "conical"
    exponent: float | None = None
    finish: float | None = None
    cd_override: float | None = None
    type: ClassVar[str] = "transition"


#: The toolbox's conical transition is a :class:`Transition` with ``shape="conical"``.
ConeTransition = Transition


@dataclass(frozen=True)
class PointMass:
    """A mass at ``radial_position`` m from the axis and ``position`` m from the nose tip."""

    mass: float
    position: float
    radial_position: float = 0.0
    name: str = ""
    type: ClassVar[str] = "point_mass"


DeployEvent = Literal["apogee", "altitude", "ejection", "time"]


@dataclass(frozen=True)
class DeployTrigger:
    """When a recovery device opens (a part's ``deploy`` key).

    * ``"apogee"``: at apogee, plus ``delay`` s;
    * ``"altitude"``: descending through ``altitude`` m above the pad, plus ``delay`` s;
    * ``"ejection"``: the motor's ejection charge — the stage's motor burns out, its own
      ejection delay (the motor's ``delay`` key) passes — then ``delay`` s more;
    * ``"time"``: ``delay`` s after lift-off.
    """

    event: DeployEvent
    altitude: float | None = None
    delay: float = 0.0


@dataclass(frozen=True)
class Parachute:
    """A canopy: drag area ``cd_s`` = Cd·S in m².

    ``role`` is ``"drogue"`` (opens at apogee) or ``"main"`` (opens at the stage's
    ``main_altitude``) when ``deploy`` is None (the toolbox's rule); ``deploy`` names the
    event otherwise. ``lag`` is the time in s from trigger to full drag. ``cd`` and
    ``area`` are kept when the user gave them, for display only.
    """

    cd_s: float = field(metadata=file_default(None))  # the file gives it, or cd and area
    mass: float = field(metadata=file_default(0.0))
    position: float
    role: ParachuteRole = field(metadata=file_default(None))  # the loader assigns the role left out
    lag: float = 0.0
    cd: float | None = None
    area: float | None = None
    name: str = ""
    deploy: DeployTrigger | None = None
    type: ClassVar[str] = "parachute"


#: Surface density of the 80 g/m² polyethylene of Niskanen's streamer tests, kg/m².
STREAMER_REFERENCE_DENSITY = 0.080


def streamer_drag_area(length: float, width: float, surface_density: float = STREAMER_REFERENCE_DENSITY) -> float:
    """Cd·S of a streamer in m² (Niskanen 2009, Appendix "Streamer drag coefficient
    estimation", eqs. for C_D·A_ref and the material correction):

    C_D·A = 0.034 · (l + 1 m) · w · (ρ_m + 25 g/m²) / (105 g/m²),

    a fit to wind-tunnel tests of 4–8 cm × 40–48 cm (and other) strips at 6–12 m/s with
    9.7 % mean error; ``surface_density`` ρ_m in kg/m². Lengths and widths in m.
    """
    return 0.034 * (length + 1.0) * width * (surface_density + 0.025) / 0.105


@dataclass(frozen=True)
class Streamer:
    """A streamer of ``length`` × ``width`` m. Its drag area ``cd_s`` (m²) is ``cd`` × l·w
    when the user gives ``cd``, else Niskanen's estimate (:func:`streamer_drag_area`) with
    the surface density mass/(l·w) (80 g/m² when the mass is 0). Without ``deploy`` it
    opens at apogee, as a drogue or single canopy does (the toolbox's rule)."""

    length: float
    width: float
    mass: float = field(metadata=file_default(0.0))
    position: float
    cd_s: float = field(metadata=NOT_IN_FILE)  # from cd, or Niskanen's estimate
    cd: float | None = None
    lag: float = 0.0
    name: str = ""
    deploy: DeployTrigger | None = None
    role: ParachuteRole = field(default="drogue", metadata=NOT_IN_FILE)
    type: ClassVar[str] = "streamer"


FinShape = Literal["trapezoidal", "elliptical", "freeform"]
FinProfile = Literal["square", "rounded", "airfoil"]


@dataclass(frozen=True)
class FinSet:
    """Set of ``count`` fins (manual §1.2.1 ``finset``).

    ``sweep`` is the axial distance from the root leading edge to the tip leading edge.
    The body diameter at the fins is derived from the body geometry, never typed in.
    ``shape`` ``"trapezoidal"`` uses root_chord, tip_chord, sweep, span; for
    ``"elliptical"`` (root_chord, span) and ``"freeform"`` (``points``: the outline as
    (x, y) in m from the root's leading edge, x aft, y outward, root edge on y = 0) the
    loader fills root_chord and span from the outline and tip_chord/sweep with the
    trapezoid of equal root chord, span, area and area centroid (what the toolbox's
    trapezoid-only methods use). ``profile`` is the edge cross-section (None: the
    aerodynamics' default); ``cant`` in degrees; ``finish`` the roughness height in m.
    """

    count: int
    # The file gives only its shape's planform keys (docs/mission.md); the loader fills the rest.
    root_chord: float = field(metadata=file_default(None))
    tip_chord: float = field(metadata=file_default(None))
    sweep: float = field(metadata=file_default(None))
    span: float = field(metadata=file_default(None))
    thickness: float
    mass: float
    position: float
    name: str = ""
    shape: FinShape = "trapezoidal"
    points: tuple[tuple[float, float], ...] | None = None
    profile: FinProfile | None = None
    cant: float = 0.0
    finish: float | None = None
    cd_override: float | None = None
    type: ClassVar[str] = "finset"


@dataclass(frozen=True)
class LaunchLug:
    """``count`` launch lugs: tubes of ``length`` m on the body's outer surface."""

    length: float
    outer_diameter: float
    inner_diameter: float
    mass: float = field(metadata=file_default(0.0))
    position: float
    count: int = 1
    name: str = ""
    finish: float | None = None
    cd_override: float | None = None
    type: ClassVar[str] = "launch_lug"


@dataclass(frozen=True)
class RailButton:
    """``count`` rail buttons of ``diameter`` m standing ``height`` m off the body;
    ``mass`` is the mass of all of them."""

    count: int = field(metadata=file_default(2))  # a rail needs two
    diameter: float
    height: float
    mass: float = field(metadata=file_default(0.0))
    position: float
    name: str = ""
    cd_override: float | None = None
    type: ClassVar[str] = "rail_button"


@dataclass(frozen=True)
class TubeFins:
    """``count`` tube fins: tubes of ``length`` m lying along the body, touching it,
    evenly spaced around it; ``mass`` is the mass of all of them."""

    count: int
    length: float
    outer_diameter: float
    inner_diameter: float
    mass: float
    position: float
    name: str = ""
    finish: float | None = None
    cd_override: float | None = None
    type: ClassVar[str] = "tube_fins"


RecoveryDevice = Union[Parachute, Streamer]

Part = Union[Nose, Cylinder, Tube, Transition, PointMass, Parachute, Streamer, FinSet, LaunchLug, RailButton, TubeFins]

#: TOML ``type`` string → part class; a literal registry.
PART_TYPES: dict[str, type] = {
    "nose": Nose,
    "cylinder": Cylinder,
    "tube": Tube,
    "transition": Transition,
    "cone_transition": Transition,
    "point_mass": PointMass,
    "parachute": Parachute,
    "streamer": Streamer,
    "finset": FinSet,
    "launch_lug": LaunchLug,
    "rail_button": RailButton,
    "tube_fins": TubeFins,
}

#: Keys of a part class that one of its TOML types leaves out: the toolbox's cone
#: transition has no shape.
LEFT_OUT: dict[str, tuple[str, ...]] = {"cone_transition": ("shape", "exponent")}


@dataclass(frozen=True)
class FileKey:
    """One key of a part table in the mission file: its name, the dataclass field's type
    (``hint``), whether the file must give it, what leaving it out means, and its unit,
    description and range (``info``)."""

    name: str
    hint: Any
    required: bool
    default: Any
    info: KeyInfo


def file_keys(type_name: str) -> tuple[FileKey, ...]:
    """The keys of TOML part type ``type_name`` (besides ``type``), in dataclass field
    order with ``name`` last: what the schema checks, the writer emits and the docs list."""
    cls = PART_TYPES[type_name]
    hints = typing.get_type_hints(cls)
    keys = []
    for f in dataclasses.fields(cls):
        if f.metadata.get(IN_FILE, True) is False or f.name in LEFT_OUT.get(type_name, ()):
            continue
        if FILE_DEFAULT in f.metadata:
            required, default = False, f.metadata[FILE_DEFAULT]
        else:
            required, default = f.default is dataclasses.MISSING, (None if f.default is dataclasses.MISSING else f.default)
        keys.append(FileKey(f.name, hints[f.name], required, default, PART_KEY_INFO[f.name]))
    return tuple(sorted(keys, key=lambda k: k.name == "name"))
