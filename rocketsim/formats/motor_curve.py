"""Shared checks for the motor readers (``eng``, ``rse``): numbers, curves, masses.

The readers collect :class:`~rocketsim.errors.Problem` objects in a list as they go and
raise one :class:`~rocketsim.errors.InputError` at the end, so a user sees every fault of
a file at once. All values handed to :func:`build_motor` are already SI (s, N, m, kg).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from rocketsim.errors import Problem
from rocketsim.rocket.motor import Motor, impulse_and_mass

# A plain decimal number: no "nan"/"inf", no underscores, no non-ASCII digits
# (all of which Python's float() would accept).
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")


def parse_number(text: str, what: str, source: str, where: str, problems: list[Problem]) -> float | None:
    """``text`` as a finite float, or ``None`` after appending a Problem naming ``what``."""
    if not _NUMBER.fullmatch(text):
        problems.append(Problem(source, where, f"{what} must be a number, got {text!r}"))
        return None
    value = float(text)
    if not math.isfinite(value):
        problems.append(Problem(source, where, f"{what} must be finite, got {text!r}"))
        return None
    return value


@dataclass(frozen=True)
class CurvePoint:
    """One point of a thrust curve as read: time in s, thrust in N, and where it was.

    ``propellant_kg`` is the propellant mass remaining at that time when the file gives
    it (RockSim ``m``), else ``None``.
    """

    time_s: float
    thrust_n: float
    where: str
    propellant_kg: float | None = None


#: How far a repeated time is moved after its twin, in s. The files write a step in
#: thrust as two points at the same time (L730 .eng ends "3.77 45.38 / 3.77 0"; several
#: .rse files start "0 0 / 0 705.97"); the Motor keeps the step but its grid stays
#: strictly increasing, which interpolators need. Changes the impulse by < F·1e-6 N·s.
STEP_S = 1e-6


def check_curve(points: list[CurvePoint], source: str, where: str, problems: list[Problem]) -> list[CurvePoint]:
    """Check a thrust curve; return it with repeated times made into steps.

    Appends a Problem for each fault: fewer than 2 points, a negative time, a time
    earlier than the point before, a negative thrust, a last point not at thrust 0
    (burnout), or no thrust at all. A time *equal* to the one before is a step and is
    moved :data:`STEP_S` later (the only change made to the data).
    """
    if len(points) < 2:
        problems.append(Problem(source, where, f"thrust curve needs at least 2 points, got {len(points)}"))
        return points
    resolved: list[CurvePoint] = []
    previous: CurvePoint | None = None
    for p in points:
        if p.time_s < 0.0:
            problems.append(Problem(source, p.where, f"time must be >= 0 s, got {p.time_s:g}"))
        elif previous is not None and p.time_s < previous.time_s:
            problems.append(Problem(source, p.where,
                                    f"times must increase: {p.time_s:g} s is before the previous point's "
                                    f"{previous.time_s:g} s"))
        if p.thrust_n < 0.0:
            problems.append(Problem(source, p.where, f"thrust must be >= 0 N, got {p.thrust_n:g}"))
        if resolved and p.time_s <= resolved[-1].time_s:
            last = resolved[-1].time_s
            bumped = float(f"{last + STEP_S:.12g}")  # 3.77 -> 3.770001, not 3.7700009999999997
            if bumped <= last:
                bumped = math.nextafter(last, math.inf)
            resolved.append(CurvePoint(bumped, p.thrust_n, p.where, p.propellant_kg))
        else:
            resolved.append(p)
        previous = p
    if points[-1].thrust_n != 0.0:
        problems.append(
            Problem(source, points[-1].where, f"the last point must have thrust 0 (burnout), got {points[-1].thrust_n:g}")
        )
    if all(p.thrust_n == 0.0 for p in points):
        problems.append(Problem(source, where, "thrust curve has no thrust (all points are 0 N)"))
    return resolved


def check_masses(
    diameter_m: float | None,
    length_m: float | None,
    propellant_kg: float | None,
    loaded_kg: float | None,
    source: str,
    where: str,
    problems: list[Problem],
) -> None:
    """Append a Problem for a non-positive size or mass, or propellant above the total.

    ``None`` values (already reported as unreadable) are skipped.
    """
    for value, what in ((diameter_m, "diameter"), (length_m, "length"),
                        (propellant_kg, "propellant mass"), (loaded_kg, "total mass")):
        if value is not None and value <= 0.0:
            problems.append(Problem(source, where, f"{what} must be > 0, got {value:g}"))
    if propellant_kg is not None and loaded_kg is not None and propellant_kg > loaded_kg:
        problems.append(
            Problem(source, where, f"propellant mass ({propellant_kg:g} kg) exceeds the total mass ({loaded_kg:g} kg)")
        )


def _frozen(values: list[float]) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    array.flags.writeable = False  # Motor is shared (library cache); keep it immutable
    return array


def build_motor(
    *,
    code: str,
    manufacturer: str,
    diameter_m: float,
    length_m: float,
    loaded_mass_kg: float,
    propellant_mass_kg: float,
    points: list[CurvePoint],
    delays: str,
    source: str,
    comments: tuple[str, ...] = (),
) -> Motor:
    """A :class:`Motor` from checked, SI values.

    The grid starts at t = 0: when the first point is later, a (0 s, 0 N) point is put in
    front (with the full propellant load). The mass column is the total motor mass, dry
    mass plus remaining propellant: from the points' ``propellant_kg`` when every point
    has one, otherwise from :func:`impulse_and_mass` (propellant burnt in proportion to
    impulse).
    """
    if points[0].time_s > 0.0:
        points = [CurvePoint(0.0, 0.0, "", propellant_mass_kg if points[0].propellant_kg is not None else None)] + points
    time_s = [p.time_s for p in points]
    thrust_n = [p.thrust_n for p in points]
    dry_kg = loaded_mass_kg - propellant_mass_kg
    if all(p.propellant_kg is not None for p in points):
        remaining = np.asarray([p.propellant_kg for p in points], dtype=float)
    else:
        remaining, _ = impulse_and_mass(np.asarray(time_s), np.asarray(thrust_n), propellant_mass_kg)
    return Motor(
        code=code,
        manufacturer=manufacturer,
        diameter_m=diameter_m,
        length_m=length_m,
        loaded_mass_kg=loaded_mass_kg,
        propellant_mass_kg=propellant_mass_kg,
        time_s=_frozen(time_s),
        thrust_n=_frozen(thrust_n),
        mass_kg=_frozen(list(dry_kg + remaining)),
        delays=delays,
        source=source,
        comments=tuple(comments),
    )


def decode_text(data: bytes) -> str:
    """File bytes as text: UTF-8 (with or without BOM), else Latin-1 (never fails)."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")
