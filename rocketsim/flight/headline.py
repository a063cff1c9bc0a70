"""The headline figures of a flight for ``summary.json``: every motor flown with
its delay and optimum delay, thrust-to-weight at lift-off, the static margins that fly (the
configuration on the rail at lift-off and rail exit; each stage's own once it flies alone),
and landing points as latitude/longitude.

Pure functions of a :class:`~rocketsim.flight.fly.FlightResult` and its legs (no printing).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rocketsim.flight.events import EventKind
from rocketsim.flight.layout import RIGID_BODY
from rocketsim.flight.legs import Leg
from rocketsim.values.mission import Site
from rocketsim.values.motor import initial_thrust_n

#: Standard gravity, m/s² (CGPM 1901): the weight in thrust-to-weight.
G0 = 9.80665


def _r(x: float | None, digits: int) -> float | None:
    if x is None or not math.isfinite(float(x)):
        return None
    return float(round(float(x), digits))


def cg_at(leg: Leg, t: float) -> float:
    """The CG (m from the nose tip) of ``leg``'s configuration at flight time t (its time
    table, held outside its range)."""
    tt = leg.config.timetable
    return float(np.interp(t - leg.config.ignition_time, tt.time_s, tt.cg_m))


def stage_legs(result) -> dict[str, list[Leg]]:
    """The path each stage flew (stacks, then its own leg), by stage name, top first."""
    return {name: result.stage_path(name) for name in result.stage_names}


def motors_flown(result) -> list[dict[str, Any]]:
    """One entry per motor mount of each stage, top stage first: ``designation`` (maker and
    code), ``stage``, ``count`` (a cluster's motors), ``delay_s`` (the ejection delay chosen,
    None when none or plugged; ``plugged: true`` then) and ``optimum_delay_s``.

    The optimum delay is the time from the motor's burnout to the apogee of the stage that
    carries it (an ejection charge then fires at the top, where the speed is least): the
    burnout is the flown ignition time plus the motor's burn time, the apogee the stage's
    first apogee along the legs it flew — or, when a canopy opened before it while still
    climbing (which stops the climb early), the apogee the stage would have coasted to
    (:func:`coast_apogee_time`). None when the motor did not light or the stage reached no
    apogee.
    """
    out: list[dict[str, Any]] = []
    for path in stage_legs(result).values():
        own = path[-1].config
        apogee_t = coast_apogee_time(path)
        for mount in own.mounts:
            lit = [m for m in own.motors if m.mount is mount and math.isfinite(m.ignition_s)]
            burnout = min((m.ignition_s + mount.motor.burn_time_s for m in lit), default=math.inf)
            optimum = apogee_t - burnout if apogee_t is not None and math.isfinite(burnout) else None
            delay = mount.ejection_delay
            entry: dict[str, Any] = {
                "designation": f"{mount.motor.manufacturer} {mount.motor.code}".strip(),
                # the stage as the mission names it, as deployments[] name it (a single
                # stage's leg is "main" whatever the stage is called)
                "stage": own.name,
                "count": int(mount.count),
                "delay_s": _r(delay, 3) if delay is not None and math.isfinite(delay) else None,
                "optimum_delay_s": _r(optimum, 2),
            }
            if delay is not None and not math.isfinite(delay):
                entry["plugged"] = True
            out.append(entry)
    return out


def coast_apogee_time(path: list[Leg]) -> float | None:
    """Flight time (s) of the apogee the stage flying ``path`` reaches with no canopy open
    on the way up: the path's first apogee, unless a device opened before it while
    climbing; then the rigid-body flight is continued, canopy closed, from the 6-DOF state
    at that opening to its apogee (the same kernel inputs as the flight)."""
    apogee = next((e for leg in path for e in leg.events if e.kind == EventKind.APOGEE), None)
    deployments = sorted((dep for leg in path for dep in leg.deployments), key=lambda dep: dep.time_s)
    first = deployments[0] if deployments else None
    if first is None or not (first.vertical_mps > 0.0) or (apogee is not None and apogee.time_s <= first.time_s):
        return apogee.time_s if apogee is not None else None
    from rocketsim.flight.legs import ascend

    leg = path[-1]
    seg = next((s for s in leg.segments if s.kind == RIGID_BODY and s.inputs is not None
                and abs(s.t_end - first.time_s) < 1e-9), None)
    if seg is None:
        return apogee.time_s if apogee is not None else None
    _, events, cause, _ = ascend(leg.config, seg.inputs, seg.t_end, seg.y_end, 0.0)
    found = next((e for e in events if e.kind == EventKind.APOGEE), None)
    if cause is not None or found is None:
        return apogee.time_s if apogee is not None else None
    return found.time_s


def thrust_to_weight(config) -> float | None:
    """Thrust-to-weight at lift-off of ``config``, the configuration on the rail: the
    *initial thrust* (mean over the first 0.5 s, ThrustCurve.org's figure for "how heavy a
    rocket the motor can safely lift"; :func:`rocketsim.values.motor.initial_thrust_n`) of
    every motor lit at lift-off (each of a cluster; lift-off is the first ignition, t = 0 or
    later with an ignition delay), times its thrust multiplier, over the lift-off
    weight m0·g0. The average thrust would understate a long-burn motor's lift-off push."""
    # lift-off is when the first motor lights (t = 0, or later with an ignition delay)
    lift_off = min((m.ignition_s for m in config.motors if math.isfinite(m.ignition_s)), default=math.inf)
    thrust = sum(initial_thrust_n(m.mount.motor.time_s, m.mount.motor.thrust_n) * m.thrust_mult
                 for m in config.motors if math.isfinite(m.ignition_s) and m.ignition_s <= lift_off + 1e-9)
    weight = config.liftoff_mass * G0
    return _r(thrust / weight, 3) if weight > 0.0 else None


def rail_exit_margin(leg: Leg, cache: dict[int, float | None] | None = None) -> float | None:
    """Static margin (cal) at rail exit of the configuration on the rail (``leg``), with the
    CP the kernel used there (:func:`rocketsim.flight.safety._leg_margins`)."""
    from rocketsim.flight.safety import _leg_margins

    if cache is not None and id(leg) in cache:
        return cache[id(leg)]
    margin = _leg_margins(leg)[1] if leg.segments else None
    if cache is not None:
        cache[id(leg)] = margin
    return margin


def path_margins(legs: list[Leg], staged: bool) -> dict[str, float | None]:
    """``static_margin_cal`` (lift-off: the configuration on the rail, the whole stack for
    a staged rocket), ``static_margin_burnout_cal`` (the configuration that flies at the
    path's last burnout, its CG then) and, staged, ``static_margin_alone_cal`` (the stage's
    own configuration at the moment it starts to fly alone)."""
    rail = legs[0].config
    out = {"static_margin_cal": _r(rail.static_margin(float(rail.timetable.cg_m[0])), 3)}
    last = None
    for leg in legs:
        for e in leg.events:
            if e.kind == EventKind.BURNOUT:
                last = (leg, e.time_s)
    own = legs[-1]
    if last is None or last[0] is own:
        burnout = own.config.static_margin(float(own.config.timetable.cg_m[-1]))
    else:
        burnout = last[0].config.static_margin(cg_at(last[0], last[1]))
    out["static_margin_burnout_cal"] = _r(burnout, 3)
    if staged:
        start = own.segments[0].t[0] if own.segments else None
        out["static_margin_alone_cal"] = (_r(own.config.static_margin(cg_at(own, float(start))), 3)
                                          if start is not None else None)
    return out


def lat_lon(site: Site, x_m: float, y_m: float) -> dict[str, float] | None:
    """``{lat_deg, lon_deg}`` of a point x m east, y m north of the pad, when the site has a
    latitude and longitude (the WGS-84 tangent plane at the pad, as ``deliver`` and
    ``landing.kml`` use)."""
    if site.latitude is None or site.longitude is None:
        return None
    from rocketsim.flight.geodesy import local_to_latlon

    lat, lon = local_to_latlon(np.array([x_m]), np.array([y_m]), site.latitude, site.longitude, site.altitude)
    return {"lat_deg": _r(float(lat[0]), 7), "lon_deg": _r(float(lon[0]), 7)}
