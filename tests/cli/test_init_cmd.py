"""``rocketsim init [FILE]``: a commented template mission that flies as written."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from typer.testing import CliRunner

from rocketsim.cli.main import app

ENV = {"COLUMNS": "200", "NO_COLOR": "1"}


def _run(*args: object, cwd: Path | None = None):
    return CliRunner().invoke(app, [str(a) for a in args], env=ENV)


def test_init_writes_a_commented_mission_that_flies(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    made = _run("init")
    assert made.exit_code == 0, made.output
    mission = tmp_path / "mission.toml"  # the default FILE
    text = mission.read_text(encoding="utf-8")
    assert sum(1 for line in text.splitlines() if "#" in line) >= 30  # commented throughout
    tomllib.loads(text)
    flown = _run("fly", "--json")  # MISSION defaults to ./mission.toml too
    assert flown.exit_code == 0, flown.output
    summary = json.loads(flown.stdout)
    # The template is the shipped CLV2/K660 mission with comments: the same flight, so its
    # apogee is the shipped file's (an independent load of missions/clv2s1_k660.toml).
    shipped = _run("fly", Path(__file__).resolve().parents[2] / "missions" / "clv2s1_k660.toml", "-o",
                   tmp_path / "shipped", "--json")
    assert shipped.exit_code == 0, shipped.output
    assert summary["apogee"]["altitude_m"] == json.loads(shipped.stdout)["apogee"]["altitude_m"]
    # A range-safe template: stable, fast off the rail, no safety warning.
    assert summary["static_margin_cal"] > 1.0 and summary["rail_exit"]["speed_mps"] > 15.0
    assert summary["warnings"] == []
    assert (tmp_path / "out" / "mission" / "summary.json").is_file()


def test_init_refuses_to_overwrite_without_force(tmp_path: Path) -> None:
    target = tmp_path / "mine.toml"
    target.write_text("# my own mission\n", encoding="utf-8")
    refused = _run("init", target)
    assert refused.exit_code == 2
    assert refused.stderr.strip() == f"{target}: already exists; use --force to overwrite it"
    assert target.read_text(encoding="utf-8") == "# my own mission\n"
    forced = _run("init", target, "--force", "--quiet")
    assert forced.exit_code == 0 and forced.stdout == ""
    assert "[rocket]" in target.read_text(encoding="utf-8")


def test_init_json_and_bad_folders(tmp_path: Path) -> None:
    made = _run("init", tmp_path / "a.toml", "--json")
    assert made.exit_code == 0 and json.loads(made.stdout) == {"mission_file": str(tmp_path / "a.toml")}
    folder = _run("init", tmp_path)
    assert folder.exit_code == 2 and "is a folder" in folder.stderr
    nowhere = _run("init", tmp_path / "no" / "such" / "m.toml")
    assert nowhere.exit_code == 2 and "does not exist" in nowhere.stderr
