"""Build the mission's atmosphere table from its ``[atmosphere]`` spec (docs/atmosphere.md).

``build_atmosphere(spec, site)`` looks the source up in :data:`BUILDERS`, a literal dict of
source name → builder (no lookup by reflection: every source is named there), then makes
the table cover every altitude a flight can reach and adds the optional constant wind:

1. **Source table.** Altitudes above mean sea level, the air's velocity (toward east,
   north, up), density, temperature, as the reader produced them.
2. **Above the source's top** (if it ends below 86 km, the top of USSA-1976): rows every
   :data:`EXTENSION_STEP_M` up to 86 km. Temperature is ISA plus the offset ΔT = T_top −
   T_ISA(z_top) at the top row, the offset tapering linearly to zero over
   :data:`TAPER_M` (so T is continuous and returns to the standard).
   Pressure is integrated hydrostatically from the top row's p = ρ R T through that
   temperature (``rocketsim.atmosphere.hydrostatic``), ρ = p/(R T): density is continuous
   at the top and, once the taper ends, equals ISA density scaled by a constant factor.
   Wind is held at the top row's value (the kernel would hold it anyway; writing it keeps
   the written table honest).
3. **Below the first row**, down to the site altitude if the source starts above the pad
   (ERA5 after its below-ground levels are dropped, an F214 form without a surface row):
   wind held at the first row's value, temperature ISA + the first row's offset (the
   standard lapse rate), pressure integrated hydrostatically down from the first row.
   Rows below the pad are kept as the source gave them (consumers never go there).
4. ``spec.wind`` (a constant wind FROM a bearing) is added to every row with
   :func:`rocketsim.atmosphere.table.with_constant_wind`.

The pad is ``site.altitude`` (m ASL); tables from weather models are above MSL.
"""

from __future__ import annotations

from dataclasses import replace
from datetime import datetime
from pathlib import Path
from typing import Callable

import numpy as np

from rocketsim.atmosphere.hydrostatic import hydrostatic_pressure
from rocketsim.atmosphere.isa import R_AIR, TOP_GEOMETRIC_M, isa, isa_table
from rocketsim.atmosphere.table import AtmosphereTable, with_constant_wind
from rocketsim.errors import InputError
from rocketsim.formats.atmosphere_csv import read_atmosphere_csv
from rocketsim.values.mission import AtmosphereSpec, Site

#: Row spacing of the ISA continuation above (and below) a source table, m.
EXTENSION_STEP_M = 200.0
#: Height over which the temperature offset at a source's top tapers to zero, m.
TAPER_M = 5000.0

#: A builder: (spec, site, source label for messages) → the source's own table.
Builder = Callable[[AtmosphereSpec, Site, str], AtmosphereTable]


def _need_file(spec: AtmosphereSpec, source_label: str) -> Path:
    """The spec's ``file``, or an InputError naming ``atmosphere.file``."""
    if spec.file is None:
        raise InputError.single(source_label, "atmosphere.file", f"source {spec.source!r} needs a file")
    return spec.file


def _need_time(spec: AtmosphereSpec, source_label: str) -> datetime:
    """The spec's ``time``, or an InputError naming ``atmosphere.time``."""
    if spec.time is None:
        raise InputError.single(source_label, "atmosphere.time", f"source {spec.source!r} needs a time")
    return spec.time


def _build_isa(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """USSA-1976, still air, from the pad (or MSL, whichever is lower) to 86 km."""
    return isa_table(bottom_m=min(0.0, site.altitude))


def _build_table(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """The project's own CSV (``rocketsim.formats.atmosphere_csv``)."""
    return read_atmosphere_csv(_need_file(spec, source_label))


def _build_f214(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """An F214 CSV (feet, FROM direction, knots, °C); surface pressure 101325 Pa at MSL."""
    from rocketsim.formats.f214 import read_f214

    return read_f214(_need_file(spec, source_label))


def _build_sounding(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """A University of Wyoming TEXT:LIST sounding."""
    from rocketsim.formats.sounding import read_sounding

    return read_sounding(_need_file(spec, source_label))


def _build_era5(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """ERA5 pressure levels at the site's latitude/longitude and the spec's time."""
    # Weather readers are imported when used: netCDF4 alone costs ~50 ms per process.
    from rocketsim.formats.era5 import read_era5

    if site.latitude is None or site.longitude is None:
        raise InputError.single(
            source_label, "launch.site", "source 'era5' needs the site's latitude and longitude"
        )
    return read_era5(_need_file(spec, source_label), _need_time(spec, source_label), site)


def _build_metoffice(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """The six xconv NetCDF files of manual §2.1 (``files = {u, v, p_rho, ...}``) at the site."""
    from rocketsim.formats.metoffice import read_metoffice

    if not isinstance(spec.files, dict):
        raise InputError.single(
            source_label, "atmosphere.files",
            "source 'metoffice' needs files = { u, v, p_rho, p_theta, p_surface, temperature }",
        )
    return read_metoffice(spec.files, _need_time(spec, source_label), site)


def _build_pp(spec: AtmosphereSpec, site: Site, source_label: str) -> AtmosphereTable:
    """Met Office PP files (``files = [...]``), fields found by STASH code, at the site."""
    from rocketsim.formats.pp import read_pp_atmosphere

    if not isinstance(spec.files, (tuple, list)) or not spec.files:
        raise InputError.single(source_label, "atmosphere.files", "source 'pp' needs files = [ ... ] (PP paths)")
    return read_pp_atmosphere(tuple(spec.files), _need_time(spec, source_label), site)


#: Source name (``[atmosphere] source``) → builder. Literal on purpose: a reader finds every
#: source here, and a typo in a name cannot reach a function by reflection.
BUILDERS: dict[str, Builder] = {
    "isa": _build_isa,
    "table": _build_table,
    "f214": _build_f214,
    "sounding": _build_sounding,
    "era5": _build_era5,
    # --- Met Office sources: owned by the Met Office reader developer. --------------
    "metoffice": _build_metoffice,
    "pp": _build_pp,
    # ---------------------------------------------------------------------------------
}


def build_atmosphere(spec: AtmosphereSpec, site: Site, source_label: str = "mission.toml") -> AtmosphereTable:
    """The atmosphere table the mission uses: source table, extended to cover the pad …
    86 km, plus ``spec.wind`` (see the module docstring). Raises InputError for an unknown
    source, a missing key, or a faulty file."""
    return build_atmosphere_and_top(spec, site, source_label)[0]


def build_atmosphere_and_top(spec: AtmosphereSpec, site: Site, source_label: str = "mission.toml"
                             ) -> tuple[AtmosphereTable, float]:
    """:func:`build_atmosphere`, and the top of the source's own data (m ASL), above which
    the table is the ISA continuation — reading the source once."""
    builder = BUILDERS.get(spec.source)
    if builder is None:
        known = ", ".join(sorted(BUILDERS))
        raise InputError.single(
            source_label, "atmosphere.source", f"unknown source {spec.source!r}; expected one of {known}"
        )
    raw = builder(spec, site, source_label)
    table = extend_table(raw, site.altitude)
    if spec.source != "isa":
        z = np.asarray(raw.altitude_m, dtype=float)
        table = replace(table, data_range_m=(float(z[0]), float(z[-1])))
    if spec.wind is not None:
        table = with_constant_wind(table, spec.wind.speed, spec.wind.from_deg)
    return table, float(np.asarray(raw.altitude_m)[-1])


def _isa_offset_rows(
    z: np.ndarray, z_ref: float, t_ref: float, rho_ref: float, taper_m: float | None
) -> tuple[np.ndarray, np.ndarray]:
    """Temperature and density at altitudes ``z`` (sorted, excluding ``z_ref``) continuing a
    reference row (z_ref, t_ref, rho_ref) with ISA + offset (tapered over ``taper_m`` if
    given) and hydrostatic pressure from p_ref = ρ_ref R T_ref."""
    t_isa_ref = float(isa(z_ref)[0])
    offset = t_ref - t_isa_ref
    weight = np.ones_like(z) if taper_m is None else np.clip(1.0 - np.abs(z - z_ref) / taper_m, 0.0, 1.0)
    temperature = isa(z)[0] + offset * weight
    order = np.argsort(np.append(z, z_ref))
    all_z = np.append(z, z_ref)[order]
    all_t = np.append(temperature, t_ref)[order]
    ref = int(np.searchsorted(all_z, z_ref))
    pressure = hydrostatic_pressure(all_z, all_t, ref, rho_ref * R_AIR * t_ref)
    pressure = np.delete(pressure, ref)
    return temperature, pressure / (R_AIR * temperature)


def _grid(start: float, stop: float, step: float) -> np.ndarray:
    """Points strictly after ``start`` up to and including ``stop`` (start < stop)."""
    n = max(1, int(np.ceil((stop - start) / step - 1e-9)))
    return np.linspace(start, stop, n + 1)[1:]


def extend_table(table: AtmosphereTable, site_altitude_m: float, top_m: float = TOP_GEOMETRIC_M) -> AtmosphereTable:
    """Continue ``table`` with ISA above its top (to ``top_m``) and below its first row
    (down to ``site_altitude_m``), as described in the module docstring."""
    m = table.as_matrix()
    z = m[:, 0]
    blocks = [m]
    if z[-1] < top_m:
        up = _grid(z[-1], top_m, EXTENSION_STEP_M)
        t, rho = _isa_offset_rows(up, z[-1], m[-1, 5], m[-1, 4], TAPER_M)
        wind = np.tile(m[-1, 1:4], (len(up), 1))
        blocks.append(np.column_stack([up, wind, rho, t]))
    if site_altitude_m < z[0]:
        # z[0] − step, z[0] − 2·step, …, the site altitude; ascending
        down = np.sort(z[0] - _grid(0.0, z[0] - site_altitude_m, EXTENSION_STEP_M))
        t, rho = _isa_offset_rows(down, z[0], m[0, 5], m[0, 4], None)
        wind = np.tile(m[0, 1:4], (len(down), 1))
        blocks.insert(0, np.column_stack([down, wind, rho, t]))
    return AtmosphereTable.from_matrix(np.vstack(blocks), source=table.source)
