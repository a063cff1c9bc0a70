"""Wind Gaussian process (reference/octave/README.md, reference/crs/uncertainty/README.md)."""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.monte.wind import (
    BASIS_ALTITUDES_M, PHI, WindProcess, basis_matrix, default_sigma, perturbed_atmosphere, profile, read_matrix_csv,
)


def _reference_sd(reference):
    return np.loadtxt(reference / "octave" / "wind_gp_sd_vs_altitude.csv", delimiter=",", skiprows=1)


def test_basis_grid_and_columns():
    assert len(BASIS_ALTITUDES_M) == 121 and BASIS_ALTITUDES_M[1] == 10.0 and BASIS_ALTITUDES_M[-1] == 11_910.0
    assert PHI.shape == (121, 15)
    assert np.all(PHI[:, 0] == 1.0)
    # bump centred at 1000 m, evaluated at 1010 m (grid point): exp(-(10)^2 / (2e6))
    assert PHI[11, 2] == pytest.approx(np.exp(-100.0 / 2e6))


def test_shipped_sigma_equals_reference(reference):
    ref = np.loadtxt(reference / "octave" / "SIGMA.csv", delimiter=",")
    assert np.array_equal(read_matrix_csv(__import__("rocketsim").__path__[0] + "/data/wind_sigma.csv"), ref)


def test_analytic_sd_matches_reference_curve(reference):
    sd = np.sqrt(np.diag(PHI @ default_sigma() @ PHI.T))
    ref = _reference_sd(reference)
    assert np.allclose(ref[:, 0], BASIS_ALTITUDES_M)
    assert np.max(np.abs(sd - ref[:, 1])) < 1e-3  # the csv holds 4 decimals


def test_sampled_sd_vs_altitude_within_statistical_bounds(reference):
    n = 4000
    proc = WindProcess(np.zeros(15), default_sigma())
    rng = np.random.default_rng(20240501)
    draws = [proc.draw(rng) for _ in range(n)]
    dx = np.array([PHI @ wx for wx, _ in draws])
    dy = np.array([PHI @ wy for _, wy in draws])
    ref = _reference_sd(reference)[:, 1]
    # the sample sd's relative standard error is ~1/sqrt(2n) = 1.1 %; allow 5 of them
    tol = 5.0 / np.sqrt(2 * n)
    for d in (dx, dy):
        assert np.all(np.abs(d.std(axis=0, ddof=1) / ref - 1.0) < tol)
        assert np.all(np.abs(d.mean(axis=0)) < 5.0 * ref / np.sqrt(n))
    corr = np.corrcoef(dx[:, 0], dy[:, 0])[0, 1]
    assert abs(corr) < 5.0 / np.sqrt(n)  # east and north drawn independently


def test_profile_held_outside_basis_and_added_to_air_velocity():
    w = np.random.default_rng(1).normal(size=15)
    top = profile(w, [11_910.0])[0]
    assert profile(w, [20_000.0, 80_000.0]) == pytest.approx([top, top])
    assert profile(w, [-50.0])[0] == pytest.approx(profile(w, [0.0])[0])
    z = np.array([100.0, 500.0, 3000.0, 50_000.0])
    table = AtmosphereTable(z, np.full(4, 2.0), np.full(4, -1.0), np.zeros(4), np.ones(4), np.full(4, 280.0))
    out = perturbed_atmosphere(table, w, -w, site_altitude_m=100.0)
    assert out.wind_east_mps == pytest.approx(2.0 + profile(w, z - 100.0))
    assert out.wind_north_mps == pytest.approx(-1.0 - profile(w, z - 100.0))
    assert np.array_equal(out.wind_up_mps, table.wind_up_mps)
    assert np.array_equal(out.density_kgm3, table.density_kgm3)


def test_read_matrix_csv_errors(tmp_path):
    bad = tmp_path / "s.csv"
    bad.write_text("1,2\n3,x\n")
    with pytest.raises(InputError, match="line 2"):
        read_matrix_csv(bad)
    bad.write_text("1,2\n3\n")
    with pytest.raises(InputError, match="rectangular"):
        read_matrix_csv(bad)
    with pytest.raises(InputError, match="cannot read"):
        read_matrix_csv(tmp_path / "missing.csv")


def test_basis_matrix_at_arbitrary_heights():
    assert basis_matrix(np.array([5000.0]))[0, 6] == pytest.approx(1.0)
