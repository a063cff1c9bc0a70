"""The ``rocketsim`` command: a thin typer layer over the library (DESIGN §1).

Each command lives in its own module with a ``register(app)`` function; this file is only
the list of commands. The modules import the library inside their command functions, so
``rocketsim --help`` stays fast.
"""

from __future__ import annotations

import typer

from rocketsim.cli import (
    atmosphere_cmd,
    deliver_cmd,
    fly_cmd,
    import_cmd,
    info_cmd,
    monte_cmd,
    motors_cmd,
)

app = typer.Typer(
    name="rocketsim",
    help="Simulate the flight and parachute recovery of high-power rockets from a TOML mission file.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

for _command in (fly_cmd, monte_cmd, deliver_cmd, info_cmd, motors_cmd, import_cmd, atmosphere_cmd):
    _command.register(app)


def main() -> None:
    """Console-script entry point."""
    app()
