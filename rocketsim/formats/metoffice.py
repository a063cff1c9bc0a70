"""Met Office UM fields as xconv NetCDF (manual §2.1.1–2.1.2 ``intab4build``;
docs/atmosphere.md).

Six files, one variable each (manual table 2), given by role:

===============  =====  ==========================================
role             STASH  field
===============  =====  ==========================================
``u``            00002  x-wind, grid-relative, rho levels (m/s)
``v``            00003  y-wind, grid-relative, rho levels (m/s)
``p_rho``        00407  pressure on rho levels (Pa)
``p_theta``      00408  pressure on theta levels (Pa)
``p_surface``    00409  surface pressure (Pa)
``temperature``  16004  temperature on theta levels (K)
``orography``    00033  optional: model orography (m), enables hybrid heights
===============  =====  ==========================================

xconv output is not guaranteed to be CF, and no real ``ncdump -h`` was available when this
was written, so the reader is tolerant:

* the variable is found by its STASH attributes (``stash_section``/``stash_item``, or
  ``stash_code``, or a ``um_stash_source`` such as ``m01s00i002``); a variable carrying a
  different STASH is refused; with no STASH attributes at all the file's only gridded
  variable is used;
* dimensions are recognised by name/attributes, never by position: time is the one whose
  coordinate has ``units = "<unit> since <date>"`` (with ``calendar``), x/y are
  ``x``/``y``/``longitude``/``latitude``/``grid_longitude``/``rlon``... (rotated values on a
  rotated grid), anything else is the vertical (``hybrid_ht``, ``hybrid_ht_1``, ``surface``);
* the pole comes from a ``grid_mapping`` variable, any variable or global attributes
  ``grid_north_pole_latitude``/``_longitude``, or the ``pole`` argument; none means an
  unrotated grid;
* hybrid-height a terms are the vertical coordinate's values (m); b (sigma) comes from
  ``formula_terms`` or a ``sigma`` variable. Without b or orography the altitudes are
  hydrostatic (:mod:`rocketsim.atmosphere.nwp_profile`).

Values of magnitude ≥ 1e29 (the UM's BMDI −1e30) and masked values are missing data.
"""

from __future__ import annotations

import re
from datetime import datetime
from pathlib import Path
from typing import Mapping

import cftime
import netCDF4
import numpy as np

from rocketsim.atmosphere.nwp_profile import FieldSnapshot, HorizontalGrid, build_profile
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.formats.netcdf_check import check_complete
from rocketsim.values.mission import Site

__all__ = ["ROLE_STASH", "read_metoffice"]

#: Role → STASH code (section·1000 + item).
ROLE_STASH: Mapping[str, int] = {
    "u": 2, "v": 3, "p_rho": 407, "p_theta": 408, "p_surface": 409, "temperature": 16004, "orography": 33,
}
_REQUIRED = ("u", "v", "p_rho", "p_theta", "p_surface", "temperature")
_X_NAMES = {"x", "lon", "longitude", "grid_longitude", "rlon", "x_1"}
_Y_NAMES = {"y", "lat", "latitude", "grid_latitude", "rlat", "y_1"}
_CF_CALENDARS = {"gregorian": "standard", "360": "360_day"}


def _stash_of(var: netCDF4.Variable) -> int | None:
    """The variable's STASH code from xconv or iris attributes, or None."""
    attrs = {k.lower(): var.getncattr(k) for k in var.ncattrs()}
    try:
        if "stash_section" in attrs and "stash_item" in attrs:
            return int(attrs["stash_section"]) * 1000 + int(attrs["stash_item"])
        if "stash_code" in attrs:
            return int(attrs["stash_code"])
    except (TypeError, ValueError):
        return None
    match = re.fullmatch(r"m\d\ds(\d+)i(\d+)", str(attrs.get("um_stash_source", "")).strip())
    return int(match.group(1)) * 1000 + int(match.group(2)) if match else None


def _find_variable(ds: netCDF4.Dataset, role: str, name: str) -> netCDF4.Variable:
    """The data variable of ``role`` in the file, checked against its STASH code."""
    want = ROLE_STASH[role]
    gridded = [v for v in ds.variables.values() if v.ndim >= 2 and v.name not in ds.dimensions]
    coded = {v.name: _stash_of(v) for v in gridded}
    hits = [v for v in gridded if coded[v.name] == want]
    if hits:
        return hits[0]
    found = sorted({c for c in coded.values() if c is not None})
    if found:
        raise InputError.single(name, role, f"holds STASH {', '.join(f'{c:05d}' for c in found)}, but {role} "
                                            f"needs STASH {want:05d}")
    if len(gridded) == 1:
        return gridded[0]
    raise InputError.single(name, role, f"no variable with STASH {want:05d} (and no STASH attributes to choose "
                                        f"among {', '.join(v.name for v in gridded) or 'no gridded variables'})")


def _coord(ds: netCDF4.Dataset, dim: str) -> netCDF4.Variable | None:
    return ds.variables.get(dim)


def _classify(ds: netCDF4.Dataset, var: netCDF4.Variable, name: str, role: str) -> dict[str, str]:
    """Map 't', 'z', 'y', 'x' to the variable's dimension names (by name and attributes).
    x and y are required; time too, except for the orography, which does not vary in time."""
    kinds: dict[str, str] = {}
    for dim in var.dimensions:
        c = _coord(ds, dim)
        std = str(getattr(c, "standard_name", "")).lower() if c is not None else ""
        axis = str(getattr(c, "axis", "")).upper() if c is not None else ""
        units = str(getattr(c, "units", "")).lower() if c is not None else ""
        low = dim.lower()
        if " since " in units:
            kind = "t"
        elif low in _X_NAMES or std in {"grid_longitude", "longitude"} or axis == "X":
            kind = "x"
        elif low in _Y_NAMES or std in {"grid_latitude", "latitude"} or axis == "Y":
            kind = "y"
        else:
            kind = "z"
        if kind in kinds:
            raise InputError.single(name, role, f"cannot tell dimensions {kinds[kind]} and {dim} apart")
        kinds[kind] = dim
    required = (("x", "x/longitude"), ("y", "y/latitude")) + ((("t", "time"),) if role != "orography" else ())
    for kind, label in required:
        if kind not in kinds or _coord(ds, kinds[kind]) is None:
            raise InputError.single(name, role, f"variable {var.name} has no {label} coordinate "
                                                f"(dimensions {', '.join(var.dimensions)})")
    return kinds


def _pole(ds: netCDF4.Dataset, var: netCDF4.Variable, pole: tuple[float, float] | None) -> tuple[float, float]:
    """Rotated-pole position (true lat, lon) from the file, else ``pole``, else the true pole."""
    candidates = []
    gm = getattr(var, "grid_mapping", None)
    if gm and gm in ds.variables:
        candidates.append(ds.variables[gm])
    candidates += list(ds.variables.values()) + [ds]
    for obj in candidates:
        names = set(obj.ncattrs())
        if {"grid_north_pole_latitude", "grid_north_pole_longitude"} <= names:
            return float(obj.getncattr("grid_north_pole_latitude")), float(obj.getncattr("grid_north_pole_longitude"))
    return pole if pole is not None else (90.0, 0.0)


def _hybrid_terms(ds: netCDF4.Dataset, zdim: str | None, nlev: int) -> tuple[np.ndarray | None, np.ndarray | None]:
    """(a in m, b) per level from the vertical coordinate and its sigma, or (None, None)."""
    if zdim is None or zdim not in ds.variables:
        return None, None
    zc = ds.variables[zdim]
    if str(getattr(zc, "units", "m")).strip().lower() not in {"m", "metres", "meters"}:
        return None, None
    a_var, b_var = zc, None
    terms = dict(re.findall(r"(\w+):\s*(\w+)", str(getattr(zc, "formula_terms", ""))))
    if terms.get("a") in ds.variables:
        a_var = ds.variables[terms["a"]]
    for cand in (terms.get("b"), "sigma", f"sigma_{zdim}"):
        if cand and cand in ds.variables and ds.variables[cand].shape == (nlev,):
            b_var = ds.variables[cand]
            break
    if b_var is None or a_var.shape != (nlev,):
        return None, None
    return np.asarray(a_var[:], dtype=float), np.asarray(b_var[:], dtype=float)


def _times(ds: netCDF4.Dataset, tdim: str, name: str, role: str) -> list[cftime.datetime]:
    tc = ds.variables[tdim]
    calendar = str(getattr(tc, "calendar", "standard")).lower()
    calendar = _CF_CALENDARS.get(calendar, calendar)
    try:
        times = cftime.num2date(np.atleast_1d(np.asarray(tc[:], dtype=float)), str(tc.units), calendar=calendar,
                                only_use_cftime_datetimes=True)
    except (ValueError, TypeError, OverflowError) as exc:
        raise InputError.single(name, role, f"cannot decode the times ({tc.units!r}, {calendar}): {exc}") from None
    return list(np.atleast_1d(times))


def _read_role(role: str, path: Path, pole: tuple[float, float] | None) -> list[FieldSnapshot]:
    """All the validity times of one role's file as snapshots."""
    name = path.name
    check_complete(path, name, role)  # a cut classic file would read its missing data as fill values
    try:
        ds = netCDF4.Dataset(path, "r")
    except (OSError, ValueError, RuntimeError) as exc:
        raise InputError.single(name, role, f"cannot open as NetCDF: {exc}") from None
    with ds:
        try:
            return _snapshots(ds, role, name, pole)
        except (ValueError, TypeError, RuntimeError, AttributeError) as exc:  # undecodable contents
            raise InputError.single(name, role, f"cannot read the data: {exc}") from None


def _snapshots(ds: netCDF4.Dataset, role: str, name: str, pole: tuple[float, float] | None) -> list[FieldSnapshot]:
    """The snapshots of an open file (see :func:`_read_role`)."""
    var = _find_variable(ds, role, name)
    kinds = _classify(ds, var, name, role)
    order = [kinds[k] for k in ("t", "z", "y", "x") if k in kinds]
    data = np.ma.filled(np.ma.asarray(var[:], dtype=float), np.nan)
    data = np.transpose(data, [var.dimensions.index(d) for d in order])
    if "t" not in kinds:  # time-invariant orography: one snapshot without a time
        data = data[np.newaxis]
    if "z" not in kinds:
        data = data[:, np.newaxis]
    data = np.where(np.abs(data) >= 1e29, np.nan, data)
    grid = HorizontalGrid(np.asarray(ds.variables[kinds["x"]][:], dtype=float),
                          np.asarray(ds.variables[kinds["y"]][:], dtype=float), *_pole(ds, var, pole))
    a, b = _hybrid_terms(ds, kinds.get("z"), data.shape[1])
    times: list[cftime.datetime | None] = [None] if "t" not in kinds else list(_times(ds, kinds["t"], name, role))
    if len(times) != data.shape[0]:
        raise InputError.single(name, role, f"{len(times)} times but {data.shape[0]} time steps of data")
    return [FieldSnapshot(role, name, None if role == "orography" else t, data[k], grid, a, b)
            for k, t in enumerate(times)]


def read_metoffice(files: Mapping[str, Path], time: datetime, site: Site,
                   pole: tuple[float, float] | None = None) -> AtmosphereTable:
    """Atmosphere table at ``site`` and ``time`` (UTC) from the six xconv NetCDF files.

    ``files`` maps the roles of :data:`ROLE_STASH` to paths (``orography`` optional);
    ``pole`` (true lat, lon of the rotated pole, degrees) is used when the files do not
    store one. Times between the files' valid times are interpolated linearly; others are
    refused. Raises :class:`InputError` naming the file and the fault.
    """
    missing = [r for r in _REQUIRED if r not in files]
    unknown = [r for r in files if r not in ROLE_STASH]
    if missing or unknown:
        msg = "; ".join(filter(None, [missing and f"missing {', '.join(missing)}",
                                      unknown and f"unknown {', '.join(unknown)}"]))
        raise InputError.single("metoffice", "files", f"{msg} (expected {', '.join(ROLE_STASH)})")
    snapshots: list[FieldSnapshot] = []
    for role, path in files.items():
        snaps = _read_role(role, Path(path), pole)
        snapshots += snaps[:1] if role == "orography" else snaps
    label = "metoffice: " + ", ".join(Path(files[r]).name for r in files)
    return build_profile(snapshots, time, site, label)
