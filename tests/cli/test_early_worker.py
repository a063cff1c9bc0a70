"""``rocketsim fly`` forks its figure helper in the entry point, before typer loads.

Checked: which command lines start it; that a helper nobody takes is stopped; and, through
the real entry point in a subprocess, that a fly with the early helper writes every figure
as a whole PNG, and that a command line which fails before flying leaves with its own exit
code and no helper behind.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from rocketsim.cli import early_worker

REPO = Path(__file__).resolve().parents[2]
CLV2 = REPO / "missions" / "clv2s1_k660.toml"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(("argv", "wanted"), [
    (["fly", "m.toml"], True),
    (["fly"], True),
    (["fly", "m.toml", "--help"], False),
    (["fly", "-h"], False),
    (["monte", "m.toml"], False),
    ([], False),
])
def test_only_a_fly_that_will_draw_starts_the_helper(argv, wanted) -> None:
    assert early_worker.wants_early_worker(argv) is wanted


def test_a_helper_nobody_takes_is_stopped() -> None:
    early_worker.start_for(["fly", "m.toml"])
    pid = early_worker._started[0]._pid
    assert pid is not None
    early_worker.discard()
    assert early_worker.take() is None
    with pytest.raises(ChildProcessError):  # reaped: no zombie left
        os.waitpid(pid, os.WNOHANG)


def _entry(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, "-m", "rocketsim.cli", *args], capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=600)


def test_a_fly_through_the_entry_point_writes_every_figure_whole(tmp_path: Path) -> None:
    done = _entry("fly", str(CLV2), "-o", str(tmp_path / "out"), "-q", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    for name in ("trajectory.png", "flight.png"):
        data = (tmp_path / "out" / name).read_bytes()
        assert data.startswith(PNG_SIGNATURE) and data.rstrip().endswith(b"IEND\xaeB`\x82")
    assert b"data:image/png;base64," in (tmp_path / "out" / "report.html").read_bytes()


def _processes_naming(text: str) -> list[int]:
    """Pids of the processes whose command line contains ``text`` (forked helpers keep
    their parent's command line)."""
    out = []
    for folder in Path("/proc").glob("[0-9]*"):
        try:
            if text in folder.joinpath("cmdline").read_bytes().decode(errors="replace"):
                out.append(int(folder.name))
        except OSError:  # gone meanwhile
            continue
    return out


@pytest.mark.skipif(not Path("/proc/self/cmdline").exists(), reason="needs /proc to list processes")
def test_a_fly_that_fails_before_flying_leaves_no_helper(tmp_path: Path) -> None:
    missing = tmp_path / "missing.toml"
    done = _entry("fly", str(missing), "-o", str(tmp_path / "out"), cwd=tmp_path)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "missing.toml" in done.stderr
    time.sleep(0.6)  # the helper's second process checks for its parent four times a second
    assert _processes_naming(str(missing)) == []
