"""The validation tables' aggregates (docs/validation.md) held, so a change that makes them
worse fails.

Oracles, independent of rocketsim: the measured apogees of six real flights
(``reference/flights/INDEX.csv``, the teams' flight cards and altimeter logs) and the
apogees OpenRocket stored in its own simulations of the reference designs
(``maxaltitude``). The flights and the tables are made by ``benchmarks/validate.py``.

The bounds are the aggregates measured when the test was written, plus a small margin
(0.3 percentage points) for run-to-run noise of nothing but floating point; improve the
physics and tighten them. The issue's targets are listed beside them; where a bound is
looser than its target the target is not met yet (docs/aerodynamics.md says why).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _validate_module():
    spec = importlib.util.spec_from_file_location("rocketsim_validate", REPO / "benchmarks" / "validate.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


validate = _validate_module()


@pytest.fixture(scope="module")
def flights_dir(reference: Path) -> Path:
    if not (reference / "flights" / "INDEX.csv").is_file():
        pytest.skip(f"real-flight reference not found at {reference / 'flights'}")
    return reference


def test_real_flights_drag_from_geometry(flights_dir: Path) -> None:
    """Target: MAE ≤ 4.5 %, bias within ±2 %, none beyond 10 %. Held: MAE 4.6 %, bias −0.0 %,
    worst +9.5 % (NDRT; its team flew a constant Cd 0.44 against the build-up's 0.31). Was
    MAE 5.2 %, bias +1.0 %, worst +9.8 % before the powered base drag took the nozzle exit
    (Defiance +7.0 % → +3.5 %)."""
    a = validate.aggregate([r.error for r in validate.real_flights(flights_dir, geometry_only=True)])
    assert a.n == 6
    assert a.mae <= 0.049, a
    assert abs(a.bias) <= 0.02, a
    assert abs(a.worst) <= 0.10, a


def test_real_flights_with_the_teams_curves(flights_dir: Path) -> None:
    """The flight dynamics with the teams' own drag: as good as RocketPy on the same inputs
    (MAE 3.3 %, bias −2.8 %; INDEX.csv ``rocketpy_apogee_as_run_m``)."""
    rows = validate.real_flights(flights_dir, geometry_only=False)
    ours = validate.aggregate([r.error for r in rows])
    rocketpy = validate.aggregate([r.extra / r.reference - 1.0 for r in rows])
    assert ours.mae <= rocketpy.mae + 0.003, (ours, rocketpy)
    # each flight within 1.5 % of RocketPy's: the same inputs, two independent integrators
    for r in rows:
        assert r.rocketsim / r.extra - 1.0 == pytest.approx(0.0, abs=0.015), r


def test_openrocket_stored_simulations(reference: Path) -> None:
    """Target: median |error| ≤ 4 %, none beyond 10 %, not all on one side. Held: median
    1.7 %, worst −3.4 %, 3 of 33 above (the 29 simulations of the reference designs and the
    4 of OpenRocket's powered-pods example, −1.5 % to +2.3 %). (Median 1.2 %, worst −2.9 %,
    6 of 29 above while the powered base drag subtracted the whole motor case, as
    OpenRocket does; on the nozzle exit the build-up's drag is above OpenRocket's while a
    motor burns.)"""
    rows = validate.openrocket_simulations(reference)
    a = validate.aggregate([r.error for r in rows])
    assert a.n == 33, [r.label for r in rows]
    assert a.median_abs <= 0.020, a
    assert abs(a.worst) <= 0.037, a
    assert a.above > 0 and a.below > 0, a


def test_aggregate_by_hand() -> None:
    """The aggregate arithmetic on three errors: +1 %, −3 %, +2 %: MAE 2 %, bias 0,
    worst −3 %, median |e| 2 %, two above and one below."""
    a = validate.aggregate([0.01, -0.03, 0.02])
    assert (a.n, a.above, a.below) == (3, 2, 1)
    assert a.mae == pytest.approx(0.02) and a.bias == pytest.approx(0.0, abs=1e-15)
    assert a.worst == -0.03 and a.median_abs == pytest.approx(0.02)
