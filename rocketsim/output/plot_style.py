"""Shared look of rocketsim's plots: colours per flight phase and per stage, event markers
and words, 2-D axes with labelled units, 3-D axes with equal scaling in metres east / north
/ up, and labels placed so that they do not overlap.

Figures are made with :class:`matplotlib.figure.Figure` directly, never through pyplot,
so the library holds no global figure state and never opens a window. Every
figure of rocketsim (flight.png, trajectory.png, the Monte Carlo figures, thrust curves of
``rocketsim motors --plot``, ``info -o``'s aero.png) takes its colours, font sizes and axes
from here, so they read alike.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from rocketsim.output.label_geometry import densify, path_crossings, path_segments, segments_cross
from rocketsim.values.stage_roles import ToolboxRole, toolbox_role

#: Colour of each phase of a single-stage flight (segment names of ``rocketsim.flight``).
SEGMENT_COLOURS: dict[str, str] = {
    "rail": "tab:blue",
    "ascent": "tab:blue",
    "ballistic": "tab:purple",
    "drogue": "tab:orange",
    "main": "tab:green",
}

#: Legend wording of each phase; rail and ascent share one entry.
SEGMENT_LABELS: dict[str, str] = {
    "rail": "ascent",
    "ascent": "ascent",
    "ballistic": "ballistic descent",
    "drogue": "drogue descent",
    "main": "main descent",
}

#: Manual Fig. 2: stages joined green, upper stage blue, booster red (a single stage blue).
LEG_COLOURS: dict[ToolboxRole, str] = {
    ToolboxRole.LONE_STAGE: "tab:blue",
    ToolboxRole.JOINED: "tab:green",
    ToolboxRole.UPPER: "tab:blue",
    ToolboxRole.BOOSTER: "tab:red",
}

#: What a legend calls the stages the toolbox names (manual Fig. 2's words).
STAGE_WORDS: dict[ToolboxRole, str] = {ToolboxRole.UPPER: "upper stage", ToolboxRole.BOOSTER: "booster"}

#: Line style per phase, so canopy descents stay distinguishable within one stage colour.
SEGMENT_LINESTYLES: dict[str, str] = {
    "rail": "-",
    "ascent": "-",
    "ballistic": "-",
    "drogue": "--",
    "main": ":",
}

#: Colours of stages by their place from the top: the top blue (manual Fig. 2's upper
#: stage), those between in colours that no other stage, stack or phase uses; red is kept
#: for the booster (by name, or the bottom stage when the number of stages is given).
STAGE_CYCLE: tuple[str, ...] = ("tab:blue", "tab:purple", "tab:orange", "tab:brown", "tab:olive", "tab:cyan",
                                "tab:pink")
BOTTOM_STAGE_COLOUR = "tab:red"

PAD_COLOUR = "black"
TARGET_COLOUR = "crimson"
GROUND_TRACK_COLOUR = "0.6"
FONT_SIZE = 9


def segment_colour(name: str) -> str:
    """Colour of a flight phase by its segment name (grey when unknown)."""
    return SEGMENT_COLOURS.get(name, "tab:gray")


#: Colours of the stacks (stages flying joined), the full stack first: the manual's green.
STACK_COLOURS: tuple[str, ...] = ("tab:green", "tab:olive", "darkgreen", "yellowgreen")


def stage_colour(name: str, stack: bool = False, order: int = 0, n_stages: int | None = None) -> str:
    """Colour of a leg of a staged flight: a stack green (the full one first, manual
    Fig. 2), a stage by its name or its place from the top (:func:`leg_colour`)."""
    if stack:
        return STACK_COLOURS[order % len(STACK_COLOURS)]
    return leg_colour(name, order, n_stages)


def leg_colour(name: str, index: int | None = None, n_stages: int | None = None) -> str:
    """Colour of a stage's path by the toolbox role its leg name stands for (``upper``
    blue, ``booster`` red, …, :mod:`rocketsim.values.stage_roles`); a name of the mission's
    own takes its place from the top: the bottom of ``n_stages`` red, the others the
    ``index``-th colour of :data:`STAGE_CYCLE` (grey when no index is given)."""
    role = toolbox_role(name)
    if role is not None:
        return LEG_COLOURS[role]
    if index is None:
        return "tab:gray"
    if n_stages is not None and n_stages > 1 and index == n_stages - 1:
        return BOTTOM_STAGE_COLOUR
    return STAGE_CYCLE[index % len(STAGE_CYCLE)]


def new_3d_figure(figsize: tuple[float, float] = (7.5, 8.0)):
    """A fresh (Figure, 3-D Axes) pair, axes labelled east / north / up in metres, with an
    Agg canvas attached (so labels can be measured and placed while it is built)."""
    import mpl_toolkits.mplot3d  # noqa: F401  registers the "3d" projection (imported only for 3-D figures)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = Figure(figsize=figsize, layout=None)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlabel("East (m)", fontsize=FONT_SIZE, labelpad=10)
    ax.set_ylabel("North (m)", fontsize=FONT_SIZE, labelpad=10)
    ax.set_zlabel("Up (m)", fontsize=FONT_SIZE, labelpad=22)
    ax.tick_params(labelsize=FONT_SIZE - 1)
    ax.tick_params(axis="z", pad=9)
    return fig, ax


def thin_ticks(ax, limits: np.ndarray) -> None:
    """Few enough ticks that 3-D tick labels never run into each other: the number on
    each horizontal axis follows its drawn length relative to the vertical one."""
    spans = limits[:, 1] - limits[:, 0]
    biggest = float(spans.max())
    for axis, span in zip((ax.xaxis, ax.yaxis), spans[:2]):
        axis.set_major_locator(MaxNLocator(nbins=max(2, int(round(7 * span / biggest))), steps=[1, 2, 2.5, 5, 10]))
    ax.zaxis.set_major_locator(MaxNLocator(nbins=max(3, int(round(8 * spans[2] / biggest)))))


def equal_limits(points: Iterable[np.ndarray], min_horizontal_fraction: float = 0.35,
                 min_span_m: float = 20.0, margin: float = 0.06) -> np.ndarray:
    """(3, 2) axis limits in m that hold every point with one scale on all three axes.

    ``points`` are (n, 3) arrays. Each horizontal span is widened (about its centre) to at
    least ``min_horizontal_fraction`` of the vertical span so a near-vertical flight does
    not become a needle; that only adds empty space, the scale stays equal. ``margin`` is
    the fraction added on every side. The ground (z = 0) is always inside.
    """
    stacked = np.vstack([np.asarray(p, dtype=float).reshape(-1, 3) for p in points] + [np.zeros((1, 3))])
    stacked = stacked[np.all(np.isfinite(stacked), axis=1)]
    lo, hi = stacked.min(axis=0), stacked.max(axis=0)
    lo[2] = min(lo[2], 0.0)
    span = np.maximum(hi - lo, min_span_m)
    span[:2] = np.maximum(span[:2], min_horizontal_fraction * span[2])
    centre = 0.5 * (lo + hi)
    centre[2] = lo[2] + 0.5 * span[2]
    span *= 1.0 + 2.0 * margin
    return np.column_stack([centre - 0.5 * span, centre + 0.5 * span])


def apply_equal_3d(ax, points: Iterable[np.ndarray], **kwargs: float) -> np.ndarray:
    """Set ``ax`` limits from :func:`equal_limits` and its box aspect to the spans, so a
    metre is as long on every axis. Returns the limits."""
    limits = equal_limits(points, **kwargs)
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    ax.set_zlim(*limits[2])
    ax.set_box_aspect(tuple(limits[:, 1] - limits[:, 0]), zoom=0.9)
    thin_ticks(ax, limits)
    return limits


# --- 2-D figures -----------------------------------------------------------------------

#: What a flight event is called on a figure (``rocketsim.flight.events.EventKind`` values,
#: plus ``burnout``, which the time-plots compute from the motor's time table).
EVENT_WORDS: dict[str, str] = {
    "rail_exit": "rail exit",
    "ignition": "ignition",
    "burnout": "burnout",
    "separation": "separation",
    "apogee": "apogee",
    "drogue_deploy": "drogue opens",
    "main_deploy": "main opens",
    "deploy": "canopy opens",
    "ground": "landing",
}

#: Marker of each event kind (a filled shape with a black edge).
EVENT_MARKERS: dict[str, str] = {
    "rail_exit": "s",
    "ignition": "*",
    "burnout": "D",
    "separation": "X",
    "apogee": "o",
    "drogue_deploy": "v",
    "main_deploy": "P",
    "deploy": "v",
    "ground": "^",
}

GRID = {"color": "0.88", "linewidth": 0.7}
EVENT_LINE = {"color": "0.55", "linewidth": 0.7, "linestyle": ":", "zorder": 1}


def event_word(kind: str) -> str:
    """Readable name of an event kind (``"main_deploy"`` → ``"main opens"``)."""
    return EVENT_WORDS.get(kind, kind.replace("_", " "))


def event_marker(kind: str) -> str:
    """Marker of an event kind (a circle when unknown)."""
    return EVENT_MARKERS.get(kind, "o")


def axis_label(quantity: str, unit: str) -> str:
    """``"altitude above the pad", "m"`` → ``"altitude above the pad (m)"``."""
    return f"{quantity} ({unit})" if unit else quantity


def new_figure(figsize: tuple[float, float] = (7.5, 5.0)) -> Figure:
    """A fresh 2-D figure with an Agg canvas attached (so text can be measured while the
    figure is built, e.g. by :func:`place_labels`). No pyplot, no window."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


def style_axes(ax, xlabel: str | None = None, ylabel: str | None = None, yticks: int | None = None,
               xticks: int | None = None) -> None:
    """Grid, tick and label sizes of a 2-D axes; ``xlabel``/``ylabel`` with their units;
    ``yticks``/``xticks``: at most about that many ticks on a linear axis (every tick is
    an object to draw: fewer read as well and draw faster); None keeps matplotlib's."""
    if yticks is not None:
        ax.yaxis.set_major_locator(MaxNLocator(nbins=yticks, steps=[1, 2, 2.5, 5, 10]))
    if xticks is not None:
        ax.xaxis.set_major_locator(MaxNLocator(nbins=xticks, steps=[1, 2, 2.5, 5, 10]))
    ax.grid(True, **GRID)
    ax.set_axisbelow(True)
    ax.tick_params(labelsize=FONT_SIZE)
    if xlabel is not None:
        ax.set_xlabel(xlabel, fontsize=FONT_SIZE + 0.5)
    if ylabel is not None:
        ax.set_ylabel(ylabel, fontsize=FONT_SIZE + 0.5)


#: Where :func:`place_labels` tries a label: rings of offsets from its anchor (points),
#: nearest ring first, and on each ring the diagonals before the straight directions.
LABEL_RADII_PT: tuple[float, ...] = (14.0, 28.0, 45.0, 65.0, 90.0, 120.0)
LABEL_ANGLES_DEG: tuple[float, ...] = (135.0, 45.0, 315.0, 225.0, 90.0, 270.0, 160.0, 20.0, 200.0, 340.0,
                                       110.0, 70.0, 250.0, 290.0, 180.0, 0.0)
LABEL_OFFSETS: tuple[tuple[float, float], ...] = tuple(
    (round(r * float(np.cos(np.radians(a))), 1), round(r * float(np.sin(np.radians(a))), 1))
    for r in LABEL_RADII_PT for a in LABEL_ANGLES_DEG
)
#: Half the side (px at 100 dpi) of the square kept free around each label's anchor (its marker).
MARKER_HALF_PX = 6.0
#: What a leader crossing one of :func:`place_labels`' ``uncrossed`` paths costs, per
#: crossing: less than a label overlapping another or leaving the axes, more than any
#: leader's length or a leader through another label.
PATH_CROSSING_PENALTY = 2e4
#: ... and each point of such a path (one every 4 px) that a label box hides.
HIDDEN_PATH_PENALTY = 4e3


def _inside(points: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """(n, m) mask: point i strictly inside box j."""
    x, y = points[:, 0:1], points[:, 1:2]
    return (x > boxes[None, :, 0]) & (x < boxes[None, :, 2]) & (y > boxes[None, :, 1]) & (y < boxes[None, :, 3])


_LEADER_STEPS = np.linspace(0.0, 1.0, 24)[:, None]


def _leader(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """24 points (px) along the straight leader line from ``start`` to ``end``."""
    return start[None, :] * (1.0 - _LEADER_STEPS) + end[None, :] * _LEADER_STEPS


def _label_box(ax, text: str, size: float, renderer):
    """Width and height (px) of ``text`` drawn in a label box at font ``size``."""
    probe = ax.text(0.0, 0.0, text, fontsize=size, transform=None)
    extent = probe.get_window_extent(renderer)
    probe.remove()
    return extent.width + 2.0 * _label_margin(ax, size), extent.height + 2.0 * _label_margin(ax, size)


def _label_margin(ax, size: float) -> float:
    """Pixels from a label's text to the edge of its planned box on each side: the round
    box's pad (0.25 font sizes, as drawn) plus 3 pt of air."""
    return (0.25 * size + 3.0) * ax.figure.dpi / 72.0


def _candidate_boxes(anchor: np.ndarray, offsets: np.ndarray, width: float, height: float,
                     margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(K, 4) label boxes for every offset (px) from ``anchor``, aligned as the annotation
    will be (left/right/centre, bottom/top/centre), and the (K, 2) leader ends. The text is
    aligned at the leader's end and its box reaches ``margin`` px beyond the text on every
    side (so a left-aligned box starts ``margin`` before the end), as the drawn box does."""
    ends = anchor[None, :] + offsets
    x0 = np.where(offsets[:, 0] > 0, ends[:, 0] - margin,
                  np.where(offsets[:, 0] < 0, ends[:, 0] + margin - width, ends[:, 0] - width / 2))
    y0 = np.where(offsets[:, 1] > 0, ends[:, 1] - margin,
                  np.where(offsets[:, 1] < 0, ends[:, 1] + margin - height, ends[:, 1] - height / 2))
    return np.column_stack([x0, y0, x0 + width, y0 + height]), ends


def _area(boxes: np.ndarray, others: np.ndarray) -> np.ndarray:
    """(K, M) areas shared by each of ``boxes`` (K, 4) with each of ``others`` (M, 4)."""
    w = np.minimum(boxes[:, None, 2], others[None, :, 2]) - np.maximum(boxes[:, None, 0], others[None, :, 0])
    h = np.minimum(boxes[:, None, 3], others[None, :, 3]) - np.maximum(boxes[:, None, 1], others[None, :, 1])
    return np.where((w > 0) & (h > 0), w * h, 0.0)


def _scores(anchor, ends, candidates, boxes, frame, points_px, leaders, segments,
            path_segs: np.ndarray | None = None, clear: float = 0.0, kept_px: np.ndarray | None = None) -> np.ndarray:
    """Penalty of each candidate placement (see :func:`place_labels`), vectorised."""
    k = len(candidates)
    width = candidates[0, 2] - candidates[0, 0]
    height = candidates[0, 3] - candidates[0, 1]
    clash = _area(candidates, boxes).sum(axis=1) if len(boxes) else np.zeros(k)
    outside = width * height - _area(candidates, frame[None, :])[:, 0]
    # Each candidate's leader (24 points) through the boxes already there.
    lines = anchor[None, None, :] * (1.0 - _LEADER_STEPS[None]) + ends[:, None, :] * _LEADER_STEPS[None]
    crossed = np.zeros(k)
    if len(boxes):
        pts = lines.reshape(-1, 2)
        inside = _inside(pts, boxes).reshape(k, len(_LEADER_STEPS), len(boxes))
        crossed += np.count_nonzero(np.any(inside, axis=1), axis=1)
    if len(leaders):  # earlier leader lines through the candidate box
        old = np.array(leaders)  # (L, 24, 2)
        hit = _inside(old.reshape(-1, 2), candidates).reshape(len(old), len(_LEADER_STEPS), k)
        crossed += np.count_nonzero(np.any(hit, axis=1), axis=0)
    if segments:  # leaders crossing each other
        a0 = np.array([sg[0] for sg in segments])[None, :, :]
        a1 = np.array([sg[1] for sg in segments])[None, :, :]
        b0 = np.broadcast_to(anchor, (k, 1, 2))
        b1 = ends[:, None, :]
        crossed += np.count_nonzero(segments_cross(b0, b1, a0, a1), axis=1)
    covered = np.zeros(k)
    along = np.zeros(k)
    if len(points_px):
        covered = np.count_nonzero(_inside(points_px, candidates), axis=0).astype(float)
        d = ends - anchor[None, :]  # (K, 2)
        length2 = np.maximum(np.sum(d * d, axis=1), 1e-9)
        rel = points_px - anchor[None, :]  # (P, 2)
        u = np.clip((rel @ d.T) / length2[None, :], 0.0, 1.0)  # (P, K)
        gx = rel[:, 0:1] - u * d[None, :, 0]
        gy = rel[:, 1:2] - u * d[None, :, 1]
        along = np.count_nonzero(gx * gx + gy * gy < 4.0, axis=0).astype(float)  # within 2 px
    # A leader across a flight path reads as a branch of it, and a box over one hides it.
    across = np.zeros(k) if path_segs is None else path_crossings(anchor, ends, path_segs, clear)
    hidden = np.zeros(k)
    if kept_px is not None and len(kept_px):
        hidden = np.count_nonzero(_inside(kept_px, candidates), axis=0).astype(float)
    length = np.hypot(ends[:, 0] - anchor[0], ends[:, 1] - anchor[1])
    return (1e7 * (clash > 0) + 100.0 * clash + 1e7 * (outside > 1e-6) + 100.0 * outside + 6e3 * crossed
            + PATH_CROSSING_PENALTY * across + HIDDEN_PATH_PENALTY * hidden + 25.0 * covered + 60.0 * along
            + 1.5 * length + 2.0 * np.arange(k))


def _plan(anchors, sizes, boxes0, frame, points_px, offsets, margin: float = 0.0,
          path_segs: np.ndarray | None = None, clear: float = 0.0, kept_px: np.ndarray | None = None):
    """Greedy placement in the given order: (total penalty, chosen offset index per label,
    their boxes)."""
    boxes = np.array(boxes0, dtype=float).reshape(-1, 4)
    leaders: list[np.ndarray] = []
    segments: list[tuple[np.ndarray, np.ndarray]] = []
    total, chosen, placed = 0.0, [], []
    reach = float(np.max(np.abs(offsets))) if len(offsets) else 0.0
    for anchor, (width, height) in zip(anchors, sizes):
        candidates, ends = _candidate_boxes(anchor, offsets, width, height, margin)
        near = points_px
        if len(points_px):  # only the points a candidate box or leader can touch
            r = reach + width + height
            near = points_px[(np.abs(points_px[:, 0] - anchor[0]) < r) & (np.abs(points_px[:, 1] - anchor[1]) < r)]
        near_segments = path_segs
        if path_segs is not None and len(path_segs):  # only those a leader can reach
            lo, hi = path_segs.min(axis=1), path_segs.max(axis=1)
            near_segments = path_segs[np.all((hi > anchor - reach) & (lo < anchor + reach), axis=1)]
        score = _scores(anchor, ends, candidates, boxes, frame, near, leaders, segments, near_segments, clear, kept_px)
        rank = int(np.argmin(score))
        total += float(score[rank])
        chosen.append(rank)
        boxes = np.vstack([boxes, candidates[rank][None, :]])
        placed.append(candidates[rank])
        leaders.append(_leader(anchor, ends[rank]))
        segments.append((anchor, ends[rank]))
    return total, chosen, placed


def place_labels(ax, labels, avoid: Iterable[np.ndarray] = (), taken: Iterable = (), fontsize: float | None = None,
                 uncrossed: Iterable[np.ndarray] = ()):
    """Annotate ``ax`` with labels that do not overlap each other or the ``taken`` boxes,
    stay inside the axes and, as far as possible, keep clear of the plotted points in
    ``avoid`` and of each other's leader lines.

    ``labels`` are (x, y, text, colour) in data coordinates. Labels are placed one after
    another; for each every offset of :data:`LABEL_OFFSETS` is scored and the cheapest
    kept: overlapping an earlier label, a marker (every anchor keeps a small square free)
    or a ``taken`` box (display-space Bboxes) costs most, as does leaving the axes; then a
    leader line across one of the ``uncrossed`` polylines ((n, 2) arrays in data units: a
    flight path, which no leader should cut and no box hide), or a box over one; then a
    leader through another label or across another leader; then covering points of
    ``avoid`` ((n, 2) arrays in data units) or running along them; then the leader's
    length. Several orders (as given, reversed, top first, bottom first) are tried and the
    cheapest layout kept. Set the axes limits (and the figure's layout) before calling.
    Returns (text, box) pairs, the box in display units, for checks.
    """
    from matplotlib.transforms import Bbox

    labels = list(labels)
    if not labels:
        return []
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    f = ax.get_window_extent(renderer)
    frame = np.array([f.x0, f.y0, f.x1, f.y1])
    points = [densify(ax.transData.transform(np.asarray(p, dtype=float).reshape(-1, 2))) for p in avoid]
    points_px = np.vstack(points) if points else np.zeros((0, 2))
    kept = [densify(ax.transData.transform(np.asarray(p, dtype=float).reshape(-1, 2))) for p in uncrossed]
    segs, kept_px = path_segments(kept), (np.vstack(kept) if kept else None)
    half = MARKER_HALF_PX * fig.dpi / 100.0
    anchors = [np.asarray(ax.transData.transform((x, y)), dtype=float) for x, y, _, _ in labels]
    boxes0 = [np.array([b.x0, b.y0, b.x1, b.y1]) for b in taken]
    boxes0 += [np.array([c[0] - half, c[1] - half, c[0] + half, c[1] + half]) for c in anchors]
    size = FONT_SIZE - 0.5 if fontsize is None else fontsize
    sizes = [_label_box(ax, text, size, renderer) for _, _, text, _ in labels]
    offsets = np.array(LABEL_OFFSETS) * fig.dpi / 72.0
    n = len(labels)
    orders = [list(range(n)), list(range(n))[::-1], sorted(range(n), key=lambda i: -anchors[i][1]),
              sorted(range(n), key=lambda i: anchors[i][1])]
    best = None
    for order in orders:
        total, chosen, boxes = _plan([anchors[i] for i in order], [sizes[i] for i in order], boxes0, frame,
                                     points_px, offsets, _label_margin(ax, size), segs, 2.0 * half, kept_px)
        if best is None or total < best[0]:
            best = (total, order, chosen, boxes)
    _, order, chosen, boxes = best
    placed: list = [None] * n
    for i, rank, box in zip(order, chosen, boxes):
        x, y, text, colour = labels[i]
        dx, dy = LABEL_OFFSETS[rank]
        # A text box at the chosen offset and a plain leader line from the anchor to it
        # (an annotation's arrow patch costs several times as much to draw).
        end = ax.transData.inverted().transform(anchors[i] + offsets[rank])
        ax.plot([x, end[0]], [y, end[1]], color=colour, linewidth=0.7, zorder=5.5, clip_on=False,
                solid_capstyle="butt")
        label = ax.text(end[0], end[1], text, ha="left" if dx > 0 else "right" if dx < 0 else "center",
                        va="bottom" if dy > 0 else "top" if dy < 0 else "center", fontsize=size, zorder=6,
                        clip_on=False, bbox={"boxstyle": "round,pad=0.25", "facecolor": "white",
                                             "edgecolor": colour, "alpha": 0.92, "linewidth": 0.8})
        placed[i] = (label, Bbox([[box[0], box[1]], [box[2], box[3]]]))
    return placed
