"""Met Office Form F214 spot wind and temperature rows (manual §2.2 ``f214read``; source
``"f214"``; docs/atmosphere.md).

Input CSV, header exactly ``altitude_ft,direction_deg,speed_kt,temperature_C``: altitude
in feet above mean sea level, the direction the wind blows FROM (degrees true), speed in
knots, temperature in °C. Rows may come in any order (the form lists them top down); they
are sorted by altitude. Blank lines and ``#`` comments are ignored. As the manual advises,
add a 0 ft row with the ground temperature (and any measured ground wind).

Conversions go through :data:`COLUMN_UNITS` and ``rocketsim.formats.met_units`` (exact
factors: 1 kt = 1852/3600 m/s — the toolbox used the mph factor 0.447, 13 % low).

Density: the toolbox took ρ = 1.2208 − 1e-4·h, a straight line. Here pressure is
integrated hydrostatically upward through the form's temperatures (linear between rows;
``rocketsim.atmosphere.hydrostatic``) from an assumed **surface pressure of 101 325 Pa at
mean sea level** (standard QNH) unless the caller gives another ``msl_pressure_Pa``;
if the lowest row is above MSL the ISA lapse rate (6.5 K/km) is assumed between MSL and
that row. ρ = p/(R T). All altitudes are taken as heights above MSL: upper rows that are
really flight levels (pressure altitudes) are not detected.

Between rows further apart than ``max_step_m`` extra rows are inserted (wind components
and temperature linear, pressure hydrostatic), so that the flight kernel's linear
interpolation of density between rows stays within ~0.05 % of the exponential profile.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from rocketsim.atmosphere.hydrostatic import hydrostatic_pressure
from rocketsim.atmosphere.isa import R_AIR
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError, Problem
from rocketsim.formats._csvtext import data_lines
from rocketsim.formats.met_units import to_si, wind_from

#: F214 CSV column → its unit (a key of ``met_units.TO_SI``), in header order.
COLUMN_UNITS: dict[str, str] = {
    "altitude_ft": "ft",
    "direction_deg": "deg",
    "speed_kt": "kt",
    "temperature_C": "degC",
}
HEADER: tuple[str, ...] = tuple(COLUMN_UNITS)

#: Standard mean-sea-level pressure, Pa (the assumed QNH).
MSL_PRESSURE_PA = 101_325.0
#: ISA tropospheric lapse rate, K/m, assumed below the lowest row.
ISA_LAPSE_K_PER_M = 0.0065
#: Plausible ranges (SI) of the converted values; anything outside is refused, not clamped.
_RANGES: dict[str, tuple[float, float]] = {
    "altitude_ft": (-1000.0, 86_000.0),  # m: below the Dead Sea … top of USSA-1976
    "direction_deg": (0.0, 360.0),
    "speed_kt": (0.0, 200.0),  # m/s (≈ 390 kt)
    "temperature_C": (123.15, 353.15),  # K: −150 … +80 °C
}
MAX_PROBLEMS = 20


def parse_f214(
    text: str, source: str, msl_pressure_Pa: float = MSL_PRESSURE_PA, max_step_m: float = 250.0
) -> AtmosphereTable:
    """Parse F214 CSV text into an atmosphere table; ``source`` names the file in errors."""
    rows = data_lines(text)
    if not rows:
        raise InputError.single(source, "", "empty file: expected the header " + ",".join(HEADER))
    header_line, names = rows[0]
    if tuple(names) != HEADER:
        raise InputError.single(
            source, f"line {header_line}", f"header must be {','.join(HEADER)}, got {','.join(names)!r}"
        )
    problems: list[Problem] = []
    values: list[list[float]] = []
    lines: list[int] = []
    for number, cells in rows[1:]:
        row = _parse_row(cells, source, f"line {number}", problems)
        if row is not None:
            values.append(row)
            lines.append(number)
        if len(problems) >= MAX_PROBLEMS:
            problems.append(Problem(source, "", "too many problems; stopped reading"))
            break
    if not problems and not values:
        problems.append(Problem(source, "", "no data rows after the header"))
    si = np.array(values, dtype=float).reshape(-1, 4)
    order = np.argsort(si[:, 0], kind="stable")
    for a, b in zip(order[:-1], order[1:]):
        if si[a, 0] == si[b, 0]:
            problems.append(Problem(source, f"line {lines[b]}", f"altitude repeats line {lines[a]}"))
    if problems:
        raise InputError(problems)
    si = si[order]
    east, north = wind_from(si[:, 2], si[:, 1])
    return f214_table(si[:, 0], east, north, si[:, 3], source, msl_pressure_Pa, max_step_m)


def _parse_row(cells: list[str], source: str, where: str, problems: list[Problem]) -> list[float] | None:
    """One data row → SI floats [altitude m, from-direction deg, speed m/s, T K], or None."""
    if len(cells) != len(HEADER):
        problems.append(Problem(source, where, f"expected {len(HEADER)} cells, got {len(cells)}"))
        return None
    row: list[float] = []
    for name, cell in zip(HEADER, cells):
        try:
            value = float(cell)
        except ValueError:
            problems.append(Problem(source, where, f"{name}: not a number: {cell!r}"))
            return None
        si = float(to_si(value, COLUMN_UNITS[name])) if math.isfinite(value) else math.nan
        low, high = _RANGES[name]
        if not low <= si <= high:
            problems.append(Problem(source, where, f"{name}: {cell} is outside the plausible range"))
            return None
        row.append(si)
    return row


def f214_table(
    altitude_m: np.ndarray,
    wind_east_mps: np.ndarray,
    wind_north_mps: np.ndarray,
    temperature_K: np.ndarray,
    source: str = "f214",
    msl_pressure_Pa: float = MSL_PRESSURE_PA,
    max_step_m: float = 250.0,
) -> AtmosphereTable:
    """Table from sorted, distinct SI rows (altitude ASL m, the air's velocity east/north
    m/s, temperature K): densified to ``max_step_m``, density from hydrostatic pressure
    anchored at ``msl_pressure_Pa`` at 0 m (see the module docstring)."""
    z = np.asarray(altitude_m, dtype=float)
    fine = _densify(z, max_step_m)
    east = np.interp(fine, z, wind_east_mps)
    north = np.interp(fine, z, wind_north_mps)
    temperature = np.interp(fine, z, temperature_K)
    # anchor row at MSL: interpolated inside the form, ISA lapse outside it
    t_msl = float(np.interp(0.0, z, temperature_K))
    if z[0] > 0.0:
        t_msl = float(temperature_K[0]) + ISA_LAPSE_K_PER_M * z[0]
    elif z[-1] < 0.0:
        t_msl = float(temperature_K[-1]) - ISA_LAPSE_K_PER_M * -z[-1]
    inserted = not np.any(fine == 0.0)
    with_msl = np.union1d(fine, [0.0])
    t_with_msl = np.interp(with_msl, fine, temperature)
    msl = int(np.searchsorted(with_msl, 0.0))
    t_with_msl[msl] = t_msl
    pressure = hydrostatic_pressure(with_msl, t_with_msl, msl, msl_pressure_Pa)
    if inserted:
        pressure = np.delete(pressure, msl)
    density = pressure / (R_AIR * temperature)
    return AtmosphereTable(fine, east, north, np.zeros_like(fine), density, temperature, source=source)


def _densify(z: np.ndarray, max_step_m: float) -> np.ndarray:
    """``z`` plus evenly spaced points so that no gap exceeds ``max_step_m``."""
    pieces = [z[:1]]
    for a, b in zip(z[:-1], z[1:]):
        n = max(1, int(math.ceil((b - a) / max_step_m - 1e-9)))
        pieces.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(pieces)


def read_f214(path: Path | str, msl_pressure_Pa: float = MSL_PRESSURE_PA) -> AtmosphereTable:
    """Read an F214 CSV file (see the module docstring)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(str(path), "", f"cannot read F214 file: {exc}") from exc
    return parse_f214(text, str(path), msl_pressure_Pa)
