"""``flight.png`` drawn in two parts by two processes: the parts laid over each other are the
figure drawn whole, and a part that fails to come leaves the whole figure drawn instead."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission
from rocketsim.output.flight_curves import FlightCurves, Mark, PhaseCurve, StageCurves, flight_curves
from rocketsim.output.flight_plot import FLIGHT_PNG_DPI, FIGSIZE, flight_figure, write_flight_png
from rocketsim.output.flight_png_parts import lay_over, part_pixels, split_flight_png
from rocketsim.output.plot_worker import PlotWorker
from rocketsim.output.run_files import flight_png_jobs
from rocketsim.output.tight_png import encode_png

MISSIONS = ("clv2s1_k660", "clv2s1_l730", "blackstreak", "camdart", "three_stage")


def _pixels(png: bytes | Path) -> np.ndarray:
    data = png.read_bytes() if isinstance(png, Path) else png
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGBA")).astype(int)


def _coast_only() -> FlightCurves:
    """A flight stopped before apogee: no descent column (its panels say so)."""
    t = np.linspace(0.0, 5.0, 11)
    up = PhaseCurve("ascent", t, 60.0 * t, np.full(11, 60.0), np.full(11, -9.0), np.full(11, -9.0))
    stage = StageCurves("main", "rocket", (up,), t, np.full(11, 1.5), (Mark("rail_exit", 0.5, 30.0),), None, None)
    return FlightCurves("stopped", "", False, (stage,), abort="max_time")


def _assert_same_figure(whole: np.ndarray, laid: np.ndarray) -> None:
    # Agg blends each artist into 8-bit pixels; a part drawn on a transparent canvas and then
    # laid over the other is rounded twice where the whole figure is rounded once: at most
    # 2 levels of 255 apart, and only where the parts' anti-aliased edges meet.
    assert whole.shape == laid.shape
    difference = np.abs(whole - laid).max(axis=-1)
    assert difference.max() <= 2
    assert np.count_nonzero(difference) < 1e-3 * difference.size


@pytest.fixture(scope="module")
def curves(repo: Path) -> dict[str, FlightCurves]:
    out = {}
    for name in MISSIONS:
        mission = load_mission(repo / "missions" / f"{name}.toml")
        out[name] = flight_curves(fly(mission), mission.safety.min_static_margin)
    out["coast_only"] = _coast_only()
    out["nothing_flown"] = FlightCurves("nothing", "", False, (), abort="no lift-off")
    return out


@pytest.mark.parametrize("name", [*MISSIONS, "coast_only", "nothing_flown"])
def test_the_parts_laid_over_each_other_are_the_whole_figure(curves, tmp_path: Path, name: str) -> None:
    whole = _pixels(write_flight_png(curves[name], tmp_path / "whole.png"))
    rest, panel = part_pixels(curves[name], "rest"), part_pixels(curves[name], "descent_speed")
    expected_shape = (round(FIGSIZE[1] * FLIGHT_PNG_DPI), round(FIGSIZE[0] * FLIGHT_PNG_DPI), 4)
    assert rest.shape == panel.shape == expected_shape
    _assert_same_figure(whole, _pixels(encode_png(lay_over(rest, panel), FLIGHT_PNG_DPI)))


def test_the_descent_speed_panel_is_drawn_only_in_its_own_place(curves) -> None:
    panel = part_pixels(curves["clv2s1_k660"], "descent_speed")
    fig = flight_figure(curves["clv2s1_k660"])
    speed_box = fig.axes[5].get_tightbbox(fig.canvas.get_renderer())  # the tall descent speed panel
    scale = FLIGHT_PNG_DPI / fig.dpi
    left, right = speed_box.x0 * scale, speed_box.x1 * scale
    height = panel.shape[0]
    top, bottom = height - speed_box.y1 * scale, height - speed_box.y0 * scale
    ink_rows, ink_cols = np.nonzero(panel[..., 3])
    assert ink_rows.size > 0
    assert ink_cols.min() >= left - 2 and ink_cols.max() <= right + 2
    assert ink_rows.min() >= top - 2 and ink_rows.max() <= bottom + 2


def test_an_unknown_part_is_refused(curves) -> None:
    with pytest.raises(ValueError, match="part must be one of"):
        flight_figure(curves["clv2s1_k660"], "ascent")


def test_a_plot_worker_draws_the_split_figure_as_the_whole_one(repo: Path, tmp_path: Path) -> None:
    mission = load_mission(repo / "missions" / "clv2s1_k660.toml")
    result = fly(mission)
    (whole_job,) = flight_png_jobs(result, mission, tmp_path / "whole")
    (tmp_path / "whole").mkdir()
    whole_job[0](*whole_job[1])
    (split_job,) = flight_png_jobs(result, mission, tmp_path / "split")
    (tmp_path / "split").mkdir()
    with PlotWorker() as worker:
        helped = worker.run(also=[split_flight_png(split_job)])
    assert helped, "the helper's two processes drew it"
    _assert_same_figure(_pixels(tmp_path / "whole" / "flight.png"), _pixels(tmp_path / "split" / "flight.png"))
