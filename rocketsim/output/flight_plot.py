"""``flight.png``: altitude, speed, acceleration and static margin against time.

Two columns of panels on shared time axes:

* **ascent** (lift-off to the last apogee): altitude above the pad (m), speed (m/s),
  the signed axial acceleration (m/s², + toward the nose, gravity included: thrust reads
  positive, the coast's deceleration negative) and the static margin (calibres) through
  powered flight and the coast to apogee, with the mission's ``[safety]
  min_static_margin`` marked in a neutral dash-dot line (no flight curve is drawn so).
  Only the rigid-body flight is drawn here: a canopy phase (drogue, main) starts at or
  after its opening and belongs to the descent column whole, so an opening shock (the
  first sample of the phase, at apogee for a canopy that opens there) never appears as
  a spike on the ascent panels, and a canopy that opens before apogee is marked in the
  descent column;
* **descent** (first apogee to the last landing): altitude, and speed over a taller panel
  so that the descent rates can be read off. Under canopy the acceleration is the opening
  shock and little else, so instead of a panel of near-zero with spikes each opening is
  marked on the speed curve with its speed and its opening shock (the largest acceleration
  within :data:`OPENING_WINDOW_S` of it, in m/s² and g).

Each stage of a staged flight is one line in its own colour (the stacked rocket green,
as in the manual's Fig. 2), a single stage one line coloured by phase (as
``trajectory.png``). Events (rail exit, burnout, separation, apogee, each deployment,
landing) are marked on the altitude panels with their time and altitude, in boxes placed
so that no two overlap (:func:`rocketsim.output.plot_style.place_labels`), and drawn as
thin vertical lines through the other panels.

What each curve is, and where burnout comes from: :mod:`rocketsim.output.flight_curves`
(plain arrays pulled out of the result once, without matplotlib, so the CLI can hand
them cheaply to its plot helper process). Opening shocks are also given in g,
1 g = 9.80665 m/s² (standard gravity, CGPM 1901). :func:`flight_figure` draws and never
shows the figure; :func:`write_flight_png` renders it atomically.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rocketsim.output import plot_style as ps
from rocketsim.output.flight_curves import FlightCurves, Mark, PhaseCurve, StageCurves, flight_curves
from rocketsim.output.units import STANDARD_GRAVITY

FIGSIZE = (11.0, 9.0)
FLIGHT_PNG_DPI = 130
#: About this many ticks on the time (x) and value (y) axes: enough to read off, and each
#: tick is an object to draw (fewer ticks: a sixth less drawing time).
TICKS = (6, 3)

#: Events of a leg without an apogee that are still drawn in the ascent column.
ASCENT_EVENTS = ("rail_exit", "ignition", "burnout", "separation", "apogee")
#: Phases flown under a canopy (point-mass descent): always in the descent column.
CANOPY_PHASES = ("drogue", "main")
#: The static-margin limit's line: neutral, dash-dot (no flight curve is drawn so).
LIMIT_LINE = {"color": "0.3", "linestyle": "-.", "linewidth": 1.0}


# --- drawing ---------------------------------------------------------------------------


def stage_colour(stage: StageCurves) -> str:
    """A stack green, a stage by its name or place (as every staged figure:
    :func:`rocketsim.output.plot_style.stage_colour`)."""
    return ps.stage_colour(stage.name, stage.stack, stage.order, stage.n_stages)


def _colour(curves: FlightCurves, stage: StageCurves, phase: str) -> str:
    return stage_colour(stage) if curves.staged else ps.segment_colour(phase)


def descent_start(stage: StageCurves) -> float | None:
    """When the stage's descent column begins (s): its apogee, or its first canopy's
    opening when that comes earlier (an ejection before apogee); None for a leg with
    neither (the stack before separation: all ascent)."""
    starts = [float(p.t[0]) for p in stage.phases if p.phase in CANOPY_PHASES and len(p.t)]
    if stage.apogee_s is not None:
        starts.append(float(stage.apogee_s))
    return min(starts) if starts else None


def _part(stage: StageCurves, p: PhaseCurve, column: str) -> slice | None:
    """The samples of phase ``p`` that belong in ``column``. A canopy phase is all descent;
    a rigid-body phase is ascent up to :func:`descent_start` and descent from it on (a
    leg without either, such as the stack before separation, is all ascent)."""
    start = descent_start(stage)
    if p.phase in CANOPY_PHASES:
        return slice(0, len(p.t)) if column == "descent" and len(p.t) else None
    if start is None:
        return slice(0, len(p.t)) if column == "ascent" else None
    eps = 1e-9
    idx = np.flatnonzero(p.t <= start + eps) if column == "ascent" else np.flatnonzero(p.t >= start - eps)
    return slice(int(idx[0]), int(idx[-1]) + 1) if len(idx) else None


def _windows(curves: FlightCurves) -> tuple[tuple[float, float], tuple[float, float] | None]:
    """Time ranges (s) of the ascent and descent columns."""
    ends = [float(p.t[s.stop - 1]) for st in curves.stages for p in st.phases
            if (s := _part(st, p, "ascent")) is not None]
    top = max(ends, default=1.0)
    ascent = (0.0, top * 1.03 if top > 0 else 1.0)
    starts = [t for s in curves.stages if (t := descent_start(s)) is not None]
    if not starts:
        return ascent, None
    first = min(starts)
    last = max(float(p.t[-1]) for s in curves.stages for p in s.phases)
    span = max(last - first, 1e-3)
    return ascent, (first - 0.02 * span, last + 0.02 * span)


def _upper(values: list[np.ndarray], headroom: float, floor: float = 1.0) -> float:
    top = max((float(np.max(v)) for v in values if len(v)), default=0.0)
    return max(top, floor) * headroom


def _line_keys(curves: FlightCurves, columns: tuple[str, ...]) -> dict[str, tuple[str, str]]:
    """The legend's entries, {label: (colour, line style)}, in the order the lines of
    ``columns`` are drawn: a staged flight's stages (and its canopies' line styles), a
    single stage's phases."""
    seen: dict[str, tuple[str, str]] = {}
    for column in columns:
        for stage in curves.stages:
            for p in stage.phases:
                if _part(stage, p, column) is None:
                    continue
                colour = _colour(curves, stage, p.phase)
                style = ps.SEGMENT_LINESTYLES.get(p.phase, "-")
                if curves.staged:
                    seen.setdefault(stage.label, (colour, "-"))
                    if p.phase in CANOPY_PHASES:
                        seen.setdefault(f"under {p.phase}", ("0.3", style))
                else:
                    seen.setdefault(ps.SEGMENT_LABELS.get(p.phase, p.phase), (colour, style))
    return seen


def _draw_column(axes, curves: FlightCurves, column: str, window: tuple[float, float]) -> list[np.ndarray]:
    """Altitude, speed (and, given a third axes, acceleration) lines of ``column`` (an
    axes of None: a panel not drawn in this part of the figure); returns the altitude
    points (for the labels to keep clear of)."""
    alt_pts: list[np.ndarray] = []
    values: dict[str, list[np.ndarray]] = {"alt": [], "speed": [], "acc": []}
    for stage in curves.stages:
        for p in stage.phases:
            sl = _part(stage, p, column)
            if sl is None:
                continue
            colour = _colour(curves, stage, p.phase)
            style = ps.SEGMENT_LINESTYLES.get(p.phase, "-")
            acc = p.axial_acceleration_mps2 if p.axial_acceleration_mps2 is not None else p.acceleration_mps2
            for ax, y, name in zip(axes, (p.altitude_m, p.speed_mps, acc), ("alt", "speed", "acc")):
                if ax is not None:
                    ax.plot(p.t[sl], y[sl], color=colour, linestyle=style, linewidth=1.7, zorder=3)
                values[name].append(y[sl])
            alt_pts.append(np.column_stack([p.t[sl], p.altitude_m[sl]]))
    limits = [(0.0, _upper(values["alt"], 1.35)), (0.0, _upper(values["speed"], 1.25 if len(axes) == 2 else 1.1))]
    for ax, limit in zip(axes, limits):
        if ax is not None:
            ax.set_ylim(*limit)
    if len(axes) > 2:  # signed: the coast's deceleration below zero
        finite = [v[np.isfinite(v)] for v in values["acc"]]
        low = min((float(np.min(v)) for v in finite if len(v)), default=0.0)
        axes[2].set_ylim(min(0.0, 1.2 * low), _upper(finite, 1.1))
        axes[2].axhline(0.0, color="0.55", linewidth=0.7, zorder=1)
    for ax in axes:
        if ax is not None:
            ax.set_xlim(*window)
    return alt_pts


def _mark_label(stage: StageCurves, marks: list[Mark], staged: bool) -> str:
    """One label for the events of a stage at one instant: ``apogee, drogue opens`` with
    the time and altitude below."""
    words = []
    for m in marks:
        word = ps.event_word(m.kind)
        if m.kind == "burnout" and m.note:
            word = f"{m.note} burnout"
        words.append(word)
    head = ", ".join(words)
    if staged and not stage.stack:
        head = f"{stage.name}: {head}"
    m = marks[0]
    return f"{head}\n{m.time_s:.1f} s, {m.altitude_m:,.0f} m"


def _column_of(stage: StageCurves, m: Mark) -> str:
    """Ascent for events up to and at the stage's apogee (a drogue opening at apogee shares
    the apogee's label), descent after it."""
    if stage.apogee_s is None:
        return "ascent" if m.kind in ASCENT_EVENTS else "descent"
    if m.kind in _DEPLOYMENTS and m.time_s < stage.apogee_s - 1e-9:
        return "descent"  # a canopy opening before apogee: a descent event, never on the ascent panels
    return "ascent" if m.time_s <= stage.apogee_s + 1e-9 else "descent"


def _grouped(stage: StageCurves, column: str, window) -> list[list[Mark]]:
    """The stage's marks of ``column`` inside ``window``, those at one instant together."""
    groups: list[list[Mark]] = []
    for m in stage.marks:
        if _column_of(stage, m) != column or not window[0] <= m.time_s <= window[1]:
            continue
        if groups and abs(groups[-1][0].time_s - m.time_s) < 1e-6:
            groups[-1].append(m)
        else:
            groups.append([m])
    return groups


def _draw_events(axes, curves: FlightCurves, window, column: str, avoid: list[np.ndarray]):
    """Markers and labels on the altitude panel, thin vertical lines through the others
    (an axes of None: not drawn in this part of the figure). (Markers are plain line
    markers and each panel's event lines one artist: a figure with a dozen events draws a
    fifth faster than with scatter and axvline artists.)"""
    labels, times = [], set()
    for stage in curves.stages:
        colour = stage_colour(stage) if curves.staged else "0.2"
        for group in _grouped(stage, column, window):
            m = group[0]
            times.add(round(m.time_s, 6))
            if axes[0] is None:
                continue
            axes[0].plot([m.time_s], [m.altitude_m], linestyle="none", marker=ps.event_marker(m.kind), markersize=7,
                         color=colour, markeredgecolor="black", markeredgewidth=0.6, zorder=5)
            labels.append((m.time_s, m.altitude_m, _mark_label(stage, group, curves.staged), colour))
    if times:
        xs = np.array([[t, t, np.nan] for t in sorted(times)]).ravel()
        ys = np.array([[0.0, 1.0, np.nan]] * len(times)).ravel()
        for ax in axes[1:]:
            if ax is not None:
                ax.plot(xs, ys, transform=ax.get_xaxis_transform(), **ps.EVENT_LINE)
    if axes[0] is not None:
        labels.sort(key=lambda label: label[0])  # left to right: each label takes the room beside its event
        ps.place_labels(axes[0], labels, avoid=avoid)


#: A canopy's opening shock is the largest acceleration within this long after it opens, s.
OPENING_WINDOW_S = 3.0
_DEPLOYMENTS = ("drogue_deploy", "main_deploy", "deploy")


def opening_peaks(stage: StageCurves) -> list[tuple[Mark, float, float]]:
    """(deployment, speed at it in m/s, the largest acceleration in m/s² within
    :data:`OPENING_WINDOW_S` after it) for each deployment of the stage."""
    t = np.concatenate([p.t for p in stage.phases]) if stage.phases else np.zeros(0)
    v = np.concatenate([p.speed_mps for p in stage.phases]) if stage.phases else np.zeros(0)
    a = np.concatenate([p.acceleration_mps2 for p in stage.phases]) if stage.phases else np.zeros(0)
    out = []
    for m in stage.marks:
        if m.kind not in _DEPLOYMENTS or not len(t):
            continue
        after = (t >= m.time_s - 1e-9) & (t <= m.time_s + OPENING_WINDOW_S)
        if np.any(after):
            out.append((m, float(np.interp(m.time_s, t, v)), float(np.max(a[after]))))
    return out


def _opening_labels(ax, curves: FlightCurves, window, avoid: list[np.ndarray]) -> None:
    """The descent speed panel: each canopy's opening marked with its opening shock (the
    acceleration under canopy is that, and g elsewhere; 1 g = 9.80665 m/s²)."""
    labels = []
    for stage in curves.stages:
        colour = stage_colour(stage) if curves.staged else "0.2"
        for m, speed, peak in opening_peaks(stage):
            if not window[0] <= m.time_s <= window[1]:
                continue
            ax.plot([m.time_s], [speed], linestyle="none", marker=ps.event_marker(m.kind), markersize=6,
                    color=colour, markeredgecolor="black", markeredgewidth=0.6, zorder=5)
            head = f"{stage.name}: " if curves.staged and not stage.stack else ""
            labels.append((m.time_s, speed, f"{head}{ps.event_word(m.kind)} at {speed:.0f} m/s\n"
                                            f"opening shock {peak:,.0f} m/s² ({peak / STANDARD_GRAVITY:.1f} g)", colour))
    labels.sort(key=lambda label: label[0])
    ps.place_labels(ax, labels, avoid=avoid)


def _margin_panel(ax, curves: FlightCurves, window) -> None:
    values = []
    for stage in curves.stages:
        if not len(stage.margin_t):
            continue
        colour = stage_colour(stage) if curves.staged else "tab:blue"
        ax.plot(stage.margin_t, stage.margin_cal, color=colour, linewidth=1.7, zorder=3)
        values.append(stage.margin_cal)
    finite = [v[np.isfinite(v)] for v in values if len(v)]
    lo = min((float(np.min(v)) for v in finite if len(v)), default=0.0)
    hi = max((float(np.max(v)) for v in finite if len(v)), default=2.0)
    low = curves.min_static_margin  # the mission's [safety] threshold (the low_stability warning's)
    lo, hi = min(lo, 0.0), max(hi, low + 0.5)
    pad = 0.12 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    ax.axhspan(lo - pad, low, color="0.5", alpha=0.10, zorder=0, lw=0)
    ax.axhline(low, zorder=2, **LIMIT_LINE)
    ax.annotate(f"limit {low:g} cal", xy=(1.0, low), xycoords=("axes fraction", "data"),
                xytext=(-4, 3), textcoords="offset points", ha="right", va="bottom", fontsize=ps.FONT_SIZE - 0.5,
                color=LIMIT_LINE["color"])
    ax.set_xlim(*window)


def _legend(fig, cell, seen: dict, low: float) -> None:
    """The key to the lines, in the empty grid ``cell``: short line samples and words
    drawn straight onto the figure (a matplotlib legend box costs a fifth of the whole
    figure's drawing time; the event markers need no key, each carries its label)."""
    from matplotlib.lines import Line2D

    box = cell.get_position(fig)
    entries = list(seen.items()) + [(f"static margin limit, {low:g} cal",
                                     (LIMIT_LINE["color"], LIMIT_LINE["linestyle"]))]
    columns = 1 if len(entries) <= 5 else 2
    rows = -(-len(entries) // columns)
    step = min(0.028, 0.7 * box.height / max(rows, 1))
    x0 = box.x0 + 0.01 * box.width
    renderer = fig.canvas.get_renderer()
    texts = [fig.text(0.0, 0.0, label, va="center", ha="left", fontsize=ps.FONT_SIZE) for label, _ in entries]
    widths = [t.get_window_extent(renderer).width / fig.bbox.width for t in texts]  # figure fractions
    sample, gap, right = 0.036, 0.015, 0.99
    top = 0.3
    if columns == 2:
        # The second column starts clear of the first's longest label (a stack's
        # "sustainer+middle joined" is twice as long as a stage's name) and must end
        # inside the figure; when both cannot be had, the words get smaller.
        second = max(x0 + 0.5 * box.width, x0 + sample + max(widths[:rows]) + gap)
        over = second + sample + max(widths[rows:]) - right
        if over > 0:
            scale = max(0.7, 1.0 - over / (2 * sample + max(widths[:rows]) + max(widths[rows:])))
            for t in texts:
                t.set_fontsize(ps.FONT_SIZE * scale)
            second = x0 + sample + scale * max(widths[:rows]) + gap
    for k, ((label, (colour, style)), text) in enumerate(zip(entries, texts)):
        col, row = divmod(k, rows)
        x = x0 if col == 0 else second
        y = box.y1 - top * box.height - row * step
        fig.add_artist(Line2D([x, x + 0.028], [y, y], color=colour, linestyle=style, linewidth=1.8,
                              transform=fig.transFigure))
        text.set_position((x + sample, y))


def _time_grid(axes, window: tuple[float, float]) -> None:
    """The column's time ticks on its bottom panel only; the panels above get the same
    vertical grid lines as one line each, and no tick objects (matplotlib makes a tick
    object per tick per axis, a quarter of this figure's drawing time). An axes of None is
    a panel not drawn in this part of the figure."""
    from matplotlib.ticker import MaxNLocator, NullLocator

    locator = MaxNLocator(nbins=TICKS[0], steps=[1, 2, 2.5, 5, 10])
    ticks = [t for t in locator.tick_values(*window) if window[0] <= t <= window[1]]
    if axes[-1] is not None:
        axes[-1].xaxis.set_major_locator(locator)
    xs = np.array([[t, t, np.nan] for t in ticks]).ravel()
    ys = np.array([[0.0, 1.0, np.nan]] * len(ticks)).ravel()
    for ax in axes[:-1]:
        if ax is None:
            continue
        ax.xaxis.set_major_locator(NullLocator())
        if len(xs):
            ax.plot(xs, ys, transform=ax.get_xaxis_transform(), zorder=0.5, **ps.GRID)


#: What :func:`flight_figure` draws: the whole figure, or one of two parts that together
#: make it, each on the whole figure's canvas at the whole figure's places: the descent
#: speed panel (on a transparent background) and the rest, so that two processes can draw
#: them at once (:mod:`rocketsim.output.flight_png_parts`).
PARTS = ("whole", "descent_speed", "rest")


def flight_figure(data, part: str = "whole"):
    """The figure of a :class:`~rocketsim.flight.fly.FlightResult` or its
    :class:`FlightCurves` (module docstring). Returns a Figure; never shows it.

    ``part`` (:data:`PARTS`): ``whole``, or ``descent_speed`` (that panel alone, on a
    transparent background) or ``rest`` (everything else), drawn exactly where the whole
    figure has them, so that the first laid over the second is the whole figure."""
    if part not in PARTS:
        raise ValueError(f"part must be one of {', '.join(PARTS)}, not {part!r}")
    curves = data if isinstance(data, FlightCurves) else flight_curves(data)
    fig = ps.new_figure(FIGSIZE)
    draws_rest, draws_speed_panel = part != "descent_speed", part != "rest"
    if not draws_rest:
        fig.patch.set_alpha(0.0)
    if not curves.stages:
        if draws_rest:
            fig.text(0.5, 0.5, f"{curves.title}\nnothing was flown ({curves.abort})", ha="center", va="center")
        return fig
    ascent, descent = _windows(curves)
    grid = fig.add_gridspec(4, 2, width_ratios=(1.35, 1.0), height_ratios=(1.9, 1.0, 1.0, 1.0),
                            left=0.075, right=0.95, top=0.9, bottom=0.07, wspace=0.32, hspace=0.12)
    ylabels = (ps.axis_label("altitude above the pad", "m"), ps.axis_label("speed", "m/s"),
               ps.axis_label("axial acceleration,\n+ toward the nose", "m/s²"), ps.axis_label("static margin", "cal"))
    if draws_rest:
        # Each panel of a column gets the column's time range (set by _draw_column): not
        # shared axes, so that the upper panels can go without time ticks (see _time_grid).
        left = [fig.add_subplot(grid[r, 0]) for r in range(4)]
        avoid = _draw_column(left[:3], curves, "ascent", ascent)
        _margin_panel(left[3], curves, ascent)
        _draw_events(left[:3] + [left[3]], curves, ascent, "ascent", avoid)
        for ax, label in zip(left, ylabels):
            ps.style_axes(ax, ylabel=label, yticks=TICKS[1] + (ax is left[0]), xticks=TICKS[0])
        left[3].set_xlabel(ps.axis_label("flight time", "s"), fontsize=ps.FONT_SIZE + 0.5)
        left[0].set_title("ascent: lift-off to apogee", fontsize=ps.FONT_SIZE + 1, loc="left", y=1.0)
        _time_grid(left, ascent)
        title = curves.title + (f"\nflight aborted: {curves.abort}" if curves.abort else f"\n{curves.subtitle}")
        fig.suptitle(title, fontsize=ps.FONT_SIZE + 2.5, y=0.985)
    if descent is not None:
        # Descent: altitude, and the speed over two rows (descent rates, each canopy's
        # opening shock written at its opening: under canopy the acceleration is nothing else).
        right = [fig.add_subplot(grid[0, 1]) if draws_rest else None,
                 fig.add_subplot(grid[1:3, 1]) if draws_speed_panel else None]
        avoid = _draw_column(right, curves, "descent", descent)
        _draw_events(right, curves, descent, "descent", avoid)
        if draws_speed_panel:
            speeds = [np.column_stack([p.t[sl], p.speed_mps[sl]]) for st in curves.stages for p in st.phases
                      if (sl := _part(st, p, "descent")) is not None]
            _opening_labels(right[1], curves, descent, speeds)
            right[1].set_xlabel(ps.axis_label("flight time", "s"), fontsize=ps.FONT_SIZE + 0.5)
        for ax, label in zip(right, ylabels[:2]):
            if ax is not None:
                ps.style_axes(ax, ylabel=label, yticks=TICKS[1] + 1, xticks=TICKS[0])  # the tall panels
        if draws_rest:
            right[0].set_title("descent: apogee to landing", fontsize=ps.FONT_SIZE + 1, loc="left", y=1.0)
        _time_grid(right, descent)
    elif draws_rest:
        right = [fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1:3, 1])]
        for ax in right:
            ax.axis("off")
        right[0].text(0.5, 0.5, f"no descent flown\n({curves.abort or 'no apogee'})", ha="center", va="center",
                      transform=right[0].transAxes, fontsize=ps.FONT_SIZE + 0.5)
    if draws_rest:
        columns = ("ascent",) if descent is None else ("ascent", "descent")
        _legend(fig, grid[3, 1], _line_keys(curves, columns), curves.min_static_margin)
    return fig


def write_flight_png(data, path: str | os.PathLike[str], dpi: int = FLIGHT_PNG_DPI) -> Path:
    """Render ``flight.png`` of a FlightResult or its :class:`FlightCurves` to ``path``
    atomically. The layout is fixed (labels were placed against it), so the figure is
    rendered as laid out, without a second "tight" layout pass (which would cost a second
    full draw)."""
    from PIL import Image

    from rocketsim.atomic import atomic_write_bytes
    from rocketsim.output.tight_png import encode_png

    fig = flight_figure(data)
    fig.set_dpi(dpi)
    fig.canvas.draw()
    return atomic_write_bytes(path, encode_png(Image.fromarray(np.asarray(fig.canvas.buffer_rgba()), "RGBA"), dpi))
