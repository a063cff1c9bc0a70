"""Physical plausibility checks on a mission, after the schema has passed.

The schema guarantees types and signs; these checks catch designs that cannot exist:
inner diameters at or above outer ones, parts ahead of the nose tip, fins that hang off
the body or are thicker than their root chord, a motor sticking out of the aft end, and
overrides or event times that contradict the rest. Each finding is one Problem with the
key path of the value at fault.
"""

from __future__ import annotations

from rocketsim.errors import Problem
from rocketsim.mission import schema as s
from rocketsim.mission.model import Stage
from rocketsim.rocket import geometry
from rocketsim.rocket import parts as p

#: Slack for positions typed to the millimetre (m).
_TOLERANCE_M = 2e-3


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
    all_parts = tuple(q for st in stages for q in st.parts)
    front, back = _body_extent(all_parts)
    if front == float("inf") and any(st.parts for st in stages):
        problems.append(Problem(source, f"{prefix[0]}.parts", "the rocket has no outer body: give a nose, a tube or a transition with surface = true"))
    for where, stage in zip(prefix, stages):
        problems += _stage_problems(stage, where, source, back)
    if m.staging is not None and m.stages:
        problems += _staging_problems(stages, prefix, source)
    return problems


def _stage_problems(stage: Stage, where: str, source: str, rocket_back: float) -> list[Problem]:
    problems: list[Problem] = []
    if not stage.parts:
        return [Problem(source, f"{where}.parts", "must list at least one part")]
    for i, q in enumerate(stage.parts):
        path = f"{where}.parts[{i}]"
        if q.position < -_TOLERANCE_M:
            problems.append(Problem(source, f"{path}.position", f"part starts {-q.position:g} m ahead of the nose tip; positions are measured aft from the nose tip (>= 0)"))
        if isinstance(q, p.Tube) and q.inner_diameter >= q.outer_diameter:
            problems.append(Problem(source, f"{path}.inner_diameter", f"must be < outer_diameter ({q.outer_diameter:g}), got {q.inner_diameter:g}"))
        if isinstance(q, p.ConeTransition) and q.upstream_diameter == 0 and q.downstream_diameter == 0:
            problems.append(Problem(source, f"{path}.upstream_diameter", "a transition needs a non-zero diameter at one end"))
        if isinstance(q, p.Nose) and q.shape == "power" and q.exponent is None:
            problems.append(Problem(source, f"{path}.exponent", "a power-series nose needs an exponent (0 < n <= 1)"))
        if isinstance(q, p.FinSet):
            problems += _fin_problems(q, path, source, stage.parts)
    if stage.motor is not None:
        motor = stage.motor
        aft = motor.position + motor.motor.length_m
        if aft > rocket_back + _TOLERANCE_M:
            problems.append(Problem(source, f"{where}.motor.position", f"the motor ({motor.motor.length_m:g} m long) would end at {aft:.3f} m, beyond the rocket's aft end at {rocket_back:.3f} m"))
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
    mass = sum(q.mass for q in stage.parts) + (stage.motor.motor.loaded_mass_kg if stage.motor else 0.0)
    if stage.overrides is not None and stage.overrides.mass is not None:
        mass = stage.overrides.mass
    if mass <= 0:
        problems.append(Problem(source, f"{where}.parts", "the stage has no mass: give part masses or overrides.mass"))
    return problems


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


def _staging_problems(stages: list[Stage], prefix: list[str], source: str) -> list[Problem]:
    # An upper stage may reach into the booster (a dart's boattail in the interstage), but
    # a lower stage's body cannot start ahead of the stage above it.
    problems: list[Problem] = []
    for upper, lower, where in zip(stages, stages[1:], prefix[1:]):
        u_front, _ = _body_extent(upper.parts)
        l_front, _ = _body_extent(lower.parts)
        if l_front <= u_front:
            problems.append(Problem(source, f"{where}.parts", f"this stage's body starts at {l_front:.3f} m, not aft of the stage above (which starts at {u_front:.3f} m); list stages top first, positions from the nose tip of the stacked rocket"))
    return problems
