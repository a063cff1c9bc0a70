"""The atmosphere table CSV of DESIGN §5 (source ``"table"``; also what ``rocketsim
atmosphere -o`` writes).

Header, exactly these six names in any order (``rocketsim.atmosphere.table.COLUMNS``):
``altitude_m,wind_east_mps,wind_north_mps,wind_up_mps,density_kgm3,temperature_K`` —
altitude above mean sea level (m), the AIR's velocity toward east, north and up (m/s),
density (kg/m³), temperature (K). Blank lines and lines starting with ``#`` are ignored.

Rejected, with an :class:`~rocketsim.errors.InputError` naming the file and line (all
problems at once, up to a limit): unknown, missing or repeated columns; rows with the wrong
number of cells; non-numeric or non-finite cells; altitudes that do not strictly increase;
density or temperature ≤ 0; a table without rows.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from rocketsim.atmosphere.table import COLUMNS, AtmosphereTable
from rocketsim.formats._csvtext import data_lines
from rocketsim.errors import InputError, Problem
from rocketsim.output.atomic import atomic_write_text

#: Stop collecting problems after this many (a wrong file would otherwise give thousands).
MAX_PROBLEMS = 20


def _header_problems(names: list[str], source: str, line: int) -> list[Problem]:
    """Problems with the header row (unknown, repeated, missing columns)."""
    where = f"line {line}"
    problems = []
    for name in names:
        if name not in COLUMNS:
            problems.append(Problem(source, where, f"unknown column {name!r}; expected {', '.join(COLUMNS)}"))
    for name in sorted({n for n in names if names.count(n) > 1}):
        problems.append(Problem(source, where, f"column {name!r} appears more than once"))
    for name in COLUMNS:
        if name not in names:
            problems.append(Problem(source, where, f"missing column {name!r}"))
    return problems


def parse_atmosphere_csv(text: str, source: str) -> AtmosphereTable:
    """Parse atmosphere-table CSV ``text``; ``source`` names the file in error messages."""
    rows = data_lines(text)
    if not rows:
        raise InputError.single(source, "", "empty file: expected the header " + ",".join(COLUMNS))
    header_line, names = rows[0]
    problems = _header_problems(names, source, header_line)
    if problems:
        raise InputError(problems)
    order = [names.index(c) for c in COLUMNS]
    values: list[list[float]] = []
    last_altitude = -math.inf
    for number, cells in rows[1:]:
        where = f"line {number}"
        if len(cells) != len(names):
            problems.append(Problem(source, where, f"expected {len(names)} cells, got {len(cells)}"))
        else:
            row = _parse_row([cells[i] for i in order], source, where, problems)
            if row is not None:
                if not row[0] > last_altitude:
                    problems.append(
                        Problem(source, where, f"altitude_m must increase, got {row[0]:g} after {last_altitude:g}")
                    )
                last_altitude = row[0]
                values.append(row)
        if len(problems) >= MAX_PROBLEMS:
            problems.append(Problem(source, "", "too many problems; stopped reading"))
            break
    if problems:
        raise InputError(problems)
    if not values:
        raise InputError.single(source, "", "no data rows after the header")
    return AtmosphereTable.from_matrix(np.array(values), source=source)


def _parse_row(cells: list[str], source: str, where: str, problems: list[Problem]) -> list[float] | None:
    """Cells in COLUMNS order → floats, or None after appending the row's problems."""
    row: list[float] = []
    ok = True
    for name, cell in zip(COLUMNS, cells):
        try:
            value = float(cell)
        except ValueError:
            problems.append(Problem(source, where, f"{name}: not a number: {cell!r}"))
            ok = False
            continue
        if not math.isfinite(value):
            problems.append(Problem(source, where, f"{name}: must be finite, got {cell!r}"))
            ok = False
        elif name in ("density_kgm3", "temperature_K") and value <= 0.0:
            problems.append(Problem(source, where, f"{name}: must be > 0, got {value:g}"))
            ok = False
        row.append(value)
    return row if ok else None


def read_atmosphere_csv(path: Path | str) -> AtmosphereTable:
    """Read an atmosphere-table CSV file (see the module docstring)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(str(path), "", f"cannot read atmosphere table: {exc}") from exc
    return parse_atmosphere_csv(text, str(path))


def format_atmosphere_csv(table: AtmosphereTable) -> str:
    """The table as CSV text with the DESIGN §5 header (floats written with repr, exact)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in table.as_matrix():
        writer.writerow([repr(float(v)) for v in row])
    return out.getvalue()


def write_atmosphere_csv(table: AtmosphereTable, path: Path | str) -> Path:
    """Write the table atomically: a temporary file in the same folder, then os.replace.

    An interrupted write never leaves a half-written ``path`` (DESIGN §1). Returns the path.
    """
    return atomic_write_text(path, format_atmosphere_csv(table))
