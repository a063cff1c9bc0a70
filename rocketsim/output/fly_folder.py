"""The whole output folder of one flight, as ``rocketsim fly`` writes it, in one call.

:func:`write_fly_outputs` writes into the folder: the flight's CSV tables, ``summary.json``
and ``trajectory.png`` (:func:`rocketsim.output.flight_files.write_flight_outputs`),
``flight.kml`` when the site has a latitude and longitude, ``flight.png`` and
``report.html`` (:mod:`rocketsim.output.run_files`); docs/outputs.md lists every file.
Each file is written atomically. The folder rules (claiming it, the marker) are
:mod:`rocketsim.output.folders`' and stay with the caller.

Speed: given a started :class:`~rocketsim.output.plot_worker.PlotWorker`, the figures are
drawn in its forked process while this one writes the CSV files and renders the report;
without one they are drawn here, one after the other, into the same files.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from rocketsim.flight import summary as summaries  # flight_summary looked up when called (a test may replace it)
from rocketsim.output.flight_files import write_flight_outputs
from rocketsim.output.flight_png_parts import split_flight_png
from rocketsim.output.plot_worker import PlotWorker
from rocketsim.output.report import render_report, write_report
from rocketsim.output.run_files import flight_png_jobs, run_files, run_jobs
from rocketsim.output.units import SI

#: Called with the flight's summary dict (summary.json's content) before any file is written.
SummaryCallback = Callable[[dict[str, Any]], None]


def write_fly_outputs(result, mission, folder: str | os.PathLike[str], *, units: str = SI,
                      plots: PlotWorker | None = None,
                      on_summary: SummaryCallback | None = None) -> tuple[dict[str, Any], list[Path]]:
    """Write every file of ``rocketsim fly`` for ``result`` (a FlightResult of ``mission``,
    the loaded Mission) into ``folder`` (created if missing); returns (the summary dict,
    the paths written: the CSVs, summary.json, trajectory.png, flight.kml if any,
    flight.png, report.html).

    ``units`` (``si`` or ``imperial``) is report.html's; the files' numbers are SI.
    ``plots``: a started plot worker that draws the figures in parallel (the CLI forks it
    before loading the mission, so that its matplotlib import overlaps the flight).
    ``on_summary`` is called with the summary as soon as it is known, before the files:
    the CLI prints the results table there, so the terminal does not wait for the figures.
    """
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    figures = flight_png_jobs(result, mission, out)
    if plots is not None:
        # trajectory.png and flight.png go to the helper first (they need only the flight)
        # and are drawn while this process sums up the flight, writes the CSV files and
        # renders report.html, which then embeds them; flight.png is drawn by both of the
        # helper's processes at once (flight_png_parts).
        plots.submit_trajectory(result, out / "trajectory.png", None, also=[split_flight_png(job) for job in figures])
    summary = summaries.flight_summary(result)
    if on_summary is not None:
        on_summary(summary)
    extra = run_files("fly", result, summary, mission, out, units=units, figures=figures)
    # Imported when the files are written rather than with this module (which the CLI
    # imports before forking the plot helper): the helper never writes the KML. Written
    # before the figures are waited for, while the helper draws them.
    from rocketsim.output.flight_kml import write_flight_kml

    kml = write_flight_kml(result, out / "flight.kml", mission.name)  # None: the site has no position
    page: str | None = None
    if plots is not None:
        page = render_report(extra.context, placeholders=True)
        written = write_flight_outputs(result, out, plot_writer=plots.write)
    else:
        written = write_flight_outputs(result, out)
        run_jobs(extra.figures)
    written += [kml] if kml is not None else []
    written += [*extra.paths[:-1], write_report(extra.report_path, extra.context, page)]
    return summary, written
