"""``rocketsim info [MISSION] [--json]``: design figures and a stability warning."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.table import Table

from rocketsim.cli.common import DEFAULT_MISSION, console, error_console, guarded


def info(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    as_json: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
) -> None:
    """Mass, CG, CP, CNa, Cd0, static margin and motor of each configuration."""
    from rocketsim.mission.loader import load_mission
    from rocketsim.rocket.report import mission_report

    with guarded():
        report = mission_report(load_mission(mission))
    if as_json:
        console.print_json(json.dumps(report))
        return
    for cfg in report["configurations"]:
        table = Table(title=f"{report['mission']} — {cfg['name']}", show_header=True, header_style="bold")
        table.add_column("quantity")
        table.add_column("lift-off", justify="right")
        table.add_column("burnout", justify="right")
        table.add_row("mass (kg)", f"{cfg['mass_liftoff_kg']:.3f}", f"{cfg['mass_burnout_kg']:.3f}")
        table.add_row("CG from nose tip (m)", f"{cfg['cg_liftoff_m']:.3f}", f"{cfg['cg_burnout_m']:.3f}")
        table.add_row("CP from nose tip (m)", f"{cfg['cp_m']:.3f}", f"{cfg['cp_m']:.3f}")
        table.add_row("static margin (cal)", f"{cfg['static_margin_liftoff_cal']:.2f}", f"{cfg['static_margin_burnout_cal']:.2f}")
        table.add_row("CNα (1/rad)", f"{cfg['cna_per_rad']:.3f}", "")
        table.add_row(f"Cd at α=0, 100 m/s (Re {cfg['cd_reynolds']:.1e})", f"{cfg['cd0']:.3f}", "")
        table.add_row("length / ref. diameter (m)", f"{cfg['length_m']:.3f}", f"{cfg['reference_diameter_m']:.4f}")
        motor = cfg.get("motor")
        if motor:
            table.add_row(
                f"motor {motor['manufacturer']} {motor['code']}",
                f"{motor['total_impulse_ns']:.0f} N·s",
                f"{motor['burn_time_s']:.2f} s burn",
            )
        for chute in cfg["parachutes"]:
            table.add_row(f"{chute['role']} canopy Cd·S (m²)", f"{chute['cd_s_m2']:.4f}", "")
        console.print(table)
        for warning in cfg["warnings"]:
            error_console.print(f"warning: {warning}", markup=False)


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(info)
