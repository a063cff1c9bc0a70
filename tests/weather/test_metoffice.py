"""xconv-layout Met Office NetCDF (manual §2.1) → atmosphere table, on files written here
with analytic fields (isothermal, so the hydrostatic heights are exact; linear in x, y and
time, so bilinear and time interpolation are exact). The isothermal pressures fix
geopotential heights H_THETA/H_RHO above the model surface; the expected geometric
altitudes come from z = r0·H/(r0 − H) (FORMATS §4.5), computed here."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import netCDF4
import numpy as np
import pytest

from rocketsim.atmosphere.rotated_pole import lltoeq, wind_rotation_coefficients
from rocketsim.errors import InputError
from rocketsim.formats.metoffice import read_metoffice
from rocketsim.values.mission import Site

R, G0, T_ISO = 287.05, 9.80665, 280.0
R0 = 6_356_766.0  # m, USSA-1976 Earth radius for geopotential height
POLE = (37.5, 177.5)
X = np.arange(358.0, 361.01, 0.5)  # rotated longitudes
Y = np.arange(-2.0, 2.01, 0.5)  # rotated latitudes
DAYS = np.array([0.0, 0.25])  # 00 and 06 UTC on 2004-06-08
H_THETA = np.array([100.0, 500.0, 1500.0])  # m above the surface
H_RHO = np.array([50.0, 300.0, 1000.0])
PS = np.array([100000.0, 101000.0])  # surface pressure at the two times, Pa
SITE_ROT = (0.3, 359.7)
PAD = 120.0
STASH = {"u": 2, "v": 3, "p_rho": 407, "p_theta": 408, "p_surface": 409, "temperature": 16004, "orography": 33}


def _write(path: Path, role: str, data: np.ndarray, zname: str | None, zvals: np.ndarray | None,
           pole: bool = True, sigma: np.ndarray | None = None, xy: tuple[str, str] = ("longitude", "latitude"),
           stash: int | None = None) -> Path:
    """One xconv-style file: dims (t, z, y, x), STASH attributes, rotated coordinates."""
    with netCDF4.Dataset(path, "w") as ds:
        xname, yname = xy
        ds.createDimension(xname, X.size)
        ds.createDimension(yname, Y.size)
        ds.createDimension("t", None)
        dims = ["t"]
        if zname is not None:
            ds.createDimension(zname, zvals.size)
            zc = ds.createVariable(zname, "f4", (zname,))
            zc.units, zc.positive = "m", "up"
            zc[:] = zvals
            dims.append(zname)
            if sigma is not None:
                s = ds.createVariable("sigma", "f4", (zname,))
                s[:] = sigma
        dims += [yname, xname]
        xc = ds.createVariable(xname, "f4", (xname,))
        xc.units = "degrees"
        xc[:] = X
        yc = ds.createVariable(yname, "f4", (yname,))
        yc.units = "degrees"
        yc[:] = Y
        tc = ds.createVariable("t", "f8", ("t",))
        tc.units, tc.calendar = "days since 2004-06-08 00:00:00", "gregorian"
        tc[:] = DAYS[: data.shape[0]]
        var = ds.createVariable(role, "f4", tuple(dims), fill_value=np.float32(-1.0e30))
        code = STASH[role] if stash is None else stash
        var.stash_model, var.stash_section, var.stash_item = 1, code // 1000, code % 1000
        if pole:
            rp = ds.createVariable("rotated_pole", "c")
            rp.grid_mapping_name = "rotated_latitude_longitude"
            rp.grid_north_pole_latitude, rp.grid_north_pole_longitude = POLE
            var.grid_mapping = "rotated_pole"
        var[:] = data if zname is not None else data[:, 0]
    return path


def _grids() -> tuple[np.ndarray, np.ndarray]:
    xx, yy = np.meshgrid(X, Y)  # (y, x)
    return xx, yy


def _u(k: int, h: np.ndarray) -> np.ndarray:
    xx, _ = _grids()
    return (5.0 + 2.0 * (xx - 359.0) + 2.0 * k)[None] + 0.01 * h[:, None, None]


def _v(k: int, h: np.ndarray) -> np.ndarray:
    _, yy = _grids()
    return (-2.0 + yy - 1.0 * k)[None] + 0.0 * h[:, None, None]


def _pressure(h: np.ndarray) -> np.ndarray:
    """(t, z, y, x) isothermal pressure at heights h above the surface."""
    p = PS[:, None] * np.exp(-G0 * h[None, :] / (R * T_ISO))
    return np.broadcast_to(p[:, :, None, None], (2, h.size, Y.size, X.size)).copy()


def _write_set(tmp: Path, pole: bool = True, sigma: bool = False) -> dict[str, Path]:
    s_theta = np.array([0.99, 0.9, 0.5]) if sigma else None
    s_rho = np.array([0.995, 0.95, 0.7]) if sigma else None
    files = {
        "u": _write(tmp / "u.nc", "u", np.stack([_u(k, H_RHO) for k in range(2)]), "hybrid_ht_1", H_RHO,
                    pole, s_rho),
        "v": _write(tmp / "v.nc", "v", np.stack([_v(k, H_RHO) for k in range(2)]), "hybrid_ht_1", H_RHO,
                    pole, s_rho, xy=("x", "y")),
        "p_rho": _write(tmp / "prho.nc", "p_rho", _pressure(H_RHO), "hybrid_ht_1", H_RHO, pole, s_rho),
        "p_theta": _write(tmp / "ptheta.nc", "p_theta", _pressure(H_THETA), "hybrid_ht", H_THETA, pole, s_theta),
        "p_surface": _write(tmp / "psurf.nc", "p_surface", _pressure(np.zeros(1)), "surface", np.zeros(1), pole),
        "temperature": _write(tmp / "temp.nc", "temperature", np.full((2, 3, Y.size, X.size), T_ISO),
                              "hybrid_ht", H_THETA, pole, s_theta),
    }
    return files


def _geometric(z_surface: float, h: np.ndarray) -> np.ndarray:
    """Geometric altitude ASL of geopotential heights ``h`` above a surface at ``z_surface``."""
    total = R0 * z_surface / (R0 + z_surface) + np.asarray(h, dtype=float)
    return R0 * total / (R0 - total)


def _site(altitude: float = PAD) -> Site:
    lat, lon = lltoeq(*SITE_ROT, *POLE)
    return Site(float(lat), float(lon), altitude)


def _expected_winds(
    k_time: float, h_theta: np.ndarray, h_rho: np.ndarray, z_surface: float = PAD
) -> tuple[np.ndarray, np.ndarray]:
    """Grid winds by hand at the site: linear in x, y, time; u linear in geometric height
    between rho levels, held above the top one; then rotated with c1, c2 at the site."""
    dx, y = SITE_ROT[1] - 359.0, SITE_ROT[0]
    u_rho = 0.01 * h_rho
    u_grid = 5.0 + 2.0 * dx + 2.0 * k_time + np.interp(_geometric(z_surface, h_theta), _geometric(z_surface, h_rho),
                                                       u_rho)
    v_grid = np.full(h_theta.shape, -2.0 + y - k_time)
    c1, c2 = wind_rotation_coefficients(*SITE_ROT, *POLE)
    return c1 * u_grid - c2 * v_grid, c1 * v_grid + c2 * u_grid


def test_halfway_in_time_hydrostatic(tmp_path: Path) -> None:
    table = read_metoffice(_write_set(tmp_path), datetime(2004, 6, 8, 3, 0), _site())
    # no orography: model surface = pad (120 m); isothermal hypsometric heights are exact
    np.testing.assert_allclose(table.altitude_m, _geometric(PAD, H_THETA), atol=1e-3)
    np.testing.assert_allclose(table.temperature_K, T_ISO, atol=1e-4)
    ps = np.sqrt(PS[0] * PS[1])  # ln p linear in time
    p = ps * np.exp(-G0 * H_THETA / (R * T_ISO))
    np.testing.assert_allclose(table.density_kgm3, p / (R * T_ISO), rtol=1e-6)
    east, north = _expected_winds(0.5, H_THETA, H_RHO)
    np.testing.assert_allclose(table.wind_east_mps, east, atol=1e-4)
    np.testing.assert_allclose(table.wind_north_mps, north, atol=1e-4)
    np.testing.assert_array_equal(table.wind_up_mps, 0.0)
    assert table.source.startswith("metoffice")


def test_exact_valid_time_and_pad_row(tmp_path: Path) -> None:
    files = _write_set(tmp_path)
    table = read_metoffice(files, datetime(2004, 6, 8, 6, 0), _site(PAD))
    east, north = _expected_winds(1.0, H_THETA, H_RHO)
    np.testing.assert_allclose(table.wind_east_mps, east, atol=1e-4)
    # pad above the first level (the model surface is the orography, 0 m here): row at the pad
    orog = _write(tmp_path / "orog.nc", "orography", np.zeros((1, 1, Y.size, X.size)), "surface", np.zeros(1))
    table = read_metoffice({**files, "orography": orog}, datetime(2004, 6, 8, 6, 0), _site(300.0))
    assert table.altitude_m[0] == pytest.approx(300.0)
    np.testing.assert_allclose(table.altitude_m[1:], _geometric(0.0, H_THETA[1:]), atol=1e-3)
    p300 = PS[1] * np.exp(-G0 * (R0 * 300.0 / (R0 + 300.0)) / (R * T_ISO))
    assert table.density_kgm3[0] == pytest.approx(p300 / (R * T_ISO), rel=1e-6)


def test_hybrid_heights_with_orography(tmp_path: Path) -> None:
    files = _write_set(tmp_path, sigma=True)
    orog = _write(tmp_path / "orog.nc", "orography", np.full((1, 1, Y.size, X.size), 200.0), "surface", np.zeros(1))
    table = read_metoffice({**files, "orography": orog}, datetime(2004, 6, 8, 0, 0), _site(0.0))
    z_theta = H_THETA + np.array([0.99, 0.9, 0.5]) * 200.0  # z = a + b·z_s
    np.testing.assert_allclose(table.altitude_m, z_theta, atol=1e-3)
    z_rho = H_RHO + np.array([0.995, 0.95, 0.7]) * 200.0
    c1, c2 = wind_rotation_coefficients(*SITE_ROT, *POLE)
    u_grid = 5.0 + 2.0 * (SITE_ROT[1] - 359.0) + 0.01 * np.interp(z_theta, z_rho, H_RHO)
    v_grid = -2.0 + SITE_ROT[0]
    np.testing.assert_allclose(table.wind_east_mps, c1 * u_grid - c2 * v_grid, atol=1e-4)


def test_pole_from_argument(tmp_path: Path) -> None:
    files = _write_set(tmp_path, pole=False)
    table = read_metoffice(files, datetime(2004, 6, 8, 3, 0), _site(), pole=POLE)
    np.testing.assert_allclose(table.altitude_m, _geometric(PAD, H_THETA), atol=1e-3)
    with pytest.raises(InputError, match="outside the grid"):  # read as unrotated
        read_metoffice(files, datetime(2004, 6, 8, 3, 0), _site())


def test_errors(tmp_path: Path) -> None:
    files = _write_set(tmp_path)
    site = _site()
    when = datetime(2004, 6, 8, 3, 0)
    with pytest.raises(InputError, match=r"u\.nc.*outside the data's valid times"):
        read_metoffice(files, datetime(2004, 6, 8, 12, 0), site)
    with pytest.raises(InputError, match=r"v\.nc: u: holds STASH 00003, but u needs STASH 00002"):
        read_metoffice({**files, "u": files["v"]}, when, site)
    with pytest.raises(InputError, match="outside the grid"):
        read_metoffice(files, when, Site(10.0, 10.0))
    with pytest.raises(InputError, match="missing p_surface"):
        read_metoffice({k: v for k, v in files.items() if k != "p_surface"}, when, site)
    bad = tmp_path / "bad.nc"
    bad.write_bytes(b"not a netcdf file")
    with pytest.raises(InputError, match=r"bad\.nc.*cannot open"):
        read_metoffice({**files, "temperature": bad}, when, site)
    missing_value = np.full((2, 3, Y.size, X.size), T_ISO)
    missing_value[:, :, 4, 3] = -1.0e30
    holes = _write(tmp_path / "holes.nc", "temperature", missing_value, "hybrid_ht", H_THETA)
    with pytest.raises(InputError, match=r"holes\.nc.*missing data"):
        read_metoffice({**files, "temperature": holes}, when, site)
    with pytest.raises(InputError, match="latitude and longitude"):
        read_metoffice(files, when, Site())


def test_registered_in_build_atmosphere(tmp_path: Path) -> None:
    from rocketsim.mission.atmosphere import build_atmosphere
    from rocketsim.values.mission import AtmosphereSpec

    files = _write_set(tmp_path)
    spec = AtmosphereSpec(source="metoffice", files=files, time=datetime(2004, 6, 8, 3, 0))
    table = build_atmosphere(spec, _site())
    assert table.altitude_m[0] == pytest.approx(PAD)  # build.py continues down to the pad
    for z in _geometric(PAD, H_THETA):
        assert np.any(np.isclose(table.altitude_m, z, atol=1e-3))
    assert table.altitude_m[-1] > 80_000.0  # ISA continuation above the model top
    with pytest.raises(InputError, match="atmosphere.files"):
        build_atmosphere(AtmosphereSpec(source="metoffice", files=(files["u"],), time=spec.time), _site())
    with pytest.raises(InputError, match="atmosphere.time"):
        build_atmosphere(AtmosphereSpec(source="metoffice", files=files), _site())
    with pytest.raises(InputError, match="atmosphere.files"):
        build_atmosphere(AtmosphereSpec(source="pp", files=files, time=spec.time), _site())


def test_orography_without_time_dimension(tmp_path: Path) -> None:
    # FORMATS trap 7: xconv's orography may come without a time stamp at all (dims y, x only)
    files = _write_set(tmp_path, sigma=True)
    path = tmp_path / "orog_notime.nc"
    with netCDF4.Dataset(path, "w") as ds:
        ds.createDimension("longitude", X.size)
        ds.createDimension("latitude", Y.size)
        for name, values in (("longitude", X), ("latitude", Y)):
            c = ds.createVariable(name, "f4", (name,))
            c.units = "degrees"
            c[:] = values
        rp = ds.createVariable("rotated_pole", "c")
        rp.grid_mapping_name = "rotated_latitude_longitude"
        rp.grid_north_pole_latitude, rp.grid_north_pole_longitude = POLE
        var = ds.createVariable("orography", "f4", ("latitude", "longitude"))
        var.stash_model, var.stash_section, var.stash_item = 1, 0, 33
        var.grid_mapping = "rotated_pole"
        var[:] = np.full((Y.size, X.size), 200.0)
    table = read_metoffice({**files, "orography": path}, datetime(2004, 6, 8, 0, 0), _site(0.0))
    np.testing.assert_allclose(table.altitude_m, H_THETA + np.array([0.99, 0.9, 0.5]) * 200.0, atol=1e-3)


def test_time_still_required_for_timed_roles(tmp_path: Path) -> None:
    files = _write_set(tmp_path)
    path = tmp_path / "u_notime.nc"
    with netCDF4.Dataset(path, "w") as ds:
        ds.createDimension("longitude", X.size)
        ds.createDimension("latitude", Y.size)
        for name, values in (("longitude", X), ("latitude", Y)):
            c = ds.createVariable(name, "f4", (name,))
            c.units = "degrees"
            c[:] = values
        var = ds.createVariable("u", "f4", ("latitude", "longitude"))
        var.stash_model, var.stash_section, var.stash_item = 1, 0, 2
        var[:] = np.zeros((Y.size, X.size))
    with pytest.raises(InputError, match="no time coordinate"):
        read_metoffice({**files, "u": path}, datetime(2004, 6, 8, 0, 0), _site(), pole=POLE)
