"""Ejection delays of a motor, from the delays field of its file.

* RASP ``.eng`` (thrustcurve.org/info/raspformat.html, "The Header Line", field 4): "the
  list of available delays, separated by dashes. If the motor has an ejection charge but
  no delay use "0" and if it has no ejection charge at all use "P" (plugged)". So
  ``"5-7-9"`` is 5, 7 or 9 s; ``"0"`` is an ejection at burnout (a booster); ``"P"`` is
  plugged. Files also write ``"p"``, ``"Plugged"``, ``"4-7-P"`` (a plugged variant besides
  4 and 7 s), stray dashes (``"1-3--4"``, ``"3-"``) and commas (``"4-7-10,"``).
* RockSim ``.rse`` ``delays`` attribute: a comma-separated list (``"6,10,14"``). RockSim
  writes ``1000`` where a motor has no ejection charge (inferred from the files — it stands
  exactly where the matching ``.eng`` says ``0``/``P``), and some RASP files ``100``; no
  motor has a delay anywhere near that long (the longest in the ThrustCurve.org set are
  20 s), so any value of :data:`NO_EJECTION_S` or more is read as "plugged", not as a
  delay.

* **Adjustable delays** (Cesaroni Pro reloads, ``-17A`` in the designation: the delay grain
  is cut down from the longest with the maker's delay tool). Most Cesaroni files list the
  settings one by one (``"5-7-9-11-14"`` for a ``14A``), but some write only the two ends:
  ``"7-17"`` for the K660 (``2437K660-17A``), K445 and K570, ``"6-16"`` for ``16A``
  reloads. Read by the RASP rule that would be "7 or 17 s", which no flyer of a 17A reload
  means. In the ThrustCurve.org set (546 Cesaroni files) each of the 19 two-delay
  Cesaroni fields belongs to an ``A`` reload whose designation's delay is the longer of
  the two, and all but one (a 14A's ``"12,14"``) span ten seconds, so a Cesaroni field of
  exactly two delays is read as the **range** from the shorter to the longer
  (:attr:`Delays.adjustable`). The files do not say in what steps the delay can be set
  inside it (the lists of other 17A reloads differ: 17-14-12-10-8, 17-15-13-11-9-7,
  7-10-12-14-17), so :meth:`Delays.nearest` proposes the whole second nearest the optimum
  inside the range — a setting to check against the maker's chart, not a delay on a list.
  Two-delay fields of other makers (AeroTech ``"4-7"``, Estes ``"3-5"``) are the two
  delays sold.

Delays are in seconds from burnout to the ejection charge.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from rocketsim.formats.motor_makers import maker_key

#: Delays of this many seconds or more are RockSim's "no ejection charge" marker.
NO_EJECTION_S = 100.0
#: Words meaning "no ejection charge" (compared in upper case).
PLUGGED_WORDS = frozenset({"P", "PLUG", "PLUGGED"})
#: Makers whose two-delay field gives the ends of an adjustable delay (module doc).
ADJUSTABLE_RANGE_MAKERS = frozenset({"cesaroni"})

_SEPARATORS = re.compile(r"[-,;/\s]+")
_SECONDS = re.compile(r"[0-9]+(?:\.[0-9]+)?")


@dataclass(frozen=True)
class Delays:
    """What a delays field says.

    ``seconds``: the available delays in s, ascending, without repeats; ``plugged``: a
    plugged variant (no ejection charge) is listed; ``unknown``: tokens that are neither
    (kept so the library build can report them, e.g. ``"NE"``); ``adjustable``: the two
    ``seconds`` are the ends of an adjustable delay, any setting between them (module doc).
    """

    seconds: tuple[float, ...] = ()
    plugged: bool = False
    unknown: tuple[str, ...] = ()
    adjustable: bool = False

    @property
    def known(self) -> bool:
        """True when the field says anything usable (a delay or plugged)."""
        return bool(self.seconds) or self.plugged

    def text(self) -> str:
        """The delays written RASP-style: ``"0-5-7"``, ``"P"``, ``"4-7-P"``; ``""`` if none
        (an adjustable range as its two ends, ``"7-17"``, as the files write it)."""
        words = [f"{s:g}" for s in self.seconds] + (["P"] if self.plugged else [])
        return "-".join(words)

    def shown(self) -> str:
        """The delays for a person: ``"5, 7, 9 s"``, ``"adjustable 7–17 s"``, ``"plugged"``."""
        if self.adjustable:
            words = [f"adjustable {self.seconds[0]:g}–{self.seconds[-1]:g} s"]
        else:
            words = [", ".join(f"{s:g}" for s in self.seconds) + " s"] if self.seconds else []
        return " or ".join(words + (["plugged"] if self.plugged else []))

    def allows(self, delay_s: float) -> bool:
        """True when ``delay_s`` (s) is one of the delays, or inside an adjustable range."""
        if self.adjustable:
            return self.seconds[0] - 1e-9 <= delay_s <= self.seconds[-1] + 1e-9
        return any(abs(delay_s - d) <= 1e-9 for d in self.seconds)

    def nearest(self, optimum_s: float) -> float | None:
        """The delay nearest ``optimum_s`` (s): the listed one (a tie: the shorter), or for an
        adjustable range the whole second nearest it inside the range (a tie: the shorter) (the file does not say
        the tool's steps: a setting to check against the maker's chart); None if none."""
        if not self.seconds:
            return None
        if self.adjustable:
            low, high = self.seconds[0], self.seconds[-1]
            return float(min(max(math.ceil(optimum_s - 0.5), low), high))  # a tie: the shorter
        return min(self.seconds, key=lambda d: (abs(d - optimum_s), d))


def parse_delays(text: str, manufacturer: str = "") -> Delays:
    """The delays in a ``.eng`` or ``.rse`` delays field (see the module doc). Never fails.
    ``manufacturer`` (any spelling) tells an adjustable Cesaroni range (``"7-17"``) from a
    list of two delays; without it the field is read as a list."""
    seconds: set[float] = set()
    plugged = False
    unknown: list[str] = []
    for token in _SEPARATORS.split(text.strip()):
        if not token:
            continue
        if token.upper() in PLUGGED_WORDS:
            plugged = True
        elif _SECONDS.fullmatch(token):
            value = float(token)
            if value >= NO_EJECTION_S:
                plugged = True
            else:
                seconds.add(value)
        else:
            unknown.append(token)
    listed = tuple(sorted(seconds))
    adjustable = len(listed) == 2 and bool(manufacturer) and maker_key(manufacturer) in ADJUSTABLE_RANGE_MAKERS
    return Delays(listed, plugged, tuple(unknown), adjustable)


#: A delay at the end of a motor name as printed on a packet: ``C6-5``, ``H128W-14A``
#: (``A`` = adjustable), ``K660-17A``, ``N5800-P``.
_NAME_DELAY = re.compile(r"^(?P<motor>.*?[A-Za-z0-9])-(?P<delay>[0-9]{1,2}(?:\.[0-9]+)?|[Pp])[Aa]?$")


def is_adjustable_name(name: str) -> bool:
    """True when the delay printed in the name is an adjustable one (``"K660-17A"``: 17 s
    as sold, to be cut shorter), False for a fixed one (``"C6-5"``) or none."""
    match = _NAME_DELAY.match(name.strip())
    return match is not None and name.strip()[-1] in "Aa" and match["delay"].upper() != "P"


def split_name_delay(name: str) -> tuple[str, float | str | None]:
    """``"Estes C6-5"`` → (``"Estes C6"``, 5.0); ``"N5800-P"`` → (``"N5800"``, ``"P"``);
    a name without a delay suffix → (name, None)."""
    match = _NAME_DELAY.match(name.strip())
    if match is None:
        return name, None
    delay = match["delay"]
    return match["motor"], ("P" if delay.upper() == "P" else float(delay))
