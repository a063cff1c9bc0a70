"""The ``rocketsim`` command: a thin typer layer over the library (DESIGN §1).

Each command lives in its own module and registers itself on :data:`app` here, so this
file is only the list of commands.
"""

from __future__ import annotations

import typer

app = typer.Typer(
    name="rocketsim",
    help="Simulate the flight and parachute recovery of high-power rockets from a TOML mission file.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

from rocketsim.cli import info_cmd, motors_cmd  # noqa: E402  (commands register on app)

info_cmd.register(app)
motors_cmd.register(app)

for _optional in ("fly_cmd", "monte_cmd", "deliver_cmd", "import_cmd", "atmosphere_cmd"):
    try:
        _module = __import__(f"rocketsim.cli.{_optional}", fromlist=["register"])
    except ModuleNotFoundError as _exc:  # a command still being written
        if _exc.name != f"rocketsim.cli.{_optional}":
            raise
        continue
    _module.register(app)


def main() -> None:
    """Console-script entry point."""
    app()
