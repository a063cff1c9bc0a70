"""The configurations of a staged rocket (manual §1.2.2), derived, never typed.

From ``[[stages]]`` (top first, indices 0 … N − 1; positions from the nose tip of the
stacked rocket) one function builds every configuration that flies
(the stack above a separation, applied repeatedly, not named cases; a single-stage
mission is the case of one stage and no stack):

* the **stack** of stages 0 … k (k ≥ 1), flown until stage k separates: every part of
  those stages; an upper stage's skin that a lower stage's body covers (a dart's boattail
  inside the interstage) is not outer surface while stacked, and packed canopies are plain
  mass (the stack itself never recovers); every motor of those stages with its ignition
  time — a motor not lit yet is carried at its loaded mass (the manual's inert cylinder);
* **stage k alone** after its separation: its parts and motors re-referenced so that its own
  front is at 0 (stage 0, the top, keeps the stack's origin), flown to the ground under its
  own recovery. A booster that parts before burnout keeps its remaining propellant and
  thrust, so the masses always add up.

Airframe mass properties are computed per stage (honouring each stage's overrides) and a
stack's airframe is their parallel-axis sum. A stack flies the aerodynamic model of its
bottom stage (the one whose motor usually flies it); per-stage ``cd``/``cna``/``xcp``
overrides describe a stage alone and are not applied to stacks.

Side boosters (a stage with ``radial_position`` > 0, OpenRocket's parallel stage): in a
stack their parts are not on the rocket's axis, so they add mass (``count`` copies at the
radius, :func:`side_booster_mass`) and, in the build-up, their own aerodynamics beside the
body, not body geometry; once separated the set flies on as one body (its ``count``
boosters together, the CG on the axis).

Names (:mod:`rocketsim.values.stage_roles`): an unnamed two-stage mission keeps the
toolbox's ``combined``, ``upper`` and ``booster``; otherwise a stack is called by its
stages' names joined with ``+`` (``sustainer+booster``) and each stage by its own name; a
single stage's leg is ``main``.
"""

from __future__ import annotations

from dataclasses import replace

from rocketsim.values import stage_roles
from rocketsim.values.mission import AeroOverrides, MassOverrides, Mission, Recovery
from rocketsim.body import geometry
from rocketsim.rocket.configuration import Configuration, build_configuration
from rocketsim.rocket.ignition import lit_motors, separation_plan
from rocketsim.body.mass import MassProperties, airframe_mass_properties
from rocketsim.values.parts import FinSet, Parachute, Part, PointMass, Streamer
from rocketsim.body.pods import combine_mass, pod_bodies, set_mass, with_pods

_COVER_TOLERANCE_M = 1e-6


def _covered(part: Part, front: float, end: float) -> bool:
    length = part.root_chord if isinstance(part, FinSet) else getattr(part, "length", 0.0)
    return part.position >= front - _COVER_TOLERANCE_M and part.position + length <= end + _COVER_TOLERANCE_M


def _hide_covered(parts: tuple[Part, ...], cover: tuple[Part, ...]) -> tuple[Part, ...]:
    """Upper-stage surface parts that lie inside the lower stages' body become internal."""
    if not geometry.body_parts(cover):
        return parts
    front, end = geometry.body_front(cover), geometry.body_end(cover)
    out = []
    for q in parts:
        if getattr(q, "surface", False) and not isinstance(q, FinSet) and _covered(q, front, end):
            q = replace(q, surface=False)
        out.append(q)
    return tuple(out)


def _as_mass(parts: tuple[Part, ...]) -> tuple[Part, ...]:
    """Packed canopies ride the stack as mass only (the stack itself never recovers)."""
    return tuple(PointMass(q.mass, q.position, name=q.name) if isinstance(q, (Parachute, Streamer)) else q
                 for q in parts)


def _shift(parts: tuple[Part, ...], dx: float) -> tuple[Part, ...]:
    return tuple(replace(q, position=q.position - dx) for q in parts)


def _as_overrides(props: MassProperties) -> MassOverrides:
    return MassOverrides(props.mass, props.cg, props.ixx, props.izz)


def side_booster_mass(stage) -> MassProperties:
    """The mass properties of a set of side boosters (:func:`rocketsim.body.pods.set_mass`)."""
    return set_mass(stage.parts, stage.overrides, stage.count, stage.radial_position)


def stage_airframe(stage) -> MassProperties:
    """A stage's airframe, its side-booster copies or its pods included."""
    base = side_booster_mass(stage) if stage.is_side_boosters else airframe_mass_properties(stage.parts, stage.overrides)
    return with_pods(base, stage.pods)


def stage_front(mission: Mission, k: int) -> float:
    """Distance from the stacked nose tip to stage k's front (its own origin), m; 0 for the top."""
    return 0.0 if k == 0 else geometry.body_front(mission.stages[k].parts)


def stack_name(mission: Mission, k: int) -> str:
    """Name of the stack of stages 0 … k (:func:`rocketsim.values.stage_roles.stack_name`)."""
    return stage_roles.stack_name([st.name for st in mission.stages], k, mission.unnamed_stages)


def leg_names(mission: Mission) -> tuple[str, ...]:
    """The name of each stage's own leg (and configuration key), top first
    (:func:`rocketsim.values.stage_roles.leg_names`: ``main`` for a single stage)."""
    return stage_roles.leg_names([st.name for st in mission.stages])


def stack_configuration(mission: Mission, k: int, separations: dict[int, float], unlit=()) -> Configuration:
    """The stack of stages 0 … k (k ≥ 1), its motors timed by the separations of the stages
    below it (those in ``separations`` with index > k): a motor that lights on this stack's
    own separation or later is carried loaded."""
    separations = {j: t for j, t in separations.items() if j > k}
    stages = mission.stages[: k + 1]
    airframe = stage_airframe(stages[0])
    for st in stages[1:]:
        airframe = combine_mass(airframe, stage_airframe(st))
    axial = [st for st in stages if not st.is_side_boosters]
    parts: tuple[Part, ...] = ()
    for j, st in enumerate(axial):
        below = tuple(q for lower in axial[j + 1:] for q in lower.parts)
        parts += _hide_covered(st.parts, below) if below else st.parts
    side = tuple((_as_mass(st.parts), st.count, st.finish, st.radial_position) for st in stages if st.is_side_boosters)
    side += tuple(body for st in stages for body in pod_bodies(st.pods))
    bottom = axial[-1]
    return build_configuration(
        stack_name(mission, k), _as_mass(parts), lit_motors(mission, separations, range(k + 1), unlit),
        AeroOverrides(model=bottom.aero.model, cd_scale=bottom.aero.cd_scale), _as_overrides(airframe), Recovery(0.0), finish=bottom.finish,
        side_boosters=side,
    )


def stage_configuration(mission: Mission, k: int, separations: dict[int, float] | None = None,
                        unlit=()) -> Configuration:
    """Stage k flying alone, re-referenced to its own front (the top stage keeps 0); its
    motors timed by ``separations`` (default: those known before flight,
    :func:`~rocketsim.rocket.ignition.separation_plan`). ``stage_configuration(mission, 0)``
    of a single-stage mission is its rocket, motors lit as their ignition events say."""
    if separations is None:
        separations = separation_plan(mission)
    stage = mission.stages[k]
    front = stage_front(mission, k)
    overrides = stage.overrides
    if overrides is not None and overrides.cg is not None and front:
        overrides = replace(overrides, cg=overrides.cg - front)
    parts = _shift(stage.parts, front) if front else stage.parts
    motors = lit_motors(mission, separations, [k], unlit, offsets={k: front})
    if stage.is_side_boosters:
        # the set flies on as one body: all its boosters' mass, each booster's aerodynamics
        mass = side_booster_mass(replace(stage, parts=parts, overrides=overrides))
        return build_configuration(stage.name, parts, motors, stage.aero, _as_overrides(mass), stage.recovery,
                                   finish=stage.finish, aero_count=stage.count)
    if stage.pods:
        pods = tuple(replace(pod, parts=_shift(pod.parts, front) if front else pod.parts) for pod in stage.pods)
        mass = with_pods(airframe_mass_properties(parts, overrides), pods)
        return build_configuration(stage.name, parts, motors, stage.aero, _as_overrides(mass), stage.recovery,
                                   finish=stage.finish, side_boosters=pod_bodies(pods))
    return build_configuration(stage.name, parts, motors, stage.aero, overrides, stage.recovery, finish=stage.finish)


def staged_configurations(mission: Mission, separations: dict[int, float] | None = None) -> dict[str, Configuration]:
    """Every configuration of a mission by name: the stacks, bottom-most first, then each
    stage top first (``combined``, ``upper``, ``booster`` for an unnamed two-stage rocket;
    a single-stage mission's one stage, no stack). Motors are timed by ``separations`` (default: the separations known before
    flight, :func:`~rocketsim.rocket.ignition.separation_plan`)."""
    plan = separation_plan(mission) if separations is None else separations
    n = len(mission.stages)
    configs = {stack_name(mission, k): stack_configuration(mission, k, plan) for k in range(n - 1, 0, -1)}
    configs.update({leg: stage_configuration(mission, k, plan) for k, leg in enumerate(leg_names(mission))})
    return configs

