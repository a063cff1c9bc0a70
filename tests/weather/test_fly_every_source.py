"""CLV2 (missions/clv2s1_k660.toml) flies with an atmosphere from every
source, each built from the real samples in ``../shared/reference/weather/`` (or, where no
real sample holds the fields, from files written here in the reader's layout).

Each flight must land (``abort is None``) with an apogee within ±30 % of the ISA flight's
(about 3.6 km above the pad). Why that band: the K660 CLV2's apogee depends on the density
it climbs through and on the wind it weathercocks into. A real day's density differs from
ISA by some per cent (a warm Oklahoma morning, a pad a few hundred metres up: lower density,
higher apogee), and a 5–15 m/s wind tilts a 2-calibre-stable rocket off the rail so it loses
perhaps 5–20 % of its height. A reader with a units or sign fault (knots read as m/s, feet
as metres, density out by a factor, pressure in hPa) moves the apogee far more than 30 %,
or wrecks the flight, so the band catches faults without pinning one day's weather.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from rocketsim.atmosphere.rotated_pole import lltoeq
from rocketsim.flight.fly import fly
from rocketsim.flight.summary import flight_summary
from rocketsim.mission.loader import load_mission
from rocketsim.values.mission import Mission

APOGEE_BAND = 0.30


def _mission(repo: Path, folder: Path, atmosphere: str, site: tuple[float, float, float]) -> Mission:
    """CLV2 with its ``[atmosphere]`` table and launch site replaced."""
    text = (repo / "missions" / "clv2s1_k660.toml").read_text(encoding="utf-8")
    text, n_site = re.subn(r"^site = \{.*\}$", "site = {{ latitude = {}, longitude = {}, altitude = {} }}".format(*site),
                           text, flags=re.M)
    text, n_atm = re.subn(r'^\[atmosphere\]\nsource = "isa"\n', "[atmosphere]\n" + atmosphere.strip() + "\n",
                          text, flags=re.M)
    assert n_site == 1 and n_atm == 1, "clv2s1_k660.toml changed shape; update this test"
    path = folder / "mission.toml"
    path.write_text(text, encoding="utf-8")
    return load_mission(path)


def _toml_path(path: Path) -> str:
    return '"' + path.resolve().as_posix() + '"'


# ----------------------------------------------------------------------- Met Office NetCDF set
# The xconv layout of manual §2.1 (one variable per file, STASH attributes, rotated grid), as in
# tests/weather/test_metoffice.py; no real xconv file exists (reference README). Isothermal
# 275 K, winds from the south-west growing with height: a plausible UK day.

POLE = (37.5, 177.5)
GX = np.arange(358.0, 361.01, 0.5)
GY = np.arange(-2.0, 2.01, 0.5)
H_THETA = np.array([20.0, 200.0, 600.0, 1500.0, 3000.0, 5000.0])
H_RHO = np.array([10.0, 100.0, 400.0, 1000.0, 2200.0, 4000.0])
T_NC, R, G0 = 275.0, 287.05, 9.80665
SITE_ROTATED = (0.3, 359.7)


def _write_nc(path: Path, name: str, stash: int, data: np.ndarray, levels: np.ndarray | None) -> Path:
    import netCDF4

    with netCDF4.Dataset(path, "w") as ds:
        ds.createDimension("longitude", GX.size)
        ds.createDimension("latitude", GY.size)
        ds.createDimension("t", None)
        zname = "hybrid_ht" if levels is not None else "surface"
        zvals = levels if levels is not None else np.zeros(1)
        ds.createDimension(zname, zvals.size)
        z = ds.createVariable(zname, "f4", (zname,))
        z.units, z.positive = "m", "up"
        z[:] = zvals
        for cname, values in (("longitude", GX), ("latitude", GY)):
            c = ds.createVariable(cname, "f4", (cname,))
            c.units = "degrees"
            c[:] = values
        t = ds.createVariable("t", "f8", ("t",))
        t.units, t.calendar = "days since 2004-06-08 00:00:00", "gregorian"
        t[:] = [0.0, 0.25]
        rp = ds.createVariable("rotated_pole", "c")
        rp.grid_mapping_name = "rotated_latitude_longitude"
        rp.grid_north_pole_latitude, rp.grid_north_pole_longitude = POLE
        var = ds.createVariable(name, "f4", ("t", zname, "latitude", "longitude"))
        var.stash_model, var.stash_section, var.stash_item = 1, stash // 1000, stash % 1000
        var.grid_mapping = "rotated_pole"
        var[:] = data
    return path


def _field(profile: np.ndarray) -> np.ndarray:
    """(t, z, y, x): the same column everywhere, slightly different at the two times."""
    column = np.stack([profile, profile * 1.01])
    return np.broadcast_to(column[:, :, None, None], (2, profile.size, GY.size, GX.size)).copy()


def _metoffice_files(folder: Path) -> dict[str, Path]:
    p_s = 101000.0

    def pressure(h: np.ndarray) -> np.ndarray:
        return p_s * np.exp(-G0 * h / (R * T_NC))

    return {
        "u": _write_nc(folder / "u.nc", "u", 2, _field(3.0 + 0.003 * H_RHO), H_RHO),
        "v": _write_nc(folder / "v.nc", "v", 3, _field(4.0 + 0.002 * H_RHO), H_RHO),
        "p_rho": _write_nc(folder / "prho.nc", "p_rho", 407, _field(pressure(H_RHO)), H_RHO),
        "p_theta": _write_nc(folder / "ptheta.nc", "p_theta", 408, _field(pressure(H_THETA)), H_THETA),
        "p_surface": _write_nc(folder / "psurf.nc", "p_surface", 409, _field(np.array([p_s])), None),
        "temperature": _write_nc(folder / "temp.nc", "temperature", 16004, np.full((2, H_THETA.size, GY.size, GX.size), T_NC),
                                 H_THETA),
    }


# ----------------------------------------------------------------------- PP winds for COLPEX
# The PP samples hold no u/v wind (reference README), so u (STASH 2) and v (3) are written on
# the COLPEX grid, times and rho levels, as in tests/weather/test_pp.py.


def _write_pp(path: Path, fields: list[tuple[dict[str, float], np.ndarray]]) -> Path:
    from rocketsim.formats.pp import INT_WORDS, REAL_WORDS

    out = bytearray()
    for header, data in fields:
        ints = np.array([int(header.get(n, 0)) for n in INT_WORDS], dtype=">i4")
        reals = np.array([float(header.get(n, 0.0)) for n in REAL_WORDS], dtype=">f4")
        for record in (ints.tobytes() + reals.tobytes(), np.asarray(data, dtype=">f4").tobytes()):
            marker = np.array([len(record)], dtype=">i4").tobytes()
            out += marker + record + marker
    path.write_bytes(bytes(out))
    return path


def _colpex_winds(folder: Path, colpex, u: float, v: float) -> Path:
    out = []
    for f in (f for f in colpex if f.stash == 4):
        for stash, value in ((2, u), (3, v)):
            header = dict(f.header)
            header.update(LBUSER4=stash, LBFC=56 if stash == 2 else 57, BLEV=f.header["BRLEV"],
                          BHLEV=f.header["BHRLEV"], LBEXT=0, BZX=f.x[0] - 0.01, BDX=0.01,
                          BZY=f.y[0] - 0.01, BDY=0.01)
            out.append((header, np.full(f.data.shape, value)))
    return _write_pp(folder / "winds.pp", out)


# ----------------------------------------------------------------------- the sources

F214_ROWS = """altitude_ft,direction_deg,speed_kt,temperature_C
24000,280,55,-33
18000,275,45,-21
10000,270,30,-5
5000,260,22,4
2000,255,15,9
1000,250,12,11
0,240,8,13
"""


def _source(name: str, reference: Path, repo: Path, folder: Path) -> tuple[str, tuple[float, float, float]]:
    """``[atmosphere]`` body and (lat, lon, pad altitude ASL) of each source."""
    weather = reference / "weather"
    if name == "table":  # Met Office mesoscale forecast 2006-10-08 12 UTC, converted from CRS
        return f'source = "table"\nfile = {_toml_path(repo / "missions" / "atmospheres" / "2006100812.csv")}', \
            (52.175, 0.043, 0.0)
    if name == "f214":
        path = folder / "f214.csv"
        path.write_text(F214_ROWS, encoding="utf-8")
        return f'source = "f214"\nfile = {_toml_path(path)}', (52.5, -2.5, 0.0)
    if name == "sounding":  # Norman OK, surface row 966 hPa at 345 m
        path = weather / "soundings" / "uwyo_72357_OUN_2011-05-22_12Z.txt"
        return f'source = "sounding"\nfile = {_toml_path(path)}', (35.18, -97.44, 345.0)
    if name == "era5-old":  # grid 46–48 N, 8–10 E; 600–1000 hPa
        path = weather / "netcdf" / "era5_oldcds_bella_lui_2020-02-22.nc"
        return f'source = "era5"\nfile = {_toml_path(path)}\ntime = 2020-02-22T12:00:00', (46.75, 8.75, 500.0)
    if name == "era5-new":  # grid 36–42 N, 10–6 W, hourly 15–20 UTC; EuRoC at Constância
        path = weather / "netcdf" / "era5_newcds_euroc_2025-10-12.nc"
        return f'source = "era5"\nfile = {_toml_path(path)}\ntime = 2025-10-12T17:00:00', (39.47, -8.32, 80.0)
    if name == "pp":  # COLPEX (mid-Wales) θ and p on theta levels + winds written here
        from rocketsim.formats.pp import read_pp

        colpex_path = weather / "pp" / "small_colpex_theta_p_alt.pp"
        colpex = read_pp(colpex_path)
        winds = _colpex_winds(folder, colpex, 6.0, -2.0)
        lat, lon = lltoeq(colpex[0].y[41], colpex[0].x[41], *colpex[0].pole)
        files = ", ".join(_toml_path(p) for p in (colpex_path, winds))
        return f'source = "pp"\nfiles = [{files}]\ntime = 2009-09-09T22:10:00', (float(lat), float(lon), 407.62)
    if name == "metoffice":
        files = _metoffice_files(folder)
        lat, lon = lltoeq(*SITE_ROTATED, *POLE)
        body = ", ".join(f"{role} = {_toml_path(p)}" for role, p in files.items())
        return f'source = "metoffice"\ntime = 2004-06-08T03:00:00\nfiles = {{ {body} }}', (float(lat), float(lon), 0.0)
    raise AssertionError(name)


SOURCES = ["table", "f214", "sounding", "era5-old", "era5-new", "pp", "metoffice"]


@pytest.fixture(scope="module")
def isa_apogee(repo: Path) -> float:
    result = fly(load_mission(repo / "missions" / "clv2s1_k660.toml"))
    assert result.abort is None
    return flight_summary(result)["apogee"]["altitude_m"]


@pytest.mark.parametrize("name", SOURCES)
def test_clv2_flies_with_every_source(reference: Path, repo: Path, tmp_path: Path, isa_apogee: float,
                                      name: str) -> None:
    atmosphere, site = _source(name, reference, repo, tmp_path)
    mission = _mission(repo, tmp_path, atmosphere, site)
    assert mission.atmosphere.source == name.split("-")[0]
    result = fly(mission)
    assert result.abort is None, result.abort
    summary = flight_summary(result)
    apogee = summary["apogee"]["altitude_m"]
    assert abs(apogee / isa_apogee - 1.0) < APOGEE_BAND, (name, apogee, isa_apogee)
    # the flight used the source's air, not ISA: some wind moved the landing point off the
    # ISA flight's line (the ISA flight drifts only along its 90° rail bearing, y = 0)
    assert abs(summary["landing"]["y_m"]) > 1.0 or abs(summary["landing"]["x_m"] - summary["apogee"]["x_m"]) > 1.0
    assert summary["landing"]["time_s"] > summary["apogee"]["time_s"]


def test_isa_reference_flight(isa_apogee: float) -> None:
    # What the band is relative to: CLV2 on a K660 climbs to about 3.6 km (3604 m) in still
    # ISA air. This is a sanity band on the baseline only, not a physics check: the flight
    # model itself is checked against independent solutions in tests/flight (1-D point mass,
    # vacuum energy, terminal speed). The one hard bound by hand: no flight with drag can
    # beat the vacuum ceiling of the K660's impulse on the burnt-out rocket, (I/m_b)²/(2 g0)
    # (m ≥ m_b throughout, so v ≤ I/m_b), with I = 2437.4 N·s (crs/motors/motors_index.csv;
    # reference/motors/README.md: 2437) and m_b = 4.5255 kg (tests/cli/test_info_motors.py
    # hand sum) → (538.6 m/s)²/19.613 m/s² = 14.79 km.
    vacuum_ceiling = (2437.4 / 4.5255) ** 2 / (2 * 9.80665)
    assert vacuum_ceiling == pytest.approx(14790.0, rel=1e-3)
    assert isa_apogee < vacuum_ceiling
    assert 3000.0 < isa_apogee < 4200.0  # regression guard on the baseline (3604 m when written)
