"""RASP ``.eng`` motor files: reader and writer.

Format (thrustcurve.org/info/raspformat.html, and what the ThrustCurve.org files hold):

* lines starting with ``;`` are comments (text after a ``;`` elsewhere is ignored too);
* a header of 7 whitespace-separated fields (spaces or tabs)::

      name  diameter_mm  length_mm  delays  propellant_kg  total_kg  manufacturer

* then one ``time_s thrust_N`` pair per line, the last at thrust 0;
* a file may hold several motors, each new header starting a new one.

The first point is usually after t = 0 (an implicit (0, 0) start); the :class:`Motor`
always starts at t = 0. Units go through :data:`ENG_UNITS`.

The text is read line by line and each point is parsed as it comes, so memory stays
bounded: at most :data:`~rocketsim.formats.motor_curve.MAX_POINTS` points per motor, and the
problem list is capped (:class:`~rocketsim.formats.motor_curve.ProblemLog`: the first 20,
then a count). Files are read through
:func:`~rocketsim.formats.motor_curve.read_motor_bytes` (at most 4 MiB).
"""

from __future__ import annotations

import io
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from rocketsim.errors import Problem
from rocketsim.formats.motor_curve import (
    MAX_POINTS,
    CurvePoint,
    ProblemLog,
    build_motor,
    check_curve,
    check_masses,
    decode_text,
    parse_number,
    read_motor_bytes,
)
from rocketsim.atomic import atomic_write_text
from rocketsim.values.motor import Motor

#: Factor from each .eng quantity's file unit to SI.
ENG_UNITS: dict[str, float] = {
    "diameter": 1e-3,  # mm -> m
    "length": 1e-3,  # mm -> m
    "propellant_mass": 1.0,  # kg
    "total_mass": 1.0,  # kg
    "time": 1.0,  # s
    "thrust": 1.0,  # N
}

HEADER_FIELDS = ("name", "diameter_mm", "length_mm", "delays", "propellant_kg", "total_kg", "manufacturer")

_LINE_BREAK = re.compile(r"\r\n|\r|\n")
_STARTS_NUMERIC = re.compile(r"[+-]?\.?[0-9]")


@dataclass
class _Block:
    """One motor as it is read: header values, comments before it, the points so far."""

    line: int
    fields: list[str]
    comments: list[str]
    values: tuple[float | None, ...] = (None, None, None, None)  # diameter, length, propellant, total (SI)
    header_ok: bool = False
    points: list[CurvePoint] = field(default_factory=list)
    data_lines: int = 0  # data lines seen (points + unreadable ones)
    too_many: bool = False  # more than MAX_POINTS data lines (reported once)


def _lines(text: str):
    """(line number, line) pairs; ``\\n``, ``\\r\\n`` and ``\\r`` all end a line."""
    for number, raw in enumerate(io.StringIO(text, newline=None), start=1):
        yield number, raw.rstrip("\n")


def _start_block(number: int, fields: list[str], comments: list[str], source: str, problems: ProblemLog) -> _Block:
    """A new motor from its header line, the header checked at once (problems in line order)."""
    block = _Block(number, fields, comments)
    start = len(problems)
    where = f"line {number}"
    if len(fields) != len(HEADER_FIELDS):
        problems.append(
            Problem(source, where, f"header must have {len(HEADER_FIELDS)} fields ({' '.join(HEADER_FIELDS)}), "
                                   f"got {len(fields)}")
        )
        return block
    raw = [parse_number(fields[i], what, source, where, problems)
           for i, what in ((1, "diameter"), (2, "length"), (4, "propellant mass"), (5, "total mass"))]
    block.values = tuple(None if v is None else v * ENG_UNITS[key]
                         for v, key in zip(raw, ("diameter", "length", "propellant_mass", "total_mass")))
    check_masses(*block.values, source, where, problems)
    block.header_ok = len(problems) == start
    return block


def _data_point(block: _Block, number: int, fields: list[str], source: str, problems: ProblemLog) -> None:
    """Add one ``time thrust`` line to the motor being read (or a problem)."""
    block.data_lines += 1
    at = f"line {number}"
    if len(fields) != 2:
        problems.append(Problem(source, at, f"expected 2 fields (time_s thrust_N), got {len(fields)}"))
        return
    if block.data_lines > MAX_POINTS:
        if not block.too_many:  # said once, at the first line too many
            block.too_many = True
            problems.append(Problem(source, at, f"more than {MAX_POINTS} data points in one motor; "
                                                "resample the curve"))
        return
    t = parse_number(fields[0], "time", source, at, problems)
    f = parse_number(fields[1], "thrust", source, at, problems)
    if t is not None and f is not None:
        block.points.append(CurvePoint(t * ENG_UNITS["time"], f * ENG_UNITS["thrust"], at))


def _finish_block(block: _Block, source: str, path_label: str, problems: ProblemLog,
                  repairs: list[str] | None) -> Motor | None:
    """Check the motor's curve; the Motor, or None if anything in it was wrong."""
    if len(block.points) != block.data_lines:  # unreadable lines, already reported
        return None
    start = len(problems)
    points = check_curve(block.points, source, f"line {block.line}", problems, repairs)
    if len(problems) > start or not block.header_ok:
        return None
    diameter, length, propellant, total = block.values
    assert diameter is not None and length is not None and propellant is not None and total is not None
    return build_motor(
        code=block.fields[0],
        manufacturer=block.fields[6],
        diameter_m=diameter,
        length_m=length,
        loaded_mass_kg=total,
        propellant_mass_kg=propellant,
        points=points,
        delays=block.fields[3],
        source=path_label,
        comments=tuple(block.comments),
    )


def parse_eng(text: str, source: str = "<eng>", path_label: str | None = None, *,
              repairs: list[str] | None = None) -> list[Motor]:
    """The motors in the text of a ``.eng`` file, in file order.

    ``source`` names the input in error messages (a file name); ``path_label`` goes into
    each ``Motor.source`` (default: ``source``). Raises :class:`InputError` listing the
    problems found (with their line numbers; the first 20, then how many more) if anything
    is malformed. ``repairs``: see :func:`~rocketsim.formats.motor_curve.check_curve`.
    """
    problems = ProblemLog()
    motors: list[Motor | None] = []
    block: _Block | None = None
    comments: list[str] = []
    label = path_label or source
    for number, raw in _lines(text):
        if problems.full or (block is not None and block.too_many):
            problems.stopped_at = f"line {number}"  # the file is refused anyway; keep the time bounded
            break
        stripped = raw.strip()
        if stripped.startswith(";"):
            if len(comments) < MAX_POINTS:  # comments are kept; bounded like the points
                comments.append(stripped[1:].rstrip())
            continue
        fields = raw.split(";", 1)[0].split()
        if not fields:
            continue
        is_data = (block is not None and len(fields) == 2) or (
            len(fields) != len(HEADER_FIELDS) and _STARTS_NUMERIC.match(fields[0]) is not None
        )
        if is_data:
            if block is None:
                problems.append(Problem(source, f"line {number}", "data point before the motor header"))
            else:
                _data_point(block, number, fields, source, problems)
            continue
        if block is not None:
            motors.append(_finish_block(block, source, label, problems, repairs))
        block, comments = _start_block(number, fields, comments, source, problems), []
    if block is not None:
        motors.append(_finish_block(block, source, label, problems, repairs))
    elif not problems:
        problems.append(Problem(source, "", "no motor header found (expected: " + " ".join(HEADER_FIELDS) + ")"))
    if problems:
        raise problems.error()
    return [m for m in motors if m is not None]


def read_eng(path: str | os.PathLike[str], *, repairs: list[str] | None = None) -> list[Motor]:
    """The motors of a ``.eng`` file (SI units). Raises :class:`InputError` on any fault."""
    p = Path(path)
    return parse_eng(decode_text(read_motor_bytes(p)), source=p.name, path_label=str(p), repairs=repairs)


def _header_num(value_si: float, unit: float) -> str:
    """A header size or mass in its file unit, without the float noise of the unit
    conversion (0.572 m → "572", not "571.9999999999999"; 9.8 g read from a RockSim file
    → "0.0098"): 12 significant digits, far below any measurement's precision."""
    return _num(float(f"{value_si / unit:.12g}"))


def _num(value: float) -> str:
    """A number for the file: 10 significant digits when that reads back exactly, else all."""
    value = float(value)
    text = format(value, ".10g")
    if float(text) != value:
        text = repr(value)
    return "0" if text == "-0" else text


def format_eng(motor: Motor) -> str:
    """The ``.eng`` text of one motor (comments, header, points; ``\\n`` line ends).

    A leading (0 s, 0 N) point is left out, as RASP implies it. Spaces in the
    manufacturer become ``_``; commas in the delays become ``-`` (RockSim → RASP).
    Raises ``ValueError`` for a code that cannot be written as one field.
    """
    code = motor.code.strip()
    if not code or any(c.isspace() for c in code) or ";" in code:
        raise ValueError(f"motor code {motor.code!r} cannot be written as a .eng field")
    manufacturer = "_".join(motor.manufacturer.replace(";", " ").split()) or "unknown"
    delays = "-".join(motor.delays.replace(",", " ").replace("-", " ").split()) or "0"
    lines = [";" + line for comment in motor.comments for line in _LINE_BREAK.split(comment)]
    lines.append(" ".join([
        code,
        _header_num(motor.diameter_m, ENG_UNITS["diameter"]),
        _header_num(motor.length_m, ENG_UNITS["length"]),
        delays.replace(";", ""),
        _header_num(motor.propellant_mass_kg, ENG_UNITS["propellant_mass"]),
        _header_num(motor.loaded_mass_kg, ENG_UNITS["total_mass"]),
        manufacturer,
    ]))
    start = 1 if motor.time_s[0] == 0.0 and motor.thrust_n[0] == 0.0 else 0
    for t, f in zip(motor.time_s[start:], motor.thrust_n[start:]):
        lines.append(f"   {_num(t / ENG_UNITS['time'])} {_num(f / ENG_UNITS['thrust'])}")
    return "\n".join(lines) + "\n"


def write_eng(motor: Motor, path: str | os.PathLike[str]) -> None:
    """Write one motor as a ``.eng`` file atomically (temporary file, then rename)."""
    atomic_write_text(path, format_eng(motor))
