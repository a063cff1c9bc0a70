"""Motor folders: what the motor library searches, read without reading every curve.

The folders searched, in order (first wins): the ``search_dirs`` passed in (a mission's
``motors/`` folder), then those listed in ``$ROCKETSIM_MOTOR_PATH`` (``os.pathsep``-separated),
then the shipped library ``motors/`` (``rocketsim/data/motors`` in an installed package).
Folders that do not exist are skipped.

* A folder with a lookup table (``names.json``, beside ``index.csv``; the shipped library,
  built by ``tools/build_motor_library.py``; :mod:`rocketsim.formats.motor_index`) is known
  from that table alone: a lookup reads it and then only the one curve it needs.
* Any other folder is read file by file (``.eng``, ``.rse``, in name order; each file read
  once per (path, mtime, size)). A file that cannot be read is *skipped*, not fatal: the
  other motors stay findable and :class:`Skipped` says what was skipped and why.

Finding motors by name is :mod:`rocketsim.motors.library`. No state beyond small
caches keyed on (path, mtime, size).
"""

from __future__ import annotations

import dataclasses
import functools
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import rocketsim
from rocketsim.errors import InputError, Problem
from rocketsim.formats.eng import read_eng
from rocketsim.formats.motor_index import (
    INDEX_NAME,
    LOOKUP_COLUMNS,
    LOOKUP_NAME,
    Lookup,
    MotorEntry,
    alias_keys,
    entry_of,
    lookup_keys,
    read_index,
    read_lookup,
)
from rocketsim.formats.motor_names import normalise
from rocketsim.values.motor import Motor

MOTOR_PATH_ENV = "ROCKETSIM_MOTOR_PATH"


def _read_rse(path: str | os.PathLike[str]) -> list[Motor]:
    # imported on first use: the shipped library is all .eng, and xml.etree costs a
    # flight's start-up ~5 ms for nothing
    from rocketsim.formats.rse import read_rse

    return read_rse(path)


#: Motor file readers by (lower-case) extension.
READERS = {".eng": read_eng, ".rse": _read_rse}


def repo_motor_dir() -> Path:
    """The shipped motors: ``rocketsim/data/motors`` (in the repository a link to the
    top-level ``motors/`` folder; in an installed wheel a copy of it), else ``motors/``
    beside the package (a checkout where the link could not be made)."""
    package = Path(rocketsim.__file__).resolve().parent
    packaged = package / "data" / "motors"
    return packaged if packaged.is_dir() else package.parent / "motors"


def motor_search_dirs(search_dirs: Iterable[str | os.PathLike[str]] | None = None) -> list[Path]:
    """The folders searched, in order: ``search_dirs``, ``$ROCKETSIM_MOTOR_PATH``, ``motors/``."""
    dirs = [Path(d) for d in (search_dirs or [])]
    dirs += [Path(d) for d in os.environ.get(MOTOR_PATH_ENV, "").split(os.pathsep) if d.strip()]
    dirs.append(repo_motor_dir())
    unique: list[Path] = []
    seen: set[Path] = set()
    for d in dirs:
        if d.is_dir() and d.resolve() not in seen:
            seen.add(d.resolve())
            unique.append(d)
    return unique


# --- reading files -----------------------------------------------------------------------------

def _stat_key(path: Path) -> tuple[str, int, int]:
    stat = path.stat()
    return str(path), stat.st_mtime_ns, stat.st_size


@functools.lru_cache(maxsize=512)
def _read_cached(path: str, mtime_ns: int, size: int) -> tuple[Motor, ...]:
    """Read one motor file; the key includes mtime and size so edits are seen."""
    return tuple(READERS[Path(path).suffix.lower()](path))


def load_motor_file(path: str | os.PathLike[str]) -> list[Motor]:
    """All motors in a ``.eng`` or ``.rse`` file (chosen by extension, any case)."""
    p = Path(path)
    if p.suffix.lower() not in READERS:
        raise InputError.single(p.name, "", f"unsupported motor file type {p.suffix!r} (use .eng or .rse)")
    try:
        key = _stat_key(p)
    except OSError as exc:
        raise InputError.single(p.name, "", f"cannot read motor file: {exc.strerror or exc}") from None
    return list(_read_cached(*key))


@functools.lru_cache(maxsize=8)
def _index_cached(path: str, mtime_ns: int, size: int):
    return read_index(path)


# --- folders -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Skipped:
    """A motor file that could not be read: its problems, and the names it seems to hold
    (its file stem and the code its header starts with, normalised)."""

    path: Path
    problems: tuple[Problem, ...]
    names: frozenset[str]

    def summary(self) -> str:
        """One line: the file and its first fault (and how many more)."""
        first = self.problems[0] if self.problems else Problem(self.path.name, "", "cannot be read")
        where = f"{first.where}: " if first.where else ""
        more = f" (and {len(self.problems) - 1} more)" if len(self.problems) > 1 else ""
        return f"{self.path}: {where}{first.message}{more}"


_SNIFF_ENG = re.compile(r"^[ \t]*([^;\s]+)[ \t]+\S+[ \t]+\S+", re.MULTILINE)
_SNIFF_RSE = re.compile(r"\bcode\s*=\s*[\"']([^\"']+)[\"']")


def _sniffed_names(path: Path) -> frozenset[str]:
    """What a broken file would be asked for by: its stem and its header's first word(s)."""
    names = {normalise(path.stem)}
    try:
        with path.open("rb") as handle:
            head = handle.read(65536).decode("latin-1")
    except OSError:
        return frozenset(names)
    pattern = _SNIFF_RSE if path.suffix.lower() == ".rse" else _SNIFF_ENG
    for match in list(pattern.finditer(head))[:1 if pattern is _SNIFF_ENG else 50]:
        names.add(normalise(match.group(1)))
    return frozenset(names)


class FolderScan:
    """The curves of one folder (from its lookup table or its files) and the files skipped.

    Curves are numbered in folder order. An indexed folder answers name lookups and loads
    curves from its lookup table alone (``names.json``); a :class:`MotorEntry` with every
    column is built only for the curves a caller asks for (:meth:`entry`), from
    ``index.csv``, which is read then.
    """

    def __init__(self, folder: Path, skipped: tuple[Skipped, ...] = (), *,
                 entries: tuple[MotorEntry, ...] = (), lookup: Lookup | None = None) -> None:
        self.folder = folder
        self.skipped = skipped
        self.indexed = lookup is not None
        self._entries = entries
        if lookup is not None:
            columns = lookup.columns
            self._keys: tuple[dict[str, list[int]], dict[str, list[int]]] | None = (lookup.codes, lookup.names)
            self._aliases = lookup.aliases
        else:
            columns = {name: [getattr(e, name) for e in entries] for name in LOOKUP_COLUMNS}
            self._keys = lookup_keys(columns["code"], [e.designation for e in entries],
                                     [e.common_name for e in entries])
            self._aliases = alias_keys([e.aliases for e in entries])
        self.files: list[str] = columns["file"]
        self.makers: list[str] = columns["maker"]
        self.motors: list[str] = columns["motor"]
        self.codes: list[str] = columns["code"]
        self.manufacturers: list[str] = columns["manufacturer"]
        # motor id → the curve a name finds: the one marked chosen, else the motor's first
        self.chosen: dict[str, int] = {}
        for i, (motor, chosen) in enumerate(zip(self.motors, columns["chosen"])):
            if chosen:
                self.chosen.setdefault(motor, i)
        for i, motor in enumerate(self.motors):
            self.chosen.setdefault(motor, i)
        self._stems: dict[str, int] | None = None

    def __len__(self) -> int:
        return len(self.files)

    def entry(self, number: int) -> MotorEntry:
        """Curve ``number`` of the folder with every index column."""
        if not self.indexed:
            return self._entries[number]
        index = _index_cached(*_stat_key(self.folder / INDEX_NAME))
        if len(index) != len(self.files) or index.rows[number][0] != self.files[number]:
            raise InputError.single(INDEX_NAME, "", f"{self.folder}: {INDEX_NAME} and {LOOKUP_NAME} do not match "
                                                    "(rebuild the library with tools/build_motor_library.py)")
        return index.entry(number)

    def entries(self) -> list[MotorEntry]:
        """Every curve of the folder."""
        return [self.entry(i) for i in range(len(self))]

    def motor(self, number: int) -> Motor:
        """The :class:`Motor` of curve ``number`` (its file read once, cached); an indexed
        curve takes the index's manufacturer name ("Cesaroni", not the file's "CTI")."""
        motors = load_motor_file(self.folder / self.files[number])
        code = self.codes[number]
        motor = next((m for m in motors if m.code == code), motors[0])
        if self.indexed and motor.manufacturer != self.manufacturers[number]:
            motor = dataclasses.replace(motor, manufacturer=self.manufacturers[number])
        return motor

    def keys(self) -> tuple[dict[str, list[int]], dict[str, list[int]]]:
        """Normalised name → curve numbers: (codes in the files, designations and common names)."""
        assert self._keys is not None
        return self._keys

    def alias_rows(self, maker: str, name: str) -> list[int]:
        """The curves a relabelled motor's other name finds (``name`` normalised; ``maker``
        a key, or ``""`` for any maker)."""
        if maker:
            return list(self._aliases.get(f"{maker}:{name}", ()))
        return [i for key, rows in self._aliases.items() if key.partition(":")[2] == name for i in rows]

    def by_stem(self, stem: str) -> int | None:
        """The curve whose file name (without extension, any case) is ``stem``."""
        if self._stems is None:
            # reversed, so that the first of two equal stems wins
            self._stems = {file.rsplit(".", 1)[0].lower(): i for i, file in reversed(list(enumerate(self.files)))}
        return self._stems.get(stem)


@functools.lru_cache(maxsize=8)
def _indexed_scan(path: str, mtime_ns: int, size: int) -> FolderScan:
    return FolderScan(Path(path).parent, lookup=read_lookup(path))


def _file_entries(path: Path, folder: Path) -> list[MotorEntry]:
    """Index records of every motor in a user's file."""
    kind = {".eng": "RASP", ".rse": "RockSim"}[path.suffix.lower()]
    return [entry_of(m, path.name, folder, source_format=kind, data_source="file")
            for m in load_motor_file(path)]


def scan_folder(folder: Path) -> FolderScan:
    """The curves of ``folder``: from its lookup table when it has one, else from its files
    (the first curve of each motor, in name order, is its chosen one)."""
    lookup = folder / LOOKUP_NAME
    if lookup.is_file():
        return _indexed_scan(*_stat_key(lookup))
    entries: list[MotorEntry] = []
    skipped: list[Skipped] = []
    seen: set[str] = set()
    try:
        paths = sorted((p for p in folder.iterdir() if p.suffix.lower() in READERS), key=lambda p: p.name)
    except OSError as exc:
        problem = Problem(str(folder), "", f"cannot list the folder: {exc.strerror or exc}")
        return FolderScan(folder, (Skipped(folder, (problem,), frozenset()),))
    for path in paths:
        if not path.is_file():
            continue
        try:
            found = _file_entries(path, folder)
        except InputError as exc:
            skipped.append(Skipped(path, exc.problems, _sniffed_names(path)))
            continue
        for e in found:
            entries.append(dataclasses.replace(e, chosen=e.motor not in seen))
            seen.add(e.motor)
    return FolderScan(folder, tuple(skipped), entries=tuple(entries))


@dataclass(frozen=True)
class Catalogue:
    """Every folder searched, in search order."""

    folders: tuple[FolderScan, ...]

    @property
    def entries(self) -> list[MotorEntry]:
        """Every curve, in search order (folder by folder)."""
        return [e for scan in self.folders for e in scan.entries()]

    @property
    def skipped(self) -> list[Skipped]:
        """Every unreadable file met."""
        return [s for scan in self.folders for s in scan.skipped]


def catalogue(search_dirs: Iterable[str | os.PathLike[str]] | None = None) -> Catalogue:
    """The motors of every search folder (see the module doc), without reading curves of
    indexed folders."""
    return Catalogue(tuple(scan_folder(d) for d in motor_search_dirs(search_dirs)))


def load_entry(entry: MotorEntry) -> Motor:
    """The :class:`Motor` of an entry (its file read once, cached); an indexed curve takes
    the index's manufacturer name (``"Cesaroni"``, not the file's ``"CTI"``)."""
    motors = load_motor_file(entry.path)
    motor = next((m for m in motors if m.code == entry.code), motors[0])
    if entry.data_source != "file" and motor.manufacturer != entry.manufacturer:
        motor = dataclasses.replace(motor, manufacturer=entry.manufacturer)
    return motor


def list_motors(search_dirs: Iterable[str | os.PathLike[str]] | None = None) -> list[Motor]:
    """The chosen curve of every motor in the search folders, read (slow for the whole
    library: prefer :func:`catalogue`, which reads only the index)."""
    return [load_entry(e) for e in catalogue(search_dirs).entries if e.chosen]
