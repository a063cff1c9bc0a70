"""Output folders through the commands (docs/outputs.md, "Output folders").

* Defaults keep commands apart: ``out/<stem>/``, ``out/<stem>-monte/``, ``out/<stem>-deliver/``.
* A command replaces its own results and removes its own stale files (another staging's
  CSVs); it refuses another command's folder (exit 2, one line naming ``--force``); with
  ``--force`` it takes the folder over.
* A finished Monte Carlo is not replaced by a fresh run, nor cut by ``--resume -n`` smaller.
* Every unwritable output (a file, a folder under a file, a read-only folder, a full disk)
  is exit 2 naming the path, found before anything is flown.
* Two runs never share a folder: the second refuses while the first holds the lock.
"""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
CLV2 = REPO / "missions" / "clv2s1_k660.toml"
CAMDART = REPO / "missions" / "camdart.toml"
ENV = {"COLUMNS": "200", "NO_COLOR": "1"}


def _run(*args: object):
    return CliRunner().invoke(app, [str(a) for a in args], env=ENV)


def _error_line(result) -> str:
    lines = [ln for ln in result.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.output
    return lines[0]


def _never(*args, **kwargs):
    raise AssertionError("flew although the output cannot be written")


def test_default_folders_keep_commands_apart(tmp_path: Path, monkeypatch) -> None:
    (tmp_path / "mission.toml").write_text(CLV2.read_text(encoding="utf-8"), encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    assert _run("fly", "-q").exit_code == 0
    assert _run("monte", "-n", "3", "-j", "1", "--seed", "1", "-q").exit_code == 0
    assert _run("deliver", "--target", "150,50", "-q").exit_code == 0
    fly = json.loads((tmp_path / "out" / "mission" / "summary.json").read_text())
    monte = json.loads((tmp_path / "out" / "mission-monte" / "summary.json").read_text())
    deliver = json.loads((tmp_path / "out" / "mission-deliver" / "summary.json").read_text())
    assert "n_runs" not in fly and "miss_distance_m" not in fly  # nobody wrote over fly's summary
    assert monte["n_runs"] == 3 and deliver["miss_distance_m"] <= 10.0
    assert not (tmp_path / "out" / "mission" / "runs.csv").exists()
    # The same again replaces each command's own results.
    assert _run("fly", "-q").exit_code == 0


def _visible(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if not p.name.startswith(".")}


def test_own_stale_files_are_removed(tmp_path: Path) -> None:
    mission = tmp_path / "m.toml"
    out = tmp_path / "out"
    mission.write_text(CAMDART.read_text(encoding="utf-8"), encoding="utf-8")  # two stages
    assert _run("fly", mission, "-o", out, "-q").exit_code == 0
    staged = _visible(out)
    assert any("booster" in n for n in staged)  # per-stage tables
    mission.write_text(CLV2.read_text(encoding="utf-8"), encoding="utf-8")  # the same mission file, now one stage
    assert _run("fly", mission, "-o", out, "-q").exit_code == 0
    single = _visible(out)
    assert {"ascent.csv", "descent.csv", "flight_variables.csv", "summary.json"} <= single
    assert not [n for n in single if "booster" in n], single  # the staged run's tables are gone
    assert staged - single  # ... and there were some to remove
    marker = json.loads((out / ".rocketsim.json").read_text())
    assert set(marker["files"]) == single  # the marker lists exactly what is there


def test_another_commands_folder_is_refused_then_forced(tmp_path: Path) -> None:
    out = tmp_path / "shared"
    assert _run("fly", CLV2, "-o", out, "-q").exit_code == 0
    before = (out / "summary.json").read_text()
    refused = _run("monte", CLV2, "-n", "3", "-j", "1", "--seed", "1", "-o", out)
    assert refused.exit_code == 2
    line = _error_line(refused)
    assert line.startswith(f"{out}: holds the results of `rocketsim fly`") and "--force" in line
    assert (out / "summary.json").read_text() == before and not (out / "runs.csv").exists()
    forced = _run("monte", CLV2, "-n", "3", "-j", "1", "--seed", "1", "-o", out, "--force", "-q")
    assert forced.exit_code == 0, forced.output
    assert not (out / "ascent.csv").exists()  # fly's results went with the takeover
    assert json.loads((out / "summary.json").read_text())["n_runs"] == 3


def test_another_missions_folder_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "o"
    assert _run("fly", CLV2, "-o", out, "-q").exit_code == 0
    refused = _run("fly", CAMDART, "-o", out)
    assert refused.exit_code == 2 and "another mission" in _error_line(refused)


def test_a_finished_monte_carlo_is_protected(tmp_path: Path) -> None:
    out = tmp_path / "mc"
    base = ["monte", CLV2, "-j", "1", "--seed", "3", "-o", out, "-q"]
    assert _run(*base, "-n", "5").exit_code == 0
    rows = (out / "runs.csv").read_text()
    fresh = _run(*base, "-n", "2")
    assert fresh.exit_code == 2 and "finished Monte Carlo of 5 runs" in _error_line(fresh)
    cut = _run(*base, "-n", "3", "--resume")
    assert cut.exit_code == 2 and "would keep only the first 3" in _error_line(cut)
    assert (out / "runs.csv").read_text() == rows  # untouched by either refusal
    grown = _run(*base, "-n", "7", "--resume")
    assert grown.exit_code == 0, grown.output
    lines = (out / "runs.csv").read_text().splitlines()
    assert len(lines) == 8 and "\n".join(lines[:6]) + "\n" == rows  # the 5 kept, 2 added
    forced = _run(*base, "-n", "2", "--force")
    assert forced.exit_code == 0 and len((out / "runs.csv").read_text().splitlines()) == 3


@pytest.mark.parametrize("command", ["fly", "deliver", "monte"])
def test_an_output_path_that_is_a_file_is_exit_2_before_flying(tmp_path: Path, monkeypatch, command: str) -> None:
    import rocketsim.deliver.solver as solver
    import rocketsim.flight.fly as fly_mod

    monkeypatch.setattr(fly_mod, "fly", _never)
    monkeypatch.setattr(solver, "deliver", _never)
    target = tmp_path / "a_file"
    target.write_text("not a folder")
    extra = {"fly": [], "deliver": ["--target", "100,0"], "monte": ["-n", "3", "-j", "1"]}[command]
    for out in (target, target / "below"):
        result = _run(command, CLV2, *extra, "-o", out)
        assert result.exit_code == 2, result.output
        assert _error_line(result).startswith(f"{out}: ")


@pytest.mark.parametrize("command", ["fly", "deliver", "monte"])
def test_a_full_disk_is_exit_2_naming_the_folder_before_flying(tmp_path: Path, monkeypatch, command: str) -> None:
    import rocketsim.deliver.solver as solver
    import rocketsim.flight.fly as fly_mod

    monkeypatch.setattr(fly_mod, "fly", _never)
    monkeypatch.setattr(solver, "deliver", _never)

    def full(fd):  # ENOSPC surfaces when the data is forced to disk
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    out = tmp_path / "out"
    extra = {"fly": [], "deliver": ["--target", "100,0"], "monte": ["-n", "3", "-j", "1"]}[command]
    result = _run(command, CLV2, *extra, "-o", out)
    assert result.exit_code == 2, result.output
    assert _error_line(result) == f"{out}: cannot write into the output folder (No space left on device)"


def test_a_disk_filling_up_while_writing_names_the_file(tmp_path: Path, monkeypatch) -> None:
    import rocketsim.atomic as atomic

    if not Path("/proc/self/fd").is_dir():
        pytest.skip("needs /proc to tell which file is being written")
    real = os.fsync

    def fills_up(fd):  # the probe and the marker fit; the first results table does not
        if ".ascent.csv." in os.readlink(f"/proc/self/fd/{fd}"):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real(fd)

    monkeypatch.setattr(atomic.os, "fsync", fills_up)
    out = tmp_path / "out"
    result = _run("fly", CLV2, "-o", out)
    assert result.exit_code == 2, result.output
    line = _error_line(result)
    assert line == f"{out / 'ascent.csv'}: cannot write (No space left on device)"
    assert not list(out.glob(".*.tmp"))


def test_a_read_only_folder_is_exit_2(tmp_path: Path, monkeypatch) -> None:
    import tempfile

    out = tmp_path / "ro"
    out.mkdir()
    if os.geteuid() != 0:  # a real read-only folder (root may write anywhere)
        os.chmod(out, 0o555)
        try:
            result = _run("fly", CLV2, "-o", out)
        finally:
            os.chmod(out, 0o755)
        assert result.exit_code == 2 and "Permission denied" in _error_line(result)
    real = tempfile.mkstemp

    def read_only(*args, dir=None, **kwargs):  # what the OS says for a read-only mount
        if dir is not None and Path(dir) == out:
            raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(dir))
        return real(*args, dir=dir, **kwargs)

    monkeypatch.setattr(tempfile, "mkstemp", read_only)
    result = _run("fly", CLV2, "-o", out)
    assert result.exit_code == 2
    assert _error_line(result) == f"{out}: cannot write into the output folder (Read-only file system)"


def test_atmosphere_output_checked_before_reading_the_weather(tmp_path: Path, monkeypatch) -> None:
    import rocketsim.mission.atmosphere as build

    monkeypatch.setattr(build, "build_atmosphere_and_top", _never)
    blocker = tmp_path / "blocker"
    blocker.write_text("x")
    result = _run("atmosphere", CLV2, "-o", blocker / "table.csv")
    assert result.exit_code == 2 and _error_line(result).startswith(f"{blocker}: ")


_HOLDER = """
import sys, time
from rocketsim.output.folders import claim_folder
with claim_folder(sys.argv[1], "fly", sys.argv[2]):
    print("holding", flush=True)
    time.sleep(float(sys.argv[3]))
"""


def _console_script() -> list[str]:
    exe = Path(sys.executable).with_name("rocketsim")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "rocketsim.cli"]


def test_a_second_process_refuses_while_the_first_holds_the_folder(tmp_path: Path) -> None:
    out = tmp_path / "busy"
    holder = subprocess.Popen([sys.executable, "-c", _HOLDER, str(out), str(CLV2), "60"], stdout=subprocess.PIPE,
                              text=True)
    try:
        assert holder.stdout.readline().strip() == "holding"
        env = {**os.environ, **ENV}
        second = subprocess.run([*_console_script(), "fly", str(CLV2), "-o", str(out), "--force"],
                                capture_output=True, text=True, env=env, timeout=300)
        assert second.returncode == 2, second.stderr
        assert second.stderr.strip() == (f"{out}: is in use by another rocketsim run (rocketsim fly, pid {holder.pid}); "
                                         "two runs never write one folder at once: wait for it to finish or use another -o")
        assert not (out / "summary.json").exists()
    finally:
        holder.kill()
        holder.wait(timeout=30)
    third = subprocess.run([*_console_script(), "fly", str(CLV2), "-o", str(out), "-q"], capture_output=True, text=True,
                           env={**os.environ, **ENV}, timeout=300)
    assert third.returncode == 0, third.stderr  # the lock died with its holder
    assert (out / "summary.json").is_file()
