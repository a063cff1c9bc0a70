"""``rocketsim info [MISSION] [-o DIR] [--json] [--quiet] [--force]``: design figures.

Prints, per configuration that flies, the mass, CG, CP, CNα, static margin (a staged
rocket's configurations in the states they fly in: the stack on the rail and at burnout,
each separated one at separation and at its own burnout), motors and
canopies (a design without a motor: the dry rocket, with a note saying so), the Cd the flight uses at 100 m/s beside the toolbox's DATCOM figure, the
build-up's Cd breakdown at Mach 0.3 (friction, pressure, base, parasitic, the fins'
share; coasting and motor burning), and the mass and CG of every part. ``-o DIR`` also
writes aero.csv, aero.png and the toolbox's INTAB1–3 (rocketsim.output.aero_files) into
DIR, claimed first by the shared folder rules (DESIGN §1). ``--json``: the same numbers as
one JSON document (with -o, the INTAB tables and the files written as well).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer
from rich.table import Table

from rocketsim.cli.result_tables import units_option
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


def _state_heading(state: dict[str, Any]) -> str:
    """A state column's heading: "on the rail", "at separation (4.49 s)", …"""
    return state["label"] if state["state"] == "liftoff" else f"{state['label']} ({state['time_s']:.2f} s)"


def _figures_table(report: dict[str, Any], cfg: dict[str, Any]) -> Table:
    table = Table(title=f"{report['mission']} — {cfg['name']}", show_header=True, header_style="bold")
    table.add_column("quantity")
    states = cfg.get("states")
    if not states:  # a single stage: lift-off and burnout, as ever
        table.add_column("lift-off", justify="right")
        table.add_column("burnout", justify="right")
        table.add_row("mass (kg)", f"{cfg['mass_liftoff_kg']:.3f}", f"{cfg['mass_burnout_kg']:.3f}")
        table.add_row("CG from nose tip (m)", f"{cfg['cg_liftoff_m']:.3f}", f"{cfg['cg_burnout_m']:.3f}")
        table.add_row("CP from nose tip (m)", f"{cfg['cp_m']:.3f}", f"{cfg['cp_m']:.3f}")
        table.add_row("static margin (cal)", f"{cfg['static_margin_liftoff_cal']:.2f}",
                      f"{cfg['static_margin_burnout_cal']:.2f}")
    else:  # a staged rocket's configuration in the states it really flies in
        table.add_column(_state_heading(states[0]), justify="right")
        table.add_column(_state_heading(states[1]) if len(states) > 1 else "", justify="right")

        def cells(key: str, fmt: str) -> list[str]:
            return [format(s[key], fmt) for s in states] + [""] * (2 - len(states))

        table.add_row("mass (kg)", *cells("mass_kg", ".3f"))
        table.add_row("CG from nose tip (m)", *cells("cg_m", ".3f"))
        table.add_row("CP from nose tip (m)", *[f"{cfg['cp_m']:.3f}"] * len(states), *[""] * (2 - len(states)))
        table.add_row("static margin (cal)", *cells("static_margin_cal", ".2f"))
        table.caption = _flight_caption(cfg)
    table.add_row("CNα (1/rad)", f"{cfg['cna_per_rad']:.3f}", "")
    table.add_row(f"Cd at α=0, 100 m/s (Re {cfg['cd_reynolds']:.1e})", f"{cfg['cd0']:.3f}", "")
    table.add_row("  toolbox DATCOM table, same flow", f"{cfg['cd_datcom']:.3f}", "")
    table.add_row("length / ref. diameter (m)", f"{cfg['length_m']:.3f}", f"{cfg['reference_diameter_m']:.4f}")
    for motor in cfg.get("motors", []):
        count = f"{motor['count']} × " if motor.get("count", 1) > 1 else ""
        table.add_row(f"motor {count}{motor['manufacturer']} {motor['code']}", f"{motor['total_impulse_ns']:.0f} N·s",
                      f"{motor['burn_time_s']:.2f} s burn")
    if not cfg.get("motors"):
        # a design with no motor at all is reported dry; an unpowered stage of a powered
        # rocket (a boosted dart) simply has none
        table.add_row("motor", "none given: dry rocket" if report.get("motor_given") is False else "none (unpowered)", "")
    for chute in cfg["parachutes"]:
        table.add_row(f"{chute['role']} canopy Cd·S (m²)", f"{chute['cd_s_m2']:.4f}", "")
    return table


def _flight_caption(cfg: dict[str, Any]) -> str:
    """When a staged configuration flies, and what is assumed."""
    states = cfg["states"]
    if cfg.get("flies_from") == "rail":
        text = "the whole stack, on the rail"
    else:
        text = f"alone from separation at {states[0]['time_s']:.2f} s"
        if cfg.get("motor_spent_at_separation"):
            text += f", motor spent (burnt out at {cfg['motor_burnout_time_s']:.2f} s)"
    if cfg.get("bottom_stage"):
        text += f"; {cfg['bottom_stage']} separates at {cfg['bottom_separation_time_s']:.2f} s"
    if cfg.get("assumption"):
        text += f"; {cfg['assumption']}"
    return text


def _breakdown_table(cfg: dict[str, Any]) -> Table:
    b = cfg["cd_buildup"]
    table = Table(title=f"build-up Cd at Mach {b['mach']:g}, α = 0 (Re {b['reynolds']:.1e}, sea level)",
                  show_header=True, header_style="bold")
    table.add_column("drag")
    table.add_column("coasting", justify="right")
    table.add_column("motor burning", justify="right")
    table.add_row("total Cd", f"{b['total']:.3f}", f"{b['total_power_on']:.3f}")
    table.add_row("  friction", f"{b['friction']:.3f}", f"{b['friction']:.3f}")
    table.add_row("  pressure (noses, transitions, fin edges)", f"{b['pressure']:.3f}", f"{b['pressure']:.3f}")
    table.add_row("  base", f"{b['base']:.3f}", f"{b['base_power_on']:.3f}")
    table.add_row("  parasitic (lugs, buttons, steps)", f"{b['parasitic']:.3f}", f"{b['parasitic']:.3f}")
    table.add_row("fins' share of the above", f"{b['fins']:.3f}", f"{b['fins']:.3f}")
    table.add_row(f"CNα at Mach {b['mach']:g} (1/rad)", f"{b['cna_per_rad']:.3f}", f"{b['cna_per_rad']:.3f}")
    table.add_row(f"CP at Mach {b['mach']:g}, from nose tip (m)", f"{b['xcp_m']:.3f}", f"{b['xcp_m']:.3f}")
    return table


def _parts_table(cfg: dict[str, Any]) -> Table:
    table = Table(title=f"parts — {cfg['name']}", show_header=True, header_style="bold")
    table.add_column("part")
    table.add_column("type")
    table.add_column("mass (kg)", justify="right")
    table.add_column("CG from nose tip (m)", justify="right")
    for row in cfg["parts"]:
        table.add_row(row["name"] or "—", row["type"], f"{row['mass_kg']:.4f}", f"{row['cg_m']:.3f}")
    return table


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
    from rocketsim.rocket.description import aero_curve, buildup_tables, configuration_report, configuration_spans
    from rocketsim.rocket.description import mission_configurations
    from rocketsim.rocket.description import toolbox_tables

    say = Printer(as_json=as_json, quiet=quiet)
    folder_path = output_dir(mission, out, "info") if out is not None else None
    with guarded(folder_path):
        from rocketsim.output.units import check_units

        units = check_units(units)
        # a design before its motor is chosen (most imported Rocksim files) is reported dry
        loaded = load_mission(mission, motor_optional=True)
        configs = mission_configurations(loaded)
        from rocketsim.mission.plausibility import cp_warnings

        # the design's own warnings (motor_overhang, suspect_input, …), as fly reports them
        design = list(loaded.notes) + cp_warnings(configs)
        report: dict[str, Any] = {"mission": loaded.name, "configurations": [],
                                  "warnings": [w.as_dict() for w in design]}
        if not any(stage.motors for stage in loaded.stages):
            report["motor_given"] = False
        for config, span in zip(configs, configuration_spans(loaded)):
            entry = configuration_report(config, span)
            tables = buildup_tables(config)
            entry["aero"] = aero_curve(tables)
            report["configurations"].append((config, entry, tables))
        if out is not None:
            from rocketsim.output.aero_files import write_configuration_files

            with claim_output(mission, out, "info", force) as folder:
                written: list[Path] = []
                several = len(configs) > 1
                for config, entry, tables in report["configurations"]:
                    toolbox = toolbox_tables(config)
                    entry.update(toolbox)
                    written += write_configuration_files(folder.path, config.name, entry["aero"], toolbox,
                                                         f"{loaded.name} — {config.name}", tables.reference_diameter,
                                                         several=several)
                folder.record(written)
            report["files"] = [str(p) for p in written]
        report["configurations"] = [entry for _, entry, _ in report["configurations"]]
        from rocketsim.rocket.stability_notes import stability_notes

        # judged on what flies (the stack on the rail; each stage once alone), as fly does
        for entry, lines in zip(report["configurations"], stability_notes(loaded, report["configurations"])):
            entry["warnings"] = lines
    if report.get("motor_given") is False:
        say.note("no motor is given: the figures are the dry rocket's (the airframe alone; lift-off = burnout); "
                 "fly, monte and deliver need a motor")
    for line in warning_lines(report["warnings"]):
        say.warn(line)
    for cfg in report["configurations"]:
        for warning in cfg["warnings"]:
            say.warn(warning)
    say.json(report)
    for cfg in report["configurations"]:
        say.table(_figures_table(report, cfg))
        say.table(_breakdown_table(cfg))
        say.table(_parts_table(cfg))
    if units != "si":  # the design figures with feet, inches and pounds beside SI (issue 16)
        from rocketsim.cli.result_tables import rich_table
        from rocketsim.output.result_rows import rocket_table

        say.table(rich_table(rocket_table(report["configurations"], units), f"{report['mission']} — imperial"))
    if folder_path is not None:
        say.line(f"outputs in {folder_path}/")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(info)
