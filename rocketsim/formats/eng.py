"""RASP ``.eng`` motor files: reader and writer.

Format (``../shared/reference/motors/README.md``, "Format notes"):

* lines starting with ``;`` are comments (text after a ``;`` elsewhere is ignored too);
* a header of 7 whitespace-separated fields (spaces or tabs)::

      name  diameter_mm  length_mm  delays  propellant_kg  total_kg  manufacturer

* then one ``time_s thrust_N`` pair per line, the last at thrust 0;
* a file may hold several motors, each new header starting a new one.

The first point is usually after t = 0 (an implicit (0, 0) start); the :class:`Motor`
always starts at t = 0. Units go through :data:`ENG_UNITS`.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from rocketsim.errors import InputError, Problem
from rocketsim.formats.motor_curve import (
    CurvePoint,
    build_motor,
    check_curve,
    check_masses,
    decode_text,
    parse_number,
)
from rocketsim.output.atomic import atomic_write_text
from rocketsim.rocket.motor import Motor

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
    """One motor's header fields and data lines, as found in the text."""

    line: int
    fields: list[str]
    comments: list[str]
    data: list[tuple[int, list[str]]] = field(default_factory=list)


def _split_blocks(text: str, source: str, problems: list[Problem]) -> list[_Block]:
    """Group the lines into motors (header + data lines), collecting comments."""
    blocks: list[_Block] = []
    comments: list[str] = []
    for number, raw in enumerate(_LINE_BREAK.split(text), start=1):
        stripped = raw.strip()
        if stripped.startswith(";"):
            comments.append(stripped[1:].rstrip())
            continue
        fields = raw.split(";", 1)[0].split()
        if not fields:
            continue
        in_motor = bool(blocks)
        is_data = (in_motor and len(fields) == 2) or (
            len(fields) != len(HEADER_FIELDS) and _STARTS_NUMERIC.match(fields[0]) is not None
        )
        if is_data:
            if not in_motor:
                problems.append(Problem(source, f"line {number}", "data point before the motor header"))
            elif len(fields) != 2:
                problems.append(
                    Problem(source, f"line {number}", f"expected 2 fields (time_s thrust_N), got {len(fields)}")
                )
            else:
                blocks[-1].data.append((number, fields))
            continue
        blocks.append(_Block(number, fields, comments))
        comments = []
    return blocks


def _parse_block(block: _Block, source: str, path_label: str, problems: list[Problem]) -> Motor | None:
    """Check one motor's header and points; the Motor, or None if anything was wrong."""
    start = len(problems)
    where = f"line {block.line}"
    if len(block.fields) != len(HEADER_FIELDS):
        problems.append(
            Problem(source, where, f"header must have {len(HEADER_FIELDS)} fields ({' '.join(HEADER_FIELDS)}), "
                                   f"got {len(block.fields)}")
        )
        values: list[float | None] = [None] * 4
    else:
        values = [
            parse_number(block.fields[i], what, source, where, problems)
            for i, what in ((1, "diameter"), (2, "length"), (4, "propellant mass"), (5, "total mass"))
        ]
    diameter, length, propellant, total = (
        None if v is None else v * ENG_UNITS[key]
        for v, key in zip(values, ("diameter", "length", "propellant_mass", "total_mass"))
    )
    check_masses(diameter, length, propellant, total, source, where, problems)
    points: list[CurvePoint] = []
    for number, (t_text, f_text) in block.data:
        at = f"line {number}"
        t = parse_number(t_text, "time", source, at, problems)
        f = parse_number(f_text, "thrust", source, at, problems)
        if t is not None and f is not None:
            points.append(CurvePoint(t * ENG_UNITS["time"], f * ENG_UNITS["thrust"], at))
    if len(points) == len(block.data):
        points = check_curve(points, source, where, problems)
    if len(problems) > start:
        return None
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


def parse_eng(text: str, source: str = "<eng>", path_label: str | None = None) -> list[Motor]:
    """The motors in the text of a ``.eng`` file, in file order.

    ``source`` names the input in error messages (a file name); ``path_label`` goes into
    each ``Motor.source`` (default: ``source``). Raises :class:`InputError` listing every
    problem found (with its line number) if anything is malformed.
    """
    problems: list[Problem] = []
    blocks = _split_blocks(text, source, problems)
    if not blocks and not problems:
        problems.append(Problem(source, "", "no motor header found (expected: " + " ".join(HEADER_FIELDS) + ")"))
    motors = [_parse_block(b, source, path_label or source, problems) for b in blocks]
    if problems:
        raise InputError(problems)
    return [m for m in motors if m is not None]


def read_eng(path: str | os.PathLike[str]) -> list[Motor]:
    """The motors of a ``.eng`` file (SI units). Raises :class:`InputError` on any fault."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputError.single(p.name, "", f"cannot read motor file: {exc.strerror or exc}") from None
    return parse_eng(decode_text(data), source=p.name, path_label=str(p))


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
        _num(motor.diameter_m / ENG_UNITS["diameter"]),
        _num(motor.length_m / ENG_UNITS["length"]),
        delays.replace(";", ""),
        _num(motor.propellant_mass_kg / ENG_UNITS["propellant_mass"]),
        _num(motor.loaded_mass_kg / ENG_UNITS["total_mass"]),
        manufacturer,
    ]))
    start = 1 if motor.time_s[0] == 0.0 and motor.thrust_n[0] == 0.0 else 0
    for t, f in zip(motor.time_s[start:], motor.thrust_n[start:]):
        lines.append(f"   {_num(t / ENG_UNITS['time'])} {_num(f / ENG_UNITS['thrust'])}")
    return "\n".join(lines) + "\n"


def write_eng(motor: Motor, path: str | os.PathLike[str]) -> None:
    """Write one motor as a ``.eng`` file atomically (temporary file, then rename)."""
    atomic_write_text(path, format_eng(motor))
