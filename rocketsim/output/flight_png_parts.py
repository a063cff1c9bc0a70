"""``flight.png`` drawn by two processes at once, as two parts laid one over the other.

``fly``'s figures take longer to draw than anything else it does after the flight, and
``flight.png`` takes about twice as long as ``trajectory.png``; drawn whole in one
process, the other waits for it. Split, the helper draws ``flight.png``'s descent speed
panel (:func:`send_descent_part`) before ``trajectory.png``, while the second process
draws the rest (:func:`write_from_parts`), lays the helper's part over its own and
writes the file (measured warm: the whole figure 0.45 s; the rest 0.30 s with the
encoding, the panel about 0.1 s).

Each part is drawn on the whole figure's canvas, at the whole figure's places
(:func:`rocketsim.output.flight_plot.flight_figure`'s ``part``), the panel on a
transparent background. Laying it over the rest with the "over" operator of
Porter & Duff (1984), "Compositing digital images", SIGGRAPH '84, §4 (what the Agg
renderer does with every artist it draws), gives the whole figure, to a level of rounding
in the few pixels where the two parts' edges meet.

The module imports matplotlib only where it draws: the process that makes the jobs (the
CLI's, which never draws) pickles its functions by name.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rocketsim.output.worker_jobs import LINK, Link, SplitJob


def part_pixels(curves, part: str) -> np.ndarray:
    """The RGBA pixels (H × W × 4, uint8, not premultiplied) of one ``part`` of the
    figure of ``curves`` (a FlightCurves), as ``write_flight_png`` renders them."""
    from rocketsim.output.flight_plot import FLIGHT_PNG_DPI, flight_figure

    fig = flight_figure(curves, part)
    fig.set_dpi(FLIGHT_PNG_DPI)
    fig.canvas.draw()
    return np.array(fig.canvas.buffer_rgba())


def lay_over(base: np.ndarray, over: np.ndarray):
    """``over`` laid on ``base`` (both RGBA uint8, not premultiplied, same shape): the
    Porter–Duff "over" operator (module docstring), as a PIL RGBA image."""
    from PIL import Image

    return Image.alpha_composite(Image.fromarray(base, "RGBA"), Image.fromarray(over, "RGBA"))


def send_descent_part(curves, link: Link) -> None:
    """The helper's part: draw the descent speed panel and hand its pixels over ``link``."""
    link.send(part_pixels(curves, "descent_speed"))


def write_from_parts(curves, path: str | os.PathLike[str], link: Link) -> Path:
    """The second process's part: draw the rest of the figure, lay the descent speed
    panel that comes over ``link`` on it, and write ``path`` atomically."""
    from rocketsim.atomic import atomic_write_bytes
    from rocketsim.output.flight_plot import FLIGHT_PNG_DPI
    from rocketsim.output.tight_png import encode_png

    base = part_pixels(curves, "rest")
    over = link.receive()
    if over is None:
        raise RuntimeError("flight.png's descent speed panel never came from the helper")
    return atomic_write_bytes(path, encode_png(lay_over(base, over), FLIGHT_PNG_DPI))


def split_flight_png(job: tuple) -> SplitJob:
    """``flight.png``'s job (``(writer, (curves, path))``, as
    :func:`rocketsim.output.run_files.flight_png_jobs` makes it) as a split job for a
    plot worker's two processes; ``job`` itself stays the way to draw it in one."""
    _, (curves, path) = job
    return SplitJob(lead=(send_descent_part, (curves, LINK)), rest=(write_from_parts, (curves, Path(path), LINK)),
                    whole=job)
