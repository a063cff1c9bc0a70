"""Units for people: SI values with feet, ft/s and pounds beside them.

rocketsim computes and writes files in SI (docs/mission.md, docs/outputs.md); ``--units imperial`` only
changes what the console tables and ``report.html`` show: every length, speed,
acceleration and mass keeps its SI value and gains the imperial one in brackets,
``3,604.3 m (11,825 ft)``. UK permissions (CAA) are written in feet above mean sea level,
so an apogee is also shown above mean sea level when the pad's altitude is known.

Conversion factors are exact by definition — the international yard and pound agreement
of 1959 (NIST SP 811, 2008, Appendix B.8 and B.9): 1 ft = 0.3048 m, 1 in = 0.0254 m,
1 lb = 0.45359237 kg; 1 lbf = 1 lb × standard gravity 9.80665 m/s² (CGPM 1901)
= 4.4482216152605 N.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocketsim.errors import InputError

FOOT_M = 0.3048
INCH_M = 0.0254
POUND_KG = 0.45359237
STANDARD_GRAVITY = 9.80665
POUND_FORCE_N = POUND_KG * STANDARD_GRAVITY

SI = "si"
IMPERIAL = "imperial"
UNIT_SYSTEMS = (SI, IMPERIAL)

#: Shown instead of a number that is missing (a flight that never got there).
MISSING = "—"


@dataclass(frozen=True)
class Quantity:
    """A kind of quantity: its SI unit, its imperial unit, and imperial units per SI unit."""

    si_unit: str
    imperial_unit: str
    per_si: float


#: The quantities rocketsim shows (the key names the kind, not the variable).
QUANTITIES: dict[str, Quantity] = {
    "length": Quantity("m", "ft", 1.0 / FOOT_M),
    "short_length": Quantity("m", "in", 1.0 / INCH_M),
    "speed": Quantity("m/s", "ft/s", 1.0 / FOOT_M),
    "acceleration": Quantity("m/s²", "ft/s²", 1.0 / FOOT_M),
    "mass": Quantity("kg", "lb", 1.0 / POUND_KG),
    "force": Quantity("N", "lbf", 1.0 / POUND_FORCE_N),
    "impulse": Quantity("N·s", "lbf·s", 1.0 / POUND_FORCE_N),
    "area": Quantity("m²", "ft²", 1.0 / FOOT_M ** 2),
}


def check_units(name: str) -> str:
    """``name`` lower-cased if it is a unit system (``si`` or ``imperial``), else an
    InputError for ``--units``."""
    key = str(name).strip().lower()
    if key not in UNIT_SYSTEMS:
        raise InputError.single("command line", "--units", f"must be one of {', '.join(UNIT_SYSTEMS)}, got {name!r}")
    return key


def to_imperial(value: float, quantity: str) -> float:
    """``value`` (SI) of ``quantity`` in its imperial unit."""
    return float(value) * QUANTITIES[quantity].per_si


def feet(metres: float) -> float:
    """Metres → international feet."""
    return float(metres) / FOOT_M


def pounds(kilograms: float) -> float:
    """Kilograms → avoirdupois pounds."""
    return float(kilograms) / POUND_KG


def _number(value: float, digits: int) -> str:
    return f"{value:,.{digits}f}"


def is_number(value) -> bool:
    """True for a finite int or float (not a bool, not None)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def quantity_text(value, quantity: str, units: str = SI, digits: int = 1, imperial_digits: int | None = None) -> str:
    """``3,604.3 m`` (SI) or ``3,604.3 m (11,825 ft)`` (imperial); :data:`MISSING` when
    ``value`` is not a finite number. ``imperial_digits`` defaults to ``digits``."""
    if not is_number(value):
        return MISSING
    q = QUANTITIES[quantity]
    text = f"{_number(value, digits)} {q.si_unit}"
    if units == IMPERIAL:
        d = digits if imperial_digits is None else imperial_digits
        text += f" ({_number(to_imperial(value, quantity), d)} {q.imperial_unit})"
    return text


def plain_text(value, unit: str = "", digits: int = 1) -> str:
    """A number with a unit that has no imperial form (s, degrees, Mach, calibres)."""
    if not is_number(value):
        return MISSING
    # Degrees hug the number (90.0°); other units stand apart (25.05 s).
    sep = "" if not unit or unit.startswith("°") else " "
    return f"{_number(value, digits)}{sep}{unit}"
