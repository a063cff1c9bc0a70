"""Rockets of any number of stages and boosted darts (manual §3.2; docs/mission.md, `[[stages]]`).

The full stack flies off the rail until its bottom stage separates; at that instant the
state splits (:func:`separate`): the separated stage flies on alone to the ground under
its own recovery, and the stack above it flies on as a new configuration until its own
bottom stage separates, and so on, until the top stage flies alone to apogee and down
(one loop over separations, nothing special per stage count; a single-stage rocket is
the loop with no separation).

A separation happens on its event (``burnout`` + delay, ``time``, ``altitude``); if the
stack reaches apogee first, the stages separate there, with a warning. Each piece starts
from the stack's state: the same attitude and angular velocity, its CG at its own place on
the axis with the rigid-body velocity there, so Σ mᵢvᵢ equals the stack's momentum and
Σ (Iᵢω + rᵢ × mᵢvᵢ) its angular momentum. Motors light on their own events, with times
resolved as separations happen (:mod:`rocketsim.rocket.ignition`). Ballistic failure: the
stages still separate, no canopy opens (manual §3.5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketsim.flight import layout
from rocketsim.flight.events import Event, EventKind
from rocketsim.flight.frames import quaternion_to_matrix
from rocketsim.flight.inputs import Perturbation
from rocketsim.flight.legs import Leg, LegSettings, ascend, burnout_events, fly_leg, initial_state, mass_at
from rocketsim.rocket.configuration import Configuration
from rocketsim.rocket.ignition import lit_motors, stage_burnout
from rocketsim.rocket.staging import leg_names, stage_front
from rocketsim.warning import FlightWarning


def _row(config: Configuration, t: float) -> np.ndarray:
    """The configuration's INTAB1 row at flight time t (its own motor clock)."""
    return config.timetable.at(t - config.ignition_time)


def separate(combined: Configuration, stage: Configuration, stage_offset: float, t: float, y: np.ndarray) -> np.ndarray:
    """The 6-DOF state of ``stage`` just after separating from ``combined`` at (t, y).

    ``stage_offset`` is where the stage's own position 0 lies on the stacked rocket's axis
    (m from the stacked nose tip): 0 for the upper stage, the booster's front for it.
    """
    r = quaternion_to_matrix(y[3:7])
    axis = r[:, 2]
    stack, own = _row(combined, t), _row(stage, t)  # columns: t, T, m, Ixx, Iyy, Izz, …, cg
    u = y[7:10] / stack[2]
    omega = r @ ((r.T @ y[10:13]) / stack[3:6])
    # The body axis points to the nose: a CG further aft (larger x) is further down the axis.
    offset = (stack[9] - (own[9] + stage_offset)) * axis
    out = y.copy()
    out[0:3] = y[0:3] + offset
    out[7:10] = own[2] * (u + np.cross(omega, offset))
    out[10:13] = r @ (own[3:6] * (r.T @ omega))
    return out


@dataclass(frozen=True)
class SeparationPoint:
    """Where a stack leg ended: flight time, state, and whether it was the planned event."""

    time_s: float
    state: np.ndarray
    planned: bool


def _retimed(config: Configuration, mission, separations: dict[int, float], stages, perturbation: Perturbation,
             offsets=None) -> Configuration:
    """``config`` with its motors timed by the separations known now (and the run's
    failed ignitions and per-motor thrust multipliers)."""
    return config.with_motors(lit_motors(mission, separations, stages, perturbation.unlit_motors, offsets,
                                         perturbation.relative_thrust()))


def _fly_stack(prepared, k: int, config: Configuration, settings: LegSettings, t0: float, y0: np.ndarray,
               rail_length: float, separations: dict[int, float],
               warnings: list[FlightWarning]) -> tuple[Leg, SeparationPoint | None]:
    """Fly the stack of stages 0 … k from flight time ``t0`` (s) and state ``y0`` (on a rail
    of ``rail_length`` m, 0 once in flight) until stage k separates (or it fails); its
    warnings are appended to ``warnings``."""
    mission = prepared.mission
    sep = mission.stages[k].separation
    unlit = settings.perturbation.unlit_motors
    tolerance = settings.tolerance
    inputs = settings.kernel_inputs(config, rail_length, y0)
    until, stop_rows = None, ()
    if sep.event == "time":
        until = float(sep.time) + sep.delay
    elif sep.event == "burnout":
        t_b = stage_burnout(mission, separations, k, unlit)
        until = t_b + sep.delay if math.isfinite(t_b) else None
    else:
        stop_rows = ((layout.EVENT_ALTITUDE, float(sep.altitude), 1),)
    if until is not None and until <= t0:
        until = t0 + 1e-9  # due already (a burnout before this stack flew)
    segments, events, cause, stopped = ascend(config, inputs, t0, y0, rail_length, until=until,
                                              tolerance=tolerance, stop_events=stop_rows, to_separation=True)
    if cause is None and stopped is not None and sep.delay > 0.0:
        # Climbing through the separation altitude: the stages part ``delay`` s later.
        t_cross, y_cross = segments[-1].t_end, segments[-1].y_end
        more, more_events, cause, _ = ascend(config, inputs, t_cross, y_cross, 0.0,
                                             until=t_cross + sep.delay, tolerance=tolerance, to_separation=True)
        segments += more
        events += more_events
    last = events[-1].kind if events else None
    t_end = segments[-1].t_end if segments else t0
    events = sorted(list(events) + burnout_events(config, t0, t_end, segments), key=lambda e: e.time_s)
    if cause is None and last == EventKind.GROUND:
        cause = "the stacked rocket hit the ground before separation"
    if cause is not None:
        return Leg(config.name, config, tuple(segments), tuple(events), cause), None
    t, y = segments[-1].t_end, segments[-1].y_end
    planned = last != EventKind.APOGEE
    if not planned:
        warnings.append(FlightWarning(
            "separation_at_apogee", f"the stack {config.name} reached apogee at {t:.2f} s before stage "
            f"{mission.stages[k].name!r} separated ({sep.event}); the stages separate at apogee", t))
    burnout = stage_burnout(mission, separations, k, unlit)
    if math.isfinite(burnout) and t < burnout - 1e-9:
        warnings.append(FlightWarning(
            "separation_before_burnout", f"stage {mission.stages[k].name!r} separates at {t:.2f} s, while its motor "
            f"still burns (burnout at {burnout:.2f} s)", t))
    velocity = y[7:10] / mass_at(config, t)
    events.append(Event(EventKind.SEPARATION, t, y[0:3].copy(), velocity, mission.stages[k].name))
    return Leg(config.name, config, tuple(segments), tuple(events)), SeparationPoint(t, y, planned)


def fly_stages(prepared, settings: LegSettings, attitude: np.ndarray) -> tuple[tuple[Leg, ...], list[FlightWarning]]:
    """Fly a prepared mission of any number of stages from the pad, its rocket at rest in
    the launch ``attitude`` (scalar-first quaternion, body to world). One stage: the loop
    over separations is empty and the stage flies alone from the rail. Returns the legs —
    the stacks from the full one up, then each stage from the top — and the warnings."""
    mission = prepared.mission
    configs = prepared.configurations
    n = len(mission.stages)
    perturbation = settings.perturbation
    stage_leg = leg_names(mission)  # k → name of stage k's own leg (its configuration's key)
    warnings: list[FlightWarning] = []
    separations: dict[int, float] = {}
    stack_legs: list[Leg] = []
    stage_legs: dict[int, Leg] = {}
    t, y = 0.0, initial_state(attitude)
    rail = mission.launch.rail_length
    names = prepared.stack_names  # k → name of the stack of stages 0 … k
    for k in range(n - 1, 0, -1):
        config = _retimed(configs[names[k]], mission, separations, range(k + 1), perturbation)
        leg, point = _fly_stack(prepared, k, config, settings, t, y, rail, separations, warnings)
        stack_legs.append(leg)
        if point is None:
            failed = "the stacked rocket failed before separation"
            for j in range(k, -1, -1):
                stage_legs[j] = Leg(stage_leg[j], configs[stage_leg[j]], (), (), failed)
            break
        t, y, rail = point.time_s, point.state, 0.0
        separations[k] = t
        lower = _retimed(configs[stage_leg[k]], mission, separations, [k], perturbation,
                         {k: stage_front(mission, k)})
        y_lower = separate(config, lower, stage_front(mission, k), t, y)
        stage_legs[k], more = fly_leg(lower, settings, t, y_lower, 0.0, k in perturbation.failed_ejections,
                                      stage_leg[k])
        warnings += more
        above = names[k - 1] if k - 1 >= 1 else stage_leg[0]
        next_config = _retimed(configs[above], mission, separations, range(k), perturbation)
        y = separate(config, next_config, 0.0, t, y)
    else:
        # The top stage alone (a single-stage rocket: from the rail, the loop above empty).
        top = _retimed(configs[stage_leg[0]], mission, separations, [0], perturbation)
        stage_legs[0], more = fly_leg(top, settings, t, y, rail, 0 in perturbation.failed_ejections, stage_leg[0])
        warnings += more
    return tuple(stack_legs) + tuple(stage_legs[j] for j in range(n)), warnings
