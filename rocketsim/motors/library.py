"""The motors rocketsim knows: the shipped library and users' folders, found by name.

The folders searched and how they are read: :mod:`rocketsim.motors.folders` (the
shipped library through its lookup table; a user's folder file by file, an unreadable file
skipped — and named when it is the one asked for).

Names (:func:`find_motor`; matching ignores case, spaces, ``-`` and ``_``), tried in order,
the first level (and within it the first folder) with any match deciding:

0. a curve's file name (``"Cesaroni_L1115_1"``, ``"Cesaroni_L1115_1.eng"``): that curve;
1. the code written in one of a motor's files (``"K660"``, ``"244H153"``,
   ``"L1115-Classic"``): an exact code is what the file calls itself, so ``"K570"`` is the
   Cesaroni K570 although AMW's K570WW has the same common name; when the code is that of
   several motors, the one whose designation it also is (``"K1050W"``: the reload, not the
   ``K1050W-SU`` whose files also say K1050W);
2. a motor's ThrustCurve.org designation (``"2437K660-17A"``, ``"WW-38-390"``, also without
   its delay: ``"2437K660"``) or its common name, class letter and average thrust
   (``"H153"``, ``"I540"``), or another name of a relabelled motor (``"Estes G40"`` is
   AeroTech's G40W).

Nothing else is accepted: a name is never replaced by a near one (``"K660W"``,
``"K660 blah"``, ``"L1115W"`` are refused, with the nearest names).

A manufacturer may come first, in any of its spellings (``"Cesaroni K660"``, ``"CTI K660"``,
``"AT H128W"``; :mod:`rocketsim.formats.motor_makers`). A delay printed after the code
(``"Estes C6-5"``, ``"H128W-14A"``) is ignored for the lookup when the full text matches
nothing (:func:`name_delay` returns it). One motor found → the curve its library marks as
chosen (``motors/README.md`` gives the rule); several motors at one level, or none, raise
:class:`InputError` with the candidates or close matches.

No state beyond small caches keyed on (path, mtime, size).
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Iterable

from rocketsim.errors import InputError, Problem
from rocketsim.formats.motor_delays import Delays, parse_delays, split_name_delay
from rocketsim.formats.motor_index import MotorEntry
from rocketsim.formats.motor_makers import is_known_maker, maker_key, maker_name
from rocketsim.formats.motor_names import MotorCode, codes_compatible, common_names, normalise
from rocketsim.values.motor import Motor
from rocketsim.motors.folders import (
    MOTOR_PATH_ENV,
    READERS,
    Catalogue,
    FolderScan,
    Skipped,
    catalogue,
    list_motors,
    load_entry,
    load_motor_file,
    motor_search_dirs,
    repo_motor_dir,
    scan_folder,
)

__all__ = [
    "MOTOR_PATH_ENV", "READERS", "Catalogue", "FolderScan", "Skipped", "available_delays", "catalogue", "suggest",
    "codes_compatible", "delays_of", "find_entry", "find_motor", "is_plugged", "list_motors", "load_entry",
    "load_motor_file", "manufacturer_key", "motor_search_dirs", "name_delay", "repo_motor_dir", "scan_folder",
]

manufacturer_key = maker_key  # the name this module exported before the maker registry


# --- delays ------------------------------------------------------------------------------------

def delays_of(motor: Motor) -> Delays:
    """What the motor's file says of its delays, read with its maker (a Cesaroni ``"7-17"``
    is an adjustable range, :mod:`rocketsim.formats.motor_delays`)."""
    return parse_delays(motor.delays, motor.manufacturer)


def available_delays(motor: Motor) -> tuple[float, ...]:
    """The ejection delays (s after burnout) the motor's file lists, ascending; ``()`` when
    it lists none (see :mod:`rocketsim.formats.motor_delays`; ``0`` = ejection at burnout;
    an adjustable range's two ends, :func:`delays_of` says which)."""
    return delays_of(motor).seconds


def is_plugged(motor: Motor) -> bool:
    """True when the motor's file lists a plugged variant (no ejection charge: ``P``)."""
    return delays_of(motor).plugged


def name_delay(name: str) -> float | str | None:
    """The delay printed at the end of a motor name (``"C6-5"`` → 5.0, ``"N5800-P"`` →
    ``"P"``), or None."""
    return split_name_delay(name)[1]


# --- finding -----------------------------------------------------------------------------------

def _split_maker(name: str) -> list[tuple[str, str]]:
    """Readings of ``name`` as (maker key, code): every known-maker prefix, longest first,
    then the whole as a code with no maker."""
    words = name.replace("_", " ").split()
    readings = [(maker_key(" ".join(words[:i])), " ".join(words[i:]))
                for i in range(len(words) - 1, 0, -1) if is_known_maker(" ".join(words[:i]))]
    return readings + [("", " ".join(words))]


#: The name levels of the module doc after file names: codes, then designations, common
#: names and aliases. (No level of "codes that nearly agree": a near name is refused.)
LEVELS = ("code", "name")


def _hits(scan: FolderScan, maker: str, code: str, level: str) -> list[int]:
    """The chosen curves of the motors in ``scan`` that ``code`` matches at ``level``."""
    codes, names = scan.keys()
    key = normalise(code)
    found = (codes if level == "code" else names).get(key, ())
    motors = {scan.motors[i] for i in found if not maker or scan.makers[i] == maker}
    if level == "name":
        motors |= {scan.motors[i] for i in scan.alias_rows(maker, key)}
    elif len(motors) > 1:
        # a code several motors' files share: the motor whose designation it also is
        named = {scan.motors[i] for i in names.get(key, ())} & motors
        motors = named if len(named) == 1 else motors
    return sorted(scan.chosen[m] for m in motors)


Curve = tuple[FolderScan, int]  # a curve: its folder and its number there


def _stem(name: str) -> str:
    """``name`` in lower case without a ``.eng``/``.rse`` extension."""
    wanted = name.strip().lower()
    for suffix in (".eng", ".rse"):
        wanted = wanted.removesuffix(suffix)
    return wanted


def _file_hit(scans: tuple[FolderScan, ...], name: str) -> Curve | None:
    wanted = _stem(name)
    for scan in scans:
        i = scan.by_stem(wanted)
        if i is not None:
            return scan, i
    return None


def _unique_names(found: list[Curve], folders: tuple[FolderScan, ...]) -> list[str]:
    """For each motor found, a name that finds it alone (maker + code, maker + designation,
    maker + common name), else its curve's file name (which always does)."""
    out = []
    for scan, i in found:
        e = scan.entry(i)
        for name in dict.fromkeys(f"{e.manufacturer} {n}" for n in (e.code, e.designation, e.common_name) if n):
            hits, _ = _match(folders, name)
            if hits == [(scan, i)]:
                out.append(name)
                break
        else:
            out.append(e.file.rsplit(".", 1)[0])
    return out


def _skipped_error(skipped: Skipped, name: str, source: str, where: str) -> InputError:
    lines = [Problem(source, where, f"motor {name!r}: its file {skipped.path} cannot be read (fix or remove it)")]
    for p in skipped.problems:
        at = f"{p.where}: " if p.where else ""
        lines.append(Problem(source, where, f"{skipped.path.name}: {at}{p.message}"))
    return InputError(lines)


def _match(scans: tuple[FolderScan, ...], name: str) -> tuple[list[Curve], list[Skipped]]:
    """The motors ``name`` finds (chosen curves, from the first level and folder with a
    match), or the unreadable files it seems to name (in a folder searched before any match)."""
    readings = _split_maker(name)
    wanted = {normalise(name), normalise(_stem(name))} | {normalise(code) for _, code in readings}
    for strip_delay in (False, True):
        for level in LEVELS:
            for scan in scans:
                for maker, code in readings:
                    if strip_delay:
                        code, delay = split_name_delay(code)
                        if delay is None:
                            continue
                    hits = _hits(scan, maker, code, level) if code.strip() else []
                    if hits:
                        return [(scan, i) for i in hits], []
                if level == "code" and not strip_delay:
                    broken = [s for s in scan.skipped if wanted & s.names]
                    if broken:
                        return [], broken
    return [], []


#: Letters often typed for the digits they look like (after a class letter).
_LOOKALIKE = str.maketrans({"O": "0", "I": "1", "L": "1", "S": "5", "B": "8"})


def _suggestions(code: str, entries: list[MotorEntry]) -> list[str]:
    """Close names to put in a 'did you mean' hint: the motors whose common name the text
    holds ("K660 blah" → Cesaroni K660), then those spelled alike (difflib)."""
    by_key: dict[str, str] = {}
    for e in entries:
        if e.chosen:
            for name in (e.code, e.common_name, e.designation):
                if name:
                    by_key.setdefault(normalise(name), e.label)
    tokens = set(common_names(code))
    same = [e.label for e in entries if e.chosen and e.common_name in tokens]
    # letters typed for the digits they look like ("K66O" for K660) first
    typed = normalise(code)
    digits = typed[:1] + typed[1:].translate(_LOOKALIKE)
    same = [by_key[digits]] + same if digits in by_key else same
    keys = difflib.get_close_matches(normalise(code), list(by_key), n=8, cutoff=0.6)
    hints = list(dict.fromkeys(same + [by_key[k] for k in keys]))[:5]
    if not hints:
        # Nothing spelled alike: offer motors of the same impulse class ("K9999" → K…).
        letter = MotorCode.of(code).core[:1]
        hints = sorted({e.label for e in entries if e.chosen and e.impulse_class == letter})[:6]
    return hints


def suggest(name: str, search_dirs: Iterable[str | os.PathLike[str]] | None = None) -> list[str]:
    """Up to five motor names close to ``name`` (its maker, if it starts with one, kept to),
    for a "did you mean" hint; ``[]`` when none is close."""
    cat = catalogue(search_dirs)
    maker, code = _split_maker(name)[0]
    pool = [e for e in cat.entries if not maker or e.maker == maker]
    hints = _suggestions(code, pool) if code.strip() else []
    return hints


def _resolvable(hints: list[str], folders: tuple[FolderScan, ...], limit: int = 5) -> list[str]:
    """``hints`` with each name that would itself be ambiguous replaced by the names that
    find each of its motors alone, so that every name offered can be typed as it stands."""
    out: list[str] = []
    for hint in hints:
        found, _ = _match(folders, hint)
        out += _unique_names(found, folders) if len(found) > 1 else [hint]
    return list(dict.fromkeys(out))[:limit]


def _unknown(name: str, cat: Catalogue, source: str, where: str) -> InputError:
    readings = _split_maker(name)
    maker, code = readings[0]
    entries = cat.entries
    if maker:
        elsewhere = _match(cat.folders, code)[0]
        pool = [e for e in entries if e.maker == maker]
        if elsewhere:
            hint = f"; {maker_name(maker)} makes none, did you mean {', '.join(_unique_names(elsewhere, cat.folders)[:5])}?"
        elif not pool:
            hint = f" (no motors by {maker_name(maker)} in the library)"
        else:
            hints = _resolvable(_suggestions(code, pool), cat.folders)
            hint = f"; did you mean {', '.join(hints)}?" if hints else ""
    else:
        hints = _resolvable(_suggestions(code, entries), cat.folders)
        hint = f"; did you mean {', '.join(hints)}?" if hints else ""
        words = name.split()
        if len(words) > 1 and not is_known_maker(" ".join(words[:-1])) and _match(cat.folders, words[-1])[0]:
            hint += f" ({' '.join(words[:-1])!r} is not a manufacturer rocketsim knows)"
    if not hint:
        hint = f" ({len(entries)} motor curves searched; see `rocketsim motors`)"
    skipped = cat.skipped
    if skipped:
        names = ", ".join(str(s.path) for s in skipped[:3]) + (", ..." if len(skipped) > 3 else "")
        hint += f" ({len(skipped)} unreadable motor file(s) skipped: {names})"
    return InputError.single(source, where, f"unknown motor {name!r}{hint}")


def _find(name: str, search_dirs: Iterable[str | os.PathLike[str]] | None, source: str, where: str) -> Curve:
    """The curve ``name`` finds (see the module doc), or the InputError saying why none."""
    if not name or not name.strip():
        raise InputError.single(source, where, "motor name is empty")
    cat = catalogue(search_dirs)
    by_file = _file_hit(cat.folders, name)
    if by_file is not None:
        return by_file
    found, broken = _match(cat.folders, name)
    if broken:
        raise _skipped_error(broken[0], name, source, where)
    if len(found) == 1:
        return found[0]
    if found:
        options = ", ".join(_unique_names(found, cat.folders))
        raise InputError.single(source, where, f"motor {name!r} is ambiguous: did you mean {options}?")
    raise _unknown(name, cat, source, where)


def find_entry(name: str, search_dirs: Iterable[str | os.PathLike[str]] | None = None, *,
               source: str = "motor", where: str = "") -> MotorEntry:
    """The library entry ``name`` finds (see the module doc), without reading its curve."""
    scan, number = _find(name, search_dirs, source, where)
    return scan.entry(number)


def find_motor(name: str, search_dirs: Iterable[str | os.PathLike[str]] | None = None, *,
               source: str = "motor", where: str = "") -> Motor:
    """The motor called ``name`` (see the module doc for the matching rules).

    ``source``/``where`` label the :class:`InputError` raised when the name is unknown or
    ambiguous (the message itself names the motor and suggests close matches). Reads the
    library's lookup table and the one curve, not the whole index.
    """
    scan, number = _find(name, search_dirs, source, where)
    return scan.motor(number)
