"""The 3-D flight-path plot (manual Fig. 1 single stage, Fig. 2 two stages).

``trajectory_figure`` returns a :class:`matplotlib.figure.Figure` and never shows it;
:func:`rocketsim.output.trajectory_png.write_trajectory_png` writes it. It draws from a
:class:`~rocketsim.output.trajectory_data.TrajectoryData` (or a FlightResult, converted),
so this module needs none of the flight's own modules. Axes are metres east / north / up
from the pad with one scale on all three.
"""

from __future__ import annotations

import numpy as np
from mpl_toolkits.mplot3d import proj3d

from rocketsim.flight.frames import vector_to_bearing
from rocketsim.output import plot_style as ps
from rocketsim.output.trajectory_data import PathLeg, TrajectoryData, trajectory_data
from rocketsim.values.stage_roles import ToolboxRole

def _stage_word(name: str, stack: bool, order: int, n_stages: int) -> str:
    """What the legend calls a leg: ``stages joined`` (the full stack), the toolbox's
    upper-stage word for the top stage and its booster word for the bottom one (of several,
    :data:`~rocketsim.output.plot_style.STAGE_WORDS`), else the stage's own name."""
    if stack:
        return "stages joined" if order == 0 else f"{name} joined"
    if n_stages > 1 and order == 0:
        return ps.STAGE_WORDS[ToolboxRole.UPPER]
    if n_stages > 1 and order == n_stages - 1:
        return ps.STAGE_WORDS[ToolboxRole.BOOSTER]
    return name




def _path_points(leg: PathLeg) -> np.ndarray:
    return np.vstack([s.positions for s in leg.segments]) if leg.segments else np.zeros((0, 3))


def _landing_text(position: np.ndarray, prefix: str) -> str:
    bearing, distance = vector_to_bearing(position)
    return f"{prefix}landing\n{distance:,.0f} m from the pad,\nbearing {bearing:03.0f}°"


def _marker(ax, position: np.ndarray, marker: str, colour: str) -> None:
    x, y, z = (float(v) for v in position)
    ax.scatter([x], [y], [z], marker=marker, s=46, color=colour, edgecolors="black", linewidths=0.6,
               depthshade=False, zorder=5)


def _ascent_points(leg: PathLeg) -> np.ndarray:
    """The leg's climb as drawn: its rail, powered and ascent segments (to apogee), (n, 3) m."""
    parts = [s.positions for s in leg.segments if s.name in ("rail", "powered", "ascent")]
    return np.vstack(parts) if parts else np.zeros((0, 3))


def place_labels_3d(ax, labels: list[tuple[np.ndarray, str, str]], avoid: list[np.ndarray],
                    uncrossed: list[np.ndarray] = ()) -> list:
    """Label 3-D points without overlaps: ``labels`` are (position (3,), text, colour).

    The 3-D axes cannot hold the 2-D label placer's texts and leader lines, so they go on a
    transparent 2-D axes laid exactly over it; each point (and each path of ``avoid`` and
    ``uncrossed``, (n, 3) arrays) is projected to the page with the 3-D axes' own
    projection, and :func:`rocketsim.output.plot_style.place_labels` then keeps the boxes
    apart, their leaders uncrossed and clear of the paths and of the axes' tick labels, and
    no leader across nor box over an ``uncrossed`` path (the climbs) where another place
    will do. Call after the view and limits are set."""
    if not labels:
        return []
    fig = ax.figure
    ax.apply_aspect()
    # As tall as the 3-D axes (the title is above, the legend below) and as wide as the
    # figure: the margins beside the axes are room for a label that would else have to
    # cross a climb to find space (the tick labels fill the axes' right-hand side).
    box = ax.get_position()
    overlay = fig.add_axes((0.0, box.y0, 1.0, box.height), label="labels", zorder=ax.get_zorder() + 1)
    overlay.set_axis_off()
    overlay.set_xlim(0.0, 1.0)
    overlay.set_ylim(0.0, 1.0)
    proj = ax.get_proj()

    def page(points: np.ndarray) -> np.ndarray:
        p = np.asarray(points, dtype=float).reshape(-1, 3)
        u, v, _ = proj3d.proj_transform(p[:, 0], p[:, 1], p[:, 2], proj)
        return overlay.transData.inverted().transform(ax.transData.transform(np.column_stack([u, v])))

    items = [(*page(pos)[0], text, colour) for pos, text, colour in labels]
    # The three axes' tick and axis labels (one box each) are no place for a label either.
    renderer = fig.canvas.get_renderer()
    taken = [b for b in (axis.get_tightbbox(renderer) for axis in (ax.xaxis, ax.yaxis, ax.zaxis))
             if b is not None and np.all(np.isfinite(b.extents))]
    return ps.place_labels(overlay, items, avoid=[page(p) for p in avoid if len(p)], taken=taken,
                           uncrossed=[page(p) for p in uncrossed if len(p)])


def _draw_single(ax, leg: PathLeg) -> None:
    seen: set[str] = set()
    for seg in leg.segments:
        label = ps.SEGMENT_LABELS.get(seg.name, seg.name)
        ax.plot(seg.positions[:, 0], seg.positions[:, 1], seg.positions[:, 2], color=ps.segment_colour(seg.name), linewidth=1.8,
                linestyle=ps.SEGMENT_LINESTYLES.get(seg.name, "-"), label=None if label in seen else label)
        seen.add(label)


def _draw_staged(ax, legs: list[PathLeg], roles: dict[str, tuple[bool, int]], n_stages: int) -> None:
    canopies = [name for name in ("drogue", "main") if any(s.name == name for leg in legs for s in leg.segments)]
    for leg in legs:
        stack, order = roles[leg.name]
        colour = ps.stage_colour(leg.name, stack, order, n_stages)
        first = True
        for seg in leg.segments:
            label = None
            if first:
                word = _stage_word(leg.name, stack, order, n_stages)
                named = not stack and leg.config_name.lower() not in word
                label = f"{word} ({leg.config_name})" if named else word
                first = False
            ax.plot(seg.positions[:, 0], seg.positions[:, 1], seg.positions[:, 2], color=colour, linewidth=1.8,
                    linestyle=ps.SEGMENT_LINESTYLES.get(seg.name, "-"), label=label)
    for name in canopies:  # legend keys for the line styles (no data)
        ax.plot([], [], [], color="0.25", linewidth=1.4, linestyle=ps.SEGMENT_LINESTYLES[name],
                label=f"under {name}")


def _ground_track(ax, legs: list[PathLeg]) -> None:
    """The path's shadow on the ground plane, to read the 3-D view."""
    first = True
    for leg in legs:
        p = _path_points(leg)
        if p.size:
            ax.plot(p[:, 0], p[:, 1], np.zeros(len(p)), color=ps.GROUND_TRACK_COLOUR, linewidth=0.8,
                    linestyle="-", label="ground track" if first else None, zorder=1)
            first = False


def _events(ax, legs: list[PathLeg], staged: bool, roles: dict[str, tuple[bool, int]], n_stages: int) -> None:
    many = staged and n_stages > 2
    landings: list[tuple[str, np.ndarray]] = []
    labels: list[tuple[np.ndarray, str, str]] = []
    for leg in legs:
        stack, order = roles[leg.name]
        colour = ps.stage_colour(leg.name, stack, order, n_stages) if staged else "tab:blue"
        word = _stage_word(leg.name, stack, order, n_stages)
        prefix = f"{word[:1].upper()}{word[1:]} " if staged else ""
        apogee = leg.apogee
        if apogee is not None:
            _marker(ax, apogee, "o", colour if staged else "gold")
            labels.append((apogee, f"{prefix}apogee\n{apogee[2]:,.0f} m above the pad", colour))
        ground = leg.ground
        if ground is None:
            continue
        _marker(ax, ground, "v", colour if staged else "tab:green")
        if many:
            # Three stages or more land close together at this scale: their markers, and one
            # label for all of them (one label each would stack on each other).
            landings.append((word, ground))
        else:
            labels.append((ground, _landing_text(ground, prefix), colour))
    # Placed together, so that no two boxes overlap and no leader crosses another.
    place_labels_3d(ax, labels, [_path_points(leg) for leg in legs], [_ascent_points(leg) for leg in legs])
    if landings:
        lines = ["Landings (from the pad)"]
        for word, position in landings:
            bearing, distance = vector_to_bearing(position)
            lines.append(f"{word}: {distance:,.0f} m, bearing {bearing:03.0f}°")
        # In the empty upper left of the view (the paths climb on the right), not at the
        # pad, where the lower stages' apogee labels are.
        ax.text2D(0.02, 0.70, "\n".join(lines), transform=ax.transAxes, fontsize=ps.FONT_SIZE - 0.5, ha="left",
                  va="top", zorder=6, bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "edgecolor": "0.3",
                                            "alpha": 0.9})


def trajectory_figure(data, target: tuple[float, float] | None = None):
    """3-D flight path of a :class:`~rocketsim.output.trajectory_data.TrajectoryData` or a
    :class:`~rocketsim.flight.fly.FlightResult`.

    Single stage: ascent, ballistic, drogue and main phases in their own colours; staged
    (manual Fig. 2): stages joined green, the upper stage blue, the booster red (any
    stages between in their own colours). Apogees and landings are
    marked and labelled (altitude above the pad; distance and bearing from the pad), the
    pad too, and ``target`` (east, north in m) with a cross when given (delivery).
    """
    result = data if isinstance(data, TrajectoryData) else trajectory_data(data)
    legs = list(result.legs)
    staged = result.is_staged
    roles = result.roles
    n_stages = sum(1 for leg in legs if not roles[leg.name][0])
    fig, ax = ps.new_3d_figure()
    points = [_path_points(leg) for leg in legs]
    if target is not None:
        points.append(np.array([[float(target[0]), float(target[1]), 0.0]]))
    ps.apply_equal_3d(ax, points)
    ax.view_init(elev=18.0, azim=-60.0)
    _ground_track(ax, legs)
    if staged:
        _draw_staged(ax, legs, roles, n_stages)
    else:
        _draw_single(ax, legs[0])
    ax.scatter([0.0], [0.0], [0.0], marker="^", s=60, color=ps.PAD_COLOUR, depthshade=False, label="launch pad",
               zorder=5)
    _events(ax, legs, staged, roles, n_stages)
    if target is not None:
        ax.scatter([target[0]], [target[1]], [0.0], marker="x", s=90, linewidths=2.2, color=ps.TARGET_COLOUR,
                   depthshade=False, label=f"target ({target[0]:,.0f}, {target[1]:,.0f}) m", zorder=6)
    # Below the plot, where no path or label can be.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=3, fontsize=ps.FONT_SIZE - 0.5, framealpha=0.9)
    subtitle = f"rail {result.declination_deg:.1f}° from vertical toward {result.bearing_deg:05.1f}°"
    if result.ballistic_failure:
        subtitle += " · ballistic failure (no canopy)"
    ax.set_title(f"{result.mission_name}\n{subtitle}", fontsize=ps.FONT_SIZE + 1.5)
    return fig

