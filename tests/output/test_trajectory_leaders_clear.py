"""trajectory.png: no label's leader line cuts across a drawn climb, and no label box hides
one (blackstreak's upper-stage landing label used to sit left of the climb, its leader
crossing it to the landing on the right).

A geometric check on the figure's own artists: the leaders are the overlay's two-point
lines; the climbs are the 3-D axes' lines whose data are the flight's rail, powered and
ascent segments, projected to the page with the axes' own projection.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from mpl_toolkits.mplot3d import proj3d

from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission
from rocketsim.output.label_geometry import densify, segments_cross
from rocketsim.output.plots import trajectory_figure

REPO = Path(__file__).resolve().parents[2]
MISSIONS = sorted(p.stem for p in (REPO / "missions").glob("*.toml"))
CLIMB = ("rail", "powered", "ascent")


def _figure(name: str):
    result = fly(load_mission(REPO / "missions" / f"{name}.toml"))
    fig = trajectory_figure(result)
    fig.canvas.draw()
    return result, fig


def _climbs_px(result, ax) -> list[np.ndarray]:
    """The drawn lines that are climbs (their 3-D data those of a climb segment), in px."""
    climbs = [s.y[:, 0:3] for leg in result.legs for s in leg.segments if s.name in CLIMB]
    out = []
    for line in ax.lines:
        xyz = np.column_stack(line.get_data_3d())
        if any(c.shape == xyz.shape and np.array_equal(c, xyz) for c in climbs):
            u, v, _ = proj3d.proj_transform(xyz[:, 0], xyz[:, 1], xyz[:, 2], ax.get_proj())
            out.append(ax.transData.transform(np.column_stack([u, v])))
    return out


def _leaders_px(fig) -> list[np.ndarray]:
    (overlay,) = [a for a in fig.axes if a.get_label() == "labels"]
    return [overlay.transData.transform(np.column_stack([ln.get_xdata(), ln.get_ydata()]))
            for ln in overlay.lines if len(ln.get_xdata()) == 2]


def test_every_shipped_mission_is_checked() -> None:
    assert {"blackstreak", "camdart", "clv2s1_k660", "clv2s1_l730", "three_stage"} <= set(MISSIONS)


@pytest.mark.parametrize("name", MISSIONS)
def test_no_leader_crosses_a_climb_and_no_box_hides_one(name: str) -> None:
    result, fig = _figure(name)
    ax3d = fig.axes[0]
    climbs = _climbs_px(result, ax3d)
    assert len(climbs) == sum(1 for leg in result.legs for s in leg.segments if s.name in CLIMB)
    leaders = _leaders_px(fig)
    assert leaders
    # A leader leaves its marker: its first 12 px (at 100 dpi; the marker is 9 px across)
    # are not a crossing — blackstreak's booster lands 505 m north of the pad, drawn 7 px
    # beside the foot of the climb, and its leader touches that foot 10 px from its marker.
    marker_px = 12.0 * fig.dpi / 100.0
    for start, end in leaders:
        d = end - start
        length = float(np.hypot(*d))
        a0 = start + d * min(marker_px / length, 1.0)
        for climb in climbs:
            hit = segments_cross(a0[None, :], end[None, :], climb[:-1], climb[1:])
            assert not np.any(hit), (name, start.round(1), end.round(1))
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_bbox_patch().get_window_extent(renderer) for a in fig.axes for t in a.texts
             if t.get_bbox_patch() is not None and ("apogee" in t.get_text() or "landing" in t.get_text())]
    for box in boxes:
        for climb in map(densify, climbs):  # a point every 4 px along each climb
            inside = ((climb[:, 0] > box.x0) & (climb[:, 0] < box.x1) & (climb[:, 1] > box.y0) & (climb[:, 1] < box.y1))
            assert not np.any(inside), name
