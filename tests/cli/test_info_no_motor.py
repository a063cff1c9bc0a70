"""``rocketsim info`` on a design without a motor reports the dry rocket (as OpenRocket shows
a design's mass, CG and CP before a motor is chosen) and says that no motor is given;
``fly``, ``monte`` and ``deliver`` still refuse it (exit 2).

Oracles: a hand sum of the parts below, and the CG Rocksim stored for BodyTubeChildrenTest
(``Stage3CG`` = 426.63 mm, a computed value: ``UseKnownMass`` = 0)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.importers.design import import_rocksim

ENV = {"COLUMNS": "200"}

DRY = """
[mission]
name = "dry"
[launch]
rail_length = 1.5
declination = 0.0
bearing = 0.0
[atmosphere]
source = "isa"
[rocket]
parts = [
  { type = "nose", shape = "conical", length = 0.3, diameter = 0.1, mass = 0.3, position = 0.0 },
  { type = "tube", surface = true, length = 1.0, inner_diameter = 0.098, outer_diameter = 0.1, mass = 0.5, position = 0.3 },
  { type = "finset", count = 3, root_chord = 0.2, tip_chord = 0.1, sweep = 0.1, span = 0.1, thickness = 0.003, mass = 0.0, position = 1.1 },
  { type = "point_mass", mass = 0.2, position = 0.5, name = "payload" },
]
[recovery]
main_altitude = 0.0
"""
# By hand: conical shell nose, CG at 2/3 of its length (0.2 m); tube at its middle
# (0.3 + 0.5 = 0.8 m); point mass at 0.5 m. Mass 0.3 + 0.5 + 0.2 = 1.0 kg;
# CG (0.3·0.2 + 0.5·0.8 + 0.2·0.5) / 1.0 = 0.56 m.
HAND_MASS, HAND_CG = 1.0, 0.56


def invoke(*args: str):
    return CliRunner().invoke(app, list(args), env=ENV)


def test_info_reports_the_dry_rocket_and_says_no_motor_is_given(tmp_path: Path) -> None:
    mission = tmp_path / "dry.toml"
    mission.write_text(DRY, encoding="utf-8")
    result = invoke("info", str(mission), "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["motor_given"] is False
    (cfg,) = doc["configurations"]
    assert cfg["mass_liftoff_kg"] == pytest.approx(HAND_MASS, abs=1e-4) and cfg["mass_burnout_kg"] == cfg["mass_liftoff_kg"]
    assert cfg["cg_liftoff_m"] == pytest.approx(HAND_CG, abs=1e-4) and cfg["cg_burnout_m"] == cfg["cg_liftoff_m"]
    assert cfg["cp_m"] > 0 and "motors" not in cfg
    assert "no motor is given" in result.stderr
    table = invoke("info", str(mission))
    assert table.exit_code == 0 and "none given: dry rocket" in table.stdout


@pytest.mark.parametrize("command", [["fly"], ["monte", "-n", "2"], ["deliver", "--target", "10,10"]])
def test_flying_commands_still_refuse_a_rocket_without_a_motor(command: list[str], tmp_path: Path) -> None:
    mission = tmp_path / "dry.toml"
    mission.write_text(DRY, encoding="utf-8")
    result = invoke(command[0], str(mission), *command[1:], "-o", str(tmp_path / "out"))
    assert result.exit_code == 2
    assert "the rocket has no motor" in result.stderr


def test_an_imported_rocksim_design_without_a_motor_shows_rocksims_cg(reference: Path, tmp_path: Path) -> None:
    result = import_rocksim(reference / "rocksim" / "BodyTubeChildrenTest.rkt")
    assert "motors = [" not in result.toml_text.replace("# motors = [", "")
    mission = tmp_path / "imported.toml"
    mission.write_text(result.toml_text, encoding="utf-8")
    done = invoke("info", str(mission), "--json")
    assert done.exit_code == 0, done.output
    (cfg,) = json.loads(done.stdout)["configurations"]
    assert cfg["cg_liftoff_m"] == pytest.approx(0.4266301716552979, rel=2e-4)
