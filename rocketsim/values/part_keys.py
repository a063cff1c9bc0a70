"""What each part key of a mission file means: its unit, its allowed range and a one-line
description, in one table beside the part dataclasses (:mod:`rocketsim.values.parts`).

The part dataclasses are the one definition of a part: their fields are the TOML keys,
in the order the mission writer emits them and docs/mission.md lists them (``type``
first, ``name`` last), with the dataclass's own types and defaults. This table adds what
a field means (the same for every part type that has the key: a ``length`` is bounded
and described alike on a nose and on a tube), and :func:`file_default` /
:data:`NOT_IN_FILE` mark, on a dataclass field, where the mission file differs from the
resolved part (a parachute's ``mass`` may be left out, meaning 0; a streamer's ``cd_s`` is
computed, never typed in). The mission schema (:mod:`rocketsim.mission.schema`) builds its
pydantic part models from both; this module imports neither rocketsim nor pydantic.

Units are SI; angles in degrees.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Mapping

# Bounds that no rocket reaches, so that a typo (1e300 for 0.3) is an input error rather
# than an overflow deep in the mass properties or the kernel.
MAX_LENGTH_M = 100.0      # a part's length, diameter, span, ...
MAX_POSITION_M = 1000.0   # a position along the axis
MAX_MASS_KG = 1.0e5
MAX_TIME_S = 1.0e4        # delays, event times


@dataclass(frozen=True)
class Bounds:
    """The allowed range of a number: ``gt``/``ge`` below, ``lt``/``le`` above (None: no
    bound); ``finite`` refuses NaN and infinities (for floats)."""

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    finite: bool = True


LENGTH = Bounds(gt=0, le=MAX_LENGTH_M)
NONNEGATIVE_LENGTH = Bounds(ge=0, le=MAX_LENGTH_M)
SIGNED_LENGTH = Bounds(ge=-MAX_LENGTH_M, le=MAX_LENGTH_M)
POSITION = Bounds(ge=-MAX_POSITION_M, le=MAX_POSITION_M)
MASS = Bounds(ge=0, le=MAX_MASS_KG)
DURATION = Bounds(ge=0, le=MAX_TIME_S)
POSITIVE = Bounds(gt=0)
#: Fins, lugs, buttons: more than 16 of one is no real design.
COUNT = Bounds(ge=1, le=16)


@dataclass(frozen=True)
class KeyInfo:
    """A part key's unit ("" for none), one-line description and allowed range (None: the
    type alone says it); ``items`` is the (fewest, most) entries of a list key."""

    unit: str
    doc: str
    bounds: Bounds | None = None
    items: tuple[int, int] | None = None


#: Every part key, by name.
PART_KEY_INFO: dict[str, KeyInfo] = {
    "type": KeyInfo("", "the part type"),
    "shape": KeyInfo("", "the shape"),
    "exponent": KeyInfo("", 'power-law exponent (shape = "power")', POSITIVE),
    "length": KeyInfo("m", "length along the axis", LENGTH),
    "diameter": KeyInfo("m", "outer diameter", LENGTH),
    "inner_diameter": KeyInfo("m", "inner diameter", NONNEGATIVE_LENGTH),
    "outer_diameter": KeyInfo("m", "outer diameter", LENGTH),
    "upstream_diameter": KeyInfo("m", "diameter at the front", NONNEGATIVE_LENGTH),
    "downstream_diameter": KeyInfo("m", "diameter at the back", NONNEGATIVE_LENGTH),
    "mass": KeyInfo("kg", "mass of the part", MASS),
    "position": KeyInfo("m", "nose tip of the complete rocket to the part's foremost point", POSITION),
    "radial_position": KeyInfo("m", "distance from the rocket's axis", NONNEGATIVE_LENGTH),
    "surface": KeyInfo("", "true: part of the outer skin (has drag)"),
    "name": KeyInfo("", "a label for tables and plots"),
    "finish": KeyInfo("m (a number) or a class", "this part's surface finish (default: the rocket's)"),
    "cd_override": KeyInfo("— (on the reference area)", "a constant drag coefficient that replaces this part's "
                           "computed drag (see Drag overrides above)", Bounds(ge=0, le=100)),
    "role": KeyInfo("", "drogue (opens at apogee) or main (opens at [recovery] main_altitude)"),
    "cd": KeyInfo("", "drag coefficient", Bounds(gt=0, le=10)),
    "area": KeyInfo("m²", "canopy reference area", Bounds(gt=0, le=1.0e4)),
    "cd_s": KeyInfo("m²", "drag area Cd·S instead of cd and area", Bounds(gt=0, le=1.0e4)),
    "lag": KeyInfo("s", "time from trigger to full drag", DURATION),
    "deploy": KeyInfo("", "when the device opens (default: the toolbox's rule)"),
    "width": KeyInfo("m", "streamer width", LENGTH),
    "count": KeyInfo("", "how many", COUNT),
    "root_chord": KeyInfo("m", "root chord", LENGTH),
    "tip_chord": KeyInfo("m", "tip chord", NONNEGATIVE_LENGTH),
    "sweep": KeyInfo("m", "leading-edge sweep distance, root to tip", SIGNED_LENGTH),
    "span": KeyInfo("m", "fin span (height) from the body", LENGTH),
    "points": KeyInfo("m", "outline [x, y] from the root's leading edge, x aft, y outward", SIGNED_LENGTH, items=(3, 1000)),
    "thickness": KeyInfo("m", "fin thickness", LENGTH),
    "profile": KeyInfo("", "fin cross-section"),
    # No finite-only flag here (as ever): NaN is refused by the range itself.
    "cant": KeyInfo("deg", "fin cant angle", Bounds(ge=-15, le=15, finite=False)),
    "height": KeyInfo("m", "button height", LENGTH),
}

#: Field-metadata keys (see :func:`file_default`, :data:`NOT_IN_FILE`).
FILE_DEFAULT = "file_default"
IN_FILE = "in_file"


def file_default(value: Any) -> Mapping[str, Any]:
    """Field metadata: the mission file may leave this key out, meaning ``value`` (the
    resolved part still needs the field: the loader fills it in)."""
    return MappingProxyType({FILE_DEFAULT: value})


#: Field metadata: a field the loader computes, not a key of the mission file.
NOT_IN_FILE: Mapping[str, Any] = MappingProxyType({IN_FILE: False})
