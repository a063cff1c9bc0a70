"""ERA5 pressure-level NetCDF (source ``"era5"``; docs/atmosphere.md), read with netCDF4.

Both CDS layouts are accepted, dimensions always selected by name:

* old (``grib_to_netcdf``): ``time`` (hours since 1900), ``level`` (millibars), int16
  with scale_factor/add_offset (netCDF4 unpacks it);
* new (cfgrib): ``valid_time`` (seconds since 1970), ``pressure_level`` (hPa), plus
  ``number``/``expver``. Any other dimension must have length 1.

Fields: geopotential ``z`` (m²/s²) → geopotential height H = z/g0 → geometric altitude
h = r0·H/(r0 − H) (r0 = 6 356 766 m, as USSA-1976); temperature ``t`` (K); ``u``/``v``
(m/s, already true east/north: the air's velocity). Vertical wind is taken as 0.
Density ρ = p/(R T) with p the level's pressure.

At the site: bilinear interpolation in latitude/longitude between the four surrounding
grid points (``horizontal="nearest"`` picks the closest one; a one-point grid is always
"nearest"); longitudes are wrapped into the file's range (0…360 or −180…180); a site
outside the grid is refused. In time: linear between the two file times either side of
the launch time (uneven steps are fine); a time outside the file's range is refused.
Naive datetimes are taken as UTC. Levels below the site altitude are dropped (ERA5 fills
in pressure levels below the ground). A file shorter than its header says (a cut download)
is refused (:mod:`rocketsim.formats.netcdf_check`).
"""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import netCDF4
import numpy as np

from rocketsim.atmosphere.interpolate import bracket, time_weights, utc_naive
from rocketsim.atmosphere.isa import G0, R_AIR, geometric_altitude
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.formats.netcdf_check import check_complete
from rocketsim.values.mission import Site

_TIME_NAMES = ("valid_time", "time")
_LEVEL_NAMES = ("pressure_level", "level", "isobaricInhPa")
_LAT_NAMES = ("latitude", "lat")
_LON_NAMES = ("longitude", "lon")
#: Pressure-level unit → Pa.
_LEVEL_UNITS_PA = {"hPa": 100.0, "millibars": 100.0, "mbar": 100.0, "hpa": 100.0, "Pa": 1.0}


def _find(ds: netCDF4.Dataset, names: tuple[str, ...], what: str, source: str) -> str:
    for name in names:
        if name in ds.variables:
            return name
    raise InputError.single(source, "", f"no {what} variable (looked for {', '.join(names)})")


def _field(ds: netCDF4.Dataset, name: str, dims: tuple[str, str, str, str], source: str) -> np.ndarray:
    """Variable ``name`` as a float array ordered (time, level, lat, lon), by dimension name."""
    if name not in ds.variables:
        raise InputError.single(source, "", f"no variable {name!r} (ERA5 needs z, t, u, v)")
    var = ds.variables[name]
    var.set_auto_maskandscale(True)
    data = np.ma.asarray(var[...])
    index = []
    for dim, size in zip(var.dimensions, data.shape):
        if dim in dims:
            index.append(slice(None))
        elif size == 1:
            index.append(0)
        else:
            raise InputError.single(source, "", f"{name}: unexpected dimension {dim!r} of length {size}")
    data = data[tuple(index)]
    kept = [d for d in var.dimensions if d in dims]
    if sorted(kept) != sorted(dims):
        raise InputError.single(source, "", f"{name}: dimensions {var.dimensions}, expected {dims}")
    return np.ma.transpose(data, [kept.index(d) for d in dims])


def _axis_weights(axis: np.ndarray, x: float, what: str, source: str, nearest: bool) -> list[tuple[int, float]]:
    """(index, weight) pairs interpolating ``axis`` (monotonic, either direction) at ``x``."""
    if len(axis) == 1:
        return [(0, 1.0)]
    lo, hi = min(axis[0], axis[-1]), max(axis[0], axis[-1])
    if not lo <= x <= hi:
        raise InputError.single(source, "", f"site {what} {x:g} is outside the file's {lo:g} … {hi:g}")
    if nearest:
        return [(int(np.argmin(np.abs(axis - x))), 1.0)]
    found = bracket(axis, x)
    if found is None:
        raise InputError.single(source, "", f"the {what} values are not strictly monotonic")
    i, w = found
    return [(i, 1.0 - w), (i + 1, w)]


def _time_weights(ds: netCDF4.Dataset, name: str, time: datetime, source: str) -> list[tuple[int, float]]:
    """(index, weight) pairs for linear interpolation in time; refuses times off the file."""
    var = ds.variables[name]
    calendar = getattr(var, "calendar", "standard")
    values = np.asarray(var[:], dtype=float)
    target = float(netCDF4.date2num(utc_naive(time), var.units, calendar))
    pairs = time_weights(values, target)
    if pairs is None:
        first, last = (netCDF4.num2date(v, var.units, calendar) for v in (values.min(), values.max()))
        raise InputError.single(
            source, "", f"time {utc_naive(time).isoformat()} UTC is outside the file's {first} … {last}"
        )
    return pairs


def read_era5(
    path: Path | str, time: datetime, site: Site, horizontal: str = "bilinear"
) -> AtmosphereTable:
    """The ERA5 profile at ``site`` (latitude, longitude in degrees; altitude ASL m) and
    ``time`` (UTC), as an atmosphere table above the site (see the module docstring)."""
    path = Path(path)
    source = str(path)
    if site.latitude is None or site.longitude is None:
        raise InputError.single(source, "", "ERA5 needs the site's latitude and longitude")
    if horizontal not in ("bilinear", "nearest"):
        raise ValueError(f"horizontal must be 'bilinear' or 'nearest', got {horizontal!r}")
    check_complete(path, source)  # netCDF-C reads a cut classic file's missing data as fill values
    try:
        ds = netCDF4.Dataset(path)
    except OSError as exc:
        raise InputError.single(source, "", f"cannot open ERA5 NetCDF: {exc}") from exc
    with ds:
        try:
            return _read(ds, time, site, horizontal == "nearest", source)
        except (ValueError, TypeError, AttributeError, RuntimeError, LookupError, OverflowError) as exc:
            # undecodable contents: missing or malformed attributes (time units, calendar, level
            # units), unreadable data; netCDF4 and cftime raise these rather than a file error
            raise InputError.single(source, "", f"cannot read the ERA5 data: {exc}") from None


def _read(ds: netCDF4.Dataset, time: datetime, site: Site, nearest: bool, source: str) -> AtmosphereTable:
    names = (
        _find(ds, _TIME_NAMES, "time", source),
        _find(ds, _LEVEL_NAMES, "pressure level", source),
        _find(ds, _LAT_NAMES, "latitude", source),
        _find(ds, _LON_NAMES, "longitude", source),
    )
    level_var = ds.variables[names[1]]
    scale = _LEVEL_UNITS_PA.get(getattr(level_var, "units", "hPa"))
    if scale is None:
        raise InputError.single(source, "", f"pressure level units {level_var.units!r} not understood")
    pressure = np.asarray(level_var[:], dtype=float) * scale
    lat = np.asarray(ds.variables[names[2]][:], dtype=float)
    lon = np.asarray(ds.variables[names[3]][:], dtype=float)
    site_lon = float(site.longitude)
    # wrap the site's longitude into the grid's own range (0…360 or −180…180)
    site_lon = (site_lon - lon.min()) % 360.0 + lon.min()
    weights = [
        (ti, li, lj, wt * wy * wx)
        for ti, wt in _time_weights(ds, names[0], time, source)
        for li, wy in _axis_weights(lat, float(site.latitude), "latitude", source, nearest)
        for lj, wx in _axis_weights(lon, site_lon, "longitude", source, nearest)
        if wt * wy * wx > 0.0
    ]
    dims = tuple(ds.variables[n].dimensions[0] for n in names)
    profile = {}
    for name in ("z", "t", "u", "v"):
        field = _field(ds, name, dims, source)  # type: ignore[arg-type]
        columns = np.ma.stack([field[ti, :, li, lj] for ti, li, lj, _ in weights])
        if np.ma.is_masked(columns):
            raise InputError.single(source, "", f"{name}: missing values next to the site")
        profile[name] = np.ma.getdata(columns).T @ np.array([w for *_, w in weights])
    altitude = geometric_altitude(profile["z"] / G0)
    order = np.argsort(altitude)
    keep = order[altitude[order] >= site.altitude]
    if len(keep) == 0:
        raise InputError.single(source, "", f"no pressure level above the site altitude {site.altitude:g} m")
    z, t = altitude[keep], profile["t"][keep]
    return AtmosphereTable(
        z, profile["u"][keep], profile["v"][keep], np.zeros_like(z), pressure[keep] / (R_AIR * t), t, source=source
    )
