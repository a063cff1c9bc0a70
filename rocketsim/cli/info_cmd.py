"""``rocketsim info [MISSION] [-o DIR] [--json] [--quiet] [--force]``: design figures.

Prints, per configuration that flies, the mass, CG, CP, CNα, static margin (a staged
rocket's configurations in the states they fly in: the stack on the rail and at burnout,
each separated one at separation and at its own burnout), motors and
canopies (a design without a motor: the dry rocket, with a note saying so), the Cd the flight uses at 100 m/s beside the toolbox's DATCOM figure, the
build-up's Cd breakdown at Mach 0.3 (friction, pressure, base, parasitic, the fins'
share; coasting and motor burning), and the mass and CG of every part. ``-o DIR`` also
writes aero.csv, aero.png and the toolbox's INTAB1–3 (rocketsim.output.aero_files) into
DIR, claimed first by the shared folder rules (docs/outputs.md). ``--json``: the same numbers
as one JSON document (with -o, the INTAB tables and the files written as well). The
document is :func:`rocketsim.output.design_report.design_report`'s, the tables
:mod:`rocketsim.output.info_rows`'; this module renders them.
"""

from __future__ import annotations

from pathlib import Path

import typer
from rich.table import Table

from rocketsim.cli.result_tables import units_option
from rocketsim.output.info_rows import InfoTable, info_tables
from rocketsim.cli.common import (
    DEFAULT_MISSION,
    Printer,
    claim_output,
    force_option,
    guarded,
    json_option,
    output_dir,
    quiet_option,
    warning_lines,
)


def _rich(table: InfoTable) -> Table:
    """A rich Table of one of :mod:`rocketsim.output.info_rows`' tables."""
    out = Table(title=table.title, show_header=True, header_style="bold", caption=table.caption)
    for heading, justify in table.columns:
        out.add_column(heading, justify=justify)
    for row in table.rows:
        out.add_row(*row)
    return out


def info(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    out: Path | None = typer.Option(None, "-o", "--out",
                                    help="Also write aero.csv, aero.png and the toolbox's INTAB1–3 CSVs into this folder."),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
    force: bool = force_option(),
    units: str = units_option(),
) -> None:
    """Mass, CG, CP, CNα, Cd breakdown, static margin, motors and parts of each configuration."""
    from rocketsim.mission.loader import load_mission
    from rocketsim.output.design_report import design_report, write_design_files

    say = Printer(as_json=as_json, quiet=quiet)
    folder_path = output_dir(mission, out, "info") if out is not None else None
    with guarded(folder_path):
        from rocketsim.output.units import check_units

        units = check_units(units)
        # a design before its motor is chosen (most imported Rocksim files) is reported dry
        loaded = load_mission(mission, motor_optional=True)
        design = design_report(loaded)
        if out is not None:
            with claim_output(mission, out, "info", force) as folder:
                folder.record(write_design_files(design, folder.path))
    report = design.document
    if report.get("motor_given") is False:
        say.note("no motor is given: the figures are the dry rocket's (the airframe alone; lift-off = burnout); "
                 "fly, monte and deliver need a motor")
    for line in warning_lines(report["warnings"]):
        say.warn(line)
    for cfg in report["configurations"]:
        for warning in cfg["warnings"]:
            say.warn(warning)
    say.json(report)
    for table in info_tables(report):
        say.table(_rich(table))
    if units != "si":  # the design figures with feet, inches and pounds beside SI
        from rocketsim.cli.result_tables import rich_table
        from rocketsim.output.result_rows import rocket_table

        say.table(rich_table(rocket_table(report["configurations"], units), f"{report['mission']} — imperial"))
    if folder_path is not None:
        say.line(f"outputs in {folder_path}/")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(info)
