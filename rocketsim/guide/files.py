"""The motor guide's files: ``guide.csv`` (one row per motor) and ``guide.png`` (apogee
against total impulse), both written atomically by :func:`write_guide_outputs` in one call
(docs/guide.md); :func:`guide_document` is the same result as one JSON-ready dict. The
figure function returns a :class:`matplotlib.figure.Figure` and never shows it.
"""

from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from rocketsim.guide.rows import GuideRow
from rocketsim.guide.runner import GuideResult
from rocketsim.output import plot_style as ps
from rocketsim.atomic import atomic_write_text
from rocketsim.output.figure_file import save_figure

#: guide.csv's header (units in the names); warnings and notes are ``;``-separated codes.
CSV_COLUMNS: tuple[str, ...] = (
    "rank", "manufacturer", "code", "designation", "file", "impulse_class", "diameter_mm", "length_mm",
    "total_impulse_ns", "position_m", "status", "reason", "safe", "apogee_m", "max_speed_mps", "max_mach",
    "rail_exit_speed_mps", "thrust_to_weight", "rail_exit_margin_cal", "optimum_delay_s", "delay_s", "delays",
    "landing_distance_m", "warnings", "notes",
)


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    return str(value)


def csv_text(result: GuideResult) -> str:
    """``guide.csv`` as text: the header, then the rows in the guide's order (rank 1 first)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for rank, row in enumerate(result.rows, start=1):
        values = {**row.as_dict(), "rank": rank, "warnings": ";".join(row.codes()),
                  "notes": ";".join(dict.fromkeys(n.code for n in row.notes))}
        writer.writerow([_cell(values[name]) for name in CSV_COLUMNS])
    return buffer.getvalue()


def write_guide_csv(result: GuideResult, path: str | Path) -> Path:
    """Write ``guide.csv`` atomically; returns its path."""
    return atomic_write_text(path, csv_text(result))


#: Lower total-impulse bound (N·s) of each class from A (NAR/TRA: each class doubles).
def _class_bounds() -> list[tuple[str, float]]:
    return [(chr(ord("A") + k), 1.25 * 2.0 ** k) for k in range(15)]


SAFE_COLOUR = "tab:blue"
UNSAFE_COLOUR = "tab:red"
OWN_COLOUR = "black"


def _labelled(result: GuideResult, own: tuple[str, str]) -> list[GuideRow]:
    """The rows worth a name on the figure: the mission's own motor, then the safe motors
    nearest the target (or the three highest and the lowest safe apogees)."""
    flown = [r for r in result.rows if r.apogee_m is not None]
    safe = [r for r in flown if r.safe]
    if result.target_apogee_m is not None:
        picks = safe[:5]  # rows are already sorted by closeness to the target
    else:
        picks = safe[-3:][::-1] + safe[:1]
    mine = [r for r in flown if (r.manufacturer, r.code) == own]
    out: list[GuideRow] = []
    for r in mine + picks:
        if r not in out:
            out.append(r)
    return out


def guide_figure(result: GuideResult):
    """Apogee (m above the pad) against total impulse (N·s, log scale with the impulse
    classes marked): a blue circle per safe motor, a red cross per motor with a safety
    warning, the mission's own motor ringed, the target apogee as a dashed line."""
    fig = ps.new_figure((8.0, 5.4))
    ax = fig.add_subplot(1, 1, 1)
    flown = [r for r in result.rows if r.apogee_m is not None]
    safe = [r for r in flown if r.safe]
    unsafe = [r for r in flown if not r.safe]
    own_motor = result.mission.stages[-1].motors[0].motor  # the guided (bottom) stage's
    own = (own_motor.manufacturer, own_motor.code)

    def xy(rows: list[GuideRow]) -> np.ndarray:
        return np.array([[r.total_impulse_ns, r.apogee_m] for r in rows], dtype=float).reshape(-1, 2)

    points = xy(flown)
    if safe:
        p = xy(safe)
        ax.scatter(p[:, 0], p[:, 1], s=22, color=SAFE_COLOUR, alpha=0.75, edgecolors="none", zorder=3,
                   label=f"safe ({len(safe)})")
    if unsafe:
        p = xy(unsafe)
        codes = sorted({c for r in unsafe for c in r.codes()} | ({"flight failed"} if any(r.status != "ok" for r in unsafe) else set()))
        ax.scatter(p[:, 0], p[:, 1], s=30, marker="x", color=UNSAFE_COLOUR, linewidths=1.3, zorder=4,
                   label=f"safety warning ({len(unsafe)}): {', '.join(codes)}")
    mine = [r for r in flown if (r.manufacturer, r.code) == own]
    if mine:
        p = xy(mine)
        ax.scatter(p[:, 0], p[:, 1], s=110, facecolors="none", edgecolors=OWN_COLOUR, linewidths=1.3, zorder=5,
                   label=f"the mission's motor ({own_motor.code})")
    if result.target_apogee_m is not None:
        ax.axhline(result.target_apogee_m, color=ps.TARGET_COLOUR, linestyle="--", linewidth=1.2, zorder=2,
                   label=f"target apogee {result.target_apogee_m:,.0f} m")
    _axes_limits(ax, points, result.target_apogee_m)
    _impulse_classes(ax)
    ps.style_axes(ax, ps.axis_label("total impulse", "N·s"), ps.axis_label("apogee above the pad", "m"), yticks=8)
    missing = len(result.rows) - len(flown)
    title = (f"{result.mission.name}: {len(result.rows)} motor{'s' if len(result.rows) != 1 else ''} of "
             f"{result.mount.diameter_mm:g} mm, "
             f"{len(result.safe)} safe")
    if missing:
        title += f" ({missing} without an apogee: failed or not fitting)"
    ax.set_title(title + "\n(letters: impulse classes)", fontsize=ps.FONT_SIZE + 1, pad=16)
    taken = []
    if ax.get_legend_handles_labels()[0]:  # nothing flew to an apogee: no legend
        ax.legend(loc="upper left", fontsize=ps.FONT_SIZE - 0.5, framealpha=0.9)
    fig.tight_layout()
    if ax.get_legend() is not None:
        taken.append(ax.get_legend().get_window_extent(fig.canvas.get_renderer()))
    labels = [(r.total_impulse_ns, r.apogee_m, r.label, OWN_COLOUR if (r.manufacturer, r.code) == own
               else (SAFE_COLOUR if r.safe else UNSAFE_COLOUR)) for r in _labelled(result, own)]
    ps.place_labels(ax, labels, avoid=[points], taken=taken)
    return fig


def _axes_limits(ax, points: np.ndarray, target: float | None) -> None:
    ax.set_xscale("log")
    if len(points):
        lo, hi = float(np.min(points[:, 0])), float(np.max(points[:, 0]))
        ax.set_xlim(lo / 1.25, hi * 1.25)
        top = max(float(np.max(points[:, 1])), target or 0.0)
        # Room above the highest point for the legend (upper left).
        ax.set_ylim(0.0, top * 1.35 if top > 0 else 1.0)


def _impulse_classes(ax) -> None:
    """Faint lines at the impulse-class bounds, the class letter above each band."""
    from matplotlib.ticker import LogLocator, NullFormatter, ScalarFormatter

    lo, hi = ax.get_xlim()
    bounds = _class_bounds()
    for (letter, start), (_, end) in zip(bounds, bounds[1:]):
        if end < lo or start > hi:
            continue
        if lo < start < hi:
            ax.axvline(start, color="0.75", linewidth=0.8, zorder=1)
        middle = math.sqrt(max(start, lo) * min(end, hi))
        ax.text(middle, 1.008, letter, transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                fontsize=ps.FONT_SIZE + 1, color="0.45", fontweight="bold")
    ax.xaxis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())


def write_guide_png(result: GuideResult, path: str | Path) -> Path:
    """Draw :func:`guide_figure` and write it atomically; returns its path."""
    return save_figure(guide_figure(result), path)


def write_guide_outputs(result: GuideResult, folder: str | os.PathLike[str]) -> list[Path]:
    """Write ``guide.csv`` and ``guide.png`` of ``result`` into ``folder`` (created if
    missing); returns their paths."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    return [write_guide_csv(result, out / "guide.csv"), write_guide_png(result, out / "guide.png")]


def guide_document(result: GuideResult, files: list[Path]) -> dict[str, Any]:
    """The guide as one JSON-ready document (``rocketsim guide --json``): the mission, the
    mount, the selection and every row in the guide's order, and the ``files`` written."""
    from rocketsim import __version__
    from rocketsim.filehash import file_sha256

    mission = result.mission
    rows = [{"rank": k, **r.as_dict()} for k, r in enumerate(result.rows, start=1)]
    return {
        "rocketsim_version": __version__,
        "mission": mission.name,
        "mission_file": str(mission.path) if mission.path is not None else None,
        "mission_sha256": file_sha256(mission.path),
        "mount": result.mount.as_dict(),
        "selection": {"impulse_class": result.selection.impulse_class, "maker": result.selection.maker,
                      "diameter_mm": result.mount.diameter_mm},
        "target_apogee_m": result.target_apogee_m,
        "sorted_by": "closeness to the target apogee" if result.target_apogee_m is not None else "apogee",
        "n_motors": len(result.rows),
        "n_safe": len(result.safe),
        "n_failed": sum(r.status != "ok" for r in result.rows),
        "elapsed_s": round(result.elapsed_s, 3),
        "files": [str(p) for p in files],
        "rows": rows,
    }


def simulation_failure(result: GuideResult) -> str | None:
    """Why the guide counts as a failed simulation (exit 3), or None: the flight failed on
    every motor."""
    if all(r.status != "ok" for r in result.rows):
        return f"the flight failed on every motor ({result.rows[0].reason})"
    return None


def strict_failure(result: GuideResult) -> str | None:
    """The ``--strict`` failure message (exit 5), or None: no motor flies without a safety
    warning."""
    if result.safe:
        return None
    return f"--strict: none of the {len(result.rows)} motors flies without a safety warning; the results are written"
