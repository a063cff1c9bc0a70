"""Finding motors by name in folders of ``.eng`` / ``.rse`` files.

Search order (first wins): the ``search_dirs`` passed in, then the folders listed in
``$ROCKETSIM_MOTOR_PATH`` (``os.pathsep``-separated), then the repository's ``motors/``.
Within a folder, files are taken in name order. Folders that do not exist are skipped.

A name matches on the motor code *inside* the file (never the file name), ignoring case,
``-`` and spaces, optionally after a manufacturer (``"Cesaroni K660"``, ``"CTI K660"``):

1. an exact code match wins (``"J350W"`` is not ambiguous with ``"J350W-L"``); the same
   code in several files resolves to the first in search order, so a folder passed in
   overrides the shipped motors;
2. otherwise the name matches codes with the same class letter and average thrust whose
   impulse prefix and propellant suffix agree where both are given: ``"H153"`` finds
   ``244H153``, ``"I540"`` finds ``I540WT`` (if no other I540 exists).

Several different motors, or none, raise :class:`InputError` with close matches. Files
are read once per (path, mtime, size): a small cache, no other state.
"""

from __future__ import annotations

import difflib
import functools
import os
import re
from dataclasses import dataclass
from pathlib import Path

import rocketsim
from rocketsim.errors import InputError, Problem
from rocketsim.formats.eng import read_eng
from rocketsim.formats.rse import read_rse
from rocketsim.rocket.motor import Motor

MOTOR_PATH_ENV = "ROCKETSIM_MOTOR_PATH"

#: Motor file readers by (lower-case) extension.
READERS = {".eng": read_eng, ".rse": read_rse}

#: Manufacturer spellings (lower case, letters and digits only) → one key.
MANUFACTURER_ALIASES: dict[str, str] = {
    "cti": "cesaroni",
    "cesaroni": "cesaroni",
    "cesaronitechnology": "cesaroni",
    "cesaronitechnologyinc": "cesaroni",
    "at": "aerotech",
    "aerotech": "aerotech",
    "rcsaerotech": "aerotech",
}

# [impulse prefix] class letter, average thrust, [propellant suffix]: 244H153, I540WT, L1395-BS
_CODE = re.compile(r"(?P<prefix>[0-9]+(?:\.[0-9]+)?)?(?P<core>[A-Z][0-9]+(?:\.[0-9]+)?)(?P<suffix>.*)")


def repo_motor_dir() -> Path:
    """The shipped motors: ``rocketsim/data/motors`` (in the repository a link to the
    top-level ``motors/`` folder; in an installed wheel a copy of it), else ``motors/``
    beside the package (a checkout where the link could not be made)."""
    package = Path(rocketsim.__file__).resolve().parent
    packaged = package / "data" / "motors"
    return packaged if packaged.is_dir() else package.parent / "motors"


def motor_search_dirs(search_dirs: list[str | os.PathLike[str]] | None = None) -> list[Path]:
    """The folders searched, in order: ``search_dirs``, ``$ROCKETSIM_MOTOR_PATH``, ``motors/``."""
    dirs = [Path(d) for d in (search_dirs or [])]
    dirs += [Path(d) for d in os.environ.get(MOTOR_PATH_ENV, "").split(os.pathsep) if d.strip()]
    dirs.append(repo_motor_dir())
    unique: list[Path] = []
    for d in dirs:
        if d.is_dir() and d.resolve() not in {u.resolve() for u in unique}:
            unique.append(d)
    return unique


@functools.lru_cache(maxsize=256)
def _read_cached(path: str, mtime_ns: int, size: int) -> tuple[Motor, ...]:
    """Read one motor file; the key includes mtime and size so edits are seen."""
    return tuple(READERS[Path(path).suffix.lower()](path))


def load_motor_file(path: str | os.PathLike[str]) -> list[Motor]:
    """All motors in a ``.eng`` or ``.rse`` file (chosen by extension, any case)."""
    p = Path(path)
    if p.suffix.lower() not in READERS:
        raise InputError.single(p.name, "", f"unsupported motor file type {p.suffix!r} (use .eng or .rse)")
    try:
        stat = p.stat()
    except OSError as exc:
        raise InputError.single(p.name, "", f"cannot read motor file: {exc.strerror or exc}") from None
    return list(_read_cached(str(p), stat.st_mtime_ns, stat.st_size))


def list_motors(search_dirs: list[str | os.PathLike[str]] | None = None) -> list[Motor]:
    """Every motor in the search folders, in search order (see module doc).

    Raises :class:`InputError` naming every unreadable file found.
    """
    motors: list[Motor] = []
    problems: list[Problem] = []
    for folder in motor_search_dirs(search_dirs):
        for path in sorted(folder.iterdir(), key=lambda p: p.name):
            if path.suffix.lower() in READERS and path.is_file():
                try:
                    motors.extend(load_motor_file(path))
                except InputError as exc:
                    problems.extend(exc.problems)
    if problems:
        raise InputError(problems)
    return motors


@dataclass(frozen=True)
class _Code:
    """A motor code split for matching: full (normalised), prefix, core, suffix."""

    full: str
    prefix: str
    core: str
    suffix: str

    @classmethod
    def of(cls, code: str) -> "_Code":
        full = re.sub(r"[\s\-_]", "", code.upper())
        match = _CODE.fullmatch(full)
        if match is None:
            return cls(full, "", full, "")
        return cls(full, match["prefix"] or "", match["core"], match["suffix"])

    def compatible(self, other: "_Code") -> bool:
        """Same core; prefixes and suffixes agree wherever both are given."""
        if self.core != other.core:
            return False
        if self.prefix and other.prefix and float(self.prefix) != float(other.prefix):
            return False
        return not (self.suffix and other.suffix and self.suffix != other.suffix)


def codes_compatible(a: str, b: str) -> bool:
    """Whether two motor codes can name the same motor (``"H153"`` and ``"244H153"``: yes)."""
    return _Code.of(a).compatible(_Code.of(b))


def manufacturer_key(name: str) -> str:
    """One key per manufacturer: ``"CTI"``, ``"Cesaroni Technology Inc."`` → ``"cesaroni"``."""
    squeezed = re.sub(r"[^a-z0-9]", "", name.lower())
    return MANUFACTURER_ALIASES.get(squeezed, squeezed)


def _split_name(name: str) -> tuple[str, str]:
    """``"CTI K660"`` → (``"cesaroni"``, ``"K660"``); no manufacturer → ``""``."""
    words = name.replace("_", " ").split()
    return (manufacturer_key(" ".join(words[:-1])) if len(words) > 1 else ""), (words[-1] if words else "")


def _label(motor: Motor) -> str:
    return f"{motor.manufacturer} {motor.code}".strip()


def _distinct(motors: list[Motor]) -> list[Motor]:
    """The first motor of each (manufacturer, code), in order: later ones are shadowed."""
    seen: dict[tuple[str, str], Motor] = {}
    for m in motors:
        seen.setdefault((manufacturer_key(m.manufacturer), _Code.of(m.code).full), m)
    return list(seen.values())


def _suggestions(code: str, motors: list[Motor]) -> list[str]:
    """Close codes (difflib) to put in a 'did you mean' hint."""
    by_key: dict[str, str] = {}
    for m in motors:
        parsed = _Code.of(m.code)
        by_key.setdefault(parsed.full, m.code)
        by_key.setdefault(parsed.core, m.code)
    keys = difflib.get_close_matches(_Code.of(code).full, list(by_key), n=6, cutoff=0.5)
    hints = list(dict.fromkeys(by_key[k] for k in keys))[:4]
    if not hints:
        # Nothing spelled alike: offer the motors of the same impulse class ("K9999" → K…).
        letter = _Code.of(code).core[:1]
        hints = sorted({m.code for m in motors if _Code.of(m.code).core[:1] == letter})[:6]
    return hints


def find_motor(
    name: str,
    search_dirs: list[str | os.PathLike[str]] | None = None,
    *,
    source: str = "motor",
    where: str = "",
) -> Motor:
    """The motor called ``name`` (see the module doc for the matching rules).

    ``source``/``where`` label the :class:`InputError` raised when the name is unknown or
    ambiguous (the message itself names the motor and suggests close matches).
    """
    maker, code = _split_name(name)
    if not code:
        raise InputError.single(source, where, "motor name is empty")
    motors = list_motors(search_dirs)
    pool = [m for m in motors if not maker or manufacturer_key(m.manufacturer) == maker]
    wanted = _Code.of(code)
    exact = _distinct([m for m in pool if _Code.of(m.code).full == wanted.full])
    candidates = exact or _distinct([m for m in pool if wanted.compatible(_Code.of(m.code))])
    if len(candidates) == 1:
        return candidates[0]
    if candidates:
        options = ", ".join(_label(m) for m in candidates)
        raise InputError.single(source, where, f"motor {name!r} is ambiguous: did you mean {options}?")
    hints = _suggestions(code, pool or motors)
    hint = f"; did you mean {', '.join(hints)}?" if hints else f" ({len(motors)} motors searched; see `rocketsim motors`)"
    scope = f" from manufacturer {maker!r}" if maker and pool else (f" (no motors by {maker!r})" if maker else "")
    raise InputError.single(source, where, f"unknown motor {name!r}{scope}{hint}")
