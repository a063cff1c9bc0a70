"""``flight.kml``: one flight's path and landing points for Google Earth.

Written by ``fly`` when the site has a latitude and longitude. Positions east/north of the
pad become latitude/longitude through the same WGS-84 tangent plane as the Monte Carlo's
``landing.kml`` (:mod:`rocketsim.monte.kml`; both are built from :mod:`rocketsim.output.kml`), so
the two files agree; heights are above mean sea level (the pad's altitude plus the
flight's height above the pad, KML ``absolute`` altitude mode).
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from rocketsim.arrays import sorted_unique
from rocketsim.flight.events import EventKind
from rocketsim.output.kml import STAGE_COLOURS, add_placemark, add_style, kml_document, to_lat_lon
from rocketsim.atomic import atomic_write_text
from rocketsim.values.stage_roles import is_lone_stage

#: At most this many points per configuration's path (KML viewers slow down on more).
MAX_POINTS = 2000


def _path(leg) -> np.ndarray:
    """The (n, 3) positions (m east, north, up from the pad) of a leg, thinned to MAX_POINTS."""
    parts = [seg.y[:, 0:3] for seg in leg.segments if len(seg.y)]
    if not parts:
        return np.zeros((0, 3))
    xyz = np.concatenate(parts)
    if len(xyz) > MAX_POINTS:
        keep = sorted_unique(np.concatenate([np.linspace(0, len(xyz) - 1, MAX_POINTS).astype(int), [len(xyz) - 1]]))
        xyz = xyz[keep]
    return xyz


def flight_kml(result, title: str) -> str | None:
    """The KML document (text) of ``result``'s flight, or None when the site has no
    latitude/longitude: the pad, each configuration's path, each stage's landing point."""
    site = result.site
    if site.latitude is None or site.longitude is None:
        return None
    root, doc = kml_document(f"{title}: flight path",
                             "Simulated flight path (heights above mean sea level) and landing points.")
    for k, leg in enumerate(result.legs):
        colour = STAGE_COLOURS[k % len(STAGE_COLOURS)]
        add_style(doc, f"path_{k}", line=colour)
        add_style(doc, f"land_{k}", icon=colour, scale=0.8)
    add_placemark(doc, "launch pad", "pad", site.latitude, site.longitude)
    for k, leg in enumerate(result.legs):
        xyz = _path(leg)
        if len(xyz) < 2:
            continue
        lat, lon = to_lat_lon(xyz[:, 0], xyz[:, 1], site.latitude, site.longitude, site.altitude)
        pm = ET.SubElement(doc, "Placemark")
        ET.SubElement(pm, "name").text = "flight path" if is_lone_stage(leg.name) else f"{leg.name} path"
        ET.SubElement(pm, "styleUrl").text = f"#path_{k}"
        line = ET.SubElement(pm, "LineString")
        ET.SubElement(line, "altitudeMode").text = "absolute"
        ET.SubElement(line, "coordinates").text = " ".join(
            f"{b:.7f},{a:.7f},{z + site.altitude:.1f}" for a, b, z in zip(lat, lon, xyz[:, 2]))
    for k, leg in enumerate(result.legs):
        ground = leg.event(EventKind.GROUND)
        if ground is None or (result.is_staged and leg.name not in result.stage_names):
            continue
        lat, lon = to_lat_lon(np.array([ground.position[0]]), np.array([ground.position[1]]),
                              site.latitude, site.longitude, site.altitude)
        add_placemark(doc, "landing" if is_lone_stage(leg.name) else f"{leg.name} landing", f"land_{k}",
                   float(lat[0]), float(lon[0]))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_flight_kml(result, path: str | os.PathLike[str], title: str) -> Path | None:
    """Write ``flight.kml`` atomically; None (nothing written) when the site has no position."""
    text = flight_kml(result, title)
    return None if text is None else atomic_write_text(Path(path), text)
