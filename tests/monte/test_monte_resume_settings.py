"""``--resume`` refuses a file made with other settings (uncertainty model, flags, mission
text): the sidecar ``.runs.json`` beside runs.csv records them at the start of a run."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace

import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.errors import InputError
from rocketsim.flight.fly import prepare
from rocketsim.mission.loader import load_mission
from rocketsim.monte.runner import run_monte_carlo
from rocketsim.monte.wind import WindProcess



def _start(prepared, model, path, **kw):
    run_monte_carlo(prepared, model, n=3, seed=1, runs_csv=path, jobs=1, **kw)


def test_a_run_records_its_settings_beside_runs_csv(prepared, model, tmp_path):
    path = tmp_path / "runs.csv"
    _start(prepared, model, path)
    meta = json.loads((tmp_path / ".runs.json").read_text())
    assert (meta["seed"], meta["n"], meta["ballistic_failure"]) == (1, 3, False)
    assert meta["uncertainty"]["cd_mult"] == model.cd_mult and meta["uncertainty_sha256"] and meta["mission_sha256"]
    run_monte_carlo(prepared, model, n=5, seed=1, runs_csv=path, jobs=1, resume=True)  # same settings: fine
    assert json.loads((tmp_path / ".runs.json").read_text())["n"] == 5


def test_resume_refuses_another_drag_sigma(prepared, model, tmp_path):
    path = tmp_path / "runs.csv"
    _start(prepared, model, path)
    with pytest.raises(InputError, match=r"cd_mult = 0\.2, now 0\.3"):
        run_monte_carlo(prepared, replace(model, cd_mult=0.3), n=5, seed=1, runs_csv=path, jobs=1, resume=True)
    assert len(path.read_text().splitlines()) == 4  # nothing flown, nothing appended


def test_resume_refuses_another_wind_covariance_and_the_ballistic_flag(prepared, model, tmp_path):
    path = tmp_path / "runs.csv"
    _start(prepared, model, path)
    other = replace(model, wind=WindProcess(model.wind.mu, 2.0 * model.wind.sigma, model.wind.scale))
    with pytest.raises(InputError) as err:
        run_monte_carlo(prepared, other, n=5, seed=1, runs_csv=path, jobs=1, resume=True, ballistic_failure=True)
    text = str(err.value)
    assert "wind_sigma" in text and "--ballistic-failure" in text and len(err.value.problems) == 2


def test_resume_refuses_an_edited_mission_file(repo, model, tmp_path):
    mission = tmp_path / "m.toml"
    shutil.copy(repo / "missions" / "clv2s1_k660.toml", mission)
    for name in ("atmosphere", "motors"):  # files the mission names, relative to it
        if (repo / "missions" / name).exists():
            shutil.copytree(repo / "missions" / name, tmp_path / name)
    try:
        first = prepare(load_mission(mission))
    except InputError:
        pytest.skip("the mission needs files beside it in missions/")
    path = tmp_path / "runs.csv"
    _start(first, model, path)
    mission.write_text(mission.read_text() + "\n# edited\n")
    with pytest.raises(InputError, match="m.toml"):
        run_monte_carlo(prepare(load_mission(mission)), model, n=5, seed=1, runs_csv=path, jobs=1, resume=True)


def test_a_file_without_its_sidecar_resumes_on_the_seed_check(prepared, model, tmp_path):
    path = tmp_path / "runs.csv"
    _start(prepared, model, path)
    (tmp_path / ".runs.json").unlink()  # a file from before the sidecar
    runs = run_monte_carlo(prepared, replace(model, cd_mult=0.3), n=4, seed=1, runs_csv=path, jobs=1, resume=True)
    assert runs.resumed == 3
    with pytest.raises(InputError, match="seed 1"):
        run_monte_carlo(prepared, model, n=5, seed=2, runs_csv=path, jobs=1, resume=True)


def test_cli_resume_with_another_option_exits_2_naming_it(repo, tmp_path):
    mission = str(repo / "missions" / "clv2s1_k660.toml")
    runner = CliRunner()
    base = ["monte", mission, "-n", "3", "--seed", "2", "--jobs", "1", "-o", str(tmp_path), "--quiet"]
    assert runner.invoke(app, base, env={"COLUMNS": "200"}).exit_code == 0
    res = runner.invoke(app, [*base, "--resume", "-n", "5", "--cd-mult", "0.25"], env={"COLUMNS": "200"})
    assert res.exit_code == 2 and "cd_mult" in res.output, res.output
    assert np.array_equal(len((tmp_path / "runs.csv").read_text().splitlines()), 4)
