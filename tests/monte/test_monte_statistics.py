"""Ellipses against a known 2-D Gaussian; summary layout; KML."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from rocketsim.monte.kml import landing_kml, to_lat_lon
from rocketsim.monte.statistics import ELLIPSE_SIGMAS, Ellipse, LegStatistics, ellipse_probability, ellipses, inside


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


def test_kml_parses_and_places_points(reference):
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
    assert lat[0] - 52.175 == pytest.approx(1000.0 / 6_371_008.8 * 180 / math.pi)
    assert lon[0] == 0.043
