"""``rocketsim fly [MISSION] [-o DIR] [--ballistic-failure] [--strict] [--force] [--json] [--quiet]``.

Writes into ``out/<stem>/`` (or ``-o DIR``), claimed before flying (the folder rules of
docs/outputs.md, :mod:`rocketsim.output.folders`), the files of
:func:`rocketsim.output.fly_folder.write_fly_outputs`.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import typer
from rich.table import Table

from rocketsim.cli import early_worker
from rocketsim.cli.result_tables import units_option
from rocketsim.cli.common import (
    input_notes,
    DEFAULT_MISSION,
    EXIT_SIMULATION,
    Printer,
    claim_output,
    fail,
    force_option,
    guarded,
    json_option,
    note_first_compile,
    out_option,
    output_dir,
    quiet_option,
    strict_exit,
    strict_option,
    warning_lines,
)


def _flush() -> None:
    """Push what was printed to the terminal now (stdout may be block-buffered in a pipe)."""
    try:
        sys.stdout.flush()
    except (OSError, ValueError):
        pass  # a closed stdout: the pipe guard drops the rest


def results_table(summary: dict[str, Any], title: str, units: str = "si", site_known: bool = True) -> Table:
    """The console table of one flight (single stage) or one column per stage: the rows of
    report.html (:func:`rocketsim.output.result_rows.flight_table`)."""
    from rocketsim.cli.result_tables import rich_table
    from rocketsim.output.result_rows import flight_table

    return rich_table(flight_table(summary, units, site_known), title)


def fly(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    out: Path | None = out_option("fly"),
    ballistic_failure: bool = typer.Option(False, "--ballistic-failure", help="No canopy opens: fly to the ground."),
    strict: bool = strict_option(),
    force: bool = force_option(),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
    units: str = units_option(),
) -> None:
    """Simulate one flight and its recovery (CSVs, flight variables, summary.json, trajectory.png,
    flight.png, report.html; flight.kml when the site has a latitude and longitude)."""
    # The entry point has usually forked the plot helper already (early_worker); when this
    # command forks its own (run in-process), the helper inherits what is imported here;
    # the mission loader, which it never needs, comes after.
    from rocketsim.flight.fly import fly as fly_mission
    from rocketsim.flight.fly import prepare
    from rocketsim.output.fly_folder import write_fly_outputs
    from rocketsim.output.plot_worker import PlotWorker
    from rocketsim.output.result_rows import site_altitude_known
    from rocketsim.output.units import check_units

    say = Printer(as_json=as_json, quiet=quiet)
    folder_path = output_dir(mission, out, "fly")
    # The plot helper is forked first (if the entry point has not) so that its matplotlib
    # import overlaps the flight;
    # the folder is claimed (locked, checked, probed) after the mission loads and before
    # any flying: a folder that cannot be written or holds other results is exit 2 at once.
    with guarded(folder_path), (early_worker.take() or PlotWorker()) as plots:
        from rocketsim.mission.loader import load_mission

        units = check_units(units)
        loaded = load_mission(mission)
        for line in input_notes(loaded):
            say.note(line)
        title = f"{loaded.name}{' — ballistic failure' if ballistic_failure else ''}"

        def show(summary: dict[str, Any]) -> None:
            """The results on the terminal as soon as the flight is done; the files follow."""
            for line in warning_lines(summary.get("warnings", ())):
                say.warn(line)
            say.table(results_table(summary, title, units, site_altitude_known(loaded.launch.site)))
            _flush()

        with claim_output(mission, out, "fly", force) as folder:
            prepared = prepare(loaded)  # reads the motor and atmosphere files: bad input stops here
            note_first_compile(not say.chatty)
            result = fly_mission(prepared, ballistic_failure=ballistic_failure)
            summary, written = write_fly_outputs(result, loaded, folder.path, units=units, plots=plots, on_summary=show)
            folder.record(written, details={"abort": result.abort or None})
    say.json(summary)
    say.line(f"outputs in {folder_path}/")
    if result.abort:
        raise fail(EXIT_SIMULATION, f"simulation failed: {result.abort} (what was flown is in {folder_path}/)")
    if strict:
        strict_exit(summary.get("warnings", ()))


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(fly)
