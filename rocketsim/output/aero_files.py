"""``rocketsim info -o DIR`` files: aero.csv, aero.png and the toolbox's INTAB1–3 CSVs.

Per configuration (docs/outputs.md): ``aero.csv`` (columns
:data:`rocketsim.rocket.description.AERO_COLUMNS`), ``aero.png``
(:func:`rocketsim.output.aero_plot.aero_figure`), ``intab1.csv`` (the time table),
``intab2.csv`` (DATCOM Cd against α and Reynolds number) and ``intab3.csv`` (CNα, Xcp),
headers with units. A staged mission has several configurations; each file then carries
the configuration's name, ``aero_<name>.csv`` and so on. Every file is written atomically.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from rocketsim.atomic import atomic_open
from rocketsim.output.figure_file import save_figure


def _number(value: float) -> str:
    return f"{value:.9g}"


def write_table_csv(path: Path, columns: Sequence[str], rows: Sequence[Sequence[float]]) -> Path:
    """``rows`` under the header ``columns`` to ``path``, atomically (9 significant digits)."""
    with atomic_open(path, "w") as handle:
        handle.write(",".join(columns) + "\n")
        for row in rows:
            handle.write(",".join(_number(float(v)) for v in row) + "\n")
    return path


def file_stem(name: str, several: bool) -> str:
    """``""`` for a lone configuration, ``"_<name>"`` (a file-name-safe form) otherwise."""
    if not several:
        return ""
    safe = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "configuration"
    return f"_{safe}"


def write_configuration_files(folder: Path, name: str, curve: Mapping[str, Sequence[float]],
                              tables: Mapping[str, Mapping[str, Any]], title: str, reference_diameter_m: float,
                              several: bool = False) -> list[Path]:
    """One configuration's five files in ``folder``; returns their paths."""
    from rocketsim.output.aero_plot import aero_figure

    stem = file_stem(name, several)
    columns = list(curve)
    rows = list(zip(*(curve[c] for c in columns)))
    written = [write_table_csv(folder / f"aero{stem}.csv", columns, rows)]
    written.append(save_figure(aero_figure(curve, title, reference_diameter_m), folder / f"aero{stem}.png"))
    for key in ("intab1", "intab2", "intab3"):
        written.append(write_table_csv(folder / f"{key}{stem}.csv", tables[key]["columns"], tables[key]["rows"]))
    return written
