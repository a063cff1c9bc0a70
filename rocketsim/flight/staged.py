"""Two-stage rockets and boosted darts: the toolbox's ``rocketflight_2_stage`` (manual §3.2).

The stacked rocket flies off the rail to ``separation_time`` (or to its apogee, if that
comes first, with a warning); at the separation instant both stages start from the stacked
state: the same attitude and angular velocity, each stage's CG at its own place on the
axis with the rigid-body velocity there (so Σ mᵢvᵢ equals the stacked momentum and
Σ (Iᵢω + rᵢ × mᵢvᵢ) its angular momentum), then each flies to apogee and down under its
own recovery (the upper stage's motor lights ``ignition_delay`` s later). Ballistic
failure: the stages still separate, no canopy opens (manual §3.5).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight.events import Event, EventKind
from rocketsim.flight.frames import launch_quaternion, quaternion_to_matrix, rail_direction
from rocketsim.flight.inputs import NOMINAL, Perturbation, kernel_inputs
from rocketsim.flight.legs import Leg, ascend, fly_leg, initial_state, mass_at
from rocketsim.rocket.configuration import Configuration
from rocketsim.rocket.staging import booster_front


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


def fly_staged(
    prepared,
    atmosphere: AtmosphereTable,
    declination_deg: float,
    bearing_deg: float,
    ballistic_failure: bool = False,
    perturbation: Perturbation = NOMINAL,
    tolerance: float = 1.0,
) -> tuple[tuple[Leg, Leg, Leg], list[str]]:
    """Fly a prepared two-stage mission; returns the (combined, upper, booster) legs."""
    mission = prepared.mission
    configs = prepared.configurations
    combined, upper, booster = configs["combined"], configs["upper"], configs["booster"]
    launch = mission.launch
    site_alt = launch.site.altitude
    direction = rail_direction(declination_deg, bearing_deg)
    t_sep = mission.staging.separation_time
    warnings: list[str] = []
    inputs = kernel_inputs(combined, atmosphere, site_alt, launch.rail_length, direction, perturbation)
    y0 = initial_state(launch_quaternion(declination_deg, bearing_deg))
    segments, events, cause = ascend("combined", combined, inputs, 0.0, y0, launch.rail_length, until=t_sep,
                                     tolerance=tolerance)
    empty_upper = Leg("upper", upper, (), (), "the stacked rocket failed before separation")
    empty_booster = Leg("booster", booster, (), (), "the stacked rocket failed before separation")
    if cause is not None or (events and events[-1].kind == EventKind.GROUND):
        cause = cause or "the stacked rocket hit the ground before separation"
        return (Leg("combined", combined, tuple(segments), tuple(events), cause), empty_upper, empty_booster), warnings
    t, y = segments[-1].t_end, segments[-1].y_end
    if events and events[-1].kind == EventKind.APOGEE:
        warnings.append(f"the stacked rocket reached apogee at {t:.2f} s, before the separation time "
                        f"{t_sep:g} s; the stages separate at apogee")
        # The upper motor's delay counts from the separation that really happened.
        upper = replace(upper, ignition_time=t + mission.staging.ignition_delay)
    velocity = y[7:10] / mass_at(combined, t)
    events = list(events) + [Event(EventKind.SEPARATION, t, y[0:3].copy(), velocity)]
    combined_leg = Leg("combined", combined, tuple(segments), tuple(events))
    legs = [combined_leg]
    for config, offset in ((upper, 0.0), (booster, booster_front(mission))):
        y_stage = separate(combined, config, offset, t, y)
        leg, more = fly_leg(config.name, config, atmosphere, site_alt, t, y_stage, 0.0, direction,
                            ballistic_failure, perturbation, tolerance)
        legs.append(Leg("upper" if config is upper else "booster", leg.config, leg.segments, leg.events, leg.abort))
        warnings += more
    return (legs[0], legs[1], legs[2]), warnings
