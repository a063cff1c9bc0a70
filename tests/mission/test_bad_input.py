"""The bad-input corpus: every broken mission gives exit code 2 and one clean line per problem.

Each ``corpus/*.toml`` starts with comment lines the test reads:

* ``# expect: <key path>`` (or ``# expect: line N``), one per problem the loader must
  report; a file with several of them must produce at least that many lines;
* ``# expect-message: <text>`` (optional): text that must appear on the expected line;
* ``# bug: <what is wrong>`` (optional): a known loader bug; the case is a strict xfail
  so that it turns red once the loader is fixed and the marker can go.

docs/commands.md ("Exit codes"): ``mission.toml: rocket.parts[3].span: must be > 0, got -0.1``,
never a traceback.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

CORPUS = Path(__file__).parent / "corpus"
FILES = sorted(CORPUS.glob("*.toml"))

# A key path as the loader writes it: dotted names with optional [i] indices.
KEY_PATH = r"[A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])*(?:\.[A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])*)*"


@dataclass
class Case:
    path: Path
    expects: list[str]
    message: str | None
    bug: str | None
    command: str = "info"  # a design without a motor is valid for info (the dry rocket), not for fly


def read_case(path: Path) -> Case:
    expects: list[str] = []
    message = bug = None
    command = "info"
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        text = line[1:].strip()
        if text.startswith("expect:"):
            expects.append(text.removeprefix("expect:").strip())
        elif text.startswith("expect-message:"):
            message = text.removeprefix("expect-message:").strip()
        elif text.startswith("bug:"):
            bug = text.removeprefix("bug:").strip()
        elif text.startswith("command:"):
            command = text.removeprefix("command:").strip()
    return Case(path, expects, message, bug, command)


CASES = [read_case(f) for f in FILES]


def _param(case: Case):
    marks = [pytest.mark.xfail(strict=True, reason=f"loader bug: {case.bug}")] if case.bug else []
    return pytest.param(case, id=case.path.stem, marks=marks)


def run_info(path: Path, command: str = "info", out: Path | None = None):
    runner = CliRunner()
    extra = ["-o", str(out)] if command != "info" and out is not None else []
    return runner.invoke(app, [command, str(path), *extra], env={"COLUMNS": "200"})


def line_regex(name: str) -> re.Pattern[str]:
    return re.compile(rf"^{re.escape(name)}: (?:line \d+|{KEY_PATH}): \S.*$")


def test_corpus_is_big_enough_and_documented():
    assert len(FILES) >= 30
    readme = (CORPUS / "README.md").read_text(encoding="utf-8")
    for case in CASES:
        assert case.expects, f"{case.path.name} has no '# expect:' line"
        assert f"`{case.path.name}`" in readme, f"{case.path.name} missing from corpus/README.md"
    multi = [c for c in CASES if len(c.expects) >= 3 and not c.bug]
    assert len(multi) >= 2, "need at least two working files with 3+ problems"


@pytest.mark.parametrize("case", [_param(c) for c in CASES])
def test_broken_mission_exit_2_one_line_per_problem(case: Case, tmp_path: Path):
    result = run_info(case.path, case.command, tmp_path / "out")
    everything = result.stdout + result.stderr
    assert "Traceback" not in everything
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert result.exit_code == 2, f"exit {result.exit_code}; output:\n{everything}"
    lines = [ln for ln in result.stderr.splitlines() if ln.strip()]
    assert lines, "no error line on stderr"
    pattern = line_regex(case.path.name)
    for ln in lines:
        assert pattern.match(ln), f"badly formed error line: {ln!r}"
    wheres = [ln[len(case.path.name) + 2:].split(": ", 1)[0] for ln in lines]
    for expected in case.expects:
        assert expected in wheres, f"expected key path {expected!r} not among {wheres}"
    assert len(lines) >= len(case.expects)
    if case.message:
        first = lines[wheres.index(case.expects[0])]
        assert case.message in first, f"{case.message!r} not in {first!r}"


def test_several_problems_all_reported():
    """Two corpus files with four and five faults: every one is a line of its own."""
    for stem, count in (("multi_schema_five", 5), ("multi_physics_four", 4)):
        result = run_info(CORPUS / f"{stem}.toml")
        assert result.exit_code == 2
        lines = [ln for ln in result.stderr.splitlines() if ln.strip()]
        assert len(lines) == count, lines
        assert len(set(lines)) == count


def test_syntax_error_line_is_the_faulty_line():
    """The duplicate rail_length is on the line the message names."""
    path = CORPUS / "syntax_duplicate_key.toml"
    result = run_info(path)
    n = int(re.search(r": line (\d+):", result.stderr).group(1))
    assert path.read_text().splitlines()[n - 1].startswith("rail_length = 3.0")


def test_missing_mission_file_is_exit_2(tmp_path):
    result = run_info(tmp_path / "nope.toml")
    assert result.exit_code == 2
    assert result.stderr.startswith("nope.toml: ")
    assert "Traceback" not in result.stdout + result.stderr


def test_bound_message_names_the_value():
    """The example of docs/commands.md ("Exit codes"): ``rocket.parts[3].span: must be > 0, got -0.1``."""
    result = run_info(CORPUS / "geometry_negative_span.toml")
    assert "rocket.parts[2].span: must be > 0, got -0.08" in result.stderr


def test_unknown_motor_suggests_motors():
    result = run_info(CORPUS / "motor_unknown_name.toml")
    line = next(ln for ln in result.stderr.splitlines() if "rocket.motor.name" in ln)
    assert "did you mean" in line and re.search(r"\bK\d+", line.split("did you mean", 1)[1])


def test_real_console_script_prints_no_traceback():
    """The installed ``rocketsim`` script, as a user runs it: exit 2, the lines, no traceback."""
    exe = shutil.which("rocketsim", path=str(Path(sys.executable).parent)) or shutil.which("rocketsim")
    if exe is None:
        pytest.skip("rocketsim console script not installed")
    path = CORPUS / "multi_physics_four.toml"
    env = {**os.environ, "COLUMNS": "200"}
    env.pop("ROCKETSIM_DEBUG", None)
    proc = subprocess.run([exe, "info", str(path)], capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 4
    assert all(line_regex(path.name).match(ln) for ln in lines), lines
