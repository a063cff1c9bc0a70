"""``rocketsim.monte.study``: the seed, the safe area and the exit-3 rule of a Monte Carlo."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from rocketsim.errors import InputError
from rocketsim.mission.loader import load_mission
from rocketsim.monte.study import read_safe_area, resolve_seed, simulation_failure


@pytest.fixture(scope="module")
def mission(repo: Path):
    return load_mission(repo / "missions" / "clv2s1_k660.toml")


def test_seed_from_the_option_then_the_mission_then_fresh(mission, tmp_path: Path) -> None:
    runs_csv = tmp_path / "runs.csv"
    seeded = dataclasses.replace(mission, monte={"seed": 77})
    assert resolve_seed(5, seeded, runs_csv, False, 10) == 5
    assert resolve_seed(None, seeded, runs_csv, False, 10) == 77
    unseeded = dataclasses.replace(mission, monte=None)
    fresh = {resolve_seed(None, unseeded, runs_csv, False, 10) for _ in range(4)}
    assert len(fresh) == 4 and all(0 <= s < 2**63 for s in fresh)


def test_safe_area_circle_polygon_or_none(tmp_path: Path) -> None:
    assert read_safe_area(None, None) is None
    assert read_safe_area(None, 250.0).radius_m == 250.0
    boundary = tmp_path / "area.csv"
    boundary.write_text("x_m,y_m\n-100,-100\n100,-100\n100,100\n-100,100\n", encoding="utf-8")
    assert read_safe_area(boundary, None).radius_m is None
    with pytest.raises(InputError, match="one safe area"):
        read_safe_area(boundary, 250.0)
    boundary.write_bytes(b"\xef\xbb\xbf" + boundary.read_bytes())
    with pytest.raises(InputError, match="byte-order mark"):
        read_safe_area(boundary, None)


def _summary(n_runs: int, failures: list[dict]) -> dict:
    return {"n_runs": n_runs, "n_failed": len(failures), "failures": failures}


def test_exit_3_only_when_the_nominal_or_every_run_fails() -> None:
    assert simulation_failure(_summary(10, [])) is None
    assert simulation_failure(_summary(10, [{"index": 3, "reason": "no rail exit"}])) is None
    assert "run 0) failed: no rail exit" in simulation_failure(_summary(10, [{"index": 0, "reason": "no rail exit"}]))
    every = [{"index": i, "reason": "x"} for i in (1, 2)]
    assert "every run failed" in simulation_failure(_summary(2, every))
