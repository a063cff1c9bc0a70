"""Ctrl-C during ``rocketsim monte -j 1``: exit 130, every finished run kept.

A real process gets a real SIGINT, as a terminal sends it: the runs fly in that process (the
serial runner), where a KeyboardInterrupt raised inside the compiled kernel used to surface
as ``SystemError: CPUDispatcher(...)``, be recorded as a failed run, and the runs went on
to exit 0. Now:

* the process exits 130 and says how to continue;
* runs.csv holds only complete rows, none "failed" (no interruption is a failure), and
  they are exactly the rows an uninterrupted run writes for those indices;
* while it runs, a second ``monte`` into the same folder refuses (the folder is locked);
* the folder's marker says the Monte Carlo is unfinished, so a fresh run refuses to
  replace it, and ``--resume`` completes it to the same bytes as an uninterrupted run.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
MISSION = REPO / "missions" / "clv2s1_k660.toml"


def _cli() -> list[str]:
    exe = Path(sys.executable).with_name("rocketsim")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "rocketsim.cli"]


def _rows(path: Path) -> list[str]:
    return path.read_text(encoding="utf-8").splitlines()[1:] if path.exists() else []


def test_sigint_stops_a_single_process_run_keeping_every_finished_run(tmp_path: Path) -> None:
    out = tmp_path / "mc"
    runs = out / "runs.csv"
    env = {**os.environ, "COLUMNS": "200"}
    env.pop("ROCKETSIM_DEBUG", None)
    args = [*_cli(), "monte", str(MISSION), "-n", "100000", "-j", "1", "--seed", "7", "-o", str(out)]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        deadline = time.monotonic() + 240
        while len(_rows(runs)) < 20:  # wait until finished runs are on disk
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no rows after 240 s"
            time.sleep(0.1)
        second = CliRunner().invoke(app, ["monte", str(MISSION), "-n", "5", "-o", str(out), "--force"])
        assert second.exit_code == 2 and "in use by another rocketsim run" in second.stderr
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and "SystemError" not in stderr
    assert "continue with --resume --seed 7" in stderr
    kept = _rows(runs)
    assert 20 <= len(kept) < 100000
    assert all(row.split(",")[2] == "ok" for row in kept)  # no run recorded as failed by the interruption
    assert [int(row.split(",", 1)[0]) for row in kept] == list(range(len(kept)))  # complete rows 0…k−1
    marker = json.loads((out / ".rocketsim.json").read_text())
    assert marker["command"] == "monte" and marker["complete"] is False
    assert marker["details"]["finished"] == len(kept)

    runner = CliRunner()
    fresh = runner.invoke(app, ["monte", str(MISSION), "-n", "10", "-j", "1", "--seed", "7", "-o", str(out)])
    assert fresh.exit_code == 2 and "interrupted Monte Carlo" in fresh.stderr
    n = len(kept) + 3
    resumed = runner.invoke(app, ["monte", str(MISSION), "-n", str(n), "-j", "1", "--resume", "-o", str(out), "-q"])
    assert resumed.exit_code == 0, resumed.output
    reference = runner.invoke(app, ["monte", str(MISSION), "-n", str(n), "-j", "1", "--seed", "7",
                                    "-o", str(tmp_path / "ref"), "-q"])
    assert reference.exit_code == 0
    assert runs.read_text() == (tmp_path / "ref" / "runs.csv").read_text()  # the kept rows were intact
    assert json.loads((out / ".rocketsim.json").read_text())["complete"] is True


def test_an_interrupt_inside_the_kernel_is_never_a_failed_run(prepared, model) -> None:
    """The SystemError numba raises for a KeyboardInterrupt inside compiled code is an interruption."""
    import pytest

    from rocketsim.monte import runner as runner_mod

    def interrupted_in_kernel(*args, **kwargs):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise SystemError("CPUDispatcher(<function rhs>) returned a result with an exception set") from exc

    job = runner_mod.RunJob(prepared, model, 1, runner_mod.leg_names(prepared), False)
    original = runner_mod.fly
    try:
        runner_mod.fly = interrupted_in_kernel
        with pytest.raises(KeyboardInterrupt):
            job.run(3)
    finally:
        runner_mod.fly = original
    assert runner_mod.interrupted_by(SystemError("x")) is False
    assert job.run(3)[2] == "ok"  # a normal run still flies
