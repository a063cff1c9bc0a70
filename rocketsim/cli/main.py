"""The ``rocketsim`` command: a thin typer layer over the library (DESIGN §1).

Each command lives in its own module with a ``register(app)`` function; this file is only
the list of commands. The modules import the library inside their command functions, so
``rocketsim --help`` stays fast.
"""

from __future__ import annotations

import os
import sys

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
    """Console-script entry point.

    Leaves with ``os._exit`` once the command's output is flushed: tearing down the
    interpreter (numba's LLVM, matplotlib's modules) costs about 0.3 s and does nothing
    for a finished command; every file is already closed and renamed into place.
    """
    code: int | str | None = 0
    try:
        app()
    except SystemExit as exc:
        code = exc.code
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(code if isinstance(code, int) else (0 if code is None else 1))
