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

Delays are in seconds from burnout to the ejection charge.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: Delays of this many seconds or more are RockSim's "no ejection charge" marker.
NO_EJECTION_S = 100.0
#: Words meaning "no ejection charge" (compared in upper case).
PLUGGED_WORDS = frozenset({"P", "PLUG", "PLUGGED"})

_SEPARATORS = re.compile(r"[-,;/\s]+")
_SECONDS = re.compile(r"[0-9]+(?:\.[0-9]+)?")


@dataclass(frozen=True)
class Delays:
    """What a delays field says.

    ``seconds``: the available delays in s, ascending, without repeats; ``plugged``: a
    plugged variant (no ejection charge) is listed; ``unknown``: tokens that are neither
    (kept so the library build can report them, e.g. ``"NE"``).
    """

    seconds: tuple[float, ...] = ()
    plugged: bool = False
    unknown: tuple[str, ...] = ()

    @property
    def known(self) -> bool:
        """True when the field says anything usable (a delay or plugged)."""
        return bool(self.seconds) or self.plugged

    def text(self) -> str:
        """The delays written RASP-style: ``"0-5-7"``, ``"P"``, ``"4-7-P"``; ``""`` if none."""
        words = [f"{s:g}" for s in self.seconds] + (["P"] if self.plugged else [])
        return "-".join(words)


def parse_delays(text: str) -> Delays:
    """The delays in a ``.eng`` or ``.rse`` delays field (see the module doc). Never fails."""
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
    return Delays(tuple(sorted(seconds)), plugged, tuple(unknown))


#: A delay at the end of a motor name as printed on a packet: ``C6-5``, ``H128W-14A``
#: (``A`` = adjustable), ``K660-17A``, ``N5800-P``.
_NAME_DELAY = re.compile(r"^(?P<motor>.*?[A-Za-z0-9])-(?P<delay>[0-9]{1,2}(?:\.[0-9]+)?|[Pp])[Aa]?$")


def split_name_delay(name: str) -> tuple[str, float | str | None]:
    """``"Estes C6-5"`` → (``"Estes C6"``, 5.0); ``"N5800-P"`` → (``"N5800"``, ``"P"``);
    a name without a delay suffix → (name, None)."""
    match = _NAME_DELAY.match(name.strip())
    if match is None:
        return name, None
    delay = match["delay"]
    return match["motor"], ("P" if delay.upper() == "P" else float(delay))
