"""``rocketsim fly [MISSION] [-o DIR] [--ballistic-failure] [--json] [--quiet]``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer
from rich.table import Table

from rocketsim.cli.common import (
    DEFAULT_MISSION,
    EXIT_SIMULATION,
    console,
    error_console,
    fail,
    guarded,
    note_first_compile,
    output_dir,
)


def _fmt(value: Any, spec: str, unit: str = "") -> str:
    if value is None:
        return "—"
    return f"{value:{spec}}{unit}"


def results_table(summary: dict[str, Any], title: str) -> Table:
    """The console table of one flight (single stage) or one column per stage."""
    columns = [("flight", summary)] if "stages" not in summary else [
        (s["name"], s) for s in (summary["stages"]["upper"], summary["stages"]["booster"])
    ]
    table = Table(title=title, header_style="bold")
    table.add_column("result")
    for name, _ in columns:
        table.add_column(name, justify="right")

    def row(label: str, getter) -> None:
        table.add_row(label, *(getter(s) for _, s in columns))

    row("apogee (m above pad)", lambda s: _fmt(s.get("apogee", {}).get("altitude_m"), ".1f"))
    row("time to apogee (s)", lambda s: _fmt(s.get("apogee", {}).get("time_s"), ".2f"))
    row("max speed (m/s)", lambda s: _fmt(s.get("max_speed_mps"), ".1f"))
    row("max Mach", lambda s: _fmt(s.get("max_mach"), ".3f"))
    row("max acceleration (m/s²)", lambda s: _fmt(s.get("max_acceleration_mps2"), ".1f"))
    row("rail-exit speed (m/s)", lambda s: _fmt(s.get("rail_exit", {}).get("speed_mps"), ".1f"))
    row("static margin (cal)", lambda s: _fmt(s.get("static_margin_cal"), ".2f"))
    row("landing distance (m)", lambda s: _fmt(s.get("landing", {}).get("distance_m"), ".1f"))
    row("landing bearing (deg)", lambda s: _fmt(s.get("landing", {}).get("bearing_deg"), ".1f"))
    row("drogue descent (m/s)", lambda s: _fmt(s.get("descent_rate_mps", {}).get("drogue"), ".1f"))
    row("main descent (m/s)", lambda s: _fmt(s.get("descent_rate_mps", {}).get("main"), ".1f"))
    row("flight time (s)", lambda s: _fmt(s.get("landing", {}).get("time_s"), ".1f"))
    return table


def fly(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    out: Path | None = typer.Option(None, "-o", "--out", help="Output folder (default out/<mission stem>/)."),
    ballistic_failure: bool = typer.Option(False, "--ballistic-failure", help="No canopy opens: fly to the ground."),
    as_json: bool = typer.Option(False, "--json", help="Print summary.json to stdout instead of the table."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing but errors."),
) -> None:
    """Simulate one flight and its recovery (CSVs, flight variables, summary.json, trajectory.png)."""
    from rocketsim.flight.fly import fly as fly_mission
    from rocketsim.flight.summary import flight_summary
    from rocketsim.mission.loader import load_mission
    from rocketsim.output.flight_files import write_flight_outputs

    from rocketsim.cli.plot_worker import PlotWorker

    with guarded(), PlotWorker() as plots:
        loaded = load_mission(mission)
        note_first_compile(quiet or as_json)
        result = fly_mission(loaded, ballistic_failure=ballistic_failure)
        summary = flight_summary(result)
        folder = output_dir(mission, out)
        write_flight_outputs(result, folder, plot_writer=plots.write)
    if not quiet:
        for warning in result.warnings:
            error_console.print(f"warning: {warning}", markup=False)
        if as_json:
            console.print_json(json.dumps(summary))
        else:
            console.print(results_table(summary, f"{loaded.name}{' — ballistic failure' if ballistic_failure else ''}"))
            console.print(f"outputs in {folder}/", markup=False)
    if result.abort:
        raise fail(EXIT_SIMULATION, f"simulation failed: {result.abort} (what was flown is in {folder}/)")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(fly)
