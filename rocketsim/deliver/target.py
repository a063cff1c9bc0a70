"""A delivery's target given by latitude and longitude, as the pad-centred point it aims at."""

from __future__ import annotations

from rocketsim.errors import InputError
from rocketsim.values.mission import Mission


def target_from_latlon(mission: Mission, latitude_deg: float, longitude_deg: float) -> tuple[float, float]:
    """The target (m east, north of the pad, on the WGS-84 tangent plane at the site) of a
    point given in degrees; an InputError when the mission's site has no latitude and
    longitude, or the latitude is outside [-90, 90]."""
    from rocketsim.flight.geodesy import latlon_to_local

    site = mission.launch.site
    if site.latitude is None or site.longitude is None:
        raise InputError.single(mission.source_label, "launch.site",
                                "--target-latlon needs the site's latitude and longitude, which the mission does not give")
    if not -90.0 <= latitude_deg <= 90.0:
        raise InputError.single("command line", "--target-latlon",
                                f"latitude must lie in [-90, 90] degrees, got {latitude_deg:g}")
    return latlon_to_local(latitude_deg, longitude_deg, site.latitude, site.longitude, site.altitude)
