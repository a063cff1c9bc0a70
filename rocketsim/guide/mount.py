"""The motor mount of a mission, which library motors fit it, and where a motor sits in it.

* **The mount** is the tube the mission's motor sits in: of the tubes (inner or body)
  that overlap the motor's length and are wide enough for it, the narrowest (a
  minimum-diameter rocket's body tube is its mount). When no tube holds the motor, the
  aft-most inner tube (``surface = false``) is taken.
* **A motor fits** a mount tube when its diameter is at most :data:`LOOSE_MM` below the
  tube's inner diameter and no more than the loader's fit slack (0.5 mm) above it: a tube
  made for a case size is a little wider than the case (a 98 mm motor in a 99.06 mm tube),
  catalogue diameters are nominal (75 and 76 mm are one case size), and the next smaller
  case size is at least 3 mm narrower (29 and 32 mm). ``diameter_mm`` given by the flyer
  (adapters are the flyer's choice) replaces the tube: motors within
  :data:`DIAMETER_TOLERANCE_MM` of it fit, as ``rocketsim motors --diameter`` finds them.
* **Where it sits**: its aft end where the mission's motor's aft end is (a reload's thrust
  ring rests on the mount's aft end or its retainer, so a shorter motor keeps its nozzle
  where the design has it, with a spacer ahead of it; a longer one reaches further
  forward). A motor longer than the mount is allowed and noted as ``motor_overhang``.

The motor varied is the bottom stage's (a single-stage rocket's only stage): the one lit at
launch, which flies the whole stack off the rail; a staged rocket keeps its upper motors
and its separation and ignition rules as the mission gives them. A cluster, several motors
in the bottom stage, side boosters as the bottom stage or an air-start there are refused
with an :class:`~rocketsim.errors.InputError` saying so (which motor, or how many, a row
stands for would be ambiguous).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from rocketsim.errors import InputError
from rocketsim.values.mission import Mission, Stage
from rocketsim.body import geometry
from rocketsim.values import parts as p
from rocketsim.values.motor import Motor, MotorMount
from rocketsim.warning import FlightWarning

#: With ``--diameter``: a motor within this many mm of it fits (as ``rocketsim motors``).
DIAMETER_TOLERANCE_MM = 1.0
#: A motor this many mm narrower than the mount tube still fits it (the tube's play).
LOOSE_MM = 2.0
#: A motor may be this much wider than the tube's nominal inner diameter (the loader's slack).
TIGHT_MM = 0.5
#: Slack in m when asking whether a tube overlaps the motor (positions typed to the mm).
_OVERLAP_M = 2e-3


@dataclass(frozen=True)
class Mount:
    """The mount motors are fitted to: the tube's name and ``index`` in ``rocket.parts``
    (None when there is no tube), its inner diameter, forward end and length in m
    (from the nose tip), the diameter motors must have in mm (the tube's, or the flyer's
    ``--diameter``), and ``aft_m``: where every motor's aft end is placed."""

    name: str
    index: int | None
    inner_diameter_m: float | None
    position_m: float | None
    length_m: float | None
    diameter_mm: float
    aft_m: float
    #: True when ``diameter_mm`` is the flyer's (``--diameter``), not the tube's.
    given: bool = False

    def as_dict(self) -> dict:
        """JSON-ready description (lengths in m, diameters in mm)."""
        inner = None if self.inner_diameter_m is None else round(self.inner_diameter_m * 1000.0, 3)
        return {"part": self.name, "index": self.index, "inner_diameter_mm": inner, "position_m": self.position_m,
                "length_m": self.length_m, "diameter_mm": self.diameter_mm, "diameter_given": self.given,
                "motor_aft_end_m": self.aft_m}


def guided_stage(mission: Mission) -> tuple[int, Stage]:
    """(index, stage) of the stage whose motor the guide varies: the bottom stage (the only
    one of a single-stage rocket), which must carry one motor on the rocket's axis lit at
    launch; an InputError otherwise."""
    source = mission.source_label
    k = len(mission.stages) - 1
    stage = mission.stages[k]
    where = "rocket" if not mission.is_staged else f"stages[{k}]"
    if stage.is_side_boosters:
        raise InputError.single(source, where, "is a set of side boosters; the motor guide varies the motor of the "
                                "bottom stage on the rocket's axis")
    if not stage.motors:
        raise InputError.single(source, f"{where}.motor", "the bottom stage has no motor (a boosted dart's booster "
                                "must carry one); the motor guide varies the motor lit at launch")
    mount = stage.motors[0]
    if len(stage.motors) != 1 or mount.count != 1 or mount.radial_position > 0.0:
        raise InputError.single(source, f"{where}.motors", "is a cluster or several motors; the motor guide varies one "
                                "motor on the rocket's axis")
    if mount.ignition.event not in ("launch", "time"):
        raise InputError.single(source, f"{where}.motor.ignition", "the bottom stage's motor is an air-start; the "
                                "motor guide varies the motor lit at launch")
    return k, stage


def _tubes(stage: Stage) -> list[tuple[int, p.Tube]]:
    return [(i, q) for i, q in enumerate(stage.parts) if isinstance(q, p.Tube)]


def find_mount(mission: Mission, diameter_mm: float | None = None) -> Mount:
    """The mount of ``mission``'s motor (see the module doc). ``diameter_mm`` replaces the
    tube's inner diameter as the size motors must have. InputError when the mission has
    no tube to fit motors to and no ``diameter_mm`` is given."""
    _, stage = guided_stage(mission)
    mount = stage.motors[0]
    motor = mount.motor
    front, aft = mount.position, mount.position + motor.length_m
    holding = [(i, q) for i, q in _tubes(stage)
               if q.position < aft - _OVERLAP_M and q.position + q.length > front + _OVERLAP_M
               and q.inner_diameter >= motor.diameter_m - TIGHT_MM / 1000.0]
    if holding:
        i, tube = min(holding, key=lambda it: (it[1].inner_diameter, -(it[1].position + it[1].length)))
    else:
        inner = [(i, q) for i, q in _tubes(stage) if not q.surface]
        i, tube = max(inner, key=lambda it: it[1].position + it[1].length) if inner else (None, None)
    if tube is None and diameter_mm is None:
        raise InputError.single(mission.source_label, "rocket.parts", "has no tube around the motor and no inner tube "
                                "(surface = false) to fit motors to; give the motor diameter with --diameter MM")
    given = diameter_mm is not None
    size = diameter_mm if given else round(tube.inner_diameter * 1000.0, 3)
    if tube is None:
        return Mount("", None, None, None, None, size, aft, given)
    return Mount(tube.name or f"parts[{i}]", i, tube.inner_diameter, tube.position, tube.length, size, aft, given)


def fits(motor_diameter_mm: float, mount: Mount) -> bool:
    """True when a motor of this diameter (mm) fits the mount (module doc)."""
    if mount.given:
        return abs(motor_diameter_mm - mount.diameter_mm) <= DIAMETER_TOLERANCE_MM
    return mount.diameter_mm - LOOSE_MM <= motor_diameter_mm <= mount.diameter_mm + TIGHT_MM


def with_motor(mission: Mission, motor: Motor, mount: Mount) -> tuple[Mission, float]:
    """``mission`` flying ``motor`` instead of its own, placed as the module doc says, and
    the motor's position (nose tip → its forward end, m).

    The mount keeps the mission's ejection delay and ignition; the loader's notes about the
    motor (``motor_overhang`` out of the aft end, ``ejection_delay``) are made again for the
    new motor, the mission's other notes kept, so the flight's warnings are those ``fly``
    gives the mission written with this motor.
    """
    from rocketsim.mission.checks import design_warnings

    k, stage = guided_stage(mission)
    position = mount.aft_m - motor.length_m
    new_mount: MotorMount = replace(stage.motors[0], motor=motor, position=position)
    stages = mission.stages[:k] + (replace(stage, motors=(new_mount,)),)
    motor_notes = ("motor_overhang", "ejection_delay")
    notes = tuple(n for n in mission.notes if n.code not in motor_notes)
    notes += tuple(w for w in design_warnings(stages) if w.code in motor_notes)
    return replace(mission, stages=stages, notes=notes), position


def placement_notes(motor: Motor, mount: Mount, position: float, stage: Stage) -> list[FlightWarning]:
    """The guide's own notes on where the motor sits: ``motor_overhang`` when it is longer
    than the mount tube (it reaches ahead of the tube's forward end)."""
    if mount.length_m is None or mount.position_m is None:
        return []
    ahead = mount.position_m - position
    if ahead > _OVERLAP_M:
        return [FlightWarning("motor_overhang", f"the {motor.manufacturer} {motor.code} ({motor.length_m * 1000:.0f} mm) "
                                                f"reaches {ahead * 1000:.0f} mm ahead of its mount {mount.name!r} "
                                                f"({mount.length_m * 1000:.0f} mm long)")]
    return []


def placement_problem(motor: Motor, position: float, stage: Stage) -> str | None:
    """Why the motor cannot sit at ``position`` (None when it can): ahead of the nose tip,
    more than half of it out of the aft end, or its middle inside a tube narrower than it
    (the loader's rules for a motor's place)."""
    if position < -_OVERLAP_M:
        return f"{motor.length_m * 1000:.0f} mm long: it would start ahead of the nose tip"
    out = position + motor.length_m - geometry.body_end(stage.parts)
    if out > motor.length_m / 2.0:
        return f"would stick {out * 1000:.0f} mm out of the aft end, more than half its length"
    middle = position + motor.length_m / 2.0
    for i, q in _tubes(stage):
        if q.position <= middle <= q.position + q.length and motor.diameter_m > q.inner_diameter + TIGHT_MM / 1000.0:
            return (f"does not fit inside parts[{i}] ({q.name or 'a tube'}, inner diameter "
                    f"{q.inner_diameter * 1000:.1f} mm) where its middle lies")
    return None
