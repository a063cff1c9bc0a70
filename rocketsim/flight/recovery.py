"""Recovery: which device opens when (docs/mission.md, ``deploy``), and the flight from then to the ground.

Each recovery device (parachute or streamer) of a configuration gets a :class:`Trigger`:

* its own ``deploy`` event: ``apogee`` (+ delay), ``altitude`` (descending through it, +
  delay; at apogee when the apogee is lower), ``ejection`` (the motor's ejection charge:
  its burnout + the motor's ``delay``, + the deploy delay), ``time`` (flight time);
* without one, the toolbox's rule (manual §1.1.1, §3.1): a drogue, a streamer or a single
  canopy at apogee; a main at the stage's ``main_altitude`` (at apogee when the apogee is
  lower, or when it is the only canopy and ``main_altitude`` is 0).

:func:`descend` flies from a state (at apogee, or at an early deployment before apogee) to
the ground: rigid-body (6-DOF) while nothing is open, point mass under the open canopies
(3-DOF) once one is, every trigger located to the root as an integrator event (time events
for time triggers, altitude events for altitude triggers), apogee still detected when the
flight is still climbing. Ballistic failure: nothing opens. Every opening is recorded as a
:class:`~rocketsim.flight.events.Deployment` (time, altitude, ground speed, airspeed, vertical
velocity).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rocketsim.flight import layout
from rocketsim.flight.events import Deployment, Event, EventKind
from rocketsim.flight.inputs import NOMINAL, KernelInputs, Perturbation
from rocketsim.flight.phases import Segment, descent_inputs, rigid_body, under_canopy
from rocketsim.rocket.configuration import Configuration
from rocketsim.values.parts import Parachute, RecoveryDevice, Streamer
from rocketsim.warning import FlightWarning

#: Longest a single phase may last before the flight is declared failed, s.
MAX_PHASE_S = 6 * 3600.0


@dataclass
class Trigger:
    """When one device opens: at flight time ``time_s`` when known (time, ejection);
    otherwise on crossing — apogee (``event == "apogee"``) or falling through ``altitude``
    m above the pad — then ``delay`` s later. ``never`` says why it cannot open."""

    device: RecoveryDevice
    label: str
    event: str
    time_s: float | None = None
    altitude: float | None = None
    delay: float = 0.0
    never: str = ""


def device_label(device: RecoveryDevice) -> str:
    """The device's name, else its kind and role (``drogue parachute``, ``streamer``)."""
    if device.name:
        return device.name
    return "streamer" if isinstance(device, Streamer) else f"{device.role} parachute"


def ejection_time(config: Configuration) -> tuple[float | None, str]:
    """Flight time of the configuration's ejection charge: the burnout of its first motor
    with an ejection delay, plus that delay; (None, why) when it never fires."""
    for lit in config.motors:
        delay = lit.mount.ejection_delay
        if delay is None:
            continue
        if not math.isfinite(delay):
            return None, f"the {lit.mount.label} is plugged"
        if not math.isfinite(lit.ignition_s):
            return None, f"the {lit.mount.label} did not light"
        return lit.ignition_s + lit.mount.motor.burn_time_s + delay, ""
    return None, "no motor with an ejection delay"


def plan_triggers(config: Configuration, ejection_failed: bool = False) -> list[Trigger]:
    """A trigger for each recovery device of ``config`` (see the module docstring)."""
    devices = config.recovery_devices
    ruled = [d for d in devices if d.deploy is None]
    has_apogee_device = any(isinstance(d, Streamer) or d.role == "drogue" for d in ruled)
    h_main = config.recovery.main_altitude
    out: list[Trigger] = []
    for d in devices:
        label = device_label(d)
        deploy = d.deploy
        if deploy is None:
            if isinstance(d, Streamer) or d.role == "drogue":
                out.append(Trigger(d, label, "apogee"))
            elif h_main > 0.0:
                out.append(Trigger(d, label, "altitude", altitude=h_main))
            elif not has_apogee_device:
                out.append(Trigger(d, label, "apogee"))
            else:
                out.append(Trigger(d, label, "altitude", never="main_altitude is 0 m"))
        elif deploy.event == "apogee":
            out.append(Trigger(d, label, "apogee", delay=deploy.delay))
        elif deploy.event == "altitude":
            out.append(Trigger(d, label, "altitude", altitude=deploy.altitude, delay=deploy.delay))
        elif deploy.event == "time":
            out.append(Trigger(d, label, "time", time_s=deploy.delay))
        else:
            t, why = ejection_time(config)
            if ejection_failed:
                t, why = None, "the ejection charge failed"
            out.append(Trigger(d, label, "ejection", time_s=None if t is None else t + deploy.delay, never=why))
    return out


def _multiplier(device: RecoveryDevice, perturbation: Perturbation) -> float:
    return perturbation.main_mult if isinstance(device, Parachute) and device.role == "main" else perturbation.drogue_mult


def _canopy_row(t_open: float, device: RecoveryDevice, perturbation: Perturbation) -> list[float]:
    return [t_open, device.lag, device.cd_s * _multiplier(device, perturbation)]


def _kind(device: RecoveryDevice) -> EventKind:
    return EventKind.MAIN if isinstance(device, Parachute) and device.role == "main" else EventKind.DROGUE


def _phase_name(device: RecoveryDevice) -> str:
    return "main" if isinstance(device, Parachute) and device.role == "main" else "drogue"


@dataclass
class _State:
    config: Configuration
    t: float
    y6: np.ndarray | None      # rigid-body state while nothing is open
    y3: np.ndarray | None      # point-mass state (position, momentum) once something is
    mass: float
    apogee_found: bool
    rows: list[list[float]] = field(default_factory=list)
    phase: str = "drogue"
    atmos: np.ndarray | None = None  # the (n, 6) atmosphere table the kernel flies through
    site_altitude: float = 0.0       # m ASL of the pad (the table's rows are ASL)

    def position(self) -> np.ndarray:
        return (self.y6 if self.y6 is not None else self.y3)[0:3].copy()

    def velocity(self) -> np.ndarray:
        if self.y6 is not None:
            return self.y6[7:10] / config_mass(self.config, self.t)
        return self.y3[3:6] / self.mass


def config_mass(config: Configuration, t: float) -> float:
    """Configuration mass at flight time t, kg (time table held outside its range)."""
    tt = config.timetable
    return float(np.interp(t - config.ignition_time, tt.time_s, tt.mass_kg))


def phase_failure(segment: Segment, what: str) -> str | None:
    """Why a phase stopped short (None when it ended on an event), in words."""
    if segment.status == layout.STATUS_EVENT:
        return None
    if segment.status == layout.STATUS_NON_FINITE:
        return f"{what}: the state became non-finite at t = {segment.t_end:.3f} s"
    if segment.status == layout.STATUS_MAX_STEPS:
        return f"{what}: the integrator took too many steps (stopped at t = {segment.t_end:.3f} s)"
    if segment.status == layout.STATUS_STEP_UNDERFLOW:
        return f"{what}: the step size collapsed at t = {segment.t_end:.3f} s"
    return f"{what}: no event after {segment.t_end - segment.t[0]:.0f} s"


@dataclass
class DescentResult:
    """What :func:`descend` flew: segments, events, abort cause, deployments, warnings."""

    segments: list[Segment]
    events: list[Event]
    cause: str | None
    deployments: list[Deployment]
    warnings: list[FlightWarning]


def descend(config: Configuration, inputs: KernelInputs, site_altitude: float, t0: float, y0: np.ndarray,
            triggers: list[Trigger], apogee_found: bool, ballistic_failure: bool,
            perturbation: Perturbation = NOMINAL, tolerance: float = 1.0) -> DescentResult:
    """Fly from the 6-DOF state ``y0`` at ``t0`` (at apogee when ``apogee_found``) to the
    ground, opening each device at its trigger (module docstring)."""
    out = DescentResult([], [], None, [], [])
    free = inputs.with_params(ON_RAIL=0.0)
    state = _State(config, t0, y0.copy(), None, config_mass(config, t0), apogee_found,
                   atmos=inputs.atmos, site_altitude=site_altitude)
    pending = [] if ballistic_failure else [tr for tr in triggers if not tr.never]
    if not ballistic_failure:
        out.warnings += [FlightWarning("recovery", f"{config.name}: the {tr.label} never opens ({tr.never})", t0)
                         for tr in triggers if tr.never]
    if apogee_found:
        _at_apogee(state, pending, config, perturbation, out)
    while True:
        for tr in [tr for tr in pending if tr.time_s is not None and tr.time_s <= state.t]:
            _crossed(state, tr, pending, config, perturbation, out)  # due already (a stage set free late)
        rows_ev, which = [(layout.EVENT_ALTITUDE, 0.0, -1)], ["ground"]
        if not state.apogee_found:
            rows_ev.append((layout.EVENT_VERTICAL_MOMENTUM, 0.0, -1))
            which.append("apogee")
        for tr in pending:
            if tr.time_s is not None:
                rows_ev.append((layout.EVENT_TIME, tr.time_s, 1))
                which.append(tr)
            elif tr.altitude is not None and state.apogee_found:
                rows_ev.append((layout.EVENT_ALTITUDE, tr.altitude, -1))
                which.append(tr)
        if state.y3 is None:
            seg = rigid_body("ascent" if not state.apogee_found else "ballistic", free, state.t, state.y6,
                             state.t + MAX_PHASE_S, rows_ev, (), tolerance)
            what = "in ballistic descent" if not pending else "in free fall before the canopies"
        else:
            d_inputs = descent_inputs(inputs.atmos, site_altitude, state.mass)  # the matrix the ascent used
            seg = under_canopy(state.phase, d_inputs, np.array(state.rows), state.t, state.y3,
                               state.t + MAX_PHASE_S, rows_ev, tolerance)
            what = "under canopy"
        out.segments.append(seg)
        cause = phase_failure(seg, what)
        if cause:
            out.cause = cause
            return out
        state.t = seg.t_end
        if state.y3 is None:
            state.y6 = seg.y_end
        else:
            state.y3 = seg.y_end
        hit = which[seg.end]
        if hit == "ground":
            out.events.append(Event(EventKind.GROUND, state.t, state.position(), state.velocity()))
            # a trigger still pending was due after the landing (a delay longer than the fall)
            out.warnings += [FlightWarning("recovery", f"{config.name}: the {tr.label} never opens (it lands at "
                                                       f"{state.t:.1f} s, before the {tr.event} trigger)", state.t)
                             for tr in pending]
            return out
        if hit == "apogee":
            state.apogee_found = True
            out.events.append(Event(EventKind.APOGEE, state.t, state.position(), state.velocity()))
            _at_apogee(state, pending, config, perturbation, out)
            continue
        _crossed(state, hit, pending, config, perturbation, out)


def _crossed(state: _State, tr: Trigger, pending: list[Trigger], config: Configuration,
             perturbation: Perturbation, out: DescentResult) -> None:
    """``tr``'s event has happened now: open its device, or start its delay."""
    if tr.time_s is None and tr.delay > 0.0:
        tr.time_s, tr.altitude, tr.delay = state.t + tr.delay, None, 0.0
        return
    pending.remove(tr)
    _open(state, tr, config, perturbation, out)


def _at_apogee(state: _State, pending: list[Trigger], config: Configuration, perturbation: Perturbation,
               out: DescentResult) -> None:
    """At apogee: apogee triggers fire; altitude triggers at or above the apogee too."""
    z = float(state.position()[2])
    for tr in list(pending):
        if tr.time_s is None and (tr.event == "apogee" or (tr.altitude is not None and tr.altitude >= z)):
            _crossed(state, tr, pending, config, perturbation, out)


def _open(state: _State, tr: Trigger, config: Configuration, perturbation: Perturbation, out: DescentResult) -> None:
    """Open ``tr``'s device now: a canopy row, a switch to 3-DOF, the event and the record."""
    position, velocity = state.position(), state.velocity()
    if state.y3 is None:
        # From here a point mass: the mass it has now (a canopy opened during the burn
        # keeps the mass of that instant; after burnout the mass no longer changes).
        state.y3 = np.concatenate([state.y6[0:3], state.y6[7:10]])
        state.y6 = None
        state.mass = config_mass(config, state.t)
    state.rows.append(_canopy_row(state.t, tr.device, perturbation))
    state.phase = _phase_name(tr.device)
    out.events.append(Event(_kind(tr.device), state.t, position, velocity, tr.label))
    out.deployments.append(Deployment(tr.label, config.name, tr.event, state.t, float(position[2]),
                                      float(np.linalg.norm(velocity)), airspeed(velocity, position, state),
                                      float(velocity[2])))


def airspeed(velocity: np.ndarray, position: np.ndarray, state: _State) -> float:
    """Speed relative to the air (m/s): |v − w(z)|, the wind w at the point's altitude ASL
    interpolated in the atmosphere table the way the kernel does (linear, rows held
    outside); the ground speed when no table is known."""
    if state.atmos is None:
        return float(np.linalg.norm(velocity))
    z = float(position[2]) + state.site_altitude
    table = state.atmos
    wind = np.array([np.interp(z, table[:, 0], table[:, k]) for k in (1, 2, 3)])
    return float(np.linalg.norm(velocity - wind))
