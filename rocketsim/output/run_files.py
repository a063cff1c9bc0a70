"""``flight.png`` and ``report.html`` of a command's run, as jobs (drawn in the plot worker or in this process).

Every command that flies (``fly``, ``monte`` for its nominal flight, ``deliver`` for the
final setting) adds the same two files to its folder. They are described here as jobs —
``(function, args)`` pairs of module-level functions that each write one file atomically —
so a caller can run them at once (:func:`run_jobs`) or hand them, pickled, to a helper
process (the ``fly`` command draws its figures in a forked helper to stay fast). The
arguments are plain data: the flight's curves (:func:`rocketsim.output.flight_curves.
flight_curves`) and the report's context (:func:`rocketsim.output.report.report_context`),
both computed here from the result and the summary dict, so the helper needs neither the
compiled kernel nor the whole result.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rocketsim.output.flight_curves import flight_curves
from rocketsim.output.report import configuration_reports, report_context, write_report
from rocketsim.output.units import SI

FLIGHT_PNG = "flight.png"
REPORT_HTML = "report.html"


def _write_flight_png(curves, path) -> Path:
    from rocketsim.output.flight_plot import write_flight_png  # matplotlib: only where drawn

    return write_flight_png(curves, path)


@dataclass(frozen=True)
class RunFiles:
    """Jobs that write ``flight.png`` (``figures``) and then ``report.html`` (``report``,
    which embeds the PNGs, so it runs after them), and the paths they write."""

    figures: tuple[tuple[Any, tuple], ...]
    report: tuple[tuple[Any, tuple], ...]
    paths: tuple[Path, ...]
    context: Mapping[str, Any] | None = None  # the report's (report_context)
    report_path: Path | None = None


def flight_png_jobs(result, mission, folder: str | os.PathLike[str]) -> tuple[tuple[Any, tuple], ...]:
    """The job that draws ``flight.png`` of ``result`` (a FlightResult of ``mission``) into
    ``folder``: needs only the flight, so a caller can hand it over before the summary."""
    curves = flight_curves(result, mission.safety.min_static_margin)
    return ((_write_flight_png, (curves, Path(folder) / FLIGHT_PNG)),)


def run_files(
    command: str,
    result,
    summary: Mapping[str, Any],
    mission,
    folder: str | os.PathLike[str],
    *,
    other_figures: Sequence[str] = ("trajectory.png",),
    units: str = SI,
    extra_warnings: Iterable[str] = (),
    figures: tuple[tuple[Any, tuple], ...] | None = None,
) -> RunFiles:
    """The jobs for ``command``'s run into ``folder``: ``result`` is the FlightResult
    drawn in ``flight.png`` (for monte, the nominal flight), ``summary`` the command's
    summary dict. The report embeds ``flight.png`` and then ``other_figures`` (file names in
    ``folder``, written by the command itself; one that is missing is left out).
    ``figures``: the :func:`flight_png_jobs` already made (None: made here)."""
    out = Path(folder)
    figures = flight_png_jobs(result, mission, out) if figures is None else figures
    names = [FLIGHT_PNG, *other_figures]
    context = report_context(command, summary, mission, configuration_reports(result), [out / n for n in names],
                             units=units, extra_warnings=extra_warnings,
                             atmosphere_label=result.atmosphere.source)
    report = ((write_report, (out / REPORT_HTML, context)),)
    return RunFiles(figures, report, (out / FLIGHT_PNG, out / REPORT_HTML), context, out / REPORT_HTML)


def run_jobs(*job_lists: Iterable[tuple[Any, tuple]]) -> None:
    """Run jobs here, in order."""
    for jobs in job_lists:
        for function, args in jobs:
            function(*args)
