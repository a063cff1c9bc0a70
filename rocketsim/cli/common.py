"""What every command shares: the console, error handling and exit codes (DESIGN §1).

Commands call the library inside :func:`guarded`, which is the only place that turns the
library's exceptions into console lines and exit codes: InputError → 2 (one line per
problem, never a traceback), SimulationError → 3, DeliveryError → 4, Ctrl-C → 130,
anything else → 1 with a one-line "this is a bug" message (set ROCKETSIM_DEBUG=1 for the
traceback).
"""

from __future__ import annotations

import os
import sys
import traceback
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import typer
from rich.console import Console

from rocketsim.errors import DeliveryError, InputError, SimulationError

EXIT_OK = 0
EXIT_BUG = 1
EXIT_INPUT = 2
EXIT_SIMULATION = 3
EXIT_DELIVERY = 4
EXIT_INTERRUPTED = 130

DEFAULT_MISSION = Path("mission.toml")

console = Console(highlight=False)
error_console = Console(stderr=True, highlight=False)


def fail(code: int, *lines: str) -> "typer.Exit":
    """Print ``lines`` to stderr and return the Exit to raise."""
    for line in lines:
        error_console.print(line, markup=False, soft_wrap=True)
    return typer.Exit(code)


@contextmanager
def guarded() -> Iterator[None]:
    """Run a command body, mapping library errors to messages and exit codes."""
    try:
        yield
    except typer.Exit:
        raise
    except InputError as exc:
        raise fail(EXIT_INPUT, *(str(p) for p in exc.problems)) from None
    except SimulationError as exc:
        raise fail(EXIT_SIMULATION, f"simulation failed: {exc}") from None
    except DeliveryError as exc:
        raise fail(EXIT_DELIVERY, str(exc)) from None
    except KeyboardInterrupt:
        raise fail(EXIT_INTERRUPTED, "interrupted") from None
    except Exception as exc:  # noqa: BLE001 - the last line of defence: a bug, reported in one line
        if os.environ.get("ROCKETSIM_DEBUG"):
            traceback.print_exc()
        raise fail(EXIT_BUG, f"internal error (a bug in rocketsim, please report it): {type(exc).__name__}: {exc}") from None


def output_dir(mission_path: Path, out: Path | None) -> Path:
    """``-o DIR`` or the default ``out/<mission file stem>/``."""
    return out if out is not None else Path("out") / mission_path.stem


def is_terminal() -> bool:
    """True when stdout is an interactive terminal (progress bars) rather than a pipe."""
    return sys.stdout.isatty()


def note_first_compile(quiet: bool) -> None:
    """Say so on stderr when the flight kernel must be compiled (first run after install)."""
    from rocketsim.flight.integrator import kernel_cached

    if not quiet and not kernel_cached():
        error_console.print("compiling the flight kernel (first run after install, about 30 s; later runs start at once)…",
                            markup=False)
