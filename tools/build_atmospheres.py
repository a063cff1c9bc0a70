"""Regenerate ``missions/atmospheres/*.csv`` from the CRS reference atmospheres.

Sources (``../shared/reference`` beside the checkout, or ``$ROCKETSIM_REFERENCE``, or
``--reference DIR``):

* ``crs/history/atmospheres/*.xml`` (``<WindProfile>``: Altitude, Xwind, Ywind, Zwind,
  Rho, Theta) for the Met Office 2006-10-08 profiles and the F214-level files;
* ``crs/atmospheres/*.csv`` for the ``wp*`` files and ``no-wind-isa``: these already hold
  the physical air velocity (``wind_toward_*``); the script checks them against the
  history XMLs of the same name where one exists.

Conversion: CRS stores the vector the wind comes FROM (the core forms the air-relative
velocity as U + W), so the air's velocity written here is −(Xwind, Ywind, Zwind).
Altitude, density and temperature are copied as stored (including the F214-level files'
0.447 speed factor and linear density: see ``missions/atmospheres/README.md``).

Usage: ``python tools/build_atmospheres.py [--reference DIR] [--out DIR]``.
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from rocketsim.atmosphere.table import AtmosphereTable  # noqa: E402 (path set above)
from rocketsim.formats.atmosphere_csv import write_atmosphere_csv  # noqa: E402

#: The XML tags read (CRS spells the winds both Xwind and XWind: matched case-insensitively).
_XML_TAGS = ("Altitude", "Xwind", "Ywind", "Zwind", "Rho", "Theta")


def read_crs_xml(path: Path) -> dict[str, np.ndarray]:
    """The six comma lists of a CRS ``<WindProfile>`` as float arrays, by tag."""
    root = ET.parse(path).getroot()
    children = {child.tag.lower(): child for child in root}
    out = {}
    for tag in _XML_TAGS:
        node = children.get(tag.lower())
        if node is None or node.text is None:
            raise ValueError(f"{path}: no <{tag}>")
        out[tag] = np.array([float(x) for x in node.text.split(",")])
    return out


def table_from_crs_xml(path: Path) -> AtmosphereTable:
    """Project-convention table from a CRS XML: wind = −(Xwind, Ywind, Zwind) (0 − x, so no −0.0)."""
    d = read_crs_xml(path)
    return AtmosphereTable(
        d["Altitude"], 0.0 - d["Xwind"], 0.0 - d["Ywind"], 0.0 - d["Zwind"], d["Rho"], d["Theta"], source=path.name
    )


def table_from_crs_csv(path: Path) -> AtmosphereTable:
    """Project-convention table from a ``crs/atmospheres`` CSV (its physical columns)."""
    with path.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    col = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return AtmosphereTable(
        col["altitude_m"],
        col["wind_toward_east_mps"],
        col["wind_toward_north_mps"],
        col["wind_up_mps"],
        col["density_kgm3"],
        col["temperature_K"],
        source=path.name,
    )


def _same(a: AtmosphereTable, b: AtmosphereTable) -> bool:
    return a.as_matrix().shape == b.as_matrix().shape and np.allclose(a.as_matrix(), b.as_matrix(), atol=1e-9)


def build(reference: Path, out: Path) -> list[Path]:
    """Write every converted table into ``out``; returns the written paths."""
    history = reference / "crs" / "history" / "atmospheres"
    modern = reference / "crs" / "atmospheres"
    out.mkdir(parents=True, exist_ok=True)
    written = []
    csv_names = {p.stem for p in modern.glob("*.csv") if p.stem != "atmospheres_index"}
    for path in sorted(modern.glob("*.csv")):
        if path.stem == "atmospheres_index":
            continue
        table = table_from_crs_csv(path)
        xml = history / f"{path.stem}.xml"
        if xml.exists() and not _same(table, table_from_crs_xml(xml)):
            raise SystemExit(f"{path} disagrees with {xml} after the sign conversion")
        written.append(write_atmosphere_csv(table, out / f"{path.stem}.csv"))
    for path in sorted(history.glob("*.xml")):
        if path.stem not in csv_names:
            written.append(write_atmosphere_csv(table_from_crs_xml(path), out / f"{path.stem}.csv"))
    return written


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; exit status 0 on success."""
    default_ref = Path(os.environ.get("ROCKETSIM_REFERENCE", REPO.parent / "shared" / "reference"))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=Path, default=default_ref)
    parser.add_argument("--out", type=Path, default=REPO / "missions" / "atmospheres")
    args = parser.parse_args(argv)
    build(args.reference, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
