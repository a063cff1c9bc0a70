"""The figures of a flight that scripts rely on (``summary.json`` keys, docs/outputs.md).

A pure function of a :class:`~rocketsim.flight.fly.FlightResult`; the JSON writer and
the console table both read this dict, so they can never disagree.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

import rocketsim
from rocketsim.filehash import file_sha256
from rocketsim.flight import layout as d
from rocketsim.flight.events import EventKind
from rocketsim.flight.frames import vector_to_bearing
from rocketsim.flight.headline import lat_lon, motors_flown, path_margins, rail_exit_margin, thrust_to_weight
from rocketsim.flight.legs import Leg


def _r(x: float, digits: int = 4) -> float | None:
    """Rounded for JSON; a non-finite number (a failed run) becomes None (JSON null)."""
    x = float(x)
    return float(round(x, digits)) if math.isfinite(x) else None


def _leg_peaks(leg: Leg) -> tuple[float, float, float]:
    """Largest speed (m/s), Mach number and acceleration (m/s²) over a leg's 6-DOF flight."""
    speed = mach = accel = 0.0
    for seg in leg.segments:
        if seg.kind != d.RIGID_BODY:
            continue
        _, diag = seg.diagnostics()
        speed = max(speed, float(np.max(np.linalg.norm(diag[:, d.D_VEL : d.D_VEL + 3], axis=1))))
        mach = max(mach, float(np.max(diag[:, d.D_MACH])))
        accel = max(accel, float(np.max(np.linalg.norm(diag[:, d.D_ACC : d.D_ACC + 3], axis=1))))
    return speed, mach, accel


def _peaks(legs: list[Leg], cache: dict[int, tuple[float, float, float]]) -> dict[str, float]:
    # ``cache`` by leg identity: a staged summary shares the stacked leg between its paths.
    for leg in legs:
        if id(leg) not in cache:
            cache[id(leg)] = _leg_peaks(leg)
    per_leg = [cache[id(leg)] for leg in legs]
    speed, mach, accel = (max(values) for values in zip(*per_leg))
    return {"max_speed_mps": _r(speed, 3), "max_mach": _r(mach, 4), "max_acceleration_mps2": _r(accel, 3)}


def _descent_rates(leg: Leg) -> dict[str, float]:
    rates: dict[str, float] = {}
    for seg in leg.segments:
        if seg.kind == d.UNDER_CANOPY and seg.name in ("drogue", "main"):
            v = seg.y[-1, 3:6] / seg.mass
            rates[seg.name] = _r(abs(v[2]), 3)
    return rates


def path_summary(name: str, legs: list[Leg], site_altitude: float, ballistic_failure: bool,
                 peaks_cache: dict | None = None, site=None, staged: bool = False,
                 margin_cache: dict | None = None) -> dict[str, Any]:
    """Per-flight keys for the path flown through ``legs`` in order (e.g. combined → upper);
    ``site`` (with a latitude and longitude) adds the landing's ``lat_deg``/``lon_deg``."""
    events = [e for leg in legs for e in leg.events]

    def first(kind: EventKind):
        return next((e for e in events if e.kind == kind), None)

    out: dict[str, Any] = {"name": name}
    apogee = first(EventKind.APOGEE)
    if apogee is not None:
        out["apogee"] = {
            "time_s": _r(apogee.time_s, 3),
            "x_m": _r(apogee.position[0], 2),
            "y_m": _r(apogee.position[1], 2),
            "altitude_m": _r(apogee.position[2], 2),
            "altitude_asl_m": _r(apogee.position[2] + site_altitude, 2),
        }
    ground = first(EventKind.GROUND)
    if ground is not None:
        bearing, distance = vector_to_bearing(ground.position)
        out["landing"] = {
            "time_s": _r(ground.time_s, 3),
            "x_m": _r(ground.position[0], 2),
            "y_m": _r(ground.position[1], 2),
            "distance_m": _r(distance, 2),
            "bearing_deg": _r(bearing, 2),
            "speed_mps": _r(float(np.linalg.norm(ground.velocity)), 3),
            "vertical_speed_mps": _r(-float(ground.velocity[2]), 3),
        }
        out["landing"].update(lat_lon(site, float(ground.position[0]), float(ground.position[1])) or {})
    rail = first(EventKind.RAIL_EXIT)
    if rail is not None:
        margin = rail_exit_margin(legs[0], margin_cache)
        out["rail_exit"] = {"time_s": _r(rail.time_s, 4), "speed_mps": _r(float(np.linalg.norm(rail.velocity)), 3),
                            "static_margin_cal": _r(margin, 3) if margin is not None else None}
    out.update(_peaks(legs, {} if peaks_cache is None else peaks_cache))
    out["thrust_to_weight"] = thrust_to_weight(legs[0].config)
    # The margins that fly: lift-off and rail exit on the rail (the whole stack of a staged
    # rocket), the stage's own from when it flies alone.
    out.update(path_margins(legs, staged))
    out["descent_rate_mps"] = _descent_rates(legs[-1])
    out["ballistic_failure"] = ballistic_failure
    out["events"] = [
        {"event": e.kind.value, "time_s": _r(e.time_s, 4), "altitude_m": _r(e.position[2], 2)} for e in events
    ]
    out["abort"] = next((leg.abort for leg in legs if leg.abort), None)
    return out


def _deployments(legs: list[Leg]) -> list[dict[str, Any]]:
    return [{"device": dep.device, "stage": dep.stage, "event": dep.event, "time_s": _r(dep.time_s, 4),
             "altitude_m": _r(dep.altitude_m, 2), "airspeed_mps": _r(dep.airspeed_mps, 3),
             "speed_mps": _r(dep.speed_mps, 3)}
            for leg in legs for dep in leg.deployments]


def flight_summary(result) -> dict[str, Any]:
    """``summary.json`` content of a flight (any number of stages).

    A staged flight gives the top stage's figures at the top level (its static margin at
    lift-off that of the full stack), ``separation`` (the first), and ``stages.<name>`` for
    each stage, top first, each the path that stage flew (the stacks it rode in, then its own
    leg).
    """
    site_alt = result.site.altitude
    head = {
        "rocketsim_version": rocketsim.__version__,
        "mission": result.mission_name,
        "mission_file": str(result.mission_file) if result.mission_file is not None else None,
        "mission_sha256": file_sha256(result.mission_file),
        "declination_deg": _r(result.declination_deg, 4),
        "bearing_deg": _r(result.bearing_deg, 4),
        "motors": motors_flown(result),
        "thrust_to_weight": thrust_to_weight(result.legs[0].config),
        "deployments": _deployments(list(result.legs)),
        "warnings": [w.as_dict() if hasattr(w, "as_dict") else {"code": "note", "message": str(w)} for w in result.warnings],
    }
    if not result.is_staged:
        leg = result.legs[0]
        body = path_summary(leg.config.name, [leg], site_alt, result.ballistic_failure, site=result.site)
        body.pop("name")
        return {**head, **body}
    cache: dict[int, tuple[float, float, float]] = {}
    margins: dict[int, float | None] = {}
    stages = {name: path_summary(name, result.stage_path(name), site_alt, result.ballistic_failure, cache,
                                 result.site, True, margins)
              for name in result.stage_names}
    top = dict(stages[result.stage_names[0]])
    top.pop("name")
    full = result.legs[0]
    sep = full.event(EventKind.SEPARATION)
    if sep is not None:
        top["separation"] = {"time_s": _r(sep.time_s, 4), "altitude_m": _r(sep.position[2], 2),
                             "speed_mps": _r(float(np.linalg.norm(sep.velocity)), 3)}
    return {**head, **top, "stages": stages}


def is_finite_summary(summary: dict[str, Any]) -> bool:
    """True when every number in the summary is finite (a sanity check for writers)."""
    def ok(v: Any) -> bool:
        if isinstance(v, dict):
            return all(ok(x) for x in v.values())
        if isinstance(v, list):
            return all(ok(x) for x in v)
        if isinstance(v, float):
            return math.isfinite(v)
        return True
    return ok(summary)
