"""``rocketsim atmosphere [MISSION] -o table.csv`` (docs/atmosphere.md): the CSV reads back
equal to ``mission_atmosphere(mission)``, ``atmosphere.png`` is written beside it, and bad
input exits 2 with one clean line."""

from __future__ import annotations

import json

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim.atmosphere.table import COLUMNS
from rocketsim.cli.main import app
from rocketsim.flight.fly import mission_atmosphere
from rocketsim.formats.atmosphere_csv import read_atmosphere_csv
from rocketsim.mission.loader import load_mission

ENV = {"COLUMNS": "120", "NO_COLOR": "1"}
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _run(*args: object):
    return CliRunner(env=ENV).invoke(app, [str(a) for a in args])


def _with_atmosphere(repo: Path, folder: Path, body: str, altitude: float = 0.0) -> Path:
    text = (repo / "missions" / "clv2s1_k660.toml").read_text(encoding="utf-8")
    text = text.replace('[atmosphere]\nsource = "isa"\n', "[atmosphere]\n" + body.strip() + "\n")
    text = text.replace("altitude = 0.0 }", f"altitude = {altitude} }}")
    path = folder / "mission.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _assert_same(written: Path, mission_path: Path) -> None:
    expected = mission_atmosphere(load_mission(mission_path))
    got = read_atmosphere_csv(written)
    assert written.read_text().splitlines()[0] == ",".join(COLUMNS)
    np.testing.assert_array_equal(got.as_matrix(), expected.as_matrix())  # repr-exact floats


@pytest.mark.parametrize("case", ["isa", "table+wind", "sounding"])
def test_writes_table_and_png(reference: Path, repo: Path, tmp_path: Path, case: str) -> None:
    if case == "isa":
        mission = repo / "missions" / "clv2s1_k660.toml"
    elif case == "table+wind":
        csv = (repo / "missions" / "atmospheres" / "2006100812.csv").resolve().as_posix()
        mission = _with_atmosphere(repo, tmp_path, f'source = "table"\nfile = "{csv}"\n'
                                   'wind = { speed = 5.0, from = 270.0 }')
    else:
        snd = (reference / "weather" / "soundings" / "uwyo_72357_OUN_2011-05-22_12Z.txt").resolve().as_posix()
        mission = _with_atmosphere(repo, tmp_path, f'source = "sounding"\nfile = "{snd}"', altitude=345.0)
    out = tmp_path / "out" / "table.csv"  # the folder is created
    result = _run("atmosphere", mission, "-o", out)
    assert result.exit_code == 0, result.output
    _assert_same(out, mission)
    png = out.parent / "atmosphere.png"
    assert png.read_bytes()[:8] == PNG_MAGIC and png.stat().st_size > 20_000
    assert not list(out.parent.glob(".*.tmp"))
    lines = result.stdout.strip().splitlines()
    assert len(lines) == 3 and "levels" in lines[0] and "at the pad" in lines[1] and str(out) in lines[2]
    if case == "sounding":
        assert "source data to 16452 m" in lines[0] and "from 18" in lines[1]  # 7 kt from ~180° at 345 m
    if case == "table+wind":
        assert "5.0 m/s from 270°" in lines[1]  # calm at 0 m in the table + the constant wind
    if case == "isa":
        assert "calm" in lines[1] and "15.0 °C" in lines[1] and "1.225 kg/m³" in lines[1]


def test_default_mission_and_output(repo: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "mission.toml").write_text((repo / "missions" / "clv2s1_k660.toml").read_text())
    monkeypatch.chdir(tmp_path)
    result = _run("atmosphere")
    assert result.exit_code == 0, result.output
    # Its own folder (docs/outputs.md, "Output folders"), not fly's out/mission/.
    own = tmp_path / "out" / "mission-atmosphere"
    assert (own / "atmosphere.csv").is_file() and (own / "atmosphere.png").is_file()
    assert not (tmp_path / "out" / "mission").exists()
    marker = json.loads((own / ".rocketsim.json").read_text(encoding="utf-8"))
    assert marker["command"] == "atmosphere" and sorted(marker["files"]) == ["atmosphere.csv", "atmosphere.png"]
    assert _run("atmosphere").exit_code == 0  # it replaces its own results
    # Another command does not write into it without --force, nor it into another's.
    fly = _run("fly", "-o", own)
    assert fly.exit_code == 2 and "--force" in fly.stderr
    fly_dir = tmp_path / "out" / "mission"
    assert _run("fly", "-q").exit_code == 0
    assert _run("atmosphere", "-o", fly_dir / "atmosphere.csv").exit_code == 0  # -o FILE: a named file, as before


def test_bad_input_exits_2(repo: Path, tmp_path: Path) -> None:
    missing = _run("atmosphere", tmp_path / "nope.toml", "-o", tmp_path / "t.csv")
    assert missing.exit_code == 2 and len(missing.stderr.strip().splitlines()) == 1
    mission = _with_atmosphere(repo, tmp_path, f'source = "sounding"\nfile = "{(tmp_path / "absent.txt").as_posix()}"')
    result = _run("atmosphere", mission, "-o", tmp_path / "t.csv")
    assert result.exit_code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "absent.txt" in lines[0] and "Traceback" not in result.output
    assert not (tmp_path / "t.csv").exists()
    folder = _run("atmosphere", mission, "-o", tmp_path)
    assert folder.exit_code == 2 and "is a folder" in folder.stderr


def test_figure_range_and_direction() -> None:
    from rocketsim.atmosphere.isa import isa_table
    from rocketsim.atmosphere.table import with_constant_wind
    from rocketsim.output.atmosphere_plot import atmosphere_figure, plot_range, wind_from_deg

    table = with_constant_wind(isa_table(), 8.0, 300.0)
    assert plot_range(table, 100.0)[1] == 15_000.0
    assert plot_range(table, 100.0, source_top_m=4_000.0)[1] == 4_000.0
    assert plot_range(table, 100.0, source_top_m=500.0)[1] == 1_100.0  # at least 1 km above the pad
    assert plot_range(table, 100.0, top_m=3_000.0)[1] == 3_000.0
    np.testing.assert_allclose(wind_from_deg(table.wind_east_mps, table.wind_north_mps), 300.0)
    np.testing.assert_allclose(wind_from_deg(np.array([0.0, -1.0]), np.array([-1.0, 0.0])), [0.0, 90.0])
    fig = atmosphere_figure(table, 100.0, source_top_m=4_000.0)
    axes = fig.axes
    assert [a.get_xlabel() for a in axes[:4]] == ["wind speed (m/s)", "wind from (° true)", "temperature (°C)",
                                                  "density (kg/m³)"]
    lo, hi = axes[0].get_ylim()
    assert lo < 0.1 < hi and 4.0 < hi < 4.2  # km, pad inside, source top plus a small margin
