"""Monte Carlo figures (manual Figs. 3–8): nominal path with the landing ellipses, landing
scatter with the ellipses, apogee histogram. Each function returns a
:class:`matplotlib.figure.Figure` (never shown; ``rocketsim.output.figure_file.save_figure``
writes it). Metres east / north (/ up) from the pad.

Colours: a single rocket's 1σ ellipse red and 2σ green (as the manual), the 95 % one
grey; staged rockets in their stage colours (upper blue, booster red as manual Figs. 6–8,
further stages in ``plot_style.STAGE_CYCLE`` order; the stacks green) with the line style
telling the ellipses apart.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from rocketsim.flight.fly import FlightResult
from rocketsim.monte.accumulate import SafeArea
from rocketsim.monte.statistics import Ellipse, LegStatistics
from rocketsim.output import plot_style as ps
from rocketsim.values.stage_roles import ToolboxRole, is_lone_stage, toolbox_role

_SINGLE_ELLIPSE_COLOURS = ("tab:red", "tab:green", "0.35")
_ELLIPSE_STYLES = ("-", "--", ":")
_LABEL_PLACES = (
    (lambda p: int(np.argmax(p[:, 1])), (0, 3), "center", "bottom"),
    (lambda p: int(np.argmax(p[:, 0])), (3, 0), "left", "center"),
    (lambda p: int(np.argmin(p[:, 1])), (0, -3), "center", "top"),
)


def _word(leg: str) -> str:
    """What a legend calls a leg: nothing for a single stage's, the toolbox's words for
    its upper stage and booster, else the leg's own name."""
    if is_lone_stage(leg):
        return ""
    return ps.STAGE_WORDS.get(toolbox_role(leg), leg)


def _colour(leg: str, order: list[str]) -> str:
    """A stage's colour by its place among the stages (top first); a stack's green."""
    if leg not in order:
        return ps.LEG_COLOURS[ToolboxRole.JOINED]
    return ps.leg_colour(leg, order.index(leg), len(order))


def _single(legs: list[str]) -> bool:
    """True when the statistics are of a single stage's one leg."""
    return len(legs) == 1 and is_lone_stage(legs[0])


def _ellipse_look(leg: str, k: int, order: list[str]) -> tuple[str, str]:
    if is_lone_stage(leg):
        return _SINGLE_ELLIPSE_COLOURS[min(k, 2)], "-"
    return _colour(leg, order), _ELLIPSE_STYLES[min(k, 2)]


def _ellipse_label(leg: str, e: Ellipse) -> str:
    return f"{_word(leg)} {e.label}".strip()


def _path_points(result: FlightResult) -> list[np.ndarray]:
    return [np.vstack([s.y[:, 0:3] for s in leg.segments]) for leg in result.legs if leg.segments]


def trajectory_figure(nominal: FlightResult, stats: Mapping[str, LegStatistics]) -> Figure:
    """The nominal 3-D path and each stage's 1σ and 2σ landing ellipses on the ground."""
    fig, ax = ps.new_3d_figure()
    outlines = {leg: [e.points() for e in s.ellipses[:2]] for leg, s in stats.items()}
    ground = [np.column_stack([p, np.zeros(len(p))]) for ps_ in outlines.values() for p in ps_]
    ps.apply_equal_3d(ax, _path_points(nominal) + ground)
    ax.view_init(elev=18.0, azim=-60.0)
    staged = nominal.is_staged
    order = list(stats)
    seen: set[str] = set()
    for leg in nominal.legs:
        for seg in leg.segments:
            if staged:
                colour = _colour(leg.name, order)
                label = _word(leg.name) if leg.name in order else "stages joined"
            else:
                colour, label = ps.segment_colour(seg.name), ps.SEGMENT_LABELS.get(seg.name, seg.name)
            ax.plot(seg.y[:, 0], seg.y[:, 1], seg.y[:, 2], color=colour, linewidth=1.6,
                    linestyle=ps.SEGMENT_LINESTYLES.get(seg.name, "-"), label=None if label in seen else label)
            seen.add(label)
    for leg, s in stats.items():
        for k, (e, pts) in enumerate(zip(s.ellipses[:2], outlines[leg])):
            colour, style = _ellipse_look(leg, k, order)
            ax.plot(pts[:, 0], pts[:, 1], np.zeros(len(pts)), color=colour, linestyle=style, linewidth=1.8,
                    label=_ellipse_label(leg, e))
    ax.scatter([0.0], [0.0], [0.0], marker="^", s=60, color=ps.PAD_COLOUR, depthshade=False, label="launch pad")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=3, fontsize=ps.FONT_SIZE - 0.5, framealpha=0.9)
    ax.set_title(f"{nominal.mission_name}\nnominal flight and landing ellipses", fontsize=ps.FONT_SIZE + 1.5)
    return fig


def _count_label(s: LegStatistics, points: int) -> str:
    """``(n)``, or ``(random 19 873 of 99 412 shown)`` for a subsampled scatter."""
    if s.sampled:
        return f"(random {points:,} of {s.n:,} shown)".replace(",", " ")
    return f"({s.n})"


def _area_outline(ax, area: SafeArea) -> None:
    if area.radius_m is not None:
        t = np.linspace(0.0, 2.0 * np.pi, 361)
        pts = np.column_stack([area.radius_m * np.cos(t), area.radius_m * np.sin(t)])
    else:
        pts = np.vstack([area.polygon, area.polygon[:1]])
    ax.plot(pts[:, 0], pts[:, 1], color="black", linestyle="-.", linewidth=1.3, label=f"safe area: {area.label}", zorder=3)


def landing_figure(stats: Mapping[str, LegStatistics], title: str, n_runs: int, n_failed: int,
                   area: SafeArea | None = None) -> Figure:
    """Landing points, the 1σ/2σ/95 % ellipses labelled with their probability, the pad
    (and the safe area's outline when given). A subsampled scatter says so in its legend."""
    fig = Figure(figsize=(7.5, 7.0))
    ax = fig.add_subplot()
    single = _single(list(stats))
    order = list(stats)
    for leg, s in stats.items():
        colour = "tab:blue" if single else _colour(leg, order)
        word = "landing points" if single else f"{_word(leg)} landings"
        ax.scatter(s.landing[:, 0], s.landing[:, 1], s=9, color=colour, alpha=0.55, linewidths=0,
                   label=f"{word} {_count_label(s, len(s.landing))}", zorder=2)
        if s.n:
            ax.scatter([s.mean[0]], [s.mean[1]], marker="+", s=90, color="black", linewidths=1.4, zorder=4)
        for k, e in enumerate(s.ellipses):
            ecolour, style = _ellipse_look(leg, k, order)
            pts = e.points()
            ax.plot(pts[:, 0], pts[:, 1], color=ecolour, linestyle=style, linewidth=1.8,
                    label=_ellipse_label(leg, e), zorder=3)
            # Labels on different sides (top, right, bottom) so nested ellipses' never collide.
            at, offset, ha, va = _LABEL_PLACES[min(k, 2)]
            spot = pts[at(pts)]
            ax.annotate(f"{100 * e.probability:.1f} %", xy=(spot[0], spot[1]), xytext=offset,
                        textcoords="offset points", ha=ha, va=va, fontsize=ps.FONT_SIZE - 1,
                        color=ecolour, bbox={"boxstyle": "round,pad=0.15", "facecolor": "white",
                                             "edgecolor": "none", "alpha": 0.75}, zorder=5)
    if area is not None:
        _area_outline(ax, area)
    ax.scatter([0.0], [0.0], marker="^", s=80, color=ps.PAD_COLOUR, label="launch pad", zorder=6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("East of the pad (m)")
    ax.set_ylabel("North of the pad (m)")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=ps.FONT_SIZE - 0.5, framealpha=0.9)
    failed = f", {n_failed} failed" if n_failed else ""
    ax.set_title(f"{title}\nlanding dispersion: {n_runs} runs{failed} (+ = mean)", fontsize=ps.FONT_SIZE + 1.5)
    return fig


#: Percentile marks on the apogee histogram: (percent, line style).
_PERCENTILE_STYLES = ((5, ":"), (50, "-"), (95, "--"))


def apogee_figure(stats: Mapping[str, LegStatistics], title: str) -> Figure:
    """Histogram of every successful run's apogee altitude (one panel per stage, top stage
    first), with vertical lines at the 5, 50 and 95 % percentiles labelled with their
    values, and the mean ± standard deviation in the panel's title."""
    legs = list(stats)
    single = _single(legs)
    fig = Figure(figsize=(7.5, 3.2 + 2.4 * len(legs)), layout="constrained")  # room for each panel's labels
    axes = fig.subplots(len(legs), 1, squeeze=False)[:, 0]
    for ax, leg in zip(axes, legs):
        s = stats[leg]
        colour = "tab:blue" if single else _colour(leg, legs)
        values = s.apogee_altitudes
        if len(values):
            bins = int(np.clip(np.ceil(2.0 * len(values) ** (1.0 / 3.0)), 5, 60))  # Rice rule: 2·n^(1/3) bins
            ax.hist(values, bins=bins, color=colour, alpha=0.55, edgecolor="white", linewidth=0.5,
                    label=f"{len(values):,} runs".replace(",", " "))
            for q, style in _PERCENTILE_STYLES:
                v = s.apogee_percentiles[q]
                ax.axvline(v, color="black", linestyle=style, linewidth=1.3, label=f"{q} %: {v:,.0f} m")
        else:
            ax.text(0.5, 0.5, "no run reached an apogee", transform=ax.transAxes, ha="center", va="center")
        word = "apogee" if single else f"{_word(leg)} apogee"
        ps.style_axes(ax, xlabel=f"{word} above the pad (m)", ylabel="runs")
        spread = (f": mean {s.apogee_mean_m:,.0f} m, standard deviation {s.apogee_std_m:,.0f} m"
                  if len(values) >= 2 else "")
        ax.set_title(f"{word}{spread}", fontsize=ps.FONT_SIZE + 0.5)
        ax.legend(loc="upper right", fontsize=ps.FONT_SIZE - 0.5, framealpha=0.9)
    fig.suptitle(f"{title}\napogee histogram with the 5, 50 and 95 % marks", fontsize=ps.FONT_SIZE + 1.5)
    return fig
