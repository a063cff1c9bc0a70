"""The motor library's index: one row per thrust curve, so a lookup reads one file, not 1700.

``motors/index.csv`` (written by ``tools/build_motor_library.py``) is a CSV file whose header
row is :data:`COLUMNS` (units in the names: mm, N·s, N, s, kg) and which has one row per
curve file in the same folder (:class:`MotorEntry`). Lists are written as text: ``delays_s``
space-separated (``"7 17"``), ``repairs`` separated by :data:`LIST_SEPARATOR`; booleans as
``true``/``false``. Rows of one motor share ``motor``; exactly one of them has ``chosen``
true (the curve a name finds; the others stay reachable by their file name).
``motors/excluded.csv`` lists the reference files left out (``reference``, ``reasons``).

A spreadsheet or ``pandas.read_csv`` reads the index as it is. Rows become
:class:`MotorEntry` objects (typed, checked) only when asked for.

``motors/names.json`` is the index's lookup table, written beside it: for each row the
columns a name lookup and a flight need (file, maker key, manufacturer, code, motor id,
chosen), and two maps from a normalised name to row numbers — ``codes`` (the code in each
file) and ``names`` (designations and common names). ``rocketsim fly`` reads only this
file and the one curve (about 2 ms to parse, against 10–15 ms for the whole index, whose
floats are the slow part) and never has to normalise 3400 names itself.

:func:`entry_of` makes the same record from a :class:`~rocketsim.values.motor.Motor` read
from a user's folder (which has no index).
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import os
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from rocketsim.errors import InputError
from rocketsim.formats.motor_delays import parse_delays, split_name_delay
from rocketsim.formats.motor_makers import maker_key, maker_name
from rocketsim.formats.motor_names import common_name, designated_class, normalise
from rocketsim.values.motor import Motor

INDEX_NAME = "index.csv"
EXCLUDED_NAME = "excluded.csv"
LOOKUP_NAME = "names.json"
LOOKUP_FORMAT = "rocketsim-motor-names/2"
#: The index columns copied into the lookup table, in order.
LOOKUP_COLUMNS = ("file", "maker", "manufacturer", "code", "motor", "chosen")
#: Between the entries of a list column (``repairs``).
LIST_SEPARATOR = " | "


@dataclass(frozen=True)
class MotorEntry:
    """One thrust curve of the library, without its points.

    ``file`` is the curve's file name in ``folder``; ``maker`` the manufacturer key and
    ``manufacturer`` its display name; ``code`` the designation inside the file,
    ``designation`` ThrustCurve.org's (``""`` when none or not trusted), ``common_name``
    class letter + average thrust; ``impulse_class`` the class it is sold as. Sizes in mm,
    impulse N·s, thrusts N, times s, masses kg. ``delays`` is the file's field as written,
    ``delays_s`` the delays it lists (s) and ``plugged`` whether a plugged variant is
    listed (:mod:`rocketsim.formats.motor_delays`). ``motor`` identifies the motor (curves
    of one motor share it) and ``chosen`` marks the curve its name finds. ``data_source``
    is ``cert`` / ``mfr`` / ``user`` (ThrustCurve.org's index) or ``crs``; ``reference``
    the source file under the reference data; ``repairs`` what the build changed;
    ``aliases`` other names of the motor as ``maker:name`` (a relabelled motor: Estes'
    ``estes:G40`` is AeroTech's G40W).
    """

    file: str
    maker: str
    manufacturer: str
    code: str
    designation: str
    common_name: str
    impulse_class: str
    diameter_mm: float
    length_mm: float
    total_impulse_ns: float
    average_thrust_n: float
    peak_thrust_n: float
    burn_time_s: float
    loaded_mass_kg: float
    propellant_mass_kg: float
    points: int
    delays: str
    delays_s: tuple[float, ...]
    plugged: bool
    motor: str
    chosen: bool
    data_source: str
    source_format: str
    contributor: str
    reference: str
    repairs: tuple[str, ...]
    aliases: tuple[str, ...] = ()
    folder: Path = Path(".")

    @property
    def path(self) -> Path:
        """The curve file."""
        return self.folder / self.file

    @property
    def label(self) -> str:
        """``"Cesaroni K660"``: manufacturer and code."""
        return f"{self.manufacturer} {self.code}".strip()

    def record(self) -> dict[str, Any]:
        """The entry as a JSON-ready dict (the columns, plus ``path``)."""
        out = {name: getattr(self, name) for name in COLUMNS}
        out["delays_s"] = list(self.delays_s)
        out["repairs"] = list(self.repairs)
        out["aliases"] = list(self.aliases)
        out["path"] = str(self.path)
        return out


#: The columns of the index, in file order (every field of MotorEntry but ``folder``).
COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(MotorEntry) if f.name != "folder")

_FLOATS = frozenset(f.name for f in fields(MotorEntry) if f.type == "float")
_LISTS = {"delays_s": " ", "repairs": LIST_SEPARATOR, "aliases": LIST_SEPARATOR}


def entry_of(motor: Motor, file: str, folder: Path, /, **overrides: Any) -> MotorEntry:
    """The index record of a motor read from a file (a user's folder, or the library build).

    ``overrides`` set fields the file cannot know (designation, data source, chosen, ...).
    """
    delays = parse_delays(motor.delays)
    designation = str(overrides.get("designation", ""))
    key = maker_key(motor.manufacturer)
    base = MotorEntry(
        file=file,
        maker=key,
        manufacturer=maker_name(motor.manufacturer),
        code=motor.code,
        designation=designation,
        common_name=common_name(motor.code, designation),
        impulse_class=designated_class(motor.code, designation, motor.total_impulse_ns),
        diameter_mm=round(motor.diameter_m * 1000.0, 6),
        length_mm=round(motor.length_m * 1000.0, 6),
        total_impulse_ns=round(motor.total_impulse_ns, 4),
        average_thrust_n=round(motor.average_thrust_n, 4),
        peak_thrust_n=round(motor.peak_thrust_n, 4),
        burn_time_s=round(motor.burn_time_s, 6),
        loaded_mass_kg=motor.loaded_mass_kg,
        propellant_mass_kg=motor.propellant_mass_kg,
        points=int(len(motor.time_s)),
        delays=motor.delays,
        delays_s=delays.seconds,
        plugged=delays.plugged,
        motor=f"{key}/{normalise(designation or motor.code)}",
        chosen=True,
        data_source="",
        source_format=Path(file).suffix.lstrip(".").lower(),
        contributor="",
        reference="",
        repairs=(),
        aliases=(),
        folder=folder,
    )
    return replace(base, **overrides)


def _cell(name: str, value: Any) -> str:
    if name in _LISTS:
        return _LISTS[name].join(f"{v:g}" if isinstance(v, float) else str(v) for v in value)
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def format_index(entries: list[MotorEntry]) -> str:
    """The text of ``index.csv``: the header row, then one row per entry (``\\n`` line ends)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for e in entries:
        writer.writerow([_cell(name, getattr(e, name)) for name in COLUMNS])
    return out.getvalue()


def format_excluded(excluded: list[tuple[str, list[str]]]) -> str:
    """The text of ``excluded.csv``: ``reference, reasons`` rows."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(("reference", "reasons"))
    for reference, reasons in excluded:
        writer.writerow((reference, LIST_SEPARATOR.join(reasons)))
    return out.getvalue()


class MotorIndex:
    """A read index: its rows as text, turned into :class:`MotorEntry` objects only when
    asked for, so a lookup costs one CSV read and a few column scans."""

    def __init__(self, rows: list[list[str]], path: Path) -> None:
        self.rows = rows
        self.path = path
        self._entries: dict[int, MotorEntry] = {}

    def __len__(self) -> int:
        return len(self.rows)

    def column(self, name: str) -> list[str]:
        """One column's text, row by row."""
        i = COLUMNS.index(name)
        return [row[i] for row in self.rows]

    def entry(self, number: int) -> MotorEntry:
        """Row ``number`` (from 0) as an entry; a damaged row is an :class:`InputError`."""
        if number not in self._entries:
            self._entries[number] = _entry(self.rows[number], number + 2, self.path)
        return self._entries[number]

    def entries(self) -> tuple[MotorEntry, ...]:
        """Every row as an entry."""
        return tuple(self.entry(i) for i in range(len(self.rows)))


def _bad(path: Path, where: str, message: str) -> InputError:
    return InputError.single(path.name, where, f"{message} (a damaged install? rebuild the library with "
                                               "tools/build_motor_library.py)")


def _entry(row: list[str], line: int, path: Path) -> MotorEntry:
    values: dict[str, Any] = {}
    for name, text in zip(COLUMNS, row):
        try:
            if name in _LISTS:
                items = [t for t in text.split(_LISTS[name].strip() or None) if t.strip()] if text else []
                values[name] = tuple(float(t) for t in items) if name == "delays_s" else tuple(t.strip() for t in items)
            elif name in _FLOATS:
                values[name] = float(text)
            elif name == "points":
                values[name] = int(text)
            elif name in ("plugged", "chosen"):
                if text not in ("true", "false"):
                    raise ValueError(text)
                values[name] = text == "true"
            else:
                values[name] = text
        except ValueError:
            raise _bad(path, f"line {line}", f"{name}: cannot read {text!r}") from None
    return MotorEntry(**values, folder=path.parent)


def parse_index(text: str, path: Path) -> MotorIndex:
    """An index from its text; ``path`` (the index file) names it in errors and gives the folder."""
    try:
        rows = list(csv.reader(io.StringIO(text)))
    except csv.Error as exc:
        raise _bad(path, "", f"invalid CSV: {exc}") from None
    if not rows or tuple(rows[0]) != COLUMNS:
        raise _bad(path, "line 1", "not a motor index of this rocketsim version (its header row differs)")
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(COLUMNS):
            raise _bad(path, f"line {line}", f"expected {len(COLUMNS)} values, got {len(row)}")
    return MotorIndex(rows[1:], path)


def _read_text(path: str | os.PathLike[str], what: str) -> tuple[str, Path]:
    """The file's UTF-8 text; a missing or unreadable file is an :class:`InputError` naming it."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8"), p
    except (OSError, UnicodeDecodeError) as exc:
        raise _bad(p, "", f"cannot read the {what}: {getattr(exc, 'strerror', None) or exc}") from None


def read_index(path: str | os.PathLike[str]) -> MotorIndex:
    """Read ``index.csv``; a missing or damaged file is an :class:`InputError` naming it."""
    return parse_index(*_read_text(path, "motor index"))


# --- the lookup table (names.json) -----------------------------------------------------------

def lookup_keys(codes: list[str], designations: list[str], commons: list[str]) -> tuple[dict[str, list[int]],
                                                                                       dict[str, list[int]]]:
    """(normalised code → rows, normalised designation (with and without its delay) or common
    name → rows)."""
    by_code: dict[str, list[int]] = {}
    by_name: dict[str, list[int]] = {}
    for i, code in enumerate(codes):
        by_code.setdefault(normalise(code), []).append(i)
    for i, (designation, common) in enumerate(zip(designations, commons)):
        # a designation also without its delay ("2437K660-17A" -> "2437K660")
        plain = split_name_delay(designation)[0] if designation else ""
        for key in dict.fromkeys(normalise(n) for n in (designation, plain, common) if n):
            by_name.setdefault(key, []).append(i)
    return by_code, by_name


@dataclass(frozen=True)
class Lookup:
    """The lookup table: :data:`LOOKUP_COLUMNS` as lists (one value per index row) and the
    two name maps (see the module doc)."""

    columns: dict[str, list[Any]]
    codes: dict[str, list[int]]
    names: dict[str, list[int]]
    aliases: dict[str, list[int]]  # "maker:NORMALISEDNAME" -> rows (a relabelled motor's other names)


def alias_keys(aliases: list[tuple[str, ...]]) -> dict[str, list[int]]:
    """``"maker:NAME"`` (the name normalised) → rows, from each row's aliases."""
    out: dict[str, list[int]] = {}
    for i, items in enumerate(aliases):
        for alias in items:
            maker, _, name = alias.partition(":")
            out.setdefault(f"{maker}:{normalise(name)}", []).append(i)
    return out


def format_lookup(entries: list[MotorEntry]) -> str:
    """The text of ``names.json`` for the rows ``entries`` (in index order)."""
    codes, names = lookup_keys([e.code for e in entries], [e.designation for e in entries],
                               [e.common_name for e in entries])
    doc = {"format": LOOKUP_FORMAT, "rows": len(entries),
           **{name: [getattr(e, name) for e in entries] for name in LOOKUP_COLUMNS},
           "codes": dict(sorted(codes.items())), "names": dict(sorted(names.items())),
           "aliases": dict(sorted(alias_keys([e.aliases for e in entries]).items()))}
    return json.dumps(doc, ensure_ascii=False, separators=(",", ":")) + "\n"


def parse_lookup(text: str, path: Path) -> Lookup:
    """A lookup table from its text; anything malformed is an :class:`InputError` naming it."""
    try:
        doc = json.loads(text)
    except (ValueError, RecursionError) as exc:
        raise _bad(path, "", f"invalid JSON: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != LOOKUP_FORMAT or not isinstance(doc.get("rows"), int):
        raise _bad(path, "", f"not a motor lookup table (format must be {LOOKUP_FORMAT!r})")
    n = doc["rows"]
    columns = {}
    for name in LOOKUP_COLUMNS:
        values = doc.get(name)
        kind = bool if name == "chosen" else str
        # set(map(type, ...)): the checks run at C speed (this file is read on every fly)
        if not isinstance(values, list) or len(values) != n or not set(map(type, values)) <= {kind}:
            raise _bad(path, name, f"must be a list of {n} {kind.__name__} values")
        columns[name] = values
    maps = []
    for name in ("codes", "names", "aliases"):
        table = doc.get(name)
        rows = list(itertools.chain.from_iterable(table.values())) if isinstance(table, dict) and \
            set(map(type, table.values())) <= {list} and all(table.values()) else None
        if rows is None or not set(map(type, rows)) <= {int} or (rows and (min(rows) < 0 or max(rows) >= n)):
            raise _bad(path, name, f"must map names to lists of row numbers below {n}")
        maps.append(table)
    return Lookup(columns, maps[0], maps[1], maps[2])


def read_lookup(path: str | os.PathLike[str]) -> Lookup:
    """Read ``names.json`` (see :func:`parse_lookup`)."""
    return parse_lookup(*_read_text(path, "motor lookup table"))
