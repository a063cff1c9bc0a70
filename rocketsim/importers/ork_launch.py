"""An OpenRocket stored simulation → the mission's launch settings (used by
:mod:`rocketsim.importers.ork_mission`).

The launch rod (length in m, angle from vertical and direction in degrees clockwise from
north), the site (latitude, longitude in degrees, altitude in m) and the average wind
(speed in m/s, direction it blows from) come from the stored simulation flying the
configuration (``ork_events``); what rocketsim cannot take over (turbulence, multi-level
wind, extended ISA, rod angles beyond 45°) is named in a warning or a note.
"""

from __future__ import annotations

from rocketsim.importers.ork_events import Simulation


def launch_settings(sim: Simulation | None, warn) -> tuple[dict[str, object], dict[str, object], str, str]:
    """(``[launch]`` table, ``[atmosphere]`` table, launch comment, atmosphere note) from
    ``sim`` (module docstring); defaults, with a warning, when the design stores none."""
    if sim is None:
        warn("the design stores no simulation: launch settings are defaults (1 m rod, vertical, ISA, no wind); edit them")
        return {"rail_length": 1.0, "declination": 0.0, "bearing": 0.0}, {"source": "isa"}, "", ""
    angle, bearing = sim.rod_angle, sim.bearing
    if angle < 0.0:
        angle, bearing = -angle, bearing + 180.0
    if angle > 45.0:
        warn(f"simulation {sim.index}: rod angle {angle:g}° from vertical is beyond rocketsim's 45°; written as 45°")
        angle = 45.0
    site: dict[str, object] = {}
    if sim.latitude is not None and -90.0 <= sim.latitude <= 90.0:
        site["latitude"] = sim.latitude
    if sim.longitude is not None and -180.0 <= sim.longitude <= 360.0:
        site["longitude"] = sim.longitude
    site["altitude"] = sim.site_altitude
    launch = {"rail_length": sim.rod_length, "declination": angle, "bearing": bearing % 360.0, "site": site}
    atmosphere: dict[str, object] = {"source": "isa"}
    if sim.wind_speed > 0.0:
        atmosphere["wind"] = {"speed": sim.wind_speed, "from": sim.wind_from_deg % 360.0}
    notes = []
    if sim.turbulence > 0.0 and sim.wind_speed > 0.0:
        notes.append(f"OpenRocket's wind turbulence ({sim.turbulence:g} of the mean) is not modelled here; "
                     "rocketsim monte perturbs the wind instead")
    if sim.wind_model.lower() == "multilevel":
        warn(f"simulation {sim.index}: uses a multi-level wind profile; imported as its average wind "
             f"{sim.wind_speed:g} m/s (give a table in [atmosphere] for the profile)")
    if sim.atmosphere != "isa" and ((sim.base_temperature or 288.15) != 288.15 or (sim.base_pressure or 101325.0) != 101325.0):
        warn(f"simulation {sim.index}: extended ISA (base {sim.base_temperature} K, {sim.base_pressure} Pa) imported as the standard ISA")
    launch_comment = (f"from OpenRocket simulation {sim.index} ({sim.name!r}): rod length, angle from vertical, "
                      "direction (deg clockwise from north)" + (", turned into the wind" if sim.into_wind else ""))
    return launch, atmosphere, launch_comment, "; ".join(notes)
