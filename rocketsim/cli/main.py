"""The ``rocketsim`` command: a thin typer layer over the library (docs/commands.md).

Each command lives in its own module with a ``register(app)`` function; this file is only
the list of commands, ``--version``, and the process-level behaviour of :func:`run` (the
console entry point, :mod:`rocketsim.cli.entry`, calls it). The modules import the library
inside their command functions, so ``rocketsim --help`` stays fast.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli import (
    atmosphere_cmd,
    compare_cmd,
    deliver_cmd,
    fly_cmd,
    guide_cmd,
    import_cmd,
    info_cmd,
    init_cmd,
    monte_cmd,
    motors_cmd,
)
from rocketsim.cli.common import install_pipe_guard

def _flags_show_no_value() -> None:
    """A flag (``--quiet``, ``--json``, ``--force``, …) takes no value, but typer's rich help
    prints its Python type as if it took one (``--quiet <bool>``), so ``--quiet true`` looks
    right and fails with "unexpected extra argument". Show no type for flags (every command,
    ``--help`` included); an option with an explicit metavar keeps it."""
    from typer.core import TyperOption

    shown = getattr(TyperOption, "display_type_rich", None)
    if shown is None or getattr(shown, "flags_show_no_value", False):
        return

    def display_type_rich(self, ctx):  # noqa: ANN001 - typer's signature
        if getattr(self, "is_flag", False) and self.metavar is None:
            return None
        return shown(self, ctx)

    display_type_rich.flags_show_no_value = True  # type: ignore[attr-defined]
    TyperOption.display_type_rich = display_type_rich  # type: ignore[method-assign]


_flags_show_no_value()

app = typer.Typer(
    name="rocketsim",
    help="Simulate the flight and parachute recovery of high-power rockets from a TOML mission file.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        from rocketsim import __version__

        typer.echo(f"rocketsim {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: Optional[bool] = typer.Option(None, "--version", callback=_version, is_eager=True,
                                           help="Print the version and exit."),
) -> None:
    """Simulate the flight and parachute recovery of high-power rockets from a TOML mission file."""


for _command in (fly_cmd, monte_cmd, deliver_cmd, info_cmd, motors_cmd, import_cmd, atmosphere_cmd, init_cmd,
                 guide_cmd, compare_cmd):
    _command.register(app)


#: How many distinct numerical warnings a command reports (one line each).
MAX_NUMERICAL_WARNINGS = 3


def run(argv: list[str] | None = None) -> int:
    """Run the command line ``argv`` (default ``sys.argv[1:]``) and return the exit code.

    * A closed stdout or stderr (``rocketsim fly … | head -1``) drops the rest of the output
      quietly; the command finishes and exits with its own code
      (:func:`rocketsim.cli.common.install_pipe_guard`).
    * numpy's RuntimeWarnings ("overflow encountered in square", printed with a line of
      source code) are not printed as they happen. They come from absurd input values
      (a 1e300 m tube, say) whose non-finite results the checks then refuse (exit 2) or the
      integrator reports (exit 3): then they are noise on top of the real error and are
      dropped. If the command still succeeds, each distinct one is reported once as a clean
      ``warning:`` line, so nothing is hidden.
    """
    install_pipe_guard()
    numerical: list[tuple[str, str, int]] = []
    original = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):  # noqa: ANN001 - warnings API
        if issubclass(category, RuntimeWarning):
            key = (str(message), filename, lineno)
            if key not in numerical:
                numerical.append(key)
            return
        original(message, category, filename, lineno, file, line)

    warnings.showwarning = show
    code: int | str | None = 0
    try:
        app(args=argv, prog_name="rocketsim")
    except SystemExit as exc:
        code = exc.code
    finally:
        warnings.showwarning = original
    status = code if isinstance(code, int) else (0 if code is None else 1)
    if status in (0, 5) and numerical:
        from rocketsim.cli.common import error_console

        for message, filename, lineno in numerical[:MAX_NUMERICAL_WARNINGS]:
            where = Path(filename).name
            error_console.print(f"warning: numerical: {message} ({where}:{lineno}); an input value may be far out "
                                "of range", markup=False, highlight=False, soft_wrap=True)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):
        pass
    return status
