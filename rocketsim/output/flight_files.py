"""Everything ``rocketsim fly`` writes for one flight (docs/outputs.md), atomically.

Single stage: ``ascent.csv``, ``descent.csv``, ``flight_variables.csv``, ``summary.json``,
``trajectory.png``. Staged: ``ascent_<config>.csv`` for each configuration flown (each
stack above a separation, then each stage under its own name), ``descent_<stage>.csv``
for each stage, ``flight_variables_<config>.csv`` for each configuration;
``summary.json``; ``trajectory.png`` (an unnamed two-stage rocket's configurations are
``combined``, ``upper`` and ``booster``). Nothing is written outside ``out_dir``.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from typing import Callable

from rocketsim.flight.summary import flight_summary
from rocketsim.atomic import atomic_write_text
from rocketsim.output.tables import ascent_table, descent_table, flight_variables, write_csv
from rocketsim.output.trajectory_png import write_trajectory_png  # imports matplotlib only when it draws



def summary_json(result, extra: dict | None = None) -> str:
    """``summary.json`` text: :func:`~rocketsim.flight.summary.flight_summary` plus the
    ``extra`` keys a command adds (delivery's setting), indented."""
    return json.dumps({**flight_summary(result), **(extra or {})}, indent=2) + "\n"


def _planned(result) -> list[tuple[str, str, object]]:
    """(file name, kind, leg) of every table of ``result``, in writing order."""
    if not result.is_staged:
        leg = result.legs[0]
        return [("ascent.csv", "ascent", leg), ("descent.csv", "descent", leg),
                ("flight_variables.csv", "variables", leg)]
    stages = [result.leg(name) for name in result.stage_names]
    plan: list[tuple[str, str, object]] = []
    plan += [(f"ascent_{file_stem(leg.name)}.csv", "ascent", leg) for leg in result.legs]
    plan += [(f"descent_{file_stem(leg.name)}.csv", "descent", leg) for leg in stages]
    plan += [(f"flight_variables_{file_stem(leg.name)}.csv", "variables", leg) for leg in result.legs]
    return plan


def file_stem(name: str) -> str:
    """A configuration's name as a file-name part: letters, digits, ``+``, ``-``, ``_``
    kept, anything else (spaces, slashes) as ``_``."""
    return "".join(c if c.isalnum() or c in "+-_" else "_" for c in name) or "stage"


_TABLES = {"ascent": ascent_table, "descent": descent_table, "variables": flight_variables}


#: Something that draws the trajectory: (result, path, target) → path written.
PlotWriter = Callable[..., Path]


def write_flight_outputs(result, out_dir: str | os.PathLike[str],
                         target: tuple[float, float] | None = None,
                         plot_writer: PlotWriter = write_trajectory_png,
                         summary_extra: dict | None = None) -> list[Path]:
    """Write the flight's files into ``out_dir`` (created, parents too) and return their
    paths in writing order. ``target`` (east, north in m) is marked on the plot;
    ``plot_writer`` draws ``trajectory.png`` (the CLI passes one that renders in a helper
    process); ``summary_extra`` keys are added to ``summary.json``.

    Each file is written atomically, so an interruption leaves every file either complete
    or absent (or at its previous content).
    """
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for name, kind, leg in _planned(result):
        headers, array = _TABLES[kind](leg)
        written.append(write_csv(folder / name, headers, array))
    written.append(atomic_write_text(folder / "summary.json", summary_json(result, summary_extra)))
    written.append(plot_writer(result, folder / "trajectory.png", target))
    return written
