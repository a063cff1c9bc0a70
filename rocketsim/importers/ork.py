"""Read an OpenRocket ``.ork`` design (OpenRocket's XML, as its own loader reads it).

:func:`parse_ork_bytes` unpacks the container (:mod:`~rocketsim.importers.ork_container`),
decodes and checks the XML (:mod:`~rocketsim.importers.ork_xml`), reads the component tree
(:mod:`~rocketsim.importers.ork_tree`) and resolves its geometry
(:mod:`~rocketsim.importers.ork_placement`). The mapping onto a rocketsim mission is
:mod:`~rocketsim.importers.ork_mission`. Every fault is an
:class:`~rocketsim.errors.InputError`; all problems of a file are reported together.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from rocketsim.errors import InputError
from rocketsim.importers.ork_container import unpack
from rocketsim.importers.ork_placement import Layout, build_layout
from rocketsim.importers.ork_tree import Component, Skip, Values, build_tree, file_version
from rocketsim.importers.ork_xml import MAX_XML_BYTES, safe_xml_root

#: Largest ``.ork`` file read (bytes): the biggest real one is 0.3 MB.
MAX_FILE_BYTES = MAX_XML_BYTES


@dataclass(frozen=True)
class OrkDesign:
    """A parsed design: source name, container, file version (major·100 + minor), name,
    the XML root (simulations are read from it), the component tree and its geometry,
    and the reader holding the warnings."""

    source: str
    container: str
    version: int
    name: str
    root: ET.Element
    rocket: Component
    layout: Layout
    values: Values


def read_design_file(path: str | Path) -> bytes:
    """The bytes of a design file (refusing absurdly large ones)."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputError.single(path.name, "", f"refused: {size / 1e6:.0f} MB is more than any design file "
                                    f"({MAX_FILE_BYTES // 2**20} MB)")
        return path.read_bytes()
    except OSError as exc:
        raise InputError.single(path.name, "", f"cannot read the file ({exc.strerror or exc})") from None


def design_root(data: bytes, source: str) -> tuple[ET.Element, str]:
    """The XML root of a design file's document and its container (zip, gzip, xml)."""
    payload = unpack(data, source)
    return safe_xml_root(payload.data, source), payload.container


def parse_ork_bytes(data: bytes, source: str) -> OrkDesign:
    """Parse the bytes of an ``.ork`` file; ``source`` names it in messages."""
    root, container = design_root(data, source)
    return parse_ork_root(root, source, container)


def parse_ork_root(root: ET.Element, source: str, container: str = "xml") -> OrkDesign:
    if root.tag != "openrocket":
        raise InputError.single(source, root.tag[:40], "not an OpenRocket design (the root element is not <openrocket>)")
    values = Values(source)
    version = file_version(root, values)
    rocket = build_tree(root, values)
    try:
        layout = build_layout(values, rocket)
    except Skip:  # a problem already recorded stopped the layout
        layout = None
    if values.problems or layout is None:
        raise InputError(values.problems)
    return OrkDesign(source, container, version, rocket.name, root, rocket, layout, values)


def parse_ork(path: str | Path) -> OrkDesign:
    """Read and parse an ``.ork`` file. Raises :class:`InputError` (exit 2) on any problem."""
    path = Path(path)
    return parse_ork_bytes(read_design_file(path), path.name)
