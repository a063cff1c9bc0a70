"""``landing.kml``: Monte Carlo landing points and ellipses for Google Earth.

Metres east/north of the pad become latitude/longitude through the inverse of the
delivery's WGS-84 tangent plane (:func:`rocketsim.flight.geodesy.local_to_latlon`,
points at the pad's altitude), so ``rocketsim deliver --target LAT,LON`` and the KML
agree on where a point is.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping

from rocketsim.monte.statistics import LegStatistics
from rocketsim.output.kml import (ELLIPSE_COLOURS, STAGE_COLOURS, add_placemark, add_style, kml_coordinates,
                                  kml_document, to_lat_lon)
from rocketsim.values.stage_roles import is_lone_stage


def landing_kml(stats: Mapping[str, LegStatistics], latitude: float, longitude: float, title: str,
                altitude_m: float = 0.0) -> str:
    """The KML document (text): the pad, each stage's landing points, its ellipses as polygons
    (pad at ``latitude``, ``longitude`` in degrees and ``altitude_m`` above the ellipsoid)."""
    root, doc = kml_document(
        f"{title}: landing dispersion",
        "Monte Carlo landing points and Mahalanobis ellipses (1σ holds 39.3 %, 2σ 86.5 % of a 2-D Gaussian, "
        "plus the 95 % ellipse).")
    styles = {leg: f"pt_{k}" for k, leg in enumerate(stats)}
    for k, leg in enumerate(stats):
        add_style(doc, styles[leg], icon=STAGE_COLOURS[k % len(STAGE_COLOURS)])
    for k, colour in enumerate(ELLIPSE_COLOURS):
        add_style(doc, f"ell_{k}", line=colour)
    add_placemark(doc, "launch pad", "pad", latitude, longitude)
    for leg, s in stats.items():
        folder = ET.SubElement(doc, "Folder")
        ET.SubElement(folder, "name").text = "landings" if is_lone_stage(leg) else f"{leg} landings"
        if s.sampled:
            ET.SubElement(folder, "description").text = f"a random {len(s.landing)} of the {s.n} landings"
        lat, lon = to_lat_lon(s.landing[:, 0], s.landing[:, 1], latitude, longitude, altitude_m)
        for i, (a, b) in enumerate(zip(lat, lon)):
            add_placemark(folder, f"{i}", styles[leg], float(a), float(b))
        for k, e in enumerate(s.ellipses):
            pts = e.points(91)
            elat, elon = to_lat_lon(pts[:, 0], pts[:, 1], latitude, longitude, altitude_m)
            pm = ET.SubElement(folder, "Placemark")
            ET.SubElement(pm, "name").text = e.label if is_lone_stage(leg) else f"{leg} {e.label}"
            ET.SubElement(pm, "description").text = (
                f"semi-axes {e.semi_major_m:.0f} m × {e.semi_minor_m:.0f} m, major axis toward {e.orientation_deg:.0f}°")
            ET.SubElement(pm, "styleUrl").text = f"#ell_{min(k, 2)}"
            poly = ET.SubElement(pm, "Polygon")
            ET.SubElement(poly, "tessellate").text = "1"
            ring = ET.SubElement(ET.SubElement(poly, "outerBoundaryIs"), "LinearRing")
            ET.SubElement(ring, "coordinates").text = kml_coordinates(elat, elon)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
