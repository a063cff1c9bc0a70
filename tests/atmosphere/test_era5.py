"""ERA5 pressure-level NetCDF, both CDS layouts (FORMATS.md §4.1; weather/README.md check
values): levels equal the file's own numbers, bilinear/time interpolation, refusals."""

from __future__ import annotations

from datetime import datetime, timezone
from pathlib import Path

import netCDF4
import numpy as np
import pytest

from rocketsim.atmosphere.isa import R_AIR, geometric_altitude, geopotential_altitude
from rocketsim.errors import InputError
from rocketsim.formats.era5 import read_era5
from rocketsim.values.mission import Site

OLD = "era5_oldcds_bella_lui_2020-02-22.nc"
NEW = "era5_newcds_euroc_2025-10-12.nc"


def _path(reference: Path, name: str) -> Path:
    return reference / "weather" / "netcdf" / name


def _at_pressure(table, pressure_pa: float) -> int:
    # each row's level is recovered from ρ R T = p
    p = table.density_kgm3 * R_AIR * table.temperature_K
    i = np.flatnonzero(np.isclose(p, pressure_pa, rtol=1e-9))
    assert len(i) == 1
    return int(i[0])


def test_old_layout_check_values(reference: Path) -> None:
    # weather/README.md: 46.75 N 8.75 E, 12 UTC, 850 hPa: z/g0 = 1599.4 m, T = 279.90 K,
    # u = 0.25, v = 0.09, ρ = 85000/(287.05 × 279.90) = 1.0579
    table = read_era5(_path(reference, OLD), datetime(2020, 2, 22, 12), Site(46.75, 8.75, 0.0))
    i = _at_pressure(table, 85000.0)
    assert float(geopotential_altitude(table.altitude_m[i])) == pytest.approx(1599.4, abs=0.05)
    assert table.altitude_m[i] == pytest.approx(float(geometric_altitude(1599.4)), abs=0.05)
    assert table.temperature_K[i] == pytest.approx(279.90, abs=0.005)
    assert table.wind_east_mps[i] == pytest.approx(0.25, abs=0.005)
    assert table.wind_north_mps[i] == pytest.approx(0.09, abs=0.005)
    assert table.density_kgm3[i] == pytest.approx(1.0579, abs=1e-4)
    assert len(table.altitude_m) == 14 and np.all(np.diff(table.altitude_m) > 0)


def _raw(path: Path, var: str, t: int, level: int, lat: int, lon: int) -> float:
    with netCDF4.Dataset(path) as ds:
        return float(ds[var][t, level, lat, lon])


def test_new_layout_grid_point_equals_file(reference: Path) -> None:
    path = _path(reference, NEW)
    # grid point latitude[10] = 39.5, longitude[6] = -8.5; valid_time[2] = 17 UTC; 700 hPa = level 11
    table = read_era5(path, datetime(2025, 10, 12, 17, tzinfo=timezone.utc), Site(39.5, -8.5, 0.0))
    i = _at_pressure(table, 70000.0)
    assert table.temperature_K[i] == pytest.approx(_raw(path, "t", 2, 11, 10, 6), rel=1e-6)
    assert table.wind_east_mps[i] == pytest.approx(_raw(path, "u", 2, 11, 10, 6), abs=1e-6)
    assert table.wind_north_mps[i] == pytest.approx(_raw(path, "v", 2, 11, 10, 6), abs=1e-6)
    assert table.altitude_m[i] == pytest.approx(float(geometric_altitude(_raw(path, "z", 2, 11, 10, 6) / 9.80665)))


def test_bilinear_and_time_interpolation(reference: Path) -> None:
    path = _path(reference, NEW)
    # halfway between lat 39.5/39.75, lon −8.5/−8.25, and 17:00/18:00: mean of 8 values
    table = read_era5(path, datetime(2025, 10, 12, 17, 30), Site(39.625, -8.375, 0.0))
    i = _at_pressure(table, 50000.0)  # level 15
    u = [_raw(path, "u", t, 15, la, lo) for t in (2, 3) for la in (9, 10) for lo in (6, 7)]
    assert table.wind_east_mps[i] == pytest.approx(np.mean(u), abs=1e-5)
    nearest = read_era5(path, datetime(2025, 10, 12, 17), Site(39.53, -8.47, 0.0), horizontal="nearest")
    assert nearest.wind_east_mps[_at_pressure(nearest, 50000.0)] == pytest.approx(_raw(path, "u", 2, 15, 10, 6))


def test_uneven_time_steps_old_file(reference: Path) -> None:
    path = _path(reference, OLD)  # times 00, 06, 12, 13, 18 UTC
    site = Site(46.75, 8.75, 0.0)
    a, b = (read_era5(path, datetime(2020, 2, 22, h), site) for h in (13, 18))
    mid = read_era5(path, datetime(2020, 2, 22, 15, 30), site)
    assert mid.temperature_K == pytest.approx(0.5 * (a.temperature_K + b.temperature_K))


def test_longitude_wrapped_into_file_range(reference: Path) -> None:
    path = _path(reference, OLD)
    a = read_era5(path, datetime(2020, 2, 22, 12), Site(46.75, 8.75, 0.0))
    b = read_era5(path, datetime(2020, 2, 22, 12), Site(46.75, 368.75, 0.0))
    np.testing.assert_allclose(a.as_matrix(), b.as_matrix())


def test_levels_below_site_dropped(reference: Path) -> None:
    table = read_era5(_path(reference, OLD), datetime(2020, 2, 22, 12), Site(46.75, 8.75, 1000.0))
    assert table.altitude_m[0] >= 1000.0 and len(table.altitude_m) == 10


@pytest.mark.parametrize(
    "time, site, message",
    [
        (datetime(2025, 10, 12, 20, 1), Site(39.5, -8.5), "outside the file's"),
        (datetime(2025, 10, 12, 14, 59), Site(39.5, -8.5), "outside the file's"),
        (datetime(2025, 10, 12, 17), Site(45.0, -8.5), "site latitude 45 is outside"),
        (datetime(2025, 10, 12, 17), Site(None, None), "latitude and longitude"),
        (datetime(2025, 10, 12, 17), Site(39.5, -8.5, 9000.0), "no pressure level above"),
    ],
)
def test_refusals(reference: Path, time: datetime, site: Site, message: str) -> None:
    with pytest.raises(InputError, match=message):
        read_era5(_path(reference, NEW), time, site)


def test_not_a_netcdf_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.nc"
    bad.write_text("hello")
    with pytest.raises(InputError, match="cannot open"):
        read_era5(bad, datetime(2020, 1, 1), Site(0.0, 0.0))


def _damaged(reference: Path, tmp_path: Path, damage) -> Path:
    path = tmp_path / "damaged.nc"
    path.write_bytes(_path(reference, OLD).read_bytes())
    with netCDF4.Dataset(path, "a") as ds:
        damage(ds)
    return path


@pytest.mark.parametrize(
    "damage",
    [
        lambda ds: ds["time"].delncattr("units"),  # AttributeError inside netCDF4
        lambda ds: ds["time"].setncattr("units", "parsecs"),  # ValueError from date2num
        lambda ds: ds["time"].setncattr("calendar", "martian"),  # ValueError: unknown calendar
        lambda ds: ds["level"].setncattr("units", np.array([1, 2])),  # TypeError: unhashable
    ],
    ids=["time-no-units", "time-bad-units", "bad-calendar", "level-units-array"],
)
def test_damaged_file_is_an_input_error(reference: Path, tmp_path: Path, damage) -> None:
    path = _damaged(reference, tmp_path, damage)
    with pytest.raises(InputError) as info:
        read_era5(path, datetime(2020, 2, 22, 12), Site(46.4, 7.0))
    assert info.value.problems[0].source == str(path)
