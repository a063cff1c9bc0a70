"""``rocketsim import`` (issues 8, 14): every geometry-bearing Rocksim file and every
OpenRocket design in the shared set imports, and the written mission passes ``rocketsim
info`` and flies with ``rocketsim fly`` (a Rocksim design given a motor that fits it); the
geometry-less Rocksim file exits 2 with clean lines; existing files are not overwritten
without --force; ``--json`` is one JSON document alone on stdout, ``--quiet`` prints nothing."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

ENV = {"COLUMNS": "120", "NO_COLOR": "1"}

#: Rocksim designs that carry geometry → a motor that fits each (its mount's diameter and
#: length; no mount: flush with the aft end). TubeFins1/2's stored simulation flew a C6.
GEOMETRY = {"BodyTubeChildrenTest.rkt": "AeroTech F20", "FinsOnTransitions.rkt": "Estes A8", "PodFins.rkt": "Estes C6",
            "PodTest.rkt": "AeroTech G64W", "TubeFins1.rkt": "Estes C6", "TubeFins2.rkt": "Estes C6",
            "rocksimTestRocket2.rkt": "Estes D12"}
NO_GEOMETRY = "icl_The_Sporadic_Impulse.rkt"
ORK = ["simple_model_rocket", "dual_parachute_deployment", "two_stage_high_power_rocket", "three_stage_low_power_rocket",
       "clustered_motors", "parallel_booster_staging", "tube_fin_rocket", "rasaero_01_one_stage",
       "base_drag_hack_short_wide", "simplerocket"]


def _run(*args: str):
    return CliRunner(env=ENV).invoke(app, [str(a) for a in args])


def test_every_reference_file_is_covered(reference: Path) -> None:
    on_disk = sorted(p.name for p in (reference / "rocksim").glob("*.rkt"))
    assert on_disk == sorted([*GEOMETRY, NO_GEOMETRY])
    assert sorted(p.stem for p in (reference / "openrocket").glob("*.ork")) == sorted(ORK)


def _import_info_fly(design: Path, out: Path, tmp_path: Path, *extra: str) -> None:
    result = _run("import", design, "-o", out, *extra)
    assert result.exit_code == 0, result.output
    assert f"wrote {out}" in result.stdout
    data = tomllib.loads(out.read_text(encoding="utf-8"))
    assert data["rocket" if "rocket" in data else "stages"]
    # warnings: one line each on stderr, never a traceback
    for line in result.stderr.splitlines():
        assert line.startswith("warning: "), line
    assert "Traceback" not in result.output
    assert not list(tmp_path.glob(".*.tmp"))  # no temporary file left behind
    info = _run("info", out, "-o", tmp_path / "info")
    assert info.exit_code == 0, info.output
    fly = _run("fly", out, "-o", tmp_path / "fly", "--json")
    assert fly.exit_code == 0, fly.output
    assert json.loads(fly.stdout)["apogee"]["altitude_m"] > 0


@pytest.mark.parametrize("name", sorted(GEOMETRY))
def test_rocksim_import_info_fly(reference: Path, tmp_path: Path, name: str) -> None:
    _import_info_fly(reference / "rocksim" / name, tmp_path / "mission.toml", tmp_path, "--motor", GEOMETRY[name])


@pytest.mark.parametrize("name", ORK)
def test_openrocket_import_info_fly(reference: Path, tmp_path: Path, name: str) -> None:
    # the design's default configuration, the launch settings of the simulation flying it
    _import_info_fly(reference / "openrocket" / f"{name}.ork", tmp_path / "mission.toml", tmp_path)


def test_json_and_quiet(reference: Path, tmp_path: Path) -> None:
    design = reference / "openrocket" / "two_stage_high_power_rocket.ork"
    result = _run("import", design, "-o", tmp_path / "a.toml", "--json", "--config", "fadeeef3")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)  # one document, alone on stdout
    assert doc["mission"] == str(tmp_path / "a.toml") and doc["format"] == "openrocket" and doc["file_version"] == "1.10"
    assert doc["stages"] == ["Sustainer", "Booster"] and doc["parts"] == 50
    assert doc["configuration"]["name"] == "[I59WN-P; I357T-14]"
    assert [(m["name"], m["found"], m["delay_s"]) for m in doc["motors"]] == [
        ("AeroTech I59WN", True, None), ("AeroTech I357T", True, 14.0)]
    assert doc["simulation"] == {"index": 2, "name": "Simulation 2", "max_altitude_m": 1374.986}
    quiet = _run("import", design, "-o", tmp_path / "b.toml", "--quiet")
    assert quiet.exit_code == 0 and quiet.stdout == "" and (tmp_path / "b.toml").is_file()
    rocksim = _run("import", reference / "rocksim" / "TubeFins1.rkt", "-o", tmp_path / "c.toml", "--json", "--motor", "Estes C6")
    # the C6 against the engine block, 577.9 mm from the tip (tests/rocksim)
    assert json.loads(rocksim.stdout)["motors"] == [{"name": "Estes C6", "stage": "main", "position_m": pytest.approx(0.577901)}]


def test_openrocket_option_errors_are_one_line(reference: Path, tmp_path: Path) -> None:
    design = reference / "openrocket" / "simple_model_rocket.ork"
    for args, expected in ((["--config", "nope"], "no motor configuration 'nope'"), (["--simulation", "9"], "no simulation '9'"),
                           (["--motor", "K660"], "names its own motors")):
        result = _run("import", design, "-o", tmp_path / "x.toml", *args)
        assert result.exit_code == 2, result.output
        assert len(result.stderr.strip().splitlines()) == 1 and expected in result.stderr, result.stderr
        assert not (tmp_path / "x.toml").exists()


def test_motor_is_written_and_checked(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "m.toml"
    result = _run("import", reference / "rocksim" / "BodyTubeChildrenTest.rkt", "-o", out,
                  "--motor", "H153", "--motor-position", "0.45")
    assert result.exit_code == 0, result.output
    assert tomllib.loads(out.read_text())["rocket"]["motors"] == [{"name": "H153", "position": 0.45}]
    bad = _run("import", reference / "rocksim" / "BodyTubeChildrenTest.rkt", "-o", tmp_path / "n.toml",
               "--motor", "K6600")
    assert bad.exit_code == 2
    assert bad.stderr.strip().splitlines() == [bad.stderr.strip()]  # one line
    assert "K6600" in bad.stderr and "did you mean" in bad.stderr
    assert not (tmp_path / "n.toml").exists()


def test_without_geometry_exits_2_cleanly(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "mission.toml"
    result = _run("import", reference / "rocksim" / NO_GEOMETRY, "-o", out)
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    # one line per problem (docs/commands.md): the stripped file lacks the Len of each of its 3 parts
    assert 1 <= len(lines) <= 3
    assert all(line.startswith(f"{NO_GEOMETRY}: ") and "geometry" in line for line in lines), lines
    assert "Traceback" not in result.output
    assert not out.exists()


def test_refuses_to_overwrite_without_force(reference: Path, tmp_path: Path) -> None:
    design = reference / "rocksim" / "PodFins.rkt"
    out = tmp_path / "mission.toml"
    out.write_text("# mine\n")
    result = _run("import", design, "-o", out)
    assert result.exit_code == 2
    assert result.stderr.strip() == f"{out}: already exists; use --force to overwrite it"
    assert out.read_text() == "# mine\n"
    forced = _run("import", design, "-o", out, "--force")
    assert forced.exit_code == 0, forced.output
    assert "PodFins" in out.read_text()


def test_input_errors_are_one_clean_line(tmp_path: Path) -> None:
    for args, expected in (
        (["import", "-o", tmp_path / "a.toml"], "give a design file"),
        (["import", tmp_path / "missing.rkt", "-o", tmp_path / "a.toml"], "missing.rkt: cannot read the file"),
        (["import", tmp_path / "missing.rkt", "-o", tmp_path / "no" / "a.toml"], "does not exist"),
        (["import", tmp_path / "missing.rkt", "-o", tmp_path / "a.toml", "--combined", tmp_path / "b.rkt"],
         "staged route needs combined, booster and upper"),
    ):
        result = _run(*args)
        assert result.exit_code == 2, result.output
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and expected in lines[0], lines


def test_three_file_route(reference: Path, tmp_path: Path) -> None:
    # only the wiring: the route itself is tested in tests/rocksim (the shared set has no real
    # three-file design, so one file stands in for all three; the importer warns of that)
    design = reference / "rocksim" / "TubeFins1.rkt"
    out = tmp_path / "staged.toml"
    result = _run("import", "-o", out, "--combined", design, "--booster", design, "--upper", design)
    assert result.exit_code == 0, result.output
    assert [s["name"] for s in tomllib.loads(out.read_text())["stages"]] == ["upper", "booster"]
    assert "lengths disagree" in result.stderr
    assert all(line.startswith("warning: ") for line in result.stderr.splitlines())
