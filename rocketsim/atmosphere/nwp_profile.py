"""Launch-site profile from UM model-level fields (manual §2.1 ``intab4build``;
docs/atmosphere.md).

Shared by the PP reader (:mod:`rocketsim.formats.pp`) and the xconv NetCDF reader
(:mod:`rocketsim.formats.metoffice`). A reader turns its file into :class:`FieldSnapshot`
objects — one variable ("role") at one validity time, all its levels on one horizontal
grid — and calls :func:`build_profile`, which

1. converts the site to the grid's rotated coordinates (:mod:`.rotated_pole`);
2. interpolates every snapshot bilinearly to the site on *its own* x/y vectors;
3. interpolates linearly in time between the two validity times around the launch time,
   ln p for pressures, refusing times outside the data;
4. rotates grid-relative u/v to true east/north at the site;
5. computes altitudes ASL: hybrid height z = a + b·z_s when every field carries (a, b) and
   an orography field is given; otherwise hydrostatically, integrating
   dH = −(R T / g0) d ln p in geopotential height H up from the surface pressure at the
   model surface z_s (the orography if given, else the pad altitude) and placing rho
   levels by ln p, then converting H to geometric altitude (:mod:`.isa`);
6. builds rows at the theta-level heights: T (STASH 16004, or θ·(p/p0)^κ from θ), p,
   ρ = p/(R_d T), u and v interpolated linearly in z from the rho levels, w = 0; cut at
   the pad (a row at the pad altitude, nothing below it), from the ground up.

ISA above the model top is not added here (``rocketsim.mission.atmosphere`` does that).
Roles: ``u, v, p_rho, p_theta, p_surface, temperature`` (manual table 2) plus the optional
``theta`` (STASH 00004) and ``orography`` (STASH 00033).
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Sequence

import cftime
import numpy as np

from rocketsim.atmosphere.interpolate import bracket, time_weights, utc_naive
from rocketsim.atmosphere.isa import G0, geometric_altitude, geopotential_altitude
from rocketsim.atmosphere.rotated_pole import eqtoll, is_unrotated, rotate_winds_to_true
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.values.mission import Site

__all__ = ["R_DRY", "CP_DRY", "KAPPA", "P0", "G0", "HorizontalGrid", "FieldSnapshot", "build_profile"]

R_DRY = 287.05  #: J kg⁻¹ K⁻¹, the UM's dry-air gas constant
CP_DRY = 1005.0  #: J kg⁻¹ K⁻¹, the UM's cp
KAPPA = R_DRY / CP_DRY  #: Exner exponent R/cp
P0 = 1.0e5  #: Pa, reference pressure of θ
TIME_TOLERANCE_S = 1.0  #: s; a launch time this close to a validity time counts as equal
_PRESSURE_ROLES = frozenset({"p_rho", "p_theta", "p_surface"})
_UNITS = "seconds since 1970-01-01 00:00:00"


@dataclass(frozen=True, eq=False)
class HorizontalGrid:
    """x (column) and y (row) coordinates in degrees, rotated if the pole is not the true
    pole; ``pole_lat``/``pole_lon`` are the true position of the grid's north pole."""

    x_deg: np.ndarray
    y_deg: np.ndarray
    pole_lat: float = 90.0
    pole_lon: float = 0.0


@dataclass(frozen=True, eq=False)
class FieldSnapshot:
    """One role at one validity time: ``data`` (levels, rows, cols), NaN where missing.

    ``time`` is a cftime datetime (UTC, in the file's calendar) or None for time-invariant
    fields (orography). ``level_height_m``/``sigma`` are the hybrid-height a/b terms per
    level, or None when unknown. ``source`` names the file for messages.
    """

    role: str
    source: str
    time: cftime.datetime | None
    data: np.ndarray
    grid: HorizontalGrid
    level_height_m: np.ndarray | None = None
    sigma: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class _Column:
    """One role interpolated to the site and the launch time."""

    values: np.ndarray
    snapshot: FieldSnapshot  # any snapshot of the role (for a/b, grid, source)


def _site_on_grid(site: Site, grid: HorizontalGrid) -> tuple[float, float]:
    """The site's (y, x) in the grid's own coordinates (rotated, x shifted by 360° multiples)."""
    lat, lon = float(site.latitude), float(site.longitude)  # type: ignore[arg-type]
    if not is_unrotated(grid.pole_lat, grid.pole_lon):
        lat_r, lon_r = eqtoll(lat, lon, grid.pole_lat, grid.pole_lon)
        lat, lon = float(lat_r), float(lon_r)
    lo, hi = float(np.min(grid.x_deg)), float(np.max(grid.x_deg))
    shifted = [lon + 360.0 * k for k in range(-3, 4) if lo <= lon + 360.0 * k <= hi]
    return lat, (shifted[0] if shifted else lon)


def _bilinear(snap: FieldSnapshot, site: Site) -> np.ndarray:
    """Bilinear interpolation of every level of ``snap`` to the site."""
    y, x = _site_on_grid(site, snap.grid)
    bx, by = bracket(snap.grid.x_deg, x), bracket(snap.grid.y_deg, y)
    if bx is None or by is None:
        raise InputError.single(
            snap.source, snap.role,
            f"site {site.latitude}, {site.longitude} (grid coordinates {y:.4f}, {x:.4f}) is outside "
            f"the grid (x {np.min(snap.grid.x_deg):.4f}..{np.max(snap.grid.x_deg):.4f}, "
            f"y {np.min(snap.grid.y_deg):.4f}..{np.max(snap.grid.y_deg):.4f})")
    (i, wx), (j, wy) = bx, by
    corners = snap.data[:, j:j + 2, i:i + 2]
    if np.isnan(corners).any():
        raise InputError.single(snap.source, snap.role, "missing data (BMDI) next to the site")
    weights = np.array([[(1 - wx) * (1 - wy), wx * (1 - wy)], [(1 - wx) * wy, wx * wy]])
    return np.einsum("kji,ji->k", corners, weights)


def _to_calendar(time: datetime, calendar: str, source: str) -> float:
    """Launch time (naive = UTC) as seconds since 1970 in ``calendar``."""
    time = utc_naive(time)
    try:
        t = cftime.datetime(time.year, time.month, time.day, time.hour, time.minute, time.second,
                            calendar=calendar)
    except ValueError as exc:
        raise InputError.single(source, "time", f"{time} does not exist in the {calendar} calendar: {exc}") from None
    return float(cftime.date2num(t, _UNITS, calendar=calendar))


def _snapshot_seconds(snap: FieldSnapshot, calendar: str) -> float:
    assert snap.time is not None
    if snap.time.calendar != calendar:
        raise InputError.single(snap.source, snap.role, f"mixes calendars {calendar} and {snap.time.calendar}")
    return float(cftime.date2num(snap.time, _UNITS, calendar=calendar))


def _column(role: str, snaps: list[FieldSnapshot], time: datetime, site: Site) -> _Column:
    """Interpolate one role to the site and, linearly (ln p for pressures), to ``time``."""
    shape = snaps[0].data.shape
    for s in snaps:
        if s.data.ndim != 3 or s.data.shape != shape:
            raise InputError.single(s.source, role, f"field shape {s.data.shape} differs from {shape}")
        if shape[0] < 1 or shape[1:] != (np.size(s.grid.y_deg), np.size(s.grid.x_deg)):
            raise InputError.single(s.source, role, f"field shape {shape} does not match its "
                                                    f"{np.size(s.grid.y_deg)} y and {np.size(s.grid.x_deg)} x values")
    timed = [s for s in snaps if s.time is not None]
    if not timed:  # time-invariant (orography)
        return _Column(_bilinear(snaps[0], site), snaps[0])
    calendar = timed[0].time.calendar  # type: ignore[union-attr]
    seconds = np.array([_snapshot_seconds(s, calendar) for s in timed])
    order = np.argsort(seconds, kind="stable")
    seconds, timed = seconds[order], [timed[k] for k in order]
    t = _to_calendar(time, calendar, timed[0].source)
    pairs = time_weights(seconds, t, TIME_TOLERANCE_S)
    if pairs is None:
        first, last = timed[0].time, timed[-1].time
        raise InputError.single(
            timed[0].source, role,
            f"launch time {time:%Y-%m-%d %H:%M:%S} is outside the data's valid times {first} .. {last}")
    k = pairs[0][0]
    if len(pairs) == 1:
        return _Column(_bilinear(timed[k], site), timed[k])
    k_hi, w = pairs[1]
    lo, hi = _bilinear(timed[k], site), _bilinear(timed[k_hi], site)
    if role in _PRESSURE_ROLES:
        if np.any(lo <= 0) or np.any(hi <= 0):
            raise InputError.single(timed[k].source, role, "pressure must be positive (Pa)")
        return _Column(np.exp((1 - w) * np.log(lo) + w * np.log(hi)), timed[k])
    return _Column((1 - w) * lo + w * hi, timed[k])


def _interp_extrap(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Linear interpolation in ascending ``xp``, extrapolated linearly from the end segments."""
    out = np.interp(x, xp, fp)
    if xp.size >= 2:
        below, above = x < xp[0], x > xp[-1]
        out[below] = fp[0] + (x[below] - xp[0]) * (fp[1] - fp[0]) / (xp[1] - xp[0])
        out[above] = fp[-1] + (x[above] - xp[-1]) * (fp[-1] - fp[-2]) / (xp[-1] - xp[-2])
    return out


def _hybrid_z(col: _Column, z_surface: float) -> np.ndarray | None:
    """z = a + b·z_s for a column whose snapshot carries hybrid-height coefficients."""
    s = col.snapshot
    if s.level_height_m is None or s.sigma is None or len(s.level_height_m) != col.values.size:
        return None
    return np.asarray(s.level_height_m, dtype=float) + np.asarray(s.sigma, dtype=float) * z_surface


def _hydrostatic_theta_h(p: np.ndarray, temp: np.ndarray, p_s: float, h_s: float, src: str) -> np.ndarray:
    """Theta-level geopotential heights (m') from the hypsometric equation, up from (p_s at
    geopotential h_s): the layer below level 1 uses T_1, each layer above the mean of its two
    temperatures."""
    p_all = np.concatenate([[p_s], p])
    if np.any(p_all <= 0) or np.any(np.diff(p_all) >= 0):
        raise InputError.single(src, "p_theta", "pressure must fall with height, from the surface "
                                                "pressure up through the theta levels")
    t_layer = np.concatenate([[temp[0]], 0.5 * (temp[1:] + temp[:-1])])
    return h_s + np.cumsum(R_DRY * t_layer / G0 * np.log(p_all[:-1] / p_all[1:]))


def _need(cols: dict[str, _Column], role: str, why: str, label: str) -> _Column:
    if role not in cols:
        raise InputError.single(label, role, f"no {role} field given ({why})")
    return cols[role]


def _heights(cols: dict[str, _Column], temp: np.ndarray, p_theta: np.ndarray, site: Site,
             label: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(z_theta, z_u, z_v) in m ASL: hybrid height if possible, else hydrostatic."""
    th_col = cols["temperature"] if "temperature" in cols else cols["theta"]
    if "orography" in cols:
        z_s = float(cols["orography"].values[0])
        zs = [_hybrid_z(c, z_s) for c in (th_col, cols["u"], cols["v"])]
        if all(z is not None for z in zs):
            return zs[0], zs[1], zs[2]  # type: ignore[return-value]
    else:
        z_s = float(site.altitude)
    p_s = float(_need(cols, "p_surface", "needed for hydrostatic heights", label).values[0])
    h_s = float(geopotential_altitude(z_s))
    h_theta = _hydrostatic_theta_h(p_theta, temp, p_s, h_s, cols["p_theta"].snapshot.source)
    p_rho = _need(cols, "p_rho", "needed to place the wind levels", label)
    if p_rho.values.size != cols["u"].values.size or p_rho.values.size != cols["v"].values.size:
        raise InputError.single(p_rho.snapshot.source, "p_rho", f"{p_rho.values.size} rho levels but u has "
                                f"{cols['u'].values.size} and v {cols['v'].values.size}")
    if np.any(p_rho.values <= 0):
        raise InputError.single(p_rho.snapshot.source, "p_rho", "pressure must be positive (Pa)")
    h_rho = _interp_extrap(-np.log(p_rho.values), -np.log(np.concatenate([[p_s], p_theta])),
                           np.concatenate([[h_s], h_theta]))
    z_rho = geometric_altitude(h_rho)
    return geometric_altitude(h_theta), z_rho, z_rho


def _thermo(cols: dict[str, _Column], label: str) -> tuple[np.ndarray, np.ndarray]:
    """(T in K, p in Pa) on theta levels; T from 16004, else from θ and p."""
    p_col = _need(cols, "p_theta", "pressure on theta levels", label)
    t_col = cols.get("temperature") or _need(cols, "theta", "temperature (16004) or theta (00004)", label)
    if t_col.values.size != p_col.values.size:
        raise InputError.single(t_col.snapshot.source, t_col.snapshot.role,
                                f"{t_col.values.size} levels but p_theta has {p_col.values.size}")
    p = p_col.values
    if np.any(p <= 0) or np.any(t_col.values <= 0):
        raise InputError.single(p_col.snapshot.source, "p_theta", "pressure and temperature must be positive")
    temp = t_col.values if "temperature" in cols else t_col.values * (p / P0) ** KAPPA
    return temp, p


def _cut_at_pad(z: np.ndarray, cols: list[np.ndarray], pad: float) -> tuple[np.ndarray, list[np.ndarray]]:
    """Drop rows at or below the pad and add one at the pad when the pad is inside the column.
    cols[-1] must be ln p (interpolated like the others, linear in z)."""
    if not z[0] < pad < z[-1]:
        return z, cols
    keep = z > pad
    return (np.concatenate([[pad], z[keep]]),
            [np.concatenate([[np.interp(pad, z, c)], c[keep]]) for c in cols])


def build_profile(snapshots: Sequence[FieldSnapshot], time: datetime, site: Site, label: str) -> AtmosphereTable:
    """The launch-site atmosphere table from UM fields (steps in the module docstring).

    ``label`` names the input set in messages and becomes the table's ``source``.
    Raises :class:`InputError` for a site without coordinates, a missing role, a time
    outside the data, a site outside a grid, missing data at the site, or inconsistent
    level counts.
    """
    if site.latitude is None or site.longitude is None:
        raise InputError.single(label, "launch.site", "latitude and longitude are needed for UM data")
    by_role: dict[str, list[FieldSnapshot]] = {}
    for s in snapshots:
        by_role.setdefault(s.role, []).append(s)
    for role in ("u", "v"):
        if role not in by_role:
            raise InputError.single(label, role, f"no {role} wind field given")
    cols = {role: _column(role, snaps, time, site) for role, snaps in by_role.items()}
    temp, p = _thermo(cols, label)
    z_t, z_u, z_v = _heights(cols, temp, p, site, label)
    u_snap = cols["u"].snapshot
    y, x = _site_on_grid(site, u_snap.grid)
    if len({(s.snapshot.grid.pole_lat, s.snapshot.grid.pole_lon) for s in (cols["u"], cols["v"])}) != 1:
        raise InputError.single(label, "v", "u and v are on grids with different poles")
    u_east, v_north = rotate_winds_to_true(
        np.interp(z_t, *_sorted(z_u, cols["u"].values)), np.interp(z_t, *_sorted(z_v, cols["v"].values)),
        y, x, u_snap.grid.pole_lat, u_snap.grid.pole_lon)
    order = np.argsort(z_t)
    z = z_t[order]
    if np.any(np.diff(z) <= 0) or not np.all(np.isfinite(z)):
        raise InputError.single(label, "", "theta-level altitudes are not distinct and finite")
    z, (ue, vn, tt, lnp) = _cut_at_pad(z, [u_east[order], v_north[order], temp[order], np.log(p[order])],
                                       float(site.altitude))
    rho = np.exp(lnp) / (R_DRY * tt)
    return AtmosphereTable(z, ue, vn, np.zeros_like(z), rho, tt, source=label)


def _sorted(z: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(z, f) sorted by z for np.interp."""
    order = np.argsort(z)
    return z[order], f[order]
