"""``write_fly_outputs``: a library user gets the folder ``rocketsim fly`` writes, in one call."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission
from rocketsim.output.fly_folder import write_fly_outputs
from rocketsim.output.folders import LOCK_NAME, MARKER_NAME
from rocketsim.output.plot_worker import PlotWorker

PNG = b"\x89PNG\r\n\x1a\n"
#: The CLI's folder bookkeeping (docs/outputs.md), not results.
BOOKKEEPING = {MARKER_NAME, LOCK_NAME}


def _files(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if p.name not in BOOKKEEPING}


@pytest.mark.parametrize("name", ["clv2s1_k660", "camdart"])
@pytest.mark.parametrize("helper", [False, True], ids=["here", "plot-worker"])
def test_library_folder_is_the_cli_folder(repo: Path, tmp_path: Path, name: str, helper: bool) -> None:
    mission_file = repo / "missions" / f"{name}.toml"
    cli_dir, lib_dir = tmp_path / "cli", tmp_path / "lib"
    ran = CliRunner().invoke(app, ["fly", str(mission_file), "-o", str(cli_dir), "--quiet"])
    assert ran.exit_code == 0, ran.output

    mission = load_mission(mission_file)
    seen: list[dict] = []
    if helper:
        with PlotWorker() as plots:
            summary, written = write_fly_outputs(fly(mission), mission, lib_dir, plots=plots, on_summary=seen.append)
    else:
        summary, written = write_fly_outputs(fly(mission), mission, lib_dir, on_summary=seen.append)

    assert _files(lib_dir) == _files(cli_dir)
    assert {p.name for p in written} == _files(cli_dir)  # every file written is returned
    assert {"summary.json", "trajectory.png", "flight.png", "report.html", "flight.kml"} <= _files(lib_dir)
    on_disk = json.loads((lib_dir / "summary.json").read_text(encoding="utf-8"))
    assert on_disk == json.loads((cli_dir / "summary.json").read_text(encoding="utf-8"))
    assert seen == [summary] and json.loads(json.dumps(summary)) == on_disk
    for csv_file in sorted(lib_dir.glob("*.csv")):  # the tables, byte for byte
        assert csv_file.read_bytes() == (cli_dir / csv_file.name).read_bytes(), csv_file.name
    for png in ("trajectory.png", "flight.png"):
        assert (lib_dir / png).read_bytes()[:8] == PNG
    assert "data:image/png;base64,iVBOR" in (lib_dir / "report.html").read_text(encoding="utf-8")
