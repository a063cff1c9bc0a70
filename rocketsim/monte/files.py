"""A Monte Carlo's files (docs/outputs.md), every one written atomically.

:func:`write_monte_outputs` writes ``summary.json``, ``trajectory.png``, ``landing.png``,
``apogee.png`` and, when the site has latitude and longitude, ``landing.kml`` (``runs.csv``
and its sidecar are the runner's). :func:`write_monte_folder` writes the whole folder as
``rocketsim monte`` does, in one call: those, then ``flight.png`` of the nominal flight and
``report.html`` embedding every figure (:mod:`rocketsim.output.run_files`). Given a started
:class:`~rocketsim.output.plot_worker.PlotWorker` (preloading :data:`MONTE_FIGURES`), the
figures are drawn on two cores in its processes; without one, here in turn.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from rocketsim.values.mission import Mission
from rocketsim.monte.kml import landing_kml
from rocketsim.monte.accumulate import SafeArea
from rocketsim.monte.runner import StreamedRuns
from rocketsim.monte.statistics import accumulate, statistics_from, summary_from
from rocketsim.atomic import atomic_write_text
from rocketsim.output.figure_file import save_figure
from rocketsim.output.plot_worker import PlotWorker
from rocketsim.output.run_files import run_files, run_jobs
from rocketsim.output.units import SI


#: Keys every summary.json has (docs/outputs.md), taken from the nominal flight (run 0).
NOMINAL_KEYS = ("rocketsim_version", "mission_file", "mission_sha256", "motors", "deployments", "warnings")


def nominal_keys(nominal) -> dict[str, Any]:
    """The summary keys (docs/outputs.md) of the nominal flight (its warnings and deployments: run 0's;
    every run's warning codes are counted under ``warning_counts``)."""
    from rocketsim.flight.summary import flight_summary

    full = flight_summary(nominal)
    return {k: full[k] for k in NOMINAL_KEYS}


def draw_figure(name: str, args: tuple, path: Path) -> Path:
    """Draw :mod:`rocketsim.monte.figures`' ``name`` of ``args`` into ``path`` (a job:
    named, so that a process handing the job on need not import matplotlib)."""
    from rocketsim.monte import figures

    return save_figure(getattr(figures, name)(*args), path)


def write_monte_outputs(runs: StreamedRuns, mission: Mission, out_dir: str | Path,
                        model: dict[str, Any] | None = None, plots: bool = True,
                        area: SafeArea | None = None,
                        draw: Callable[[list[tuple[Any, tuple]]], None] | None = None,
                        ) -> tuple[dict[str, Any], list[Path]]:
    """Write the summary and figures into ``out_dir``; returns (summary, paths written).

    One streaming pass over the runs (in memory, or runs.csv for :class:`StreamedRuns`)
    gives every figure; ``area`` adds the fraction landing outside it. ``draw``: given the
    figures as jobs (``(function, args)``, each writing one PNG atomically), heaviest
    first, it runs them (the CLI collects them to draw with flight.png on two cores);
    by default they are drawn here, in turn. The paths returned include the figures'.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    acc = accumulate(runs, area)
    stats = statistics_from(acc)
    summary = {**nominal_keys(runs.nominal), **summary_from(acc, mission.name, model, stats)}
    written = [atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")]
    if plots:
        n_failed = summary["n_failed"]
        jobs = [(draw_figure, ("trajectory_figure", (runs.nominal, stats), out / "trajectory.png")),
                (draw_figure, ("landing_figure", (stats, mission.name, summary["n_runs"], n_failed, area),
                               out / "landing.png")),
                (draw_figure, ("apogee_figure", (stats, mission.name), out / "apogee.png"))]
        (draw or run_jobs)(jobs)
        written.extend(args[2] for _, args in jobs)
    site = mission.launch.site
    if site.latitude is not None and site.longitude is not None:
        written.append(atomic_write_text(out / "landing.kml", landing_kml(stats, site.latitude, site.longitude, mission.name,
                                                                         site.altitude)))
    return summary, written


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
