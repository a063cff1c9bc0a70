"""The console-script entry point (``rocketsim``, ``python -m rocketsim.cli``).

Before anything else loads, a ``fly`` forks its figure helper
(:mod:`rocketsim.cli.early_worker`), so that matplotlib's import overlaps typer's, the
mission's and the flight's; then :func:`rocketsim.cli.main.run` runs the command.

It leaves with ``os._exit`` once the command's output is flushed: tearing down the
interpreter (matplotlib's and the other modules) would take about 0.3 s that do nothing
for a finished command, whose every file is already closed and renamed into place.
"""

from __future__ import annotations

import os
import sys


def main() -> None:
    """Run the ``rocketsim`` command line and leave with its exit status."""
    from rocketsim.cli import early_worker

    early_worker.start_for(sys.argv[1:])
    from rocketsim.cli.main import run

    try:
        status = run()
    finally:
        early_worker.discard()
    os._exit(status)
