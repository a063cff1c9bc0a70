"""The hand-written three-stage mission through the commands a flyer uses:
``fly``, ``monte -n 200`` and ``deliver`` (the top stage is aimed)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
MISSION = str(REPO / "missions" / "three_stage.toml")
STAGES = ["sustainer", "middle", "booster"]


def run(*args: str):
    return CliRunner().invoke(app, list(args), env={"COLUMNS": "160"})


def test_fly_writes_a_file_set_per_configuration(tmp_path: Path) -> None:
    res = run("fly", MISSION, "-o", str(tmp_path))
    assert res.exit_code == 0, res.output
    for config in ["sustainer+middle+booster", "sustainer+middle", *STAGES]:
        assert (tmp_path / f"ascent_{config}.csv").stat().st_size > 0
        assert (tmp_path / f"flight_variables_{config}.csv").stat().st_size > 0
    for stage in STAGES:
        assert (tmp_path / f"descent_{stage}.csv").stat().st_size > 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert list(summary["stages"]) == STAGES
    assert summary["apogee"] == summary["stages"]["sustainer"]["apogee"]
    assert [d["stage"] for d in summary["deployments"]] == ["sustainer", "sustainer", "middle", "booster"]
    assert sorted(m["designation"] for m in summary["motors"]) == ["Cesaroni K570", "Cesaroni K660", "Cesaroni L1115"]
    for stage in STAGES:  # one console column per stage
        assert stage in res.output


def test_monte_200_runs_every_stage(tmp_path: Path) -> None:
    res = run("monte", MISSION, "-n", "200", "--seed", "7", "--jobs", "2", "-o", str(tmp_path), "--quiet")
    assert res.exit_code == 0, res.output
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["n_runs"] == 200 and summary["n_failed"] == 0
    assert list(summary["stages"]) == STAGES
    with open(tmp_path / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 200
    # Three motors: each has its own thrust multiplier, the first the toolbox's.
    mults = [[float(x) for x in r["motor_thrust_mults"].split(";")] for r in rows[1:]]
    assert all(len(m) == 3 and m[0] == float(r["thrust_mult"]) for m, r in zip(mults, rows[1:]))
    assert len({m[1] for m in mults}) > 100  # independent draws
    for stage in STAGES:
        spread = [float(r[f"{stage}_landing_x_m"]) for r in rows]
        assert max(spread) > min(spread)  # one shared wind draw moves every stage


def test_deliver_aims_the_sustainer(tmp_path: Path) -> None:
    res = run("deliver", MISSION, "--target", "400,300", "--tolerance", "20", "-o", str(tmp_path), "--json")
    assert res.exit_code == 0, res.output
    summary = json.loads(res.stdout)
    land = summary["stages"]["sustainer"]["landing"]
    assert math.hypot(land["x_m"] - 400.0, land["y_m"] - 300.0) <= 20.0
    assert summary["miss_distance_m"] <= 20.0
