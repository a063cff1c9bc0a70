"""``--strict`` (docs/commands.md): exit 5 on a safety warning (docs/safety.md), files still written;
notes that are not safety warnings (an ejection delay the motor does not list) pass."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]


def run(*args: str):
    return CliRunner().invoke(app, list(args), env={"COLUMNS": "120"})


def test_a_safety_warning_is_exit_5_with_the_files_written(tmp_path: Path) -> None:
    res = run("fly", str(REPO / "missions" / "blackstreak.toml"), "-o", str(tmp_path), "--strict", "--quiet")
    assert res.exit_code == 5
    codes = {w["code"] for w in json.loads((tmp_path / "summary.json").read_text())["warnings"]}
    assert "low_rail_exit_speed" in codes


def test_a_clean_flight_passes(tmp_path: Path) -> None:
    assert run("fly", str(REPO / "missions" / "clv2s1_k660.toml"), "-o", str(tmp_path), "--strict", "--quiet").exit_code == 0


def test_a_note_is_not_a_safety_warning(tmp_path: Path) -> None:
    sys.path.insert(0, str(REPO / "tests" / "staging"))
    from test_n_stages import MODEL_ROCKET

    mission = tmp_path / "model.toml"
    # 6 s: not among the C6's 0-3-5-7 s (a note); it fires 0.2 s after this rocket's apogee (its
    # optimum delay is 5.8 s), whereas 4 s would open it still climbing at 19 m/s (early_deployment).
    mission.write_text(MODEL_ROCKET.replace("delay = 5.0", "delay = 6.0") + "\n[safety]\nmax_landing_speed = 50.0\n")
    res = run("fly", str(mission), "-o", str(tmp_path / "out"), "--strict", "--json")
    summary = json.loads(res.stdout)
    assert [w["code"] for w in summary["warnings"]] == ["ejection_delay"]  # the only warning: a note
    assert res.exit_code == 0
