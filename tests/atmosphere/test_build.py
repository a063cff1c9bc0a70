"""build_atmosphere: the literal registry, ISA continuation above/below a source, the
constant wind, and errors naming the mission key."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import numpy as np
import pytest

from rocketsim.mission.atmosphere import BUILDERS, build_atmosphere, extend_table
from rocketsim.atmosphere.isa import isa
from rocketsim.errors import InputError
from rocketsim.values.mission import AtmosphereSpec, ConstantWind, Site

KLOB1 = Path(__file__).resolve().parents[2] / "missions" / "atmospheres" / "klob1.csv"
NW02 = KLOB1.with_name("wpNWsterly02.csv")


def test_registry_is_a_literal_dict_of_the_sources() -> None:
    assert {"isa", "table", "f214", "sounding", "era5"} <= set(BUILDERS)


def test_unknown_source() -> None:
    with pytest.raises(InputError, match=r"mission.toml: atmosphere.source: unknown source 'gfs'"):
        build_atmosphere(AtmosphereSpec(source="gfs"), Site())


@pytest.mark.parametrize("source", ["table", "f214", "sounding", "era5"])
def test_missing_file(source: str) -> None:
    with pytest.raises(InputError, match="m.toml: atmosphere.file: source"):
        build_atmosphere(AtmosphereSpec(source=source), Site(52.0, 0.0), "m.toml")


def test_era5_needs_site_and_time(tmp_path: Path) -> None:
    spec = AtmosphereSpec(source="era5", file=tmp_path / "x.nc")
    with pytest.raises(InputError, match="launch.site"):
        build_atmosphere(spec, Site())
    with pytest.raises(InputError, match="atmosphere.time"):
        build_atmosphere(spec, Site(52.0, 0.0))


def test_isa_source_and_constant_wind() -> None:
    table = build_atmosphere(AtmosphereSpec(wind=ConstantWind(speed=5.0, from_deg=270.0)), Site(altitude=120.0))
    assert table.altitude_m[0] <= 120.0 and table.altitude_m[-1] == 86000.0
    # FROM 270° → the air moves east
    assert np.allclose(table.wind_east_mps, 5.0) and np.allclose(table.wind_north_mps, 0.0, atol=1e-12)
    assert table.density_kgm3[0] == pytest.approx(1.225, rel=1e-5)


def test_table_source_extended_to_86_km_smoothly() -> None:
    table = build_atmosphere(AtmosphereSpec(source="table", file=KLOB1), Site())
    top = int(np.flatnonzero(table.altitude_m == 7317.12)[0])
    assert table.altitude_m[-1] == 86000.0 and np.all(np.diff(table.altitude_m) > 0)
    # wind held at the top row
    assert np.all(table.wind_east_mps[top:] == table.wind_east_mps[top])
    assert np.all(table.wind_north_mps[top:] == table.wind_north_mps[top])
    # temperature and density continuous: the first extension row differs by little more
    # than ISA does over one 200 m step (lapse 6.5 K/km; density scale height ~7 km)
    dt = abs(table.temperature_K[top + 1] - table.temperature_K[top])
    assert dt < 2.0
    drho = table.density_kgm3[top + 1] / table.density_kgm3[top]
    assert 0.96 < drho < 1.0
    # the offset tapers away: 5 km above the top the temperature is ISA again
    z = table.altitude_m[-10:]
    assert table.temperature_K[-10:] == pytest.approx(isa(z)[0])
    assert np.all(np.diff(table.density_kgm3) < 0)


def test_extension_below_first_row_to_the_site() -> None:
    table = build_atmosphere(AtmosphereSpec(source="table", file=NW02), Site(altitude=0.0))
    assert table.altitude_m[0] == 0.0
    first = int(np.flatnonzero(table.altitude_m == 304.88)[0])
    assert table.wind_east_mps[0] == table.wind_east_mps[first]
    assert table.density_kgm3[0] > table.density_kgm3[first]
    assert table.temperature_K[0] == pytest.approx(table.temperature_K[first] + 0.0065 * 304.88, abs=0.01)


def test_extend_table_keeps_a_full_table() -> None:
    full = build_atmosphere(AtmosphereSpec(), Site())
    again = extend_table(full, 0.0)
    np.testing.assert_array_equal(again.as_matrix(), full.as_matrix())


def test_f214_sounding_era5_through_build(reference: Path, tmp_path: Path) -> None:
    form = tmp_path / "f214.csv"
    form.write_text("altitude_ft,direction_deg,speed_kt,temperature_C\n0,340,0,12\n24000,330,25,-28\n")
    f214 = build_atmosphere(AtmosphereSpec(source="f214", file=form), Site())
    sounding = build_atmosphere(
        AtmosphereSpec(source="sounding", file=reference / "weather" / "soundings" / "uwyo_72357_OUN_2011-05-22_12Z.txt"),
        Site(altitude=357.0),
    )
    era5 = build_atmosphere(
        AtmosphereSpec(source="era5", file=reference / "weather" / "netcdf" / "era5_oldcds_bella_lui_2020-02-22.nc",
                       time=datetime(2020, 2, 22, 12)),
        Site(46.75, 8.75, 1000.0),
    )
    for table in (f214, sounding, era5):
        assert table.altitude_m[-1] == 86000.0 and np.all(np.diff(table.altitude_m) > 0)
        assert np.all(np.isfinite(table.as_matrix())) and np.all(table.density_kgm3 > 0)
    assert era5.altitude_m[0] == 1000.0
