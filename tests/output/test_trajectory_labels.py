"""trajectory.png's apogee and landing labels: no two boxes overlap, no leader line
crosses another, none covers a marker or the axes' tick labels (blackstreak's four
labels used to stack at fixed offsets with crossing leaders)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission
from rocketsim.output.label_geometry import segments_cross
from rocketsim.output.plots import trajectory_figure


@pytest.mark.parametrize("name", ["blackstreak", "camdart", "clv2s1_k660"])
def test_labels_are_apart_and_leaders_uncrossed(repo: Path, name: str) -> None:
    fig = trajectory_figure(fly(load_mission(repo / "missions" / f"{name}.toml")))
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    labels = [t for ax in fig.axes for t in ax.texts if t.get_bbox_patch() is not None and
              ("apogee" in t.get_text() or "landing" in t.get_text())]
    assert len(labels) == (4 if name != "clv2s1_k660" else 2)
    boxes = [t.get_bbox_patch().get_window_extent(renderer) for t in labels]
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            assert not boxes[i].overlaps(boxes[j]), (labels[i].get_text(), labels[j].get_text())
    overlay = labels[0].axes
    leaders = [ln for ln in overlay.lines if len(ln.get_xdata()) == 2]
    assert len(leaders) == len(labels)
    ends = [overlay.transData.transform(np.column_stack([ln.get_xdata(), ln.get_ydata()])) for ln in leaders]
    for i in range(len(ends)):
        for j in range(i + 1, len(ends)):
            assert not segments_cross(ends[i][0], ends[i][1], ends[j][0], ends[j][1]), (i, j)
    ax3d = fig.axes[0]
    ticks = [a.get_tightbbox(renderer) for a in (ax3d.xaxis, ax3d.yaxis, ax3d.zaxis)]
    for t, b in zip(labels, boxes):
        assert not any(b.overlaps(tb) for tb in ticks if tb is not None), t.get_text()
    # each leader starts at its point: the marker stays uncovered
    for (start, _), b in zip(ends, boxes):
        assert not b.contains(*start)
