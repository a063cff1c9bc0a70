"""University of Wyoming TEXT:LIST radiosonde soundings (source ``"sounding"``;
docs/atmosphere.md).

Layout: an optional title line, a dashed rule, a names row (``PRES HGHT TEMP DWPT ...``),
a units row, another rule, then data rows of fixed 7-character columns. Fields can be
blank (rows below the ground often hold only PRES and HGHT), so rows are cut by position,
and each name's column is found from where it ends in the names row. The table ends at the
first line that is not a data row (the "Station information" footer, a rule, text).

Used columns: PRES (hPa), HGHT (geopotential metres above MSL → geometric altitude,
``isa.geometric_altitude``), TEMP (°C), DRCT (degrees true the wind blows FROM) and SKNT
(knots) — or SPED (m/s) in the newer layout. Rows missing any of these are skipped (they
are below-ground or wind-less levels, not interpolated). Density is dry,
ρ = PRES·100 / (R T) (the moist virtual-temperature correction, ≤ 1 %, is not applied).
Units go through ``rocketsim.formats.met_units``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from rocketsim.atmosphere.isa import R_AIR, geometric_altitude
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.formats.met_units import to_si, wind_from

#: Width of every column of the TEXT:LIST table, characters.
COLUMN_WIDTH = 7
#: Sounding column → unit (a key of ``met_units.TO_SI``); one of SKNT/SPED is needed.
COLUMN_UNITS: dict[str, str] = {"PRES": "hPa", "HGHT": "m", "TEMP": "degC", "DRCT": "deg", "SKNT": "kt", "SPED": "m/s"}
_REQUIRED = ("PRES", "HGHT", "TEMP", "DRCT")


def _columns(names_row: str) -> dict[str, int]:
    """Column index of each name in the names row (names are right-aligned in 7 chars)."""
    columns: dict[str, int] = {}
    position = 0
    for token in names_row.split():
        start = names_row.index(token, position)
        position = start + len(token)
        columns[token] = (position - 1) // COLUMN_WIDTH
    return columns


def _cell(line: str, column: int) -> str:
    """The stripped text of one fixed-width column of ``line``."""
    return line[column * COLUMN_WIDTH : (column + 1) * COLUMN_WIDTH].strip()


def _is_rule(line: str) -> bool:
    return bool(line.strip()) and set(line.strip()) == {"-"}


def _find_table(lines: list[str], source: str) -> tuple[int, dict[str, int]]:
    """Index of the first data line and the column map, or an InputError."""
    for i, line in enumerate(lines):
        tokens = line.split()
        if "PRES" in tokens and "HGHT" in tokens:
            columns = _columns(line)
            start = i + 1
            if start < len(lines) and not _is_rule(lines[start]):
                start += 1  # the units row
            if start < len(lines) and _is_rule(lines[start]):
                start += 1
            missing = [n for n in _REQUIRED if n not in columns]
            if "SKNT" not in columns and "SPED" not in columns:
                missing.append("SKNT or SPED")
            if missing:
                raise InputError.single(source, f"line {i + 1}", f"missing column(s) {', '.join(missing)}")
            return start, columns
    raise InputError.single(source, "", "no sounding table found (expected a names row with PRES and HGHT)")


def parse_sounding(text: str, source: str) -> AtmosphereTable:
    """Parse Wyoming TEXT:LIST ``text``; ``source`` names the file in error messages."""
    lines = text.splitlines()
    start, columns = _find_table(lines, source)
    speed_name = "SKNT" if "SKNT" in columns else "SPED"
    wanted = (*_REQUIRED, speed_name)
    rows: list[list[float]] = []
    last_line = 0
    for number, line in enumerate(lines[start:], start=start + 1):
        cells = line.split()
        if not cells or not all(_is_number(c) for c in cells):
            break  # footer, rule or text: the table has ended
        raw = [_cell(line, columns[name]) for name in wanted]
        if not all(raw):
            continue  # below ground or no wind at this level
        if not all(_is_number(v) for v in raw):
            raise InputError.single(source, f"line {number}", "a column is not a number (misaligned row?)")
        values = [float(to_si(float(v), COLUMN_UNITS[name])) for v, name in zip(raw, wanted)]
        if not all(math.isfinite(v) for v in values):
            raise InputError.single(source, f"line {number}", "non-finite value")
        if rows and not values[1] > rows[-1][1]:
            raise InputError.single(source, f"line {number}", f"HGHT must increase, got {raw[1]} after line {last_line}")
        if not values[0] > 0.0 or not values[2] > 0.0:
            raise InputError.single(source, f"line {number}", "PRES and TEMP must give positive p and T")
        if not 0.0 <= values[3] <= 360.0 or values[4] < 0.0:
            raise InputError.single(source, f"line {number}", "DRCT must be 0–360 and speed ≥ 0")
        if not -1000.0 <= values[1] <= 86_000.0:
            raise InputError.single(source, f"line {number}", f"HGHT {raw[1]} m is outside −1000 … 86000")
        rows.append(values)
        last_line = number
    if not rows:
        raise InputError.single(source, "", "no complete levels (PRES, HGHT, TEMP, DRCT and speed) in the sounding")
    data = np.array(rows)
    pressure, height, temperature, direction, speed = data.T
    east, north = wind_from(speed, direction)
    return AtmosphereTable(
        geometric_altitude(height),
        east,
        north,
        np.zeros_like(height),
        pressure / (R_AIR * temperature),
        temperature,
        source=source,
    )


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def read_sounding(path: Path | str) -> AtmosphereTable:
    """Read a University of Wyoming TEXT:LIST sounding file (see the module docstring)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="strict")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(str(path), "", f"cannot read sounding: {exc}") from exc
    return parse_sounding(text, str(path))
