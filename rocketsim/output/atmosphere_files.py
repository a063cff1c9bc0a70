"""``rocketsim atmosphere``'s files: the table a mission flies through as a CSV (the header
of docs/atmosphere.md) and ``atmosphere.png`` (:mod:`rocketsim.output.atmosphere_plot`).

The table is :func:`rocketsim.mission.atmosphere.build_atmosphere_and_top` of the mission
(any source, extended to 86 km, with the optional constant wind), so what a flyer inspects
is what ``fly`` uses. Both files are written atomically.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rocketsim.values.mission import Mission


@dataclass(frozen=True)
class AtmosphereFiles:
    """What :func:`write_atmosphere_outputs` wrote: the table (an AtmosphereTable), the top
    of the source's own data (m ASL; ISA-based above it), the pad's altitude (m ASL)."""

    table: Any
    source_top_m: float
    pad_altitude_m: float
    csv_path: Path
    png_path: Path


def source_label(mission: Mission) -> str:
    """Short label of the mission's atmosphere source (the plot's title): the source, its
    files (the first three), its time and the constant wind (m/s, from degrees true)."""
    spec = mission.atmosphere
    files: list[Path] = []
    if spec.file is not None:
        files = [Path(spec.file)]
    elif isinstance(spec.files, dict):
        files = [Path(p) for p in spec.files.values()]
    elif spec.files:
        files = [Path(p) for p in spec.files]
    text = f"source {spec.source}"
    if files:
        names = ", ".join(p.name for p in files[:3]) + (", ..." if len(files) > 3 else "")
        text += f" ({names})"
    if spec.time is not None:
        text += f" at {spec.time.isoformat(sep=' ')}"
    if spec.wind is not None:
        text += f" + constant wind {spec.wind.speed:g} m/s from {spec.wind.from_deg:g}°"
    return text


def write_atmosphere_outputs(mission: Mission, csv_path: str | os.PathLike[str], png_path: str | os.PathLike[str],
                             top_m: float | None = None) -> AtmosphereFiles:
    """Build the mission's atmosphere table and write it to ``csv_path`` and its plot to
    ``png_path`` (up to ``top_m`` m ASL, by default 15 km or the source's own top); an
    InputError when ``top_m`` is not above the pad."""
    from rocketsim.errors import InputError
    from rocketsim.formats.atmosphere_csv import write_atmosphere_csv
    from rocketsim.mission.atmosphere import build_atmosphere_and_top
    from rocketsim.output.atmosphere_plot import atmosphere_figure
    from rocketsim.output.figure_file import save_figure

    table, source_top = build_atmosphere_and_top(mission.atmosphere, mission.launch.site, mission.source_label)
    site = mission.launch.site.altitude
    if top_m is not None and top_m <= site:
        raise InputError.single("command line", "--top", f"must be above the pad ({site:g} m ASL), got {top_m:g}")
    write_atmosphere_csv(table, csv_path)
    save_figure(atmosphere_figure(table, site, top_m, source_top_m=source_top, title=source_label(mission)), png_path)
    return AtmosphereFiles(table, source_top, site, Path(csv_path), Path(png_path))
