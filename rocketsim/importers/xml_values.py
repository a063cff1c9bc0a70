"""Reading the values of one XML design file (OpenRocket ``.ork``, Rocksim ``.rkt``).

:class:`XmlValues` holds what the two importers' readers share: the file's problems and
warnings, and the checks whose messages must read the same in both — a text that is not a
finite number, a count that is not whole, a value below its minimum. Each importer's
reader adds what differs: OpenRocket's magnitude limits and element paths
(:class:`rocketsim.importers.ork_tree.Values`), Rocksim's stored units
(:class:`rocketsim.importers.rkt_design.Reader`). Problems name the element path
(``rocket/stage[1]/bodytube[2]/length``) and are reported together, one per line, when
the import ends; a reader never clamps a value.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import ClassVar

from rocketsim.errors import Problem


class Skip(Exception):
    """Raised after a problem is recorded: the reading of the current item stops there."""


def text_of(elem: ET.Element, tag: str) -> str | None:
    """The stripped text of ``elem``'s first ``tag`` child; None when there is no such child
    or it holds no text."""
    child = elem.find(tag)
    return child.text.strip() if child is not None and child.text else None


@dataclass
class XmlValues:
    """The problems and warnings of one file, and the value checks both importers share.

    ``skip`` is the exception :meth:`fail` returns (each importer catches its own)."""

    source: str
    problems: list[Problem] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    skip: ClassVar[type[Skip]] = Skip

    def fail(self, where: str, message: str) -> Skip:
        """Record a problem at element path ``where``; returns the exception that stops
        reading the current item (raise it)."""
        self.problems.append(Problem(self.source, where, message))
        return self.skip(message)

    def warn(self, message: str) -> None:
        """Record a warning once."""
        if message not in self.warnings:
            self.warnings.append(message)

    def parse(self, text: str, where: str) -> float:
        """A finite number (Java ``Double.parseDouble`` / C ``strtod`` syntax, as both
        programs write them)."""
        try:
            value = float(text)
        except ValueError:
            raise self.fail(where, f"not a number: {text[:40]!r}") from None
        if not math.isfinite(value):
            raise self.fail(where, f"not a finite number: {text[:40]!r}")
        return value

    def whole(self, value: float, where: str) -> int:
        """``value`` as an int; a fraction is a problem."""
        if value != int(value):
            raise self.fail(where, f"must be a whole number, got {value:g}")
        return int(value)

    def at_least(self, value: float, minimum: float, where: str, unit: str = "") -> float:
        """``value``, or a problem when it is below ``minimum`` (``unit``: the file's unit,
        named in the message)."""
        if value < minimum:
            raise self.fail(where, f"must be >= {minimum:g}, got {value:g}" + (f" {unit}" if unit else ""))
        return value
