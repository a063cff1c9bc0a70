"""Thrust-curve figures for ``rocketsim motors --plot DIR``.

* :func:`motor_figure`: one motor — thrust (N) against time (s), the file's points marked,
  the motor's total mass (kg) on a second axis, the average thrust as a dotted line over the
  burn, and a box with the figures a flyer compares (impulse, average and peak thrust, burn
  time, size, masses, delays, data source, file).
* :func:`overlay_figure`: a few motors on one axes, each labelled with its impulse.
* :func:`write_motor_plots`: both written into a folder, the files ``rocketsim motors
  --plot DIR`` makes.

Figures are made without pyplot and styled by :mod:`rocketsim.output.plot_style` (the
project's one figure style) and saved with :func:`rocketsim.output.figure_file.save_figure`.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from rocketsim.formats.motor_index import MotorEntry
from rocketsim.output.plot_style import FONT_SIZE, STAGE_CYCLE, axis_label, new_figure, style_axes
from rocketsim.values.motor import Motor

THRUST_COLOUR = "tab:red"
MASS_COLOUR = "tab:blue"
#: Most curves drawn on one overlay (more read as a tangle).
MAX_OVERLAY = 8


def _number(value: float, unit: str) -> str:
    """``4,966 N·s`` for big values, three significant digits for small ones (``8.82 N·s``)."""
    return f"{value:,.0f} {unit}" if abs(value) >= 100 else f"{value:.3g} {unit}"


def _title(entry: MotorEntry) -> str:
    designation = f"  ({entry.designation})" if entry.designation and entry.designation != entry.code else ""
    return f"{entry.manufacturer} {entry.code}{designation}"


def _facts(entry: MotorEntry, motor: Motor) -> str:
    delays = entry.delays if entry.delays else "–"
    source = {"cert": "certification", "mfr": "manufacturer", "user": "user", "crs": "CRS", "file": "your file"}.get(
        entry.data_source, entry.data_source or "–")
    return "\n".join([
        f"total impulse  {motor.total_impulse_ns:,.1f} N·s  (class {entry.impulse_class})",
        f"average thrust {motor.average_thrust_n:,.1f} N",
        f"peak thrust    {motor.peak_thrust_n:,.1f} N",
        f"burn time      {motor.burn_time_s:.2f} s",
        f"size           {motor.diameter_m * 1000:g} × {motor.length_m * 1000:g} mm",
        f"mass           {motor.loaded_mass_kg:.4g} kg loaded, {motor.propellant_mass_kg:.4g} kg propellant",
        f"delays         {delays}",
        f"data           {source}, {len(motor.time_s)} points",
        f"file           {entry.file}",
    ])


def motor_figure(entry: MotorEntry, motor: Motor) -> Figure:
    """One motor's thrust curve (see the module doc)."""
    fig = new_figure((10.0, 4.6))
    ax = fig.add_subplot(1, 1, 1)
    fig.subplots_adjust(left=0.08, right=0.6, top=0.9, bottom=0.12)
    t, f, m = motor.time_s, motor.thrust_n, motor.mass_kg
    ax.fill_between(t, 0.0, f, color=THRUST_COLOUR, alpha=0.12, linewidth=0)
    ax.plot(t, f, color=THRUST_COLOUR, linewidth=1.6, marker="o", markersize=2.5, label="thrust (file points)")
    if motor.burn_time_s > 0:
        ax.hlines(motor.average_thrust_n, 0.0, motor.burn_time_s, colors=THRUST_COLOUR, linestyles=":",
                  linewidth=1.0, label=f"average {_number(motor.average_thrust_n, 'N')}")
    ax.set_xlim(0.0, float(t[-1]) * 1.04 if t[-1] > 0 else 1.0)
    ax.set_ylim(0.0, float(np.max(f)) * 1.12 if np.max(f) > 0 else 1.0)
    style_axes(ax, axis_label("time", "s"), axis_label("thrust", "N"))
    mass_ax = ax.twinx()
    mass_ax.plot(t, m, color=MASS_COLOUR, linewidth=1.1, linestyle="--", label="motor mass")
    mass_ax.set_ylim(0.0, float(motor.loaded_mass_kg) * 1.12)
    mass_ax.set_ylabel(axis_label("motor mass", "kg"), fontsize=FONT_SIZE + 0.5, color=MASS_COLOUR)
    mass_ax.tick_params(labelsize=FONT_SIZE, colors=MASS_COLOUR)
    ax.set_title(_title(entry), fontsize=FONT_SIZE + 2)
    # the facts and the legend sit in a panel right of the axes, clear of any curve shape
    fig.text(0.695, 0.9, _facts(entry, motor), fontsize=FONT_SIZE - 0.5, family="monospace", ha="left", va="top",
             transform=fig.transFigure, bbox={"boxstyle": "round,pad=0.6", "facecolor": "0.97", "edgecolor": "0.8"})
    handles = ax.get_legend_handles_labels()[0] + mass_ax.get_legend_handles_labels()[0]
    labels = ax.get_legend_handles_labels()[1] + mass_ax.get_legend_handles_labels()[1]
    fig.legend(handles, labels, fontsize=FONT_SIZE - 0.5, loc="lower left", bbox_to_anchor=(0.69, 0.1),
               frameon=False)
    return fig


def overlay_figure(pairs: list[tuple[MotorEntry, Motor]]) -> Figure:
    """Up to :data:`MAX_OVERLAY` motors' thrust curves on one axes, for comparison."""
    if not 1 <= len(pairs) <= MAX_OVERLAY:
        raise ValueError(f"an overlay takes 1 to {MAX_OVERLAY} motors, got {len(pairs)}")
    fig = new_figure((8.0, 5.0))
    ax = fig.add_subplot(1, 1, 1)
    top, end = 0.0, 0.0
    titles = [_title(entry) for entry, _ in pairs]
    for i, (entry, motor) in enumerate(pairs):
        colour = STAGE_CYCLE[i % len(STAGE_CYCLE)]
        name = titles[i] + (f" [{entry.file}]" if titles.count(titles[i]) > 1 else "")
        ax.plot(motor.time_s, motor.thrust_n, color=colour, linewidth=1.5,
                label=f"{name}: {_number(motor.total_impulse_ns, 'N·s')}, {motor.burn_time_s:.2f} s")
        top, end = max(top, float(np.max(motor.thrust_n))), max(end, float(motor.time_s[-1]))
    ax.set_xlim(0.0, end * 1.04 if end > 0 else 1.0)
    ax.set_ylim(0.0, top * 1.12 if top > 0 else 1.0)
    style_axes(ax, axis_label("time", "s"), axis_label("thrust", "N"))
    ax.legend(fontsize=FONT_SIZE - 0.5, loc="best", framealpha=0.9)
    ax.set_title(f"thrust curves of {len(pairs)} motors", fontsize=FONT_SIZE + 2)
    return fig


def write_motor_plots(entries: Sequence[MotorEntry], folder: str | os.PathLike[str]) -> list[Path]:
    """Write one ``<file stem>.png`` per motor curve of ``entries`` into ``folder`` (created
    if missing), and ``thrust_curves.png`` overlaying them when there are 2 to
    :data:`MAX_OVERLAY`; returns the paths written."""
    from rocketsim.motors.library import load_entry
    from rocketsim.output.figure_file import save_figure

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    pairs = [(e, load_entry(e)) for e in entries]
    written = []
    for entry, motor in pairs:
        written.append(save_figure(motor_figure(entry, motor), out / (entry.file.rsplit(".", 1)[0] + ".png")))
    if 2 <= len(pairs) <= MAX_OVERLAY:
        written.append(save_figure(overlay_figure(pairs), out / "thrust_curves.png"))
    return written
