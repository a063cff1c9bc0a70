"""The safety warnings of a flight (docs/safety.md), from its stored solution.

Each check is a plain function of the flight result and the mission's ``[safety]``
thresholds (:class:`~rocketsim.values.mission.SafetyThresholds`, one place for every
threshold); each finding is a :class:`~rocketsim.warning.FlightWarning` with its code:

* ``unstable`` — the static margin (x_cp − x_cg)/d_ref is below 0 at any sample of powered
  flight (the thrust on), of any configuration flown; the CP is the one the kernel used
  (Mach-dependent with the build-up aerodynamics, perturbed in a Monte Carlo run);
* ``low_stability`` — the margin at rail exit is below ``min_static_margin`` (1 cal: the
  usual rule of thumb for a rocket leaving a rail at low speed, e.g. NAR/TRA practice and
  Niskanen 2009 §2.3);
* ``low_rail_exit_speed`` — rail exit slower than ``min_rail_exit_speed`` (15 m/s);
* ``fast_deployment`` — a recovery device opens at an airspeed above
  ``max_deployment_speed`` (30 m/s). The opening shock grows with the dynamic pressure
  ½ρV² of the air flowing past the canopy (Knacke, *Parachute Recovery Systems Design
  Manual*, 1992, opening forces: F = Cx·Cd·S·q), so V is the speed relative to the air —
  the ground velocity minus the wind at that altitude — not the ground speed;
* ``early_deployment`` — a recovery device opens before apogee while the rocket still
  climbs faster than ``max_deployment_climb`` (5 m/s): an ejection delay too short (the
  rocket is still fast and the canopy is loaded along the climb);
* ``hard_landing`` — a stage's **vertical** descent rate at the ground is above
  ``max_landing_speed`` (9 m/s). The horizontal part of the ground velocity is the wind's
  drift, which the canopy rides with; canopies are sized for a descent (sink) rate
  (Knacke 1992, rate of descent), and that is what the threshold means;
* ``main_above_apogee`` — a device set to open at an altitude at or above the apogee (it
  opened at apogee instead);
* ``wind_extrapolated`` — the flight climbs more than :data:`TOP_SLACK_M` above the
  atmosphere source's own data, or the pad lies more than :data:`PAD_SLACK_M` below it
  (the table is then the ISA continuation with the wind held);
* ``separation_before_burnout`` (a stage parts while its motor burns) comes from the
  staging, ``suspect_input`` from the mission checks; the notes ``motor_overhang`` and
  ``ejection_delay`` from the loader, where those facts are known.
"""

from __future__ import annotations

import numpy as np

from rocketsim.flight import layout as d
from rocketsim.flight.events import EventKind
from rocketsim.values.mission import SafetyThresholds
from rocketsim.warning import FlightWarning

#: How far above the atmosphere data's top a flight may go before it is reported, m.
TOP_SLACK_M = 50.0
#: How far below the data's lowest row the pad may lie before it is reported, m (ERA5's
#: lowest level above ground is often 100-200 m over the pad; the standard lapse rate
#: covers that well).
PAD_SLACK_M = 250.0

#: Codes produced by this module (the others come from staging and the loader).
CODES = ("unstable", "low_stability", "low_rail_exit_speed", "fast_deployment", "early_deployment", "hard_landing",
         "main_above_apogee", "wind_extrapolated")
#: The safety codes (``--strict`` exits 5 on any of them). Other warnings are notes about
#: the inputs or the flight (``motor_overhang``, ``ejection_delay``, ``separation_at_apogee``,
#: ``point_mass_stage``, ``recovery``, …): shown and written, never a strict failure.
SAFETY_CODES = CODES + ("separation_before_burnout", "suspect_input")


def _leg_margins(leg) -> tuple[tuple[float, float] | None, float | None]:
    """(lowest static margin in powered flight and its time, the margin at rail exit) of a
    leg, from one evaluation of the derivative at its powered rigid-body samples (the CP
    lever x_cp − x_cg does not depend on the rail constraint; the rail's last sample is the
    rail exit, always powered)."""
    d_ref = leg.config.reference_diameter
    segs = [s for s in leg.segments if s.kind == d.RIGID_BODY and s.inputs is not None]
    if d_ref <= 0.0 or not segs:
        return None, None  # no body, no margin (a point-mass stage)
    picks = [(seg, seg.powered_samples()) for seg in segs]
    picks = [(seg, idx) for seg, idx in picks if idx.size]
    if not picks:
        return None, None
    t = np.concatenate([seg.t[idx] for seg, idx in picks])
    y = np.concatenate([seg.y[idx] for seg, idx in picks])
    lever = evaluate_levers(picks[0][0], t, y)
    margins = lever / d_ref
    i = int(np.argmin(margins))
    rail_exit = None
    if leg.event(EventKind.RAIL_EXIT) is not None and picks[0][0].name == "rail":
        rail = picks[0]
        if rail[1][-1] == len(rail[0].t) - 1:
            rail_exit = float(margins[len(rail[1]) - 1])
    return (float(margins[i]), float(t[i])), rail_exit


def evaluate_levers(seg, t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The CP lever x_cp − x_cg (m) at states (t, y) with ``seg``'s kernel inputs."""
    from rocketsim.flight import kernel
    from rocketsim.flight.phases import _NO_CANOPY

    i = seg.inputs
    _, diag = kernel.diagnostics(6, np.ascontiguousarray(t), np.ascontiguousarray(y), i.params, i.timetable, i.drag_alpha,
                             i.drag_logre, i.drag_cd, i.mach_cd, i.mach_cd_on, i.aero_rows, i.aero_logre, i.aero_cd,
                             i.atmos, _NO_CANOPY)
    return diag[:, d.D_LEVER]


def stability_warnings(result, limits: SafetyThresholds) -> list[FlightWarning]:
    """``unstable`` (any configuration) and ``low_stability`` (at rail exit)."""
    out: list[FlightWarning] = []
    for leg in result.legs:
        worst, margin = _leg_margins(leg)
        if worst is not None and worst[0] < 0.0:
            out.append(FlightWarning("unstable", f"{leg.name}: static margin {worst[0]:.2f} cal at {worst[1]:.2f} s "
                                                 "in powered flight (the CP is ahead of the CG)", worst[1]))
        if margin is not None and margin < limits.min_static_margin:
            t = leg.event(EventKind.RAIL_EXIT).time_s
            out.append(FlightWarning("low_stability", f"{leg.name}: static margin {margin:.2f} cal at rail exit "
                                                      f"(below {limits.min_static_margin:g} cal)", t))
    return out


def event_warnings(result, limits: SafetyThresholds) -> list[FlightWarning]:
    """Rail-exit speed, deployment speeds, landing speeds, mains set above the apogee."""
    out: list[FlightWarning] = []
    for leg in result.legs:
        rail = leg.event(EventKind.RAIL_EXIT)
        if rail is not None:
            v = float(np.linalg.norm(rail.velocity))
            if v < limits.min_rail_exit_speed:
                out.append(FlightWarning("low_rail_exit_speed", f"{leg.name}: leaves the rail at {v:.1f} m/s "
                                                                f"(below {limits.min_rail_exit_speed:g} m/s)", rail.time_s))
        for dep in leg.deployments:
            out += deployment_warnings(dep, limits)
        ground = leg.event(EventKind.GROUND)
        if ground is not None and result.is_staged and leg.name not in result.stage_names:
            ground = None  # a stack that hits the ground is an abort, reported as such
        if ground is not None:
            sink = -float(ground.velocity[2])
            if sink > limits.max_landing_speed:
                drift = float(np.hypot(ground.velocity[0], ground.velocity[1]))
                out.append(FlightWarning("hard_landing", f"{leg.name}: lands at {sink:.1f} m/s vertical "
                                                         f"(above {limits.max_landing_speed:g} m/s; "
                                                         f"{drift:.1f} m/s drift)", ground.time_s))
        apogee = leg.event(EventKind.APOGEE)
        if apogee is None:
            continue
        for q in leg.config.recovery_devices:
            altitude = q.deploy.altitude if q.deploy is not None and q.deploy.event == "altitude" else None
            if altitude is None and q.deploy is None and getattr(q, "role", "") == "main":
                altitude = leg.config.recovery.main_altitude or None
            if altitude is not None and altitude >= apogee.position[2] and not result.ballistic_failure:
                out.append(FlightWarning("main_above_apogee", f"{leg.name}: the {q.name or 'main'} is set to open at "
                                                              f"{altitude:g} m, at or above the apogee "
                                                              f"({apogee.position[2]:.0f} m); it opens at apogee",
                                         apogee.time_s))
    return out


def deployment_warnings(dep, limits: SafetyThresholds) -> list[FlightWarning]:
    """``fast_deployment`` (airspeed at the opening) and ``early_deployment`` (opening while
    still climbing) of one :class:`~rocketsim.flight.events.Deployment`."""
    out: list[FlightWarning] = []
    airspeed = dep.airspeed_mps if np.isfinite(dep.airspeed_mps) else dep.speed_mps
    if airspeed > limits.max_deployment_speed:
        out.append(FlightWarning("fast_deployment", f"{dep.stage}: the {dep.device} opens at {airspeed:.1f} m/s "
                                                    f"airspeed (above {limits.max_deployment_speed:g} m/s)", dep.time_s))
    if np.isfinite(dep.vertical_mps) and dep.vertical_mps > limits.max_deployment_climb:
        out.append(FlightWarning("early_deployment", f"{dep.stage}: the {dep.device} opens before apogee, climbing at "
                                                     f"{dep.vertical_mps:.1f} m/s ({dep.speed_mps:.1f} m/s; "
                                                     "the ejection delay is too short)", dep.time_s))
    return out


def atmosphere_warnings(result) -> list[FlightWarning]:
    """``wind_extrapolated`` when the flight leaves the atmosphere source's own data."""
    span = result.atmosphere.data_range_m
    if span is None:
        return []
    bottom, top = span
    pad = result.site.altitude
    highest = max((float(np.max(seg.y[:, 2])) for leg in result.legs for seg in leg.segments), default=0.0) + pad
    out: list[FlightWarning] = []
    if highest > top + TOP_SLACK_M:
        out.append(FlightWarning("wind_extrapolated", f"the flight reaches {highest:.0f} m ASL, above the top of the "
                                                      f"atmosphere data ({top:.0f} m ASL): the wind there is held at "
                                                      "the top row's value and the air is the ISA continuation"))
    if pad < bottom - PAD_SLACK_M:
        out.append(FlightWarning("wind_extrapolated", f"the pad ({pad:.0f} m ASL) lies {bottom - pad:.0f} m below the "
                                                      f"lowest atmosphere data ({bottom:.0f} m ASL): the air below is "
                                                      "extrapolated (standard lapse rate, wind held)"))
    return out


def safety_warnings(result, limits: SafetyThresholds) -> list[FlightWarning]:
    """Every safety warning this module finds in ``result`` (see the module docstring)."""
    return stability_warnings(result, limits) + event_warnings(result, limits) + atmosphere_warnings(result)
