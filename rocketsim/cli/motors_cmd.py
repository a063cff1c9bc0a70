"""``rocketsim motors [PATTERN]``: the shipped motors with impulse, burn time, size, masses."""

from __future__ import annotations

import fnmatch

import typer
from rich.table import Table

from rocketsim.cli.common import console, guarded


def motors(pattern: str = typer.Argument("*", help="Shell-style filter on the motor code, e.g. 'K*'.")) -> None:
    """List the motors rocketsim knows (shipped motors/ and $ROCKETSIM_MOTOR_PATH)."""
    from rocketsim.rocket.motor_library import list_motors

    with guarded():
        found = [m for m in list_motors() if fnmatch.fnmatch(m.code.upper(), pattern.upper())
                 or fnmatch.fnmatch(f"{m.manufacturer} {m.code}".upper(), pattern.upper())]
    table = Table(show_header=True, header_style="bold",
                  caption="I total impulse, F̄ average thrust, L length, full = loaded mass, prop = propellant")
    for col, justify in (("make", "left"), ("code", "left"), ("I N·s", "right"), ("F̄ N", "right"),
                         ("burn s", "right"), ("Ø mm", "right"), ("L mm", "right"), ("full kg", "right"),
                         ("prop kg", "right")):
        table.add_column(col, justify=justify, no_wrap=True)
    for m in sorted(found, key=lambda m: (m.total_impulse_ns, m.code)):
        table.add_row(m.manufacturer, m.code, f"{m.total_impulse_ns:.0f}", f"{m.average_thrust_n:.0f}",
                      f"{m.burn_time_s:.2f}", f"{m.diameter_m * 1000:.0f}", f"{m.length_m * 1000:.0f}",
                      f"{m.loaded_mass_kg:.3f}", f"{m.propellant_mass_kg:.3f}")
    console.print(table)
    if not found:
        console.print(f"no motor matches {pattern!r}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(motors)
