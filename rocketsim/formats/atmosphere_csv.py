"""The atmosphere table CSV of docs/atmosphere.md (source ``"table"``; also what
``rocketsim atmosphere -o`` writes).

Header, these names in any order (``rocketsim.atmosphere.table.COLUMNS``):
``altitude_m,wind_east_mps,wind_north_mps,wind_up_mps,density_kgm3,temperature_K`` —
altitude above mean sea level (m), the AIR's velocity toward east, north and up (m/s),
density (kg/m³), temperature (K). Blank lines and lines starting with ``#`` are ignored.
The file is UTF-8 (a UTF-8/16/32 byte-order mark is accepted; :mod:`rocketsim.formats.textdecode`).

``altitude_m``, ``wind_east_mps`` and ``wind_north_mps`` are required; the others may be left
out (a wind-only table from a balloon or a forecast is common), and are then filled in, with
:func:`fill_note` saying so:

* ``wind_up_mps`` → 0 (still air vertically, as the ERA5 and sounding readers assume);
* ``temperature_K`` → the US Standard Atmosphere 1976 temperature at that altitude
  (:func:`rocketsim.atmosphere.isa.isa`);
* ``density_kgm3`` → ideal gas, ρ = p/(R·T) (USSA-1976 eq. 42), with p the USSA-1976 pressure
  at that altitude and T the table's temperature when given (ISA's otherwise, which is then
  exactly ISA's density). A day's temperature departs from ISA by up to ~10 %, its pressure
  near the ground by ~3 %, so using the given temperature is the better density.

Rejected, with an :class:`~rocketsim.errors.InputError` naming the file and line (all
problems at once, up to a limit): unknown, missing or repeated columns; rows with the wrong
number of cells; non-numeric or non-finite cells; altitudes that do not strictly increase;
density or temperature ≤ 0; a table without rows.
"""

from __future__ import annotations

import csv
import difflib
import io
import math
from pathlib import Path

import numpy as np

from rocketsim.atmosphere.table import COLUMNS, AtmosphereTable
from rocketsim.formats._csvtext import data_lines
from rocketsim.formats.textdecode import decode_text
from rocketsim.errors import InputError, Problem
from rocketsim.atomic import atomic_write_text

#: Stop collecting problems after this many (a wrong file would otherwise give thousands).
MAX_PROBLEMS = 20
#: Columns every table must have; the others of :data:`COLUMNS` are filled in when absent.
REQUIRED: tuple[str, ...] = ("altitude_m", "wind_east_mps", "wind_north_mps")
OPTIONAL: tuple[str, ...] = tuple(c for c in COLUMNS if c not in REQUIRED)


def _header_problems(names: list[str], source: str, line: int) -> list[Problem]:
    """Problems with the header row (unknown, repeated, missing required columns)."""
    where = f"line {line}"
    problems = []
    for name in names:
        if name not in COLUMNS:
            close = difflib.get_close_matches(name, COLUMNS, n=1, cutoff=0.6)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            problems.append(Problem(source, where, f"unknown column {name!r}{hint}; expected {', '.join(COLUMNS)} "
                                    f"({', '.join(OPTIONAL)} optional)"))
    for name in sorted({n for n in names if names.count(n) > 1}):
        problems.append(Problem(source, where, f"column {name!r} appears more than once"))
    for name in REQUIRED:
        if name not in names:
            problems.append(Problem(source, where, f"missing column {name!r}"))
    return problems


def parse_atmosphere_csv(text: str, source: str) -> AtmosphereTable:
    """Parse atmosphere-table CSV ``text``; ``source`` names the file in error messages."""
    return parse_atmosphere_csv_filled(text, source)[0]


def parse_atmosphere_csv_filled(text: str, source: str) -> tuple[AtmosphereTable, tuple[str, ...]]:
    """Parse ``text``: the table and the optional columns that were absent and filled in."""
    rows = data_lines(text)
    if not rows:
        raise InputError.single(source, "", "empty file: expected the header " + ",".join(COLUMNS))
    header_line, names = rows[0]
    problems = _header_problems(names, source, header_line)
    if problems:
        raise InputError(problems)
    present = [c for c in COLUMNS if c in names]
    order = [names.index(c) for c in present]
    values: list[list[float]] = []
    last_altitude = -math.inf
    for number, cells in rows[1:]:
        where = f"line {number}"
        if len(cells) != len(names):
            problems.append(Problem(source, where, f"expected {len(names)} cells, got {len(cells)}"))
        else:
            row = _parse_row(present, [cells[i] for i in order], source, where, problems)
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
    given = dict(zip(present, np.array(values, dtype=float).T))
    filled = tuple(c for c in OPTIONAL if c not in given)
    return AtmosphereTable.from_matrix(_complete(given), source=source), filled


def _complete(given: dict[str, np.ndarray]) -> np.ndarray:
    """The (n, 6) matrix in COLUMNS order, absent optional columns filled (module docstring)."""
    from rocketsim.atmosphere.isa import R_AIR, isa

    z = given["altitude_m"]
    columns = dict(given)
    columns.setdefault("wind_up_mps", np.zeros_like(z))
    if "temperature_K" not in columns or "density_kgm3" not in columns:
        t_isa, p_isa, _ = isa(z)
        columns.setdefault("temperature_K", np.asarray(t_isa, dtype=float))
        # ideal gas with the standard pressure at that altitude (USSA-1976 eq. 42: ρ = p M0/(R* T))
        columns.setdefault("density_kgm3", np.asarray(p_isa, dtype=float) / (R_AIR * columns["temperature_K"]))
    return np.column_stack([columns[c] for c in COLUMNS])


def fill_note(source: str, filled: tuple[str, ...]) -> str | None:
    """A one-line note saying which columns were filled in, or None when none were."""
    if not filled:
        return None
    how = {"wind_up_mps": "0", "temperature_K": "the ISA temperature",
           "density_kgm3": "p_ISA/(R·T)" if "temperature_K" not in filled else "the ISA density"}
    return f"{source}: no {', '.join(filled)} column{'s' if len(filled) > 1 else ''}: " \
           + "; ".join(f"{c} = {how[c]}" for c in filled) + " (US Standard Atmosphere 1976)"


def _parse_row(names: list[str], cells: list[str], source: str, where: str, problems: list[Problem]) -> list[float] | None:
    """Cells of the ``names`` columns → floats, or None after appending the row's problems."""
    row: list[float] = []
    ok = True
    for name, cell in zip(names, cells):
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


def _read_text(path: Path) -> str:
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError.single(str(path), "", f"cannot read atmosphere table: {exc.strerror or exc}") from None
    return decode_text(data, str(path), "atmosphere table")


def read_atmosphere_csv(path: Path | str) -> AtmosphereTable:
    """Read an atmosphere-table CSV file (see the module docstring)."""
    return read_atmosphere_csv_filled(path)[0]


def read_atmosphere_csv_filled(path: Path | str) -> tuple[AtmosphereTable, tuple[str, ...]]:
    """Read a file: the table and the optional columns that were absent and filled in."""
    path = Path(path)
    return parse_atmosphere_csv_filled(_read_text(path), str(path))


def filled_columns(path: Path | str) -> tuple[str, ...]:
    """The optional columns the file's header lacks (read cheaply: the header only); ``()``
    when the file cannot be read (the reader reports that itself)."""
    try:
        rows = data_lines(_read_text(Path(path))[:65536])
    except InputError:
        return ()
    if not rows:
        return ()
    names = rows[0][1]
    return tuple(c for c in OPTIONAL if c not in names)


def format_atmosphere_csv(table: AtmosphereTable) -> str:
    """The table as CSV text with the header of :data:`rocketsim.atmosphere.table.COLUMNS`
    (floats written with repr, exact)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in table.as_matrix():
        writer.writerow([repr(float(v)) for v in row])
    return out.getvalue()


def write_atmosphere_csv(table: AtmosphereTable, path: Path | str) -> Path:
    """Write the table atomically: a temporary file in the same folder, then os.replace.

    An interrupted write never leaves a half-written ``path``. Returns the path.
    """
    return atomic_write_text(path, format_atmosphere_csv(table))
