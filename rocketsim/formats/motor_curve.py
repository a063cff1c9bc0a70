"""Shared checks for the motor readers (``eng``, ``rse``): numbers, curves, masses, limits.

The readers collect :class:`~rocketsim.errors.Problem` objects in a :class:`ProblemLog` as
they go and raise one :class:`~rocketsim.errors.InputError` at the end, so a user sees the
faults of a file at once — the first :data:`MAX_PROBLEMS` of them, then one line saying how
many more there were (a 10 MB broken file is a screenful, not 770,000 lines). All values
handed to :func:`build_motor` are already SI (s, N, m, kg).

Repairs: :func:`check_curve` (and the ``.rse`` reader's mass column) can mend the faults
found in published files — a last point that still has thrust, points out of time order, a
mass column that contradicts its header — when the caller passes a ``repairs`` list; each
repair is described there in one line. Without it (the default, used for every file a user
names) those faults are errors. ``tools/build_motor_library.py`` uses the repairs and
records them in ``motors/index.json``.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rocketsim.errors import InputError, Problem
from rocketsim.values.motor import Motor, impulse_and_mass

#: Problems listed per file before the rest are only counted.
MAX_PROBLEMS = 20
#: A reader stops reading a file once it has found this many problems (time stays bounded).
STOP_AFTER_PROBLEMS = 1000
#: Points per thrust curve: the ThrustCurve.org set has at most 72, CRS's N2000W 769; RASP
#: itself allowed 32. Beyond this a file is refused (the reader's memory stays bounded).
MAX_POINTS = 50_000
#: Largest motor file read, in bytes (the largest of the 1707 ThrustCurve.org files is 4.8 kB).
MAX_FILE_BYTES = 4 * 1024 * 1024


class ProblemLog:
    """The problems of one input: the first :data:`MAX_PROBLEMS` kept, the rest counted.

    Used like a list (``append``, ``extend``, ``len``, truth); ``len`` counts every problem
    appended, so "did this block add problems?" still works once the log is full. Memory
    stays bounded whatever the input.
    """

    def __init__(self, limit: int = MAX_PROBLEMS) -> None:
        self.limit = limit
        self.kept: list[Problem] = []
        self.count = 0
        self.stopped_at = ""  # where reading stopped early, if it did

    @property
    def full(self) -> bool:
        """True once :data:`STOP_AFTER_PROBLEMS` problems were found: stop reading."""
        return self.count >= STOP_AFTER_PROBLEMS

    def append(self, problem: Problem) -> None:
        self.count += 1
        if len(self.kept) < self.limit:
            self.kept.append(problem)

    def extend(self, problems: "list[Problem] | tuple[Problem, ...] | ProblemLog") -> None:
        for problem in (problems.kept if isinstance(problems, ProblemLog) else problems):
            self.append(problem)
        if isinstance(problems, ProblemLog):
            self.count += problems.count - len(problems.kept)

    def __len__(self) -> int:
        return self.count

    def __bool__(self) -> bool:
        return self.count > 0

    def problems(self) -> list[Problem]:
        """The kept problems, plus one line counting those left out (and where reading stopped)."""
        stopped = f"; stopped reading at {self.stopped_at}" if self.stopped_at else ""
        if self.count <= len(self.kept) and not stopped:
            return list(self.kept)
        more = self.count - len(self.kept)
        source = self.kept[0].source if self.kept else "<input>"
        counted = f"... and {more:,} more problems (the first {len(self.kept)} are shown)" if more else "..."
        return self.kept + [Problem(source, "", counted + stopped)]

    def error(self) -> InputError:
        """One :class:`InputError` with :meth:`problems`."""
        return InputError(self.problems())


#: Where problems are collected: a plain list (unbounded) or a :class:`ProblemLog`.
Problems = list[Problem] | ProblemLog


def read_motor_bytes(path: str | os.PathLike[str]) -> bytes:
    """A motor file's bytes, refusing anything larger than :data:`MAX_FILE_BYTES`.

    Reads at most ``MAX_FILE_BYTES + 1`` bytes, so a special file (``/dev/zero``) or a file
    growing while read cannot exhaust memory. Raises :class:`InputError` naming the file.
    """
    p = Path(path)
    try:
        with p.open("rb") as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise InputError.single(p.name, "", f"cannot read motor file: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise InputError.single(p.name, "", f"motor file is larger than {MAX_FILE_BYTES // (1024 * 1024)} MiB; "
                                            "a thrust curve needs a few hundred points at most (resample it)")
    return data

# A plain decimal number: no "nan"/"inf", no underscores, no non-ASCII digits
# (all of which Python's float() would accept).
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")


def parse_number(text: str, what: str, source: str, where: str, problems: Problems) -> float | None:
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


def _step_after(time_s: float) -> float:
    """The time :data:`STEP_S` after ``time_s``, written short (3.77 -> 3.770001)."""
    bumped = float(f"{time_s + STEP_S:.12g}")  # not 3.7700009999999997
    return bumped if bumped > time_s else math.nextafter(time_s, math.inf)


def _sorted_if_it_mends(points: list[CurvePoint], repairs: list[str] | None) -> list[CurvePoint]:
    """Points out of time order, sorted (stable) when ``repairs`` allows it and the sort
    keeps the burnout point last; otherwise unchanged (and reported by the checks).

    The ThrustCurve.org files with this fault hold one transposed pair mid-burn
    (AMW_I315.rse "0.12 / 0.08 / 0.17"; AeroTech_J1299.rse "0.61 / 0.605 / 0.62"): their own
    RockSim mass column falls monotonically in the *sorted* order, so sorting restores what
    was measured. A file whose zero-thrust end would move (Cesaroni_O5100.rse ends
    "5.89 s 333 N / 5.86 s 0 N") is not mended.
    """
    out_of_order = [i for i in range(1, len(points)) if points[i].time_s < points[i - 1].time_s]
    if repairs is None or not out_of_order or any(p.time_s < 0.0 for p in points):
        return points
    ordered = sorted(points, key=lambda p: p.time_s)
    if ordered[-1] is not points[-1]:
        return points
    first = points[out_of_order[0]]
    repairs.append(f"{len(out_of_order)} point(s) out of time order sorted by time (first at {first.where}: "
                   f"{first.time_s:g} s after {points[out_of_order[0] - 1].time_s:g} s)")
    return ordered


def check_curve(points: list[CurvePoint], source: str, where: str, problems: Problems,
                repairs: list[str] | None = None) -> list[CurvePoint]:
    """Check a thrust curve; return it with repeated times made into steps.

    Appends a Problem for each fault: fewer than 2 points, a negative time, a time
    earlier than the point before, a negative thrust, a last point not at thrust 0
    (burnout), or no thrust at all. A time *equal* to the one before is a step and is
    moved :data:`STEP_S` later (the only change made to the data).

    With a ``repairs`` list, two faults of published files are mended instead, each
    described in one line appended to ``repairs``: points out of time order are sorted
    when that keeps the zero-thrust end last (:func:`_sorted_if_it_mends`), and a last
    point that still has thrust gets a (t + :data:`STEP_S`, 0 N) point after it — the
    RASP format ends every curve at zero thrust (thrustcurve.org/info/raspformat.html), and
    a drop at the last measured time adds no impulse (< F·1 µs) and no burn time.
    """
    if len(points) < 2:
        problems.append(Problem(source, where, f"thrust curve needs at least 2 points, got {len(points)}"))
        return points
    points = _sorted_if_it_mends(points, repairs)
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
            resolved.append(CurvePoint(_step_after(resolved[-1].time_s), p.thrust_n, p.where, p.propellant_kg))
        else:
            resolved.append(p)
        previous = p
    last = points[-1]
    if last.thrust_n > 0.0 and repairs is not None and math.isfinite(resolved[-1].time_s):
        repairs.append(f"the last point ({last.where}: {last.time_s:g} s, {last.thrust_n:g} N) still has thrust; "
                       f"a 0 N point added {STEP_S * 1e6:g} µs after it (burnout)")
        resolved.append(CurvePoint(_step_after(resolved[-1].time_s), 0.0, last.where,
                                   0.0 if last.propellant_kg is not None else None))
    elif last.thrust_n != 0.0:
        problems.append(
            Problem(source, last.where, f"the last point must have thrust 0 (burnout), got {last.thrust_n:g}")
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
    problems: Problems,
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
