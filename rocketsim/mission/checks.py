"""Physical plausibility checks on a mission, after the schema has passed.

The schema guarantees types and signs; these checks catch designs that cannot exist:
inner diameters at or above outer ones, parts ahead of the nose tip, fins that hang off
the body or are thicker than their root chord, a motor sticking out of the aft end, and
overrides or event times that contradict the rest. Each finding is one Problem with the
key path of the value at fault.
"""

from __future__ import annotations

from dataclasses import replace

from rocketsim.errors import Problem
from rocketsim.mission import schema as s
from rocketsim.values.mission import Stage
from rocketsim.body import geometry
from rocketsim.values import parts as p
from rocketsim.values.motor import MotorMount
from rocketsim.warning import FlightWarning

#: Slack for positions typed to the millimetre (m).
_TOLERANCE_M = 2e-3
#: Slack for a motor's diameter against its mount's (m): catalogue diameters are nominal.
_FIT_TOLERANCE_M = 0.5e-3


def _body_extent(parts: tuple[p.Part, ...]) -> tuple[float, float]:
    """Foremost and aftmost axial positions (m) of the outer body (surface parts only);
    (inf, -inf) when the parts have no outer body at all."""
    if not geometry.body_parts(parts):
        return float("inf"), float("-inf")
    return geometry.body_front(parts), geometry.body_end(parts)


def physics_problems(stages: list[Stage], m: s.MissionSchema, source: str) -> list[Problem]:
    """Every physical contradiction in the stages, as Problems."""
    problems: list[Problem] = []
    prefix = ["rocket"] if m.rocket is not None else [f"stages[{i}]" for i in range(len(stages))]
    # The body on the rocket's axis: side boosters' parts lie on their own axes.
    all_parts = tuple(q for st in stages if not st.is_side_boosters for q in st.parts)
    front, back = _body_extent(all_parts)
    if front == float("inf") and any(st.parts for st in stages):
        problems.append(Problem(source, f"{prefix[0]}.parts", "the rocket has no outer body: give a nose, a tube or a transition with surface = true"))
    for where, stage in zip(prefix, stages):
        own_back = _body_extent(stage.parts)[1] if stage.is_side_boosters else back
        problems += _stage_problems(stage, where, source, own_back)
    problems += _side_booster_problems(stages, prefix, source)
    if m.stages:
        problems += _staging_problems(stages, prefix, source)
    problems += _event_problems(stages, prefix, source)
    return problems


def _event_problems(stages: list[Stage], prefix: list[str], source: str) -> list[Problem]:
    """Ignition and separation events that cannot happen (docs/mission.md, ``[[stages]]``)."""
    problems: list[Problem] = []
    bottom = len(stages) - 1
    for k, (stage, where) in enumerate(zip(stages, prefix)):
        for key, mount in motor_keys(stage, where):
            event = mount.ignition.event
            if event == "separation" and k == bottom:
                problems.append(Problem(source, f"{key}.ignition.event", "'separation' means the separation of the stage below; "
                                        "the bottom stage has none (use 'launch', 'burnout' or 'time')"))
            if event == "burnout" and k == bottom and all(m.ignition.event == "burnout" for m in stage.motors):
                problems.append(Problem(source, f"{key}.ignition.event", "'burnout' in the bottom stage is the burnout of its "
                                        "motors lit at launch, and it has none"))
        if stage.separation is not None and stage.separation.event == "burnout" and not stage.motors:
            problems.append(Problem(source, f"{where}.separation.event", "separation on 'burnout' needs a motor in this stage"))
    return problems


def _stage_problems(stage: Stage, where: str, source: str, rocket_back: float) -> list[Problem]:
    problems: list[Problem] = []
    if not stage.parts:
        return [Problem(source, f"{where}.parts", "must list at least one part")]
    for i, q in enumerate(stage.parts):
        path = f"{where}.parts[{i}]"
        if q.position < -_TOLERANCE_M:
            problems.append(Problem(source, f"{path}.position", f"part starts {-q.position:g} m ahead of the nose tip; positions are measured aft from the nose tip (>= 0)"))
        if isinstance(q, (p.Tube, p.LaunchLug, p.TubeFins)) and q.inner_diameter >= q.outer_diameter:
            problems.append(Problem(source, f"{path}.inner_diameter", f"must be < outer_diameter ({q.outer_diameter:g}), got {q.inner_diameter:g}"))
        if isinstance(q, (p.LaunchLug, p.RailButton, p.TubeFins)):
            problems += _on_body_problems(q, path, source, stage.parts)
        if isinstance(q, p.Transition) and q.upstream_diameter == 0 and q.downstream_diameter == 0:
            problems.append(Problem(source, f"{path}.upstream_diameter", "a transition needs a non-zero diameter at one end"))
        if isinstance(q, (p.Nose, p.Transition)) and q.shape == "power" and q.exponent is None:
            problems.append(Problem(source, f"{path}.exponent", "a power-series nose needs an exponent (0 < n <= 1)"))
        if isinstance(q, p.FinSet):
            problems += _fin_problems(q, path, source, stage.parts)
    for key, mount in motor_keys(stage, where):
        if stage.is_side_boosters:
            # a side booster's motors sit on its own axis (written at its radius from the
            # rocket's): check them against its own tubes
            mount = replace(mount, radial_position=abs(mount.radial_position - stage.radial_position), count=1)
        problems += _motor_problems(mount, key, source, stage.parts, rocket_back)
    if stage.overrides is not None and stage.overrides.cg is not None and not (0 <= stage.overrides.cg <= rocket_back + _TOLERANCE_M):
        problems.append(Problem(source, f"{where}.overrides.cg", f"must lie within the rocket (0 … {rocket_back:.3f} m), got {stage.overrides.cg:g}"))
    if stage.aero.xcp is not None and not (0 <= stage.aero.xcp <= rocket_back + _TOLERANCE_M):
        problems.append(Problem(source, f"{where}.aero.xcp", f"must lie within the rocket (0 … {rocket_back:.3f} m), got {stage.aero.xcp:g}"))
    for key in ("cd_mach", "cd_mach_power_on"):
        table = getattr(stage.aero, key)
        if table is not None:
            machs = [row[0] for row in table]
            if len(table) < 2 or any(b <= a for a, b in zip(machs, machs[1:])):
                problems.append(Problem(source, f"{where}.aero.{key}", "needs at least two [Mach, Cd] rows with Mach strictly increasing"))
    mass = sum(q.mass for q in stage.parts) + sum(mt.loaded_mass_kg for mt in stage.motors)
    if stage.overrides is not None and stage.overrides.mass is not None:
        mass = stage.overrides.mass
    if mass <= 0:
        problems.append(Problem(source, f"{where}.parts", "the stage has no mass: give part masses or overrides.mass"))
    return problems


def motor_keys(stage: Stage, where: str) -> list[tuple[str, MotorMount]]:
    """(key path, mount) of each motor of a stage: ``motor`` for one, ``motors[i]`` else."""
    if len(stage.motors) == 1:
        return [(f"{where}.motor", stage.motors[0])]
    return [(f"{where}.motors[{i}]", m) for i, m in enumerate(stage.motors)]


def motor_overhang(mount: MotorMount, rocket_back: float) -> float:
    """How far (m) the motor's aft end sticks out past the rocket's aft end (0 if not)."""
    return max(0.0, mount.position + mount.motor.length_m - rocket_back)


def _motor_problems(mount: MotorMount, key: str, source: str, parts: tuple[p.Part, ...], rocket_back: float) -> list[Problem]:
    motor = mount.motor
    length, aft = motor.length_m, mount.position + motor.length_m
    if mount.position < -_TOLERANCE_M:
        return [Problem(source, f"{key}.position", f"the motor starts {-mount.position:g} m ahead of the nose tip; positions are measured aft from the nose tip (>= 0)")]
    if mount.position >= rocket_back:
        return [Problem(source, f"{key}.position", f"the motor would start at {mount.position:.3f} m, aft of the rocket's aft end at {rocket_back:.3f} m")]
    # A motor may stick out of the aft end (flown rockets do, by a few cm): reported as
    # motor_overhang; more than half its length out is a position typed wrong.
    if aft - rocket_back > length / 2.0:
        return [Problem(source, f"{key}.position", f"the motor ({length:g} m long) would end at {aft:.3f} m, more than half its length beyond the rocket's aft end at {rocket_back:.3f} m")]
    return _mount_fit_problems(mount, key, source, parts)


def _mount_fit_problems(mount: MotorMount, key: str, source: str, parts: tuple[p.Part, ...]) -> list[Problem]:
    """A motor must fit inside every tube around it (all tubes are coaxial), and a cluster's
    motors inside the body."""
    motor = mount.motor
    middle = mount.position + motor.length_m / 2.0
    outer = mount.radial_position + motor.diameter_m / 2.0  # motor's outermost radius
    for i, q in enumerate(parts):
        if not isinstance(q, p.Tube) or not (q.position <= middle <= q.position + q.length):
            continue
        inner = q.inner_diameter / 2.0
        if mount.radial_position > 0.0 and mount.radial_position - motor.diameter_m / 2.0 >= inner:
            continue  # a tube between the motors of a cluster
        if outer > inner + _FIT_TOLERANCE_M:
            what = f"{motor.diameter_m * 1000:.0f} mm motor" + (f"s at {mount.radial_position:g} m from the axis" if mount.radial_position > 0 else "")
            return [Problem(source, f"{key}.name" if motor.code else f"{key}.file",
                            f"the {what} do{'es' if mount.radial_position <= 0 else ''} not fit inside parts[{i}] "
                            f"({q.name or 'a tube'}, inner diameter {q.inner_diameter * 1000:.1f} mm)")]
    return []


def _on_body_problems(q: p.Part, path: str, source: str, parts: tuple[p.Part, ...]) -> list[Problem]:
    front, back = _body_extent(parts)
    length = getattr(q, "length", getattr(q, "diameter", 0.0))
    if q.position < front - _TOLERANCE_M or q.position + length > back + _TOLERANCE_M:
        return [Problem(source, f"{path}.position", f"the {q.type.replace('_', ' ')} ({q.position:g} … {q.position + length:g} m) must lie on the body ({front:g} … {back:g} m)")]
    return []


def _fin_problems(fin: p.FinSet, path: str, source: str, parts: tuple[p.Part, ...]) -> list[Problem]:
    problems: list[Problem] = []
    if fin.thickness >= fin.root_chord:
        problems.append(Problem(source, f"{path}.thickness", f"must be smaller than root_chord ({fin.root_chord:g}), got {fin.thickness:g}"))
    # A tip whose leading edge reaches more than a root chord ahead of the root's leading
    # edge overhangs the body: no real fin of that root chord can carry it.
    if fin.sweep < -fin.root_chord:
        problems.append(Problem(source, f"{path}.sweep", f"the fin tip ({fin.sweep:g} m sweep, {fin.tip_chord:g} m chord) lies beyond what a {fin.root_chord:g} m root chord can carry"))
    front, back = _body_extent(parts)
    if fin.position < front - _TOLERANCE_M or fin.position + fin.root_chord > back + _TOLERANCE_M:
        problems.append(Problem(source, f"{path}.position", f"the fin root ({fin.position:g} … {fin.position + fin.root_chord:g} m) must lie on the body ({front:g} … {back:g} m)"))
    return problems


def _side_booster_problems(stages: list[Stage], prefix: list[str], source: str) -> list[Problem]:
    """Side boosters (``radial_position`` > 0): at least two, evenly spaced (their CG on the
    axis), separating before every stage on the axis (the bottom of the list), and clear
    of the body they ride on."""
    problems: list[Problem] = []
    for k, (stage, where) in enumerate(zip(stages, prefix)):
        if not stage.is_side_boosters:
            if stage.count != 1:
                problems.append(Problem(source, f"{where}.count", "count only goes with radial_position (side boosters)"))
            continue
        if k == 0:
            problems.append(Problem(source, f"{where}.radial_position", "the top stage cannot be a set of side boosters"))
        if stage.count < 2:
            problems.append(Problem(source, f"{where}.count", "side boosters come in evenly spaced sets of 2 or more "
                                    "(count >= 2), so that their CG lies on the rocket's axis"))
        if any(not other.is_side_boosters for other in stages[k + 1:]):
            problems.append(Problem(source, f"{where}.radial_position", "side boosters separate first: list them below "
                                    "every stage on the rocket's axis"))
    return problems


def _staging_problems(stages: list[Stage], prefix: list[str], source: str) -> list[Problem]:
    # An upper stage may reach into the booster (a dart's boattail in the interstage), but
    # a lower stage's body cannot start ahead of the stage above it.
    problems: list[Problem] = []
    for upper, lower, where in zip(stages, stages[1:], prefix[1:]):
        if lower.is_side_boosters:
            continue  # beside the stack, not below it
        u_front, _ = _body_extent(upper.parts)
        l_front, _ = _body_extent(lower.parts)
        if l_front <= u_front:
            problems.append(Problem(source, f"{where}.parts", f"this stage's body starts at {l_front:.3f} m, not aft of the stage above (which starts at {u_front:.3f} m); list stages top first, positions from the nose tip of the stacked rocket"))
    return problems


def design_warnings(stages: list[Stage] | tuple[Stage, ...], prefix: list[str] | None = None) -> list[FlightWarning]:
    """Warnings about the design that are not errors: a motor sticking out of the aft end
    (the note ``motor_overhang``, docs/safety.md)."""
    out: list[FlightWarning] = []
    all_parts = tuple(q for st in stages for q in st.parts)
    _, back = _body_extent(all_parts)
    for i, stage in enumerate(stages):
        where = (prefix or ["rocket"] * len(stages))[i] if prefix else ("rocket" if len(stages) == 1 else f"stages[{i}]")
        if len(stages) > 1 and not geometry.body_parts(stage.parts):
            out.append(FlightWarning("point_mass_stage", f"{where}: stage {stage.name!r} has no outer body (no nose, tube "
                                                         "or transition with surface = true): once it separates it "
                                                         "flies as a point mass, without aerodynamics"))
        for key, mount in motor_keys(stage, where):
            over = motor_overhang(mount, back)
            if over > _TOLERANCE_M:
                out.append(FlightWarning("motor_overhang", f"{key}: the {mount.label} sticks {over * 1000:.0f} mm out of the aft end"))
            out += _delay_warnings(mount, key)
    return out


def _delay_warnings(mount: MotorMount, key: str) -> list[FlightWarning]:
    """An ejection delay the motor's file does not list, or outside the adjustable range it
    gives (``ejection_delay``): some motors' delays are cut in the field (AeroTech RMS), so
    it is a note, not an error."""
    from rocketsim.motors.library import delays_of

    delay = mount.ejection_delay
    if delay is None:
        return []
    delays = delays_of(mount.motor)
    if delay == float("inf"):
        if delays.seconds and not delays.plugged:
            return [FlightWarning("ejection_delay", f"{key}.delay: plugged, but the {mount.label}'s file lists no plugged variant")]
        return []
    if delays.seconds and not delays.allows(delay):
        where = "outside the range the" if delays.adjustable else "not among the delays the"
        return [FlightWarning("ejection_delay", f"{key}.delay: {delay:g} s is {where} {mount.label} "
                                                f"comes with ({delays.shown()})")]
    return []
