"""Uncertainty model: defaults, overrides, reproducible draws, sample statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rocketsim.errors import InputError
from rocketsim.mission.loader import load_mission
from rocketsim.monte.uncertainty import DEFAULTS, draw_run, rng_for_run, uncertainty_model, zero_model


@pytest.fixture(scope="module")
def mission(repo):
    return load_mission(repo / "missions" / "clv2s1_k660.toml")


def _truncated_sd_factor(k: float = 1.0) -> float:
    """sd of N(0,1) truncated to ±k (standard result: 1 − 2kφ(k)/(2Φ(k) − 1))."""
    phi = math.exp(-0.5 * k * k) / math.sqrt(2 * math.pi)
    big = 0.5 * (1 + math.erf(k / math.sqrt(2)))
    return math.sqrt(1 - 2 * k * phi / (2 * big - 1))


def test_run_generator_is_the_spawned_child():
    for i in (0, 1, 7, 499):
        a = np.random.default_rng(np.random.SeedSequence(42).spawn(500)[i]).random(4)
        assert np.array_equal(rng_for_run(42, i).random(4), a)


def test_defaults_and_overrides(mission, tmp_path):
    model = uncertainty_model(mission)
    assert (model.cd_mult, model.cn_mult, model.cp_mult, model.cdd_mult, model.cdp_mult) == (0.2, 0.1, 0.1, 0.1, 0.1)
    assert (model.thrust, model.declination) == (0.01, 1.0)
    assert DEFAULTS["wind_scale"] == model.wind.scale == 1.0
    mu = tmp_path / "mu.csv"
    mu.write_text("\n".join(["0.5"] * 15) + "\n")
    changed = uncertainty_model(mission, {"cd_mult": 0.3, "wind_mu": mu, "cp_mult": None})
    assert changed.cd_mult == 0.3 and changed.cp_mult == 0.1 and np.all(changed.wind.mu == 0.5)
    bad = tmp_path / "sigma.csv"
    bad.write_text("1,2\n3,4\n")
    with pytest.raises(InputError, match="15x15"):
        uncertainty_model(mission, {"wind_sigma": bad})
    with pytest.raises(InputError, match="monte.cd_mult"):
        uncertainty_model(mission, {"cd_mult": -1.0})


def test_run_zero_is_nominal_and_draws_are_reproducible(mission):
    model = uncertainty_model(mission)
    nominal = draw_run(model, 9, 0, 2.0)
    assert nominal.perturbation == type(nominal.perturbation)()
    assert nominal.declination_deg == 2.0 and nominal.wind_x is None
    a, b = draw_run(model, 9, 5, 2.0), draw_run(model, 9, 5, 2.0)
    assert a.perturbation == b.perturbation and np.array_equal(a.wind_x, b.wind_x)
    assert draw_run(model, 10, 5, 2.0).perturbation.cd_mult != a.perturbation.cd_mult


def test_sample_statistics_match_the_model(mission):
    model = uncertainty_model(mission)
    n = 4000
    draws = [draw_run(model, 123, i, 2.0) for i in range(1, n + 1)]
    table = np.array([[d.perturbation.cd_mult, d.perturbation.cna_mult, d.perturbation.cp_arm_mult, d.perturbation.main_mult,
                        d.perturbation.drogue_mult, d.perturbation.thrust_mult, d.declination_deg]
                      for d in draws])
    t = _truncated_sd_factor()
    expected_mean = np.array([1, 1, 1, 1, 1, 1, 2.0])
    expected_sd = np.array([0.2, 0.1, 0.1, 0.1, 0.1, 0.01 * t, 1.0 * t])
    mean, sd = table.mean(axis=0), table.std(axis=0, ddof=1)
    assert np.all(np.abs(mean - expected_mean) < 5 * expected_sd / math.sqrt(n))
    assert np.all(np.abs(sd / expected_sd - 1) < 5 / math.sqrt(2 * n))
    # independent variables: off-diagonal correlations ~ N(0, 1/n)
    corr = np.corrcoef(table.T)
    assert np.max(np.abs(corr - np.diag(np.diag(corr)))) < 5 / math.sqrt(n)
    # truncation at ±1σ (thrust, declination)
    assert np.all(np.abs(table[:, 5] - 1) <= 0.01) and np.all(np.abs(table[:, 6] - 2) <= 1.0)


def test_cp_arm_multiplier_never_flips_the_margin(mission):
    model = uncertainty_model(mission, {"cp_mult": 0.8})
    arms = np.array([draw_run(model, 3, i, 2.0).perturbation.cp_arm_mult for i in range(1, 2001)])
    assert np.all(arms > 0) and arms.min() < 0.2  # truncated, not clipped far from 0


def test_zero_model_draws_nominal(mission):
    d = draw_run(zero_model(), 1, 17, 2.0)
    assert d.perturbation == type(d.perturbation)() and d.declination_deg == 2.0 and d.wind_x is None
