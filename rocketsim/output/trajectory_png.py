"""The job that writes ``trajectory.png``: a module of its own, importing no matplotlib,
so that a process can name the job (and pickle it for the plot helper) without importing
the plot; the plot (:mod:`rocketsim.output.plots`) is imported when it is drawn.
"""

from __future__ import annotations

import os
from pathlib import Path

#: trajectory.png's resolution, dots per inch.
FIGURE_DPI = 150


def write_trajectory_png(data, path: str | os.PathLike[str], target: tuple[float, float] | None = None) -> Path:
    """Render ``trajectory.png`` of ``data`` (a
    :class:`~rocketsim.output.trajectory_data.TrajectoryData` or a FlightResult) to ``path``
    atomically; returns the path."""
    from rocketsim.output.figure_file import save_figure
    from rocketsim.output.plots import trajectory_figure

    return save_figure(trajectory_figure(data, target=target), path, dpi=FIGURE_DPI)
