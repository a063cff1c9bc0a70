"""Fly one configuration from a given state to the ground: rail, ascent, recovery.

A :class:`Leg` is one configuration's whole trajectory as a tuple of segments plus its
events. ``fly_leg`` strings the phases together the way the toolbox's ``rocketflight``
does (manual §3.1), with events found to the root: rail exit, apogee, drogue at apogee,
main at ``main_altitude`` above the pad, ground contact at the pad's altitude.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight import integrator as ig
from rocketsim.flight.events import Event, EventKind
from rocketsim.flight.layout import P_T_IGNITION
from rocketsim.flight.inputs import NOMINAL, KernelInputs, Perturbation, burn_end_time, kernel_inputs
from rocketsim.flight.phases import Segment, descent_inputs, rigid_body, under_canopy
from rocketsim.rocket.configuration import Configuration

#: Guide length that stands for "no rail" on the pad: the pad holds the rocket, m.
PAD_LUG_M = 0.01
#: Longest a single phase may last before the flight is declared failed, s.
MAX_PHASE_S = 6 * 3600.0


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


def _failure(segment: Segment, what: str) -> str | None:
    if segment.status in (ig.STATUS_EVENT,):
        return None
    if segment.status == ig.STATUS_NON_FINITE:
        return f"{what}: the state became non-finite at t = {segment.t_end:.3f} s"
    if segment.status == ig.STATUS_MAX_STEPS:
        return f"{what}: the integrator took too many steps (stopped at t = {segment.t_end:.3f} s)"
    if segment.status == ig.STATUS_STEP_UNDERFLOW:
        return f"{what}: the step size collapsed at t = {segment.t_end:.3f} s"
    return f"{what}: no event after {segment.t_end - segment.t[0]:.0f} s"


def initial_state(quaternion: np.ndarray) -> np.ndarray:
    """6-DOF state at rest at the origin with the given attitude."""
    y = np.zeros(13)
    y[3:7] = quaternion
    return y


def mass_at(config: Configuration, t: float) -> float:
    """Configuration mass at flight time t, kg (time table held outside its range)."""
    tt = config.timetable
    return float(np.interp(t - config.ignition_time, tt.time_s, tt.mass_kg))


def ascend(
    name: str,
    config: Configuration,
    inputs: KernelInputs,
    t0: float,
    y0: np.ndarray,
    rail_length: float,
    until: float | None = None,
    tolerance: float = 1.0,
) -> tuple[list[Segment], list[Event], str | None]:
    """Rail (if any) then free flight to apogee, ground, or flight time ``until``.

    Returns the segments, the events, and an abort cause (None when fine).
    """
    stops = tuple(s for s in (config.ignition_time, burn_end_time(config)) if s > t0)
    segments: list[Segment] = []
    events: list[Event] = []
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
        rail = rigid_body("rail", inputs, t, y, t_end, [(ig.EVENT_RAIL_TRAVEL, rail_length, 1)], stops, tolerance)
        segments.append(rail)
        if rail.status != ig.STATUS_EVENT:
            if until is not None and rail.t_end >= until:
                return segments, events, None
            thrust = float(np.max(config.timetable.thrust_n))
            weight = config.liftoff_mass * 9.80665
            cause = (f"never leaves the {rail_length:g} m rail (peak thrust {thrust:.0f} N against "
                     f"a weight of {weight:.0f} N)") if rail.status == ig.STATUS_T_END else _failure(rail, "on the rail")
            return segments, events, cause
        events.append(_event(EventKind.RAIL_EXIT, rail))
        t, y = rail.t_end, rail.y_end
    free = inputs.with_params(ON_RAIL=0.0)
    burn_end = burn_end_time(config)
    if rail_length <= 0 and until is None and burn_end > t:
        # A stage set free with its motor still to burn (an upper stage; a booster parted
        # early): fly the burn first, so that the momentary standstill of a separation at
        # apogee is not taken for this stage's apogee.
        powered = rigid_body("powered", free, t, y, burn_end, [(ig.EVENT_ALTITUDE, 0.0, -1)], stops, tolerance)
        segments.append(powered)
        if powered.status == ig.STATUS_EVENT:
            return segments, [_event(EventKind.GROUND, powered)], None
        if powered.status != ig.STATUS_T_END:
            return segments, events, _failure(powered, "in powered flight")
        t, y = powered.t_end, powered.y_end
    if rail_length <= 0 and y[9] < 0.0 and until is None:
        # Already coming down (separated after its apogee, or it peaked under thrust):
        # the apogee is the highest point flown so far; recovery starts from here.
        start = Segment("ascent", 6, np.array([t]), y[None, :].copy(), ig.STATUS_EVENT, 0, inputs=free)
        top = _highest(segments + [start])
        return segments + [start], [top], None
    t_end = until if until is not None else t + MAX_PHASE_S
    flight = rigid_body("ascent", free, t, y, t_end,
                        [(ig.EVENT_VERTICAL_MOMENTUM, 0.0, -1), (ig.EVENT_ALTITUDE, 0.0, -1)], stops, tolerance)
    segments.append(flight)
    if flight.status == ig.STATUS_T_END and until is not None:
        return segments, events, None
    cause = _failure(flight, "in powered/coasting flight")
    if cause:
        return segments, events, cause
    events.append(_event(EventKind.APOGEE if flight.end == 0 else EventKind.GROUND, flight))
    return segments, events, None


def _canopy_row(t_open: float, chute, multiplier: float) -> list[float]:
    return [t_open, chute.lag, chute.cd_s * multiplier]


def recover(
    config: Configuration,
    inputs: KernelInputs,
    site_altitude: float,
    t0: float,
    y0: np.ndarray,
    ballistic_failure: bool,
    perturbation: Perturbation = NOMINAL,
    tolerance: float = 1.0,
) -> tuple[list[Segment], list[Event], str | None, list[str]]:
    """From apogee (6-DOF state y0) to the ground: canopies per the recovery rules.

    Drogue (or a single chute) at apogee, main at ``main_altitude`` m above the pad (at
    apogee if that is lower than the main altitude); a main with no drogue waits for its
    altitude in 6-DOF free fall; ballistic failure: no canopy, 6-DOF to the ground.
    Returns segments, events, abort cause, warnings.
    """
    warnings: list[str] = []
    chutes = config.parachutes
    drogue = next((c for c in chutes if c.role == "drogue"), None)
    main = next((c for c in chutes if c.role == "main"), None)
    h_main = config.recovery.main_altitude
    segments: list[Segment] = []
    events: list[Event] = []
    free = inputs.with_params(ON_RAIL=0.0)
    if ballistic_failure or (drogue is None and main is None):
        fall = rigid_body("ballistic", free, t0, y0, t0 + MAX_PHASE_S, [(ig.EVENT_ALTITUDE, 0.0, -1)], (), tolerance)
        segments.append(fall)
        cause = _failure(fall, "in ballistic descent")
        if not cause:
            events.append(_event(EventKind.GROUND, fall))
        return segments, events, cause, warnings
    apogee_z = float(y0[2])
    rows: list[list[float]] = []
    if drogue is not None:
        rows.append(_canopy_row(t0, drogue, perturbation.drogue_mult))
    main_open = main is not None and (h_main >= apogee_z or (drogue is None and h_main <= 0.0))
    if main_open:
        rows.append(_canopy_row(t0, main, perturbation.main_mult))
    main_pending = main is not None and not main_open and h_main > 0.0
    if main is not None and not main_open and not main_pending:
        warnings.append(f"{config.name}: the main parachute never opens (main_altitude = 0 m); set [recovery] main_altitude")
    t, y6 = t0, y0
    mass = mass_at(config, t0)
    if not rows:  # only a main, waiting for its altitude: fall as a rigid body
        fall = rigid_body("ballistic", free, t, y6, t + MAX_PHASE_S,
                          [(ig.EVENT_ALTITUDE, h_main, -1), (ig.EVENT_ALTITUDE, 0.0, -1)], (), tolerance)
        segments.append(fall)
        cause = _failure(fall, "in free fall before the main")
        if cause:
            return segments, events, cause, warnings
        if fall.end == 1:  # reached the ground first (the main altitude is below the pad?)
            events.append(_event(EventKind.GROUND, fall))
            return segments, events, None, warnings
        t, y6 = fall.t_end, fall.y_end
        rows.append(_canopy_row(t, main, perturbation.main_mult))
        main_open, main_pending = True, False
        events.append(_event(EventKind.MAIN, fall))
    else:
        at_apogee = _point(t, y6, mass)
        if drogue is not None:
            events.append(_event(EventKind.DROGUE, at_apogee))
        if main_open:
            events.append(_event(EventKind.MAIN, at_apogee))
    y = np.concatenate([y6[0:3], y6[7:10]])
    d_inputs = descent_inputs(inputs.atmos, site_altitude, mass)  # the matrix the ascent used
    while True:
        ev = [(ig.EVENT_ALTITUDE, 0.0, -1)]
        if main_pending:
            ev.append((ig.EVENT_ALTITUDE, h_main, -1))
        seg = under_canopy("main" if main_open else "drogue", d_inputs, np.array(rows), t, y, t + MAX_PHASE_S, ev,
                           tolerance)
        segments.append(seg)
        cause = _failure(seg, "under canopy")
        if cause:
            return segments, events, cause, warnings
        if seg.end == 0:
            events.append(_event(EventKind.GROUND, seg))
            return segments, events, None, warnings
        t, y = seg.t_end, seg.y_end
        rows.append(_canopy_row(t, main, perturbation.main_mult))
        main_open, main_pending = True, False
        events.append(_event(EventKind.MAIN, seg))


def _point(t: float, y6: np.ndarray, mass: float) -> Segment:
    y3 = np.concatenate([y6[0:3], y6[7:10]])[None, :]
    return Segment("point", 3, np.array([t]), y3, ig.STATUS_EVENT, 0, mass=mass)


def fly_leg(
    name: str,
    config: Configuration,
    atmosphere: AtmosphereTable,
    site_altitude: float,
    t0: float,
    y0: np.ndarray,
    rail_length: float,
    rail_direction: np.ndarray,
    ballistic_failure: bool = False,
    perturbation: Perturbation = NOMINAL,
    tolerance: float = 1.0,
) -> tuple[Leg, list[str]]:
    """A configuration's whole flight from (t0, y0): ascent then recovery."""
    inputs = kernel_inputs(config, atmosphere, site_altitude, rail_length, rail_direction, perturbation, y0[0:3])
    segments, events, cause = ascend(name, config, inputs, t0, y0, rail_length, tolerance=tolerance)
    warnings: list[str] = []
    if cause is None and events and events[-1].kind == EventKind.APOGEE:
        t, y = segments[-1].t_end, segments[-1].y_end
        more, more_events, cause, warnings = recover(config, inputs, site_altitude, t, y,
                                                     ballistic_failure, perturbation, tolerance)
        segments += more
        events += more_events
    return Leg(name, config, tuple(segments), tuple(events), cause), warnings
