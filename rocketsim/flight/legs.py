"""Fly one configuration from a given state to the ground: rail, ascent, recovery.

A :class:`Leg` is one configuration's whole trajectory as a tuple of segments plus its
events and deployments. ``fly_leg`` strings the phases together the way the toolbox's
``rocketflight`` does (manual §3.1), with events found to the root: rail exit, burnout,
apogee, each recovery device on its trigger (:mod:`rocketsim.flight.recovery`), ground
contact at the pad's altitude.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight import layout
from rocketsim.flight.events import Deployment, Event, EventKind
from rocketsim.flight.layout import P_T_IGNITION, RIGID_BODY
from rocketsim.flight.inputs import NOMINAL, KernelInputs, Perturbation, burn_end_time, kernel_inputs
from rocketsim.flight.phases import TUMBLING_TOLERANCE, Segment, rigid_body
from rocketsim.flight.recovery import MAX_PHASE_S, descend, phase_failure, plan_triggers
from rocketsim.rocket.configuration import Configuration
from rocketsim.warning import FlightWarning

#: Guide length that stands for "no rail" on the pad: the pad holds the rocket, m.
PAD_LUG_M = 0.01


@dataclass(frozen=True, eq=False)
class Leg:
    """One configuration's flight: its segments in time order and its events.

    ``abort`` is None for a flight that reached the ground (or its planned end), else the
    cause in words; the segments flown until then are kept.
    """

    name: str
    config: Configuration
    segments: tuple[Segment, ...]
    events: tuple[Event, ...]
    abort: str | None = None
    deployments: tuple[Deployment, ...] = ()

    def event(self, kind: EventKind) -> Event | None:
        """The first event of ``kind``, or None."""
        return next((e for e in self.events if e.kind == kind), None)


def _event(kind: EventKind, segment: Segment, note: str = "") -> Event:
    return Event(kind, segment.t_end, segment.y_end[0:3], segment.end_velocity(), note)


def _highest(segments: list[Segment]) -> Event:
    """APOGEE event at the highest stored sample of ``segments`` (6-DOF)."""
    best = max(((seg, int(np.argmax(seg.y[:, 2]))) for seg in segments), key=lambda s_i: s_i[0].y[s_i[1], 2])
    seg, i = best
    table = seg.inputs.timetable
    mass = float(np.interp(seg.t[i] - seg.inputs.params[P_T_IGNITION], table[:, 0], table[:, 2]))
    return Event(EventKind.APOGEE, float(seg.t[i]), seg.y[i, 0:3].copy(), seg.y[i, 7:10] / mass)


def initial_state(quaternion: np.ndarray) -> np.ndarray:
    """6-DOF state at rest at the origin with the given attitude."""
    y = np.zeros(13)
    y[3:7] = quaternion
    return y


def mass_at(config: Configuration, t: float) -> float:
    """Configuration mass at flight time t, kg (time table held outside its range)."""
    tt = config.timetable
    return float(np.interp(t - config.ignition_time, tt.time_s, tt.mass_kg))


def motor_stops(config: Configuration, t0: float) -> tuple[float, ...]:
    """Flight times after ``t0`` where the thrust jumps (each motor's ignition and burnout):
    the integrator steps exactly onto them."""
    times = {config.ignition_time, burn_end_time(config)}
    for lit in config.motors:
        if np.isfinite(lit.ignition_s):
            times |= {lit.ignition_s, lit.ignition_s + lit.mount.motor.burn_time_s}
    return tuple(sorted(s for s in times if s > t0))


def ascend(
    config: Configuration,
    inputs: KernelInputs,
    t0: float,
    y0: np.ndarray,
    rail_length: float,
    until: float | None = None,
    tolerance: float = 1.0,
    stop_events: tuple[tuple[int, float, int], ...] = (),
    to_separation: bool = False,
) -> tuple[list[Segment], list[Event], str | None, int | None]:
    """Rail (if any) then free flight to apogee, ground, flight time ``until``, or the first
    of ``stop_events`` (kernel event rows: a separation altitude, an early deployment).

    ``to_separation``: a stack flying to a separation (no powered-phase or coming-down
    special cases; ``until`` or a stop event ends it). Returns the segments, the events, an
    abort cause (None when fine) and the index of the stop event that ended it (or None).
    """
    stops = motor_stops(config, t0)
    segments: list[Segment] = []
    events: list[Event] = []
    stack = to_separation or until is not None
    t, y = t0, y0
    if rail_length <= 0 and y[2] <= 0.0 and not np.any(y[7:10]):
        # Resting on the pad without a rail: the pad still holds the rocket until the
        # thrust beats its weight, modelled as a launch lug of PAD_LUG_M.
        rail_length = PAD_LUG_M
        inputs = inputs.with_params(ON_RAIL=1.0, RAIL_LEN=PAD_LUG_M)
    if rail_length > 0:
        t_end = max(burn_end_time(config), t0) + 2.0
        if until is not None:
            t_end = min(t_end, until)
        rail = rigid_body("rail", inputs, t, y, t_end, [(layout.EVENT_RAIL_TRAVEL, rail_length, 1)], stops, tolerance)
        segments.append(rail)
        if rail.status != layout.STATUS_EVENT:
            if until is not None and rail.t_end >= until:
                return segments, events, None, None
            thrust = float(np.max(config.timetable.thrust_n))
            weight = config.liftoff_mass * 9.80665
            cause = (f"never leaves the {rail_length:g} m rail (peak thrust {thrust:.0f} N against "
                     f"a weight of {weight:.0f} N)") if rail.status == layout.STATUS_T_END else phase_failure(rail, "on the rail")
            return segments, events, cause, None
        events.append(_event(EventKind.RAIL_EXIT, rail))
        t, y = rail.t_end, rail.y_end
    free = inputs.with_params(ON_RAIL=0.0)
    burn_end = burn_end_time(config)
    if rail_length <= 0 and not stack and burn_end > t:
        # A stage set free with its motor still to burn (an upper stage; a booster parted
        # early): fly the burn first, so that the momentary standstill of a separation at
        # apogee is not taken for this stage's apogee.
        powered = rigid_body("powered", free, t, y, burn_end, [(layout.EVENT_ALTITUDE, 0.0, -1), *stop_events], stops,
                             tolerance)
        segments.append(powered)
        if powered.status == layout.STATUS_EVENT:
            if powered.end == 0:
                return segments, [_event(EventKind.GROUND, powered)], None, None
            return segments, events, None, powered.end - 1
        if powered.status != layout.STATUS_T_END:
            return segments, events, phase_failure(powered, "in powered flight"), None
        t, y = powered.t_end, powered.y_end
    if rail_length <= 0 and y[9] < 0.0 and not stack:
        # Already coming down (separated after its apogee, or it peaked under thrust):
        # the apogee is the highest point flown so far; recovery starts from here.
        start = Segment("ascent", RIGID_BODY, np.array([t]), y[None, :].copy(), layout.STATUS_EVENT, 0, inputs=free)
        top = _highest(segments + [start])
        return segments + [start], [top], None, None
    t_end = until if until is not None else t + MAX_PHASE_S
    flight = rigid_body("ascent", free, t, y, t_end,
                        [(layout.EVENT_VERTICAL_MOMENTUM, 0.0, -1), (layout.EVENT_ALTITUDE, 0.0, -1), *stop_events], stops,
                        tolerance)
    segments.append(flight)
    if flight.status == layout.STATUS_T_END and until is not None:
        return segments, events, None, None
    cause = phase_failure(flight, "in powered/coasting flight")
    if cause:
        return segments, events, cause, None
    if flight.end >= 2:
        return segments, events, None, flight.end - 2
    events.append(_event(EventKind.APOGEE if flight.end == 0 else EventKind.GROUND, flight))
    return segments, events, None, None


def burnout_events(config: Configuration, t0: float, t1: float, segments: list[Segment]) -> list[Event]:
    """A BURNOUT event for each lit motor (a cluster once) whose burnout falls in [t0, t1]."""
    out: list[Event] = []
    seen: set[float] = set()
    for lit in config.motors:
        if not np.isfinite(lit.ignition_s):
            continue
        t_b = lit.ignition_s + lit.mount.motor.burn_time_s
        if t0 <= t_b <= t1 and t_b not in seen:
            seen.add(t_b)
            point = _state_at(segments, t_b)
            if point is not None:
                out.append(Event(EventKind.BURNOUT, t_b, point[0], point[1], lit.mount.label))
    return out


def _state_at(segments: list[Segment], t: float) -> tuple[np.ndarray, np.ndarray] | None:
    """(position, ground velocity) at the stored sample nearest t (the integrator steps
    onto every burnout, so a sample lies there)."""
    for seg in segments:
        if seg.kind == RIGID_BODY and seg.t[0] <= t <= seg.t[-1]:
            i = int(np.argmin(np.abs(seg.t - t)))
            table = seg.inputs.timetable
            mass = float(np.interp(seg.t[i] - seg.inputs.params[P_T_IGNITION], table[:, 0], table[:, 2]))
            return seg.y[i, 0:3].copy(), seg.y[i, 7:10] / mass
    return None


@dataclass(frozen=True, eq=False)
class LegSettings:
    """What every leg of one flight flies with.

    ``atmosphere`` the air it flies through; ``site_altitude`` the pad's altitude above
    mean sea level, m (the ground every leg lands on); ``rail_direction`` the unit vector
    up the rail (world frame: east, north, up); ``ballistic_failure`` no canopy opens
    (manual §3.5); ``perturbation`` the Monte Carlo run's draws; ``tolerance`` scales the
    integrator's error tolerances.
    """

    atmosphere: AtmosphereTable
    site_altitude: float
    rail_direction: np.ndarray
    ballistic_failure: bool = False
    perturbation: Perturbation = NOMINAL
    tolerance: float = 1.0

    def kernel_inputs(self, config: Configuration, rail_length: float, y0: np.ndarray) -> KernelInputs:
        """The kernel's inputs for ``config`` starting at state ``y0`` on a rail of
        ``rail_length`` m (0: free flight)."""
        return kernel_inputs(config, self.atmosphere, self.site_altitude, rail_length, self.rail_direction,
                             self.perturbation, y0[0:3])


def fly_leg(
    config: Configuration,
    settings: LegSettings,
    t0: float,
    y0: np.ndarray,
    rail_length: float = 0.0,
    ejection_failed: bool = False,
    name: str | None = None,
) -> tuple[Leg, list[FlightWarning]]:
    """A configuration's whole flight from flight time ``t0`` (s) and 6-DOF state ``y0``:
    the rail (``rail_length`` m; 0 for a stage set free in flight), ascent, then recovery
    (every device on its trigger, :mod:`rocketsim.flight.recovery`; ``ejection_failed``:
    the motor's ejection charge fails, so no device set to open on it does). The leg is
    called ``name``, by default the configuration's (a single stage's leg is ``main``)."""
    tolerance = settings.tolerance
    if settings.ballistic_failure:
        tolerance = min(tolerance, TUMBLING_TOLERANCE)  # a tumbling descent: phases.TUMBLING_TOLERANCE
    inputs = settings.kernel_inputs(config, rail_length, y0)
    triggers = [] if settings.ballistic_failure else plan_triggers(config, ejection_failed)
    early = [tr for tr in triggers if tr.time_s is not None and not tr.never]
    stop_rows = tuple((layout.EVENT_TIME, tr.time_s, 1) for tr in early if tr.time_s > t0)
    segments, events, cause, stopped = ascend(config, inputs, t0, y0, rail_length, tolerance=tolerance,
                                              stop_events=stop_rows)
    warnings: list[FlightWarning] = []
    deployments: tuple[Deployment, ...] = ()
    at_apogee = bool(events) and events[-1].kind == EventKind.APOGEE
    if cause is None and (at_apogee or stopped is not None):
        t, y = segments[-1].t_end, segments[-1].y_end
        result = descend(config, inputs, settings.site_altitude, t, y, triggers, at_apogee,
                         settings.ballistic_failure, settings.perturbation, tolerance)
        segments += result.segments
        events += result.events
        cause = result.cause
        warnings += result.warnings
        deployments = tuple(result.deployments)
    t_last = segments[-1].t_end if segments else t0
    events = sorted(events + burnout_events(config, t0, t_last, segments), key=lambda e: e.time_s)
    leg_name = config.name if name is None else name
    return Leg(leg_name, config, tuple(segments), tuple(events), cause, deployments), warnings
