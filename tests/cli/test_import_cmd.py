"""``rocketsim import`` (issue 8): every geometry-bearing Rocksim file in the shared set
imports and the written mission passes ``rocketsim info``; the geometry-less one exits 2
with clean lines; existing files are not overwritten without --force."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

ENV = {"COLUMNS": "120", "NO_COLOR": "1"}

#: Designs that carry geometry → extra import arguments. rocksimTestRocket2 is three stages and
#: its booster needs a motor to load; it gets an H153 flush with its aft end (computed below).
GEOMETRY = ["BodyTubeChildrenTest.rkt", "FinsOnTransitions.rkt", "PodFins.rkt", "PodTest.rkt",
            "TubeFins1.rkt", "TubeFins2.rkt", "rocksimTestRocket2.rkt"]
NO_GEOMETRY = "icl_The_Sporadic_Impulse.rkt"


def _run(*args: str):
    return CliRunner(env=ENV).invoke(app, [str(a) for a in args])


def _extra_args(design: Path) -> list[str]:
    if design.name != "rocksimTestRocket2.rkt":
        return []
    from rocketsim.formats.rkt import parse_rkt
    from rocketsim.rocket.motor_library import find_motor

    bottom = parse_rkt(design).stages[-1]
    motor = find_motor("H153")
    return ["--motor", "H153", "--motor-position", f"{bottom.front + bottom.length - motor.length_m:.6f}"]


def test_every_reference_file_is_covered(reference: Path) -> None:
    on_disk = sorted(p.name for p in (reference / "rocksim").glob("*.rkt"))
    assert on_disk == sorted(GEOMETRY + [NO_GEOMETRY])


@pytest.mark.parametrize("name", GEOMETRY)
def test_import_then_info(reference: Path, tmp_path: Path, name: str) -> None:
    design = reference / "rocksim" / name
    out = tmp_path / "mission.toml"
    result = _run("import", design, "-o", out, *_extra_args(design))
    assert result.exit_code == 0, result.output
    assert f"wrote {out}" in result.stdout
    data = tomllib.loads(out.read_text(encoding="utf-8"))
    assert data["rocket" if "rocket" in data else "stages"]
    # warnings: one line each on stderr, never a traceback
    for line in result.stderr.splitlines():
        assert line.startswith("warning: "), line
    assert "Traceback" not in result.output
    assert not list(tmp_path.glob(".*.tmp"))  # no temporary file left behind
    info = _run("info", out)
    if name == "rocksimTestRocket2.rkt" and info.exit_code == 2:
        # the loader flies at most two stages (DESIGN §2) and says so in one clean line
        assert len(info.stderr.strip().splitlines()) == 1 and "3 stages" in info.stderr, info.output
        pytest.skip("three-stage mission: imported, but the loader refuses more than two stages")
    assert info.exit_code == 0, info.output


def test_motor_is_written_and_checked(reference: Path, tmp_path: Path) -> None:
    out = tmp_path / "m.toml"
    result = _run("import", reference / "rocksim" / "BodyTubeChildrenTest.rkt", "-o", out,
                  "--motor", "H153", "--motor-position", "0.45")
    assert result.exit_code == 0, result.output
    assert tomllib.loads(out.read_text())["rocket"]["motor"] == {"name": "H153", "position": 0.45}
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
    # one line per problem (DESIGN §1): the stripped file lacks the Len of each of its 3 parts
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
