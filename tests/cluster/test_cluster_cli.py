"""``rocketsim monte --scheduler``: the same files as a local run, the install hint when
Dask is missing, ``--radius``/``--boundary`` in summary.json and the table; the Wilson
interval against published values."""

from __future__ import annotations

import json
import math
import sys

import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.monte.accumulate import MonteAccumulator, SafeArea, wilson_interval

RUNNER = CliRunner()


def _monte(*args: str):
    return RUNNER.invoke(app, ["monte", *args], env={"COLUMNS": "160"})


def test_scheduler_local_gives_the_local_files(repo, tmp_path):
    pytest.importorskip("distributed", reason="Dask distributed is not installed (pip install 'rocketsim[cluster]')")
    mission = str(repo / "missions" / "clv2s1_k660.toml")
    a = _monte(mission, "-n", "24", "--seed", "3", "--jobs", "2", "--radius", "250", "-o", str(tmp_path / "a"), "--quiet")
    assert a.exit_code == 0, a.output
    b = _monte(mission, "-n", "24", "--seed", "3", "--scheduler", "local:2", "--chunk-size", "5", "--radius", "250",
               "-o", str(tmp_path / "b"))
    assert b.exit_code == 0, b.output
    for name in ("runs.csv", "summary.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    summary = json.loads((tmp_path / "b" / "summary.json").read_text())
    assert summary["exceedance"]["n_landed"] == 24 and "Wilson" in summary["exceedance"]["ci_method"]
    assert "outside radius 250 m" in b.output and "95 % CI" in b.output


def test_scheduler_without_dask_exits_2_with_the_install_hint(repo, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # makes `import distributed` fail
    res = _monte(str(repo / "missions" / "clv2s1_k660.toml"), "-n", "3", "--scheduler", "tcp://127.0.0.1:1",
                 "-o", str(tmp_path))
    assert res.exit_code == 2
    assert "pip install 'rocketsim[cluster]'" in res.output
    assert not (tmp_path / "runs.csv").exists()


def test_bad_scheduler_and_areas_exit_2(repo, tmp_path):
    mission = str(repo / "missions" / "clv2s1_k660.toml")
    assert _monte(mission, "-n", "2", "--scheduler", "local:0", "-o", str(tmp_path)).exit_code == 2
    assert _monte(mission, "-n", "2", "--radius", "100", "--boundary", "x.csv", "-o", str(tmp_path)).exit_code == 2
    bad = tmp_path / "b.csv"
    bad.write_text("x_m,y_m\n0,0\n1,oops\n")
    res = _monte(mission, "-n", "2", "--boundary", str(bad), "-o", str(tmp_path))
    assert res.exit_code == 2 and "row 2" in res.output


def test_wilson_interval_against_hand_and_published_values():
    z = 1.959963984540054
    # k = 10 of n = 100 by hand: p = 0.1, z² = 3.8414588, z²/n = 0.0384146, 1 + z²/n = 1.0384146;
    # centre (0.1 + 0.0192073)/1.0384146 = 0.1147974;
    # half z·√(0.0009 + 3.8414588/40000)/1.0384146 = 1.959964·0.0315601/1.0384146 = 0.0595683
    # -> (0.0552291, 0.1743657)
    lo, hi = wilson_interval(10, 100)
    assert lo == pytest.approx(0.0552291, abs=2e-7) and hi == pytest.approx(0.1743657, abs=2e-7)
    # k = 0: the interval is (0, z²/(n + z²))
    assert wilson_interval(0, 100) == (0.0, pytest.approx(z * z / (100 + z * z)))
    # Newcombe, Statistics in Medicine 17 (1998) 857-872, Table II, method 3 (score, no continuity correction)
    for k, n, want in ((81, 263, (0.2553, 0.3662)), (15, 148, (0.0624, 0.1605)),
                       (0, 20, (0.0, 0.1611)), (1, 29, (0.0061, 0.1718))):
        got = wilson_interval(k, n)
        assert got == pytest.approx(want, abs=6e-5), (k, n)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_polygon_outside_by_the_even_odd_rule():
    square = SafeArea(label="sq", polygon=np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]))
    x = np.array([0.0, 0.9, 1.1, -2.0, 0.0])
    y = np.array([0.0, -0.9, 0.0, 0.0, 5.0])
    assert square.outside(x, y).tolist() == [False, False, True, True, True]
    concave = SafeArea(label="L", polygon=np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float))
    assert concave.outside(np.array([0.5, 1.5, 1.5]), np.array([1.5, 0.5, 1.5])).tolist() == [False, False, True]
    assert SafeArea.circle(2.0).outside(np.array([1.0, 3.0]), np.array([1.0, 0.0])).tolist() == [False, True]


def test_streaming_moments_match_two_pass_and_subsample_is_bounded():
    rng = np.random.default_rng(1)
    n = 10_000
    pts = rng.multivariate_normal([100.0, -50.0], [[400.0, 120.0], [120.0, 90.0]], size=n)
    cols = ("index", "seed", "status", "reason", "apogee_x_m", "apogee_y_m", "apogee_alt_m", "landing_x_m", "landing_y_m")
    rows = [[str(i), "1", "ok", "", "0.0", "0.0", repr(1000.0 + i % 7), repr(float(x)), repr(float(y))] for i, (x, y) in enumerate(pts)]
    acc = MonteAccumulator(cols, ("main",), n, seed=1, sample_limit=1000).add_all(rows)
    leg = acc.legs_acc["main"]
    assert np.allclose(leg.landing.mean, pts.mean(axis=0), rtol=1e-12)
    assert np.allclose(leg.landing.cov(), np.cov(pts.T), rtol=1e-10)
    assert leg.max_distance == pytest.approx(float(np.max(np.hypot(pts[:, 0], pts[:, 1]))))
    assert acc.sampled and sum(len(s) for s in leg.sample_landing) == 1000
    assert math.isclose(leg.max_apogee, 1006.0)
