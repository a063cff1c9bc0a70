"""Truncated NetCDF weather files are refused, not read as complete.

netCDF-C opens a classic-format (NetCDF-3) file whose data section was cut short and
returns fill values for the missing bytes: a cut ERA5 download flew as a "complete"
atmosphere with a landing 330 m off. :mod:`rocketsim.formats.netcdf_check` compares the
file's size with what its header declares (NetCDF classic format specification; HDF5
superblock end-of-file address). Checked here:

* files this test writes with netCDF4 in every format (CDF-1, CDF-2, CDF-5, NetCDF-4,
  NetCDF-4 classic), with record and fixed variables: complete → accepted; one data byte
  missing → refused; only trailing pad bytes missing → accepted (the spec pads to 4 bytes);
* the reference ERA5 files (old CDS NetCDF-3, new CDS NetCDF-4): a mission flies them whole,
  and a cut copy is exit 2 with one line naming the file, through ``rocketsim atmosphere``;
* the Met Office reader refuses a cut file naming its role.
"""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import netCDF4
import numpy as np
import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.errors import InputError
from rocketsim.formats.netcdf_check import check_complete, is_complete

REPO = Path(__file__).resolve().parents[2]
FORMATS = ["NETCDF3_CLASSIC", "NETCDF3_64BIT_OFFSET", "NETCDF3_64BIT_DATA", "NETCDF4", "NETCDF4_CLASSIC"]


def _write(path: Path, fmt: str, last: str) -> Path:
    """A small file: a fixed variable, and record variables; ``last`` picks the record
    variable written last in each record ("f8": no padding; "i2": 2 pad bytes per record)."""
    with netCDF4.Dataset(path, "w", format=fmt) as ds:
        ds.createDimension("time", None)
        ds.createDimension("level", 4)
        ds.title = "rocketsim truncation test"
        z = ds.createVariable("level", "f4", ("level",))
        z[:] = [1000.0, 850.0, 700.0, 500.0]
        t = ds.createVariable("t", "f8", ("time", "level"))
        t[:] = np.full((6, 4), 288.0)
        tail = ds.createVariable("tail", last, ("time",))
        tail[:] = np.arange(6)
    return path


def _cut(path: Path, drop: int) -> Path:
    data = path.read_bytes()
    cut = path.with_name(f"cut{drop}_{path.name}")
    cut.write_bytes(data[: len(data) - drop])
    return cut


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("last", ["f8", "i2"])
def test_written_files_pass_whole_and_fail_cut(tmp_path: Path, fmt: str, last: str) -> None:
    path = _write(tmp_path / f"{fmt}_{last}.nc", fmt, last)
    check_complete(path)  # the whole file
    classic = fmt.startswith("NETCDF3")
    # One record's last value: 8 bytes (f8) or 2 value bytes + 2 pad bytes (i2, classic).
    data_bytes = 8 if last == "f8" or not classic else 4
    missing_data = _cut(path, data_bytes)
    with pytest.raises(InputError, match="is truncated") as info:
        check_complete(missing_data, "weather.nc", "atmosphere.file")
    (problem,) = info.value.problems
    assert (problem.source, problem.where) == ("weather.nc", "atmosphere.file")
    assert f"has {missing_data.stat().st_size:,}" in problem.message
    assert not is_complete(_cut(path, path.stat().st_size // 2))  # half a download
    if classic and last == "i2":
        assert is_complete(_cut(path, 2))  # only the final record's 2 pad bytes: every value is there
        with netCDF4.Dataset(_cut(path, 2)) as ds:
            assert list(ds["tail"][:]) == list(range(6))


def test_not_netcdf_is_left_to_the_reader(tmp_path: Path) -> None:
    text = tmp_path / "notes.txt"
    text.write_text("CDX hello")
    assert is_complete(text) and is_complete(tmp_path / "absent.nc")


def _era5_mission(folder: Path, nc: Path, lat: float, lon: float, when: str) -> Path:
    text = (REPO / "missions" / "clv2s1_k660.toml").read_text(encoding="utf-8")
    text = text.replace('[atmosphere]\nsource = "isa"\n',
                        f'[atmosphere]\nsource = "era5"\nfile = "{nc.as_posix()}"\ntime = {when}\n')
    text = text.replace("site = { latitude = 52.175, longitude = 0.043, altitude = 0.0 }",
                        f"site = {{ latitude = {lat}, longitude = {lon}, altitude = 0.0 }}")
    path = folder / f"m_{nc.stem}.toml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("name, lat, lon, when", [
    ("era5_oldcds_bella_lui_2020-02-22.nc", 46.75, 8.75, "2020-02-22T12:00:00"),  # NetCDF-3, 64-bit offset
    ("era5_newcds_euroc_2025-10-12.nc", 39.5, -8.5, "2025-10-12T17:00:00"),       # NetCDF-4 (HDF5)
])
def test_a_cut_era5_download_is_exit_2_naming_the_file(reference: Path, tmp_path: Path, name: str, lat: float,
                                                       lon: float, when: str) -> None:
    whole = tmp_path / name
    whole.write_bytes((reference / "weather" / "netcdf" / name).read_bytes())
    runner = CliRunner()
    ok = runner.invoke(app, ["atmosphere", str(_era5_mission(tmp_path, whole, lat, lon, when)), "-o",
                             str(tmp_path / "ok" / "t.csv"), "-q"])
    assert ok.exit_code == 0, ok.output
    # Cut in the data (the last 1000 bytes): before, the old-CDS file read as complete.
    cut = _cut(whole, 1000)
    bad = runner.invoke(app, ["atmosphere", str(_era5_mission(tmp_path, cut, lat, lon, when)), "-o",
                              str(tmp_path / "bad" / "t.csv")])
    assert bad.exit_code == 2, bad.output
    lines = bad.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{cut}: is truncated: the NetCDF") and "Traceback" not in bad.output
    assert not (tmp_path / "bad" / "t.csv").exists()


def test_the_met_office_reader_refuses_a_cut_file(reference: Path, tmp_path: Path) -> None:
    from rocketsim.formats.metoffice import ROLE_STASH, read_metoffice
    from rocketsim.values.mission import Site

    cut = _cut(_copy(reference, tmp_path, "hybrid_height.nc"), 5000)  # NetCDF-4 (HDF5), 5 kB short
    files = {role: cut for role in ROLE_STASH if role != "orography"}
    with pytest.raises(InputError) as info:
        read_metoffice(files, datetime(2009, 9, 9, 22), Site(52.4, -3.1, 0.0))
    (problem,) = info.value.problems
    assert problem.source == cut.name and problem.where == next(iter(files)) and "is truncated" in problem.message


def _copy(reference: Path, folder: Path, name: str) -> Path:
    target = folder / name
    target.write_bytes((reference / "weather" / "netcdf" / name).read_bytes())
    return target
