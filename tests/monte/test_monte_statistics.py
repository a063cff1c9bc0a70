"""Ellipses against a known 2-D Gaussian; summary layout; KML."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from rocketsim.monte.kml import landing_kml
from rocketsim.output.kml import to_lat_lon
from rocketsim.monte.statistics import ELLIPSE_SIGMAS, LegStatistics, ellipse_probability, ellipses, inside


def test_probabilities_are_the_2d_values():
    assert [round(ellipse_probability(k), 3) for k in ELLIPSE_SIGMAS] == [0.393, 0.865, 0.95]


def test_fraction_inside_each_ellipse_matches_its_probability():
    rng = np.random.default_rng(7)
    mean = np.array([120.0, -40.0])
    cov = np.array([[900.0, -350.0], [-350.0, 300.0]])
    pts = rng.multivariate_normal(mean, cov, 200_000)
    sample_mean, sample_cov = pts.mean(axis=0), np.cov(pts.T, ddof=1)
    for e in ellipses(sample_mean, sample_cov):
        frac = inside(pts, sample_mean, sample_cov, e.sigma).mean()
        assert abs(frac - e.probability) < 0.01


def test_ellipse_geometry_and_orientation():
    cov = np.diag([400.0, 100.0])  # long axis east-west
    e = ellipses(np.zeros(2), cov)[1]
    assert e.semi_major_m == pytest.approx(40.0) and e.semi_minor_m == pytest.approx(20.0)
    assert e.orientation_deg == pytest.approx(90.0)
    pts = e.points()
    d2 = np.einsum("ij,jk,ik->i", pts, np.linalg.inv(cov), pts)
    assert d2 == pytest.approx(np.full(len(pts), 4.0))
    tilted = ellipses(np.zeros(2), np.array([[250.0, 150.0], [150.0, 250.0]]))[0]
    assert tilted.orientation_deg == pytest.approx(45.0)  # north-east


def test_kml_parses_and_places_points():
    land = np.array([[100.0, 0.0], [0.0, 200.0], [50.0, 50.0]])
    cov = np.cov(land.T)
    stats = {"main": LegStatistics("main", 3, land, np.zeros((3, 3)), land.mean(axis=0), cov,
                                   tuple(ellipses(land.mean(axis=0), cov)), 200.0, 1.0, 0.0)}
    text = landing_kml(stats, 52.175, 0.043, "test & <mission>")
    root = ET.fromstring(text.encode())
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    assert len(root.findall(".//k:Polygon", ns)) == 3
    assert len(root.findall(".//k:Point", ns)) == 4  # pad + 3 landings
    lat, lon = to_lat_lon(np.array([0.0]), np.array([1000.0]), 52.175, 0.043)
    # 1 km north: Δφ = d / M, the WGS-84 meridian radius of curvature M = a(1 − e²)/(1 − e² sin²φ)^1.5
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    m = a * (1 - e2) / (1 - e2 * math.sin(math.radians(52.175)) ** 2) ** 1.5
    assert lat[0] - 52.175 == pytest.approx(1000.0 / m * 180 / math.pi, rel=1e-6)
    assert lon[0] == pytest.approx(0.043, abs=1e-12)


def test_ellipse_label_names_the_sigma_and_probability():
    one, two, p95 = ellipses(np.zeros(2), np.diag([4.0, 1.0]))
    assert (one.label, two.label, p95.label) == ("1σ (39.3 %)", "2σ (86.5 %)", "95 %")


def test_kml_positions_invert_the_wgs84_tangent_plane_of_delivery():
    from rocketsim.flight.geodesy import latlon_to_local

    east = np.array([0.0, 1000.0, -2500.0, 4000.0])
    north = np.array([0.0, -3000.0, 1500.0, 4000.0])
    lat, lon = to_lat_lon(east, north, 52.175, 0.043, 120.0)
    back = np.array([latlon_to_local(a, b, 52.175, 0.043, 120.0) for a, b in zip(lat, lon)])
    assert back == pytest.approx(np.column_stack([east, north]), abs=1e-4)


def test_write_monte_outputs_computes_the_statistics_once(repo, tmp_path, monkeypatch):
    import rocketsim.monte.statistics as st
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission
    from rocketsim.monte.files import write_monte_outputs
    from rocketsim.monte.runner import run_monte_carlo
    from rocketsim.monte.uncertainty import uncertainty_model

    mission = load_mission(repo / "missions" / "clv2s1_k660.toml")
    prepared = prepare(mission)
    runs = run_monte_carlo(prepared, uncertainty_model(mission), n=4, seed=1, runs_csv=tmp_path / "r.csv", jobs=1)
    calls = []
    real = st._leg_result
    monkeypatch.setattr(st, "_leg_result", lambda *a, **k: calls.append(a[0]) or real(*a, **k))
    summary, _ = write_monte_outputs(runs, mission, tmp_path, plots=False)
    assert calls == ["main"] and summary["n_runs"] == 4
