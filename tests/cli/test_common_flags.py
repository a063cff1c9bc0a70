"""Flags and process behaviour shared by every command (docs/commands.md, "Shared behaviour").

* ``--json``: stdout is exactly one JSON document (parsed whole by ``json.loads``), and it
  is the command's results (fly/deliver: the summary.json written; atmosphere: the files and
  the pad values of the table written).
* ``--quiet``: stdout is empty, the command still succeeds and writes its files.
* ``rocketsim --version`` prints the package version, exit 0; ``monte --help`` shows
  ``[monte] n`` (rich markup used to eat the brackets).
* A closed stdout (``| head``) is not an error: exit 0, nothing on stderr, files written.
* numpy RuntimeWarnings never reach stderr raw (one clean line if the command succeeds).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim import __version__
from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
MISSION = REPO / "missions" / "clv2s1_k660.toml"
ENV = {"COLUMNS": "200", "NO_COLOR": "1"}


def _run(*args: object):
    return CliRunner().invoke(app, [str(a) for a in args], env=ENV)


def _commands(tmp: Path) -> dict[str, list[object]]:
    """Each of this module's commands with arguments that succeed quickly."""
    return {
        "fly": ["fly", MISSION, "-o", tmp / "fly"],
        "monte": ["monte", MISSION, "-n", "3", "-j", "1", "--seed", "1", "-o", tmp / "monte"],
        # Still air: declining the rail 2° east lands ~250 m east; a target 150 m east and
        # 50 m north is within reach of a small tilt.
        "deliver": ["deliver", MISSION, "--target", "150,50", "-o", tmp / "deliver"],
        "atmosphere": ["atmosphere", MISSION, "-o", tmp / "atm" / "table.csv"],
        "init": ["init", tmp / "new.toml"],
    }


@pytest.mark.parametrize("command", ["fly", "monte", "deliver", "atmosphere", "init"])
def test_json_is_one_document_alone_on_stdout(tmp_path: Path, command: str) -> None:
    args = _commands(tmp_path)[command]
    result = _run(*args, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)  # the whole of stdout: one document, nothing else
    assert isinstance(doc, dict) and doc
    if command in ("fly", "monte", "deliver"):
        written = json.loads((Path(args[-1]) / "summary.json").read_text(encoding="utf-8"))
        assert doc == written
    if command == "deliver":
        assert doc["miss_distance_m"] <= 10.0 and {"declination_deg", "bearing_deg", "iterations"} <= set(doc)
    if command == "atmosphere":
        # The pad row of the ISA table at 0 m: 288.15 K and 1.225 kg/m³ (USSA-1976 sea level).
        assert doc["pad"]["temperature_K"] == pytest.approx(288.15) and doc["pad"]["density_kgm3"] == pytest.approx(1.225, abs=5e-4)
        assert Path(doc["table"]).is_file() and Path(doc["plot"]).is_file()
    if command == "init":
        tomllib.loads(Path(doc["mission_file"]).read_text(encoding="utf-8"))


@pytest.mark.parametrize("command", ["fly", "monte", "deliver", "atmosphere", "init"])
def test_quiet_prints_nothing_on_stdout(tmp_path: Path, command: str) -> None:
    args = _commands(tmp_path)[command]
    result = _run(*args, "--quiet")
    assert result.exit_code == 0, result.output
    assert result.stdout == ""
    target = Path(args[-1])
    assert (target / "summary.json").is_file() if command in ("fly", "monte", "deliver") else target.is_file()


@pytest.mark.parametrize("flag", ["--json", "--quiet"])
@pytest.mark.parametrize("command, args", [
    ("info", ["info", MISSION]),
    ("motors", ["motors", "K660"]),
])
def test_other_commands_take_the_flags_too(command: str, args: list, flag: str) -> None:
    """info and motors get their flags from their own owners (through cli/common.py);
    this holds them to the same rules once they have them."""
    result = _run(*args, flag)
    if result.exit_code == 2 and "No such option" in result.output:
        pytest.skip(f"`rocketsim {command}` has no {flag} yet")
    assert result.exit_code == 0, result.output
    if flag == "--json":
        json.loads(result.stdout)
    else:
        assert result.stdout == ""


def test_version() -> None:
    result = _run("--version")
    assert result.exit_code == 0 and result.stdout.strip() == f"rocketsim {__version__}"
    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]
    assert __version__ == project


def test_monte_help_shows_the_table_name() -> None:
    result = _run("monte", "--help")
    assert result.exit_code == 0
    assert "[monte] n" in result.stdout and "[monte] seed" in result.stdout


def _console_script() -> list[str]:
    exe = Path(sys.executable).with_name("rocketsim")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "rocketsim.cli"]


@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_a_closed_stdout_is_not_an_error(tmp_path: Path, extra: list[str]) -> None:
    """``rocketsim fly … | head -0``: the reader has gone before the first line."""
    read_end, write_end = os.pipe()
    os.close(read_end)  # every write to stdout now fails with EPIPE
    env = {**os.environ, **ENV}
    env.pop("ROCKETSIM_DEBUG", None)
    proc = subprocess.run([*_console_script(), "fly", str(MISSION), "-o", str(tmp_path / "o"), *extra],
                          stdout=write_end, stderr=subprocess.PIPE, text=True, env=env, timeout=300)
    os.close(write_end)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""  # no traceback, no "internal error", no "Broken pipe"
    assert (tmp_path / "o" / "summary.json").is_file()  # the work was done


def test_numerical_warnings_are_one_clean_line_or_none(monkeypatch, capsys, tmp_path: Path) -> None:
    """Through :func:`rocketsim.cli.main.run` (what the console script runs)."""
    import rocketsim.flight.summary as summary_mod
    from rocketsim.cli.main import run

    real = summary_mod.flight_summary

    def noisy(result, *a, **k):
        with np.errstate(over="warn"):
            np.float64(1e308) * np.float64(10.0)  # RuntimeWarning: overflow encountered in scalar multiply
        return real(result, *a, **k)

    monkeypatch.setattr(summary_mod, "flight_summary", noisy)
    with warnings.catch_warnings():
        warnings.simplefilter("default")
        assert run(["fly", str(MISSION), "-o", str(tmp_path / "ok"), "--quiet"]) == 0
    err = capsys.readouterr().err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: numerical: overflow encountered") and "RuntimeWarning" not in err
    # A command that fails anyway reports its error alone (the warnings were only noise).
    assert run(["fly", str(tmp_path / "missing.toml"), "-o", str(tmp_path / "no")]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "warning: numerical" not in err
