"""The pieces every rocketsim KML file shares: the document and its pad, styles, placemarks.

Metres east/north of the pad become latitude/longitude through the inverse of the
delivery's WGS-84 tangent plane (:func:`rocketsim.flight.geodesy.local_to_latlon`,
points at the pad's altitude), so ``rocketsim deliver --target LAT,LON`` and the KML
agree on where a point is.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping

import numpy as np

from rocketsim.flight.geodesy import local_to_latlon

_NS = "http://www.opengis.net/kml/2.2"
#: KML colours are aabbggrr.
#: Landing-point icon colours by stage, top first (blue, red, purple, orange, brown, olive).
STAGE_COLOURS = ("ffb47a1f", "ff2827d6", "ffbd6794", "ff0e7fff", "ff4b568c", "ff22bdbc")
ELLIPSE_COLOURS = ("ff2827d6", "ff2ca02c", "ff595959")


def to_lat_lon(east_m: np.ndarray, north_m: np.ndarray, lat0: float, lon0: float,
               altitude_m: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Latitude and longitude (deg) of points east/north (m) of (lat0, lon0) at ``altitude_m``."""
    return local_to_latlon(east_m, north_m, lat0, lon0, altitude_m)


def kml_coordinates(lat: np.ndarray, lon: np.ndarray) -> str:
    return " ".join(f"{b:.7f},{a:.7f},0" for a, b in zip(lat, lon))


def add_style(doc: ET.Element, sid: str, line: str | None = None, icon: str | None = None, scale: float = 0.5) -> None:
    style = ET.SubElement(doc, "Style", id=sid)
    if icon:
        s = ET.SubElement(style, "IconStyle")
        ET.SubElement(s, "color").text = icon
        ET.SubElement(s, "scale").text = f"{scale:g}"
        ic = ET.SubElement(s, "Icon")
        ET.SubElement(ic, "href").text = "http://maps.google.com/mapfiles/kml/shapes/shaded_dot.png"
    if line:
        s = ET.SubElement(style, "LineStyle")
        ET.SubElement(s, "color").text = line
        ET.SubElement(s, "width").text = "2"
        p = ET.SubElement(style, "PolyStyle")
        ET.SubElement(p, "color").text = "33" + line[2:]


def add_placemark(parent: ET.Element, name: str, style: str, lat: float, lon: float) -> None:
    pm = ET.SubElement(parent, "Placemark")
    ET.SubElement(pm, "name").text = name
    ET.SubElement(pm, "styleUrl").text = f"#{style}"
    pt = ET.SubElement(pm, "Point")
    ET.SubElement(pt, "coordinates").text = f"{lon:.7f},{lat:.7f},0"


def kml_document(name: str, description: str) -> tuple[ET.Element, ET.Element]:
    """A new KML root and its ``Document`` (named, described, with the pad's style); the
    description gains the frame sentence every rocketsim KML carries."""
    ET.register_namespace("", _NS)
    root = ET.Element(f"{{{_NS}}}kml")
    doc = ET.SubElement(root, "Document")
    ET.SubElement(doc, "name").text = name
    ET.SubElement(doc, "description").text = f"{description} Positions from the WGS-84 local tangent plane at the pad."
    add_style(doc, "pad", icon="ff000000", scale=1.0)
    return root, doc
