"""Searching the motor library (``rocketsim motors``): by name pattern, impulse class,
diameter, maker and total-impulse range, over a :class:`rocketsim.motors.library.Catalogue`.

:func:`search` returns the matching curves in the listing's order (total impulse, then
maker and code, the chosen curve of a motor before its alternates);
:func:`nothing_found` is the line that says a search matched nothing, with the nearest
motor names for a pattern.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Sequence
from dataclasses import dataclass

from rocketsim.formats.motor_index import MotorEntry

#: ``diameter_mm`` matches motors within this many mm (files say 75 or 76 for one case size).
DIAMETER_TOLERANCE_MM = 1.0


@dataclass(frozen=True)
class MotorQuery:
    """What to look for; None: any. ``pattern``: shell-style, any case (see
    :func:`matches_pattern`); ``impulse_class``: ``A`` … ``O``, ``1/2A`` …; ``maker``: a
    manufacturer key (:func:`rocketsim.formats.motor_makers.maker_key`); ``diameter_mm``
    (± :data:`DIAMETER_TOLERANCE_MM`); total impulse bounds in N·s, inclusive;
    ``every_curve``: every curve of each motor, not only its chosen one."""

    pattern: str | None = None
    impulse_class: str | None = None
    maker: str | None = None
    diameter_mm: float | None = None
    min_impulse_ns: float | None = None
    max_impulse_ns: float | None = None
    every_curve: bool = False


@dataclass(frozen=True)
class MotorSearch:
    """The curves listed (``rows``, in order) and how many matched in all (``matched``,
    alternates included, so ``matched - len(rows)`` more are shown with ``every_curve``)."""

    rows: tuple[MotorEntry, ...]
    matched: int


def matches_pattern(entry: MotorEntry, pattern: str) -> bool:
    """Shell-style match (any case) on code, designation, common name, file, maker + code, or a
    relabelled motor's other name ("Estes G40")."""
    from rocketsim.formats.motor_makers import maker_name

    wanted = pattern.upper()
    aliases = tuple(f"{maker_name(a.partition(':')[0])} {a.partition(':')[2]}" for a in entry.aliases)
    names = (entry.code, entry.designation, entry.common_name, entry.file, entry.file.rsplit(".", 1)[0],
             f"{entry.manufacturer} {entry.code}", f"{entry.manufacturer} {entry.designation}", *aliases)
    return any(name and fnmatch.fnmatchcase(name.upper(), wanted) for name in names)


def search(entries: Sequence[MotorEntry], query: MotorQuery) -> MotorSearch:
    """The curves of ``entries`` that ``query`` asks for, in the listing's order."""
    q = query
    found = [e for e in entries if (q.pattern is None or matches_pattern(e, q.pattern))
             and (q.impulse_class is None or e.impulse_class == q.impulse_class)
             and (q.maker is None or e.maker == q.maker)
             and (q.diameter_mm is None or abs(e.diameter_mm - q.diameter_mm) <= DIAMETER_TOLERANCE_MM)
             and (q.min_impulse_ns is None or e.total_impulse_ns >= q.min_impulse_ns)
             and (q.max_impulse_ns is None or e.total_impulse_ns <= q.max_impulse_ns)]
    rows = sorted((e for e in found if q.every_curve or e.chosen),
                  key=lambda e: (e.total_impulse_ns, e.manufacturer, e.code, not e.chosen, e.file))
    return MotorSearch(tuple(rows), len(found))


def nothing_found(pattern: str | None, asked: Sequence[str], folders: Sequence[str]) -> str:
    """The line saying that nothing matched: ``asked`` (the options as the user typed them,
    e.g. ``--class K``), and for a pattern the nearest motor names in ``folders``. An empty
    search is an answer, not an error: the query was valid."""
    from rocketsim.motors.library import suggest

    if pattern is None:
        return f"no motor matches {' '.join(asked)}"
    text = f"no motor matches {pattern!r}" + (f" with {' '.join(asked)}" if asked else "")
    plain = "".join(c for c in pattern if c not in "*?[]").strip()
    hints = suggest(plain, folders) if plain else []
    return text + (f"; did you mean {', '.join(hints)}?" if hints else "")
