"""``rocketsim fly``'s figure helper, forked by the entry point before typer loads.

The helper spends about half a second importing matplotlib; forked first thing in the
process (:func:`start_for`, called by :func:`rocketsim.cli.entry.main` with the command
line), that import runs on the other core while this process loads typer, the mission
and flies, instead of after them. The ``fly`` command takes the started helper
(:func:`take`) or, when it was not started here (the command run in-process, as the
tests do), forks its own. Only the entry point and the ``fly`` command use it.
"""

from __future__ import annotations

from collections.abc import Sequence

from rocketsim.output.plot_worker import PlotWorker

#: The process's started helper until the ``fly`` command takes it: one process runs one
#: command, so one slot (written by :func:`start_for`, emptied by :func:`take`).
_started: list[PlotWorker] = []


def wants_early_worker(argv: Sequence[str]) -> bool:
    """True for a ``fly`` command line that will draw (not ``--help``)."""
    return len(argv) > 0 and argv[0] == "fly" and not any(a in ("--help", "-h") for a in argv[1:])


def start_for(argv: Sequence[str]) -> None:
    """Fork the figure helper now if ``argv`` (the arguments after the program name) is a
    ``fly`` that will draw."""
    if wants_early_worker(argv) and not _started:
        _started.append(PlotWorker().start())


def take() -> PlotWorker | None:
    """The helper :func:`start_for` forked (once), or None."""
    return _started.pop() if _started else None


def discard() -> None:
    """Stop a helper nobody took (the command line failed before ``fly`` ran)."""
    worker = take()
    if worker is not None:
        worker.__exit__(None, None, None)
