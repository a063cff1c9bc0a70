"""``write_flight_outputs``: the file set of docs/outputs.md, single and two-stage, written whole
into the folder it is given and nowhere else."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

from rocketsim.flight.fly import fly
from rocketsim.flight.summary import flight_summary
from rocketsim.mission.loader import load_mission
from rocketsim.output.flight_files import write_flight_outputs
from rocketsim.output.plots import trajectory_figure
from rocketsim.output.tables import FLIGHT_VARIABLE_HEADERS

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(data: bytes) -> tuple[int, int]:
    """Width and height from the IHDR chunk (PNG spec §11.2.2)."""
    assert data[:8] == PNG_SIGNATURE
    return struct.unpack(">II", data[16:24])


@pytest.fixture(scope="module")
def single(repo):
    return fly(load_mission(repo / "missions" / "clv2s1_k660.toml"))


@pytest.fixture(scope="module")
def staged(repo):
    return fly(load_mission(repo / "missions" / "camdart.toml"))


def test_single_stage_file_set(single, tmp_path):
    out = tmp_path / "out" / "clv2"
    paths = write_flight_outputs(single, out)
    names = ["ascent.csv", "descent.csv", "flight_variables.csv", "summary.json", "trajectory.png"]
    assert [p.name for p in paths] == names
    assert all(p.parent == out for p in paths)
    assert sorted(p.name for p in out.iterdir()) == sorted(names)  # no temp files left
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == sorted(names)  # nothing elsewhere
    assert json.loads((out / "summary.json").read_text()) == json.loads(json.dumps(flight_summary(single)))
    assert (out / "flight_variables.csv").read_text().splitlines()[0] == ",".join(FLIGHT_VARIABLE_HEADERS)


def test_single_stage_png_is_a_real_picture(single, tmp_path):
    path = write_flight_outputs(single, tmp_path)[-1]
    data = path.read_bytes()
    width, height = png_size(data)
    assert width > 600 and height > 600
    assert len(data) > 30_000


def test_csv_rows_match_the_summary(single, tmp_path):
    write_flight_outputs(single, tmp_path)
    summary = json.loads((tmp_path / "summary.json").read_text())
    asc = np.loadtxt(tmp_path / "ascent.csv", delimiter=",", skiprows=1)
    des = np.loadtxt(tmp_path / "descent.csv", delimiter=",", skiprows=1)
    assert asc[-1, 3] == pytest.approx(summary["apogee"]["altitude_m"], abs=0.01)
    assert des[-1, 1] == pytest.approx(summary["landing"]["x_m"], abs=0.01)
    assert des[-1, 2] == pytest.approx(summary["landing"]["y_m"], abs=0.01)


def test_rewriting_replaces_the_files(single, tmp_path):
    first = write_flight_outputs(single, tmp_path)
    second = write_flight_outputs(single, tmp_path)
    assert first == second
    assert len(list(tmp_path.iterdir())) == len(first)


def test_target_is_drawn(single, tmp_path):
    fig = trajectory_figure(single, target=(400.0, -200.0))
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert any(label.startswith("target") for label in labels)
    paths = write_flight_outputs(single, tmp_path, target=(400.0, -200.0))
    assert paths[-1].stat().st_size > 30_000


def test_single_stage_plot_has_the_phases_and_events(single):
    fig = trajectory_figure(single)
    ax = fig.axes[0]
    labels = ax.get_legend_handles_labels()[1]
    for expected in ("ascent", "drogue descent", "main descent", "launch pad"):
        assert expected in labels
    texts = " ".join(t.get_text() for a in fig.axes for t in a.texts)  # the labels sit on an overlay axes
    assert "apogee" in texts and "landing" in texts
    assert single.mission_name in ax.get_title()
    spans = [np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()), np.ptp(ax.get_zlim())]
    aspect = ax.get_box_aspect()
    np.testing.assert_allclose(aspect / aspect[2], np.array(spans) / spans[2], rtol=1e-9)  # equal scaling


def test_two_stage_file_set(staged, tmp_path):
    paths = write_flight_outputs(staged, tmp_path)
    names = {p.name for p in paths}
    # camdart's stages are called "dart" and "booster" (files carry the names: docs/outputs.md).
    assert names == {
        "ascent_dart+booster.csv", "ascent_booster.csv", "ascent_dart.csv", "descent_booster.csv", "descent_dart.csv",
        "flight_variables_dart+booster.csv", "flight_variables_dart.csv", "flight_variables_booster.csv",
        "summary.json", "trajectory.png",
    }
    assert {p.name for p in tmp_path.iterdir()} == names
    combined = np.loadtxt(tmp_path / "ascent_dart+booster.csv", delimiter=",", skiprows=1)
    upper = np.loadtxt(tmp_path / "ascent_dart.csv", delimiter=",", skiprows=1)
    booster = np.loadtxt(tmp_path / "ascent_booster.csv", delimiter=",", skiprows=1)
    # Both stages start when and where the stack separated (each stage's own CG, so within
    # a rocket length of the stack's CG).
    for stage in (upper, booster):
        assert stage[0, 0] == pytest.approx(combined[-1, 0], abs=1e-9)
        assert np.linalg.norm(stage[0, 1:4] - combined[-1, 1:4]) < 3.0
    assert png_size((tmp_path / "trajectory.png").read_bytes())[0] > 600


def test_two_stage_plot_uses_the_manual_colours(staged):
    from matplotlib.colors import to_rgb

    from rocketsim.output.plot_style import LEG_COLOURS
    from rocketsim.values.stage_roles import ToolboxRole

    fig = trajectory_figure(staged)
    ax = fig.axes[0]
    handles, labels = ax.get_legend_handles_labels()
    by_label = dict(zip(labels, handles))
    assert to_rgb(by_label["stages joined"].get_color()) == to_rgb(LEG_COLOURS[ToolboxRole.JOINED])
    assert any(label.startswith("booster") for label in labels)
    assert any(label.startswith("upper stage") for label in labels)
    texts = " ".join(t.get_text() for a in fig.axes for t in a.texts)  # the labels sit on an overlay axes
    assert "Upper stage landing" in texts and "Booster landing" in texts
