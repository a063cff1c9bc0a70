"""The whole output folder of a Monte Carlo, as ``rocketsim monte`` writes it, in one call.

After the runs (``runs.csv`` and its sidecar are the runner's), :func:`write_monte_folder`
writes ``summary.json``, ``trajectory.png``, ``landing.png``, ``apogee.png``,
``landing.kml`` when the site has a latitude and longitude
(:func:`rocketsim.monte.report.write_monte_outputs`), ``flight.png`` of the nominal flight
and ``report.html`` embedding every figure (:mod:`rocketsim.output.run_files`);
docs/monte-carlo.md describes them. Given a started
:class:`~rocketsim.output.plot_worker.PlotWorker` (preloading :data:`MONTE_FIGURES`), the
figures are drawn on two cores in its processes; without one, here in turn.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from rocketsim.monte.accumulate import SafeArea
from rocketsim.monte.report import write_monte_outputs
from rocketsim.monte.runner import StreamedRuns
from rocketsim.output.plot_worker import PlotWorker
from rocketsim.output.run_files import run_files, run_jobs
from rocketsim.output.units import SI
from rocketsim.values.mission import Mission

#: What a plot worker imports for ``monte`` while the runs fly: its three dispersion
#: figures and the nominal flight's flight.png.
MONTE_FIGURES = ("rocketsim.monte.figures", "rocketsim.output.flight_plot")


def write_monte_folder(runs: StreamedRuns, mission: Mission, folder: str | os.PathLike[str],
                       model: dict[str, Any] | None = None, *, area: SafeArea | None = None, units: str = SI,
                       plots: PlotWorker | None = None) -> tuple[dict[str, Any], list[Path]]:
    """Write the Monte Carlo's files for ``runs`` of ``mission`` into ``folder``; returns
    (the summary dict written to summary.json, the paths written, report.html last).

    ``model``: the uncertainty model's ``as_dict()`` (recorded in the summary); ``area``:
    the safe area whose exceedance is reported; ``units``: report.html's (``si`` or
    ``imperial``; the files' numbers are SI).
    """
    figures: list = []
    summary, written = write_monte_outputs(runs, mission, folder, model, area=area, draw=figures.extend)
    extra = run_files("monte", runs.nominal, summary, mission, folder, units=units,
                      other_figures=[p.name for p in written if p.suffix == ".png"])
    if plots is not None:
        # The helper draws trajectory and landing, its fork flight.png and apogee.
        plots.run(first=figures[:2], also=[*extra.figures, *figures[2:]])
    else:
        run_jobs(figures, extra.figures)
    run_jobs(extra.report)  # after the figures: the page embeds them
    return summary, [*written, *extra.paths]
