"""Motor manufacturers: one key per maker, its names, and the spellings found in files.

The ThrustCurve.org set (its catalogue, ``00INDEX.txt``; motors/README.md) names
22 manufacturers in full ("Cesaroni Technology"); the files themselves spell them in ~70
ways ("CTI", "Cesaroni Technology Inc.", "AT/RCS", "Animal_Motor_Works", "HT", ...), and the
file names use short prefixes ("AMW_", "GR_", "KBA_", "SkyR_"). :data:`MAKERS` maps every
spelling met there, and the names flyers use, onto one key. Spellings are compared ignoring
case, spaces and punctuation (:func:`squeeze`). Single letters ("A", "E", "Q", "K") also
appear as manufacturer fields but are not aliases: "K" is Kosdon in one file and AMW in
another.

Klima (Germany) is listed so that ``"Klima C6"`` is understood, though the 2015 set holds
none of its motors.
"""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class Maker:
    """A manufacturer: ``key`` (stable id), ``name`` (short, shown in listings and written
    into shipped files), ``full_name`` (as ThrustCurve.org's index has it) and other
    ``aliases``."""

    key: str
    name: str
    full_name: str
    aliases: tuple[str, ...] = ()


_MAKERS = (
    Maker("aerotech", "AeroTech", "AeroTech",
          ("AT", "RCS", "RCS Rocket Motor Components", "AT/RCS", "Aerotech/RCS", "RCS/Aerotech", "AT-RMS", "AERO")),
    Maker("alpha", "Alpha Hybrids", "Alpha Hybrids", ("Alpha", "AHR")),
    Maker("amw", "AMW", "Animal Motor Works", ("Animal", "AMW/ProX", "AMW-ProX", "ProX")),
    Maker("apogee", "Apogee", "Apogee Components", ()),
    Maker("cesaroni", "Cesaroni", "Cesaroni Technology",
          ("CTI", "Ces", "Cesaroni Technology Inc.", "Cesaroni Technology Incorporated", "Cesarioni",
           "Pro24", "Pro29", "Pro38", "Pro54", "Pro75", "Pro98", "Pro150")),
    Maker("contrail", "Contrail", "Contrail Rockets", ()),
    Maker("ellis", "Ellis Mountain", "Ellis Mountain", ("Ellis", "EM")),
    Maker("estes", "Estes", "Estes Industries", ()),
    Maker("gorilla", "Gorilla", "Gorilla Rocket Motors", ("GR", "Gorilla Motors")),
    Maker("hypertek", "Hypertek", "Hypertek", ("HT",)),
    Maker("kosdon", "Kosdon", "Kosdon TRM", ("TRM",)),
    Maker("kba", "Kosdon by AeroTech", "Kosdon by AeroTech", ("KBA",)),
    Maker("klima", "Klima", "Klima", ()),
    Maker("loki", "Loki", "Loki Research", ()),
    Maker("pp", "Propulsion Polymers", "Propulsion Polymers", ("PP",)),
    Maker("pml", "Public Missiles", "Public Missiles, Ltd.", ("PML", "Public Missiles Ltd")),
    Maker("quest", "Quest", "Quest Aerospace", ()),
    Maker("ratt", "R.A.T.T. Works", "R.A.T.T. Works", ("RATT", "RTW")),
    Maker("roadrunner", "Roadrunner", "Roadrunner Rocketry", ("RR",)),
    Maker("rocketvision", "Rocketvision", "Rocketvision Flight-Star", ("RV", "Flight-Star")),
    Maker("scr", "Southern Cross", "Southern Cross Rocketry", ("SCR",)),
    Maker("skyripper", "Sky Ripper", "Sky Ripper Systems", ("SRS", "SkyR")),
    Maker("wch", "West Coast Hybrids", "West Coast Hybrids", ("WCH",)),
)

#: Every manufacturer by key.
MAKERS: dict[str, Maker] = {m.key: m for m in _MAKERS}


def squeeze(name: str) -> str:
    """``name`` lower-cased with everything but letters and digits removed."""
    return re.sub(r"[^a-z0-9]", "", name.lower())


#: Squeezed spelling → maker key (names, full names, aliases, keys).
SPELLINGS: dict[str, str] = {
    squeeze(spelling): m.key
    for m in _MAKERS
    for spelling in (m.key, m.name, m.full_name, *m.aliases)
}


def maker_key(name: str) -> str:
    """The maker key of a spelling (``"CTI"`` → ``"cesaroni"``); an unknown name → its squeezed form."""
    squeezed = squeeze(name)
    return SPELLINGS.get(squeezed, squeezed)


def is_known_maker(name: str) -> bool:
    """True when ``name`` is a spelling of one of :data:`MAKERS`."""
    return squeeze(name) in SPELLINGS


def maker_name(key_or_spelling: str) -> str:
    """The short display name (``"cti"`` → ``"Cesaroni"``); unknown spellings come back as given."""
    maker = MAKERS.get(maker_key(key_or_spelling))
    return maker.name if maker else key_or_spelling
