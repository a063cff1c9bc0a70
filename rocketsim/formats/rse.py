"""RockSim ``.rse`` motor files (XML): reader.

Structure (RockSim's engine file, as the ThrustCurve.org ``.rse`` files hold it)::

    <engine-database><engine-list>
      <engine code= mfg= dia= len= initWt= propWt= delays= ...>
        <comments>...</comments>            (optional)
        <data><eng-data t= f= m= cg=/>...</data>
      </engine>...
    </engine-list></engine-database>

Sizes are in mm, masses in g (``m`` = propellant remaining); units go through
:data:`RSE_UNITS`. The motor's mass column comes from the ``m`` points when every point
has one, else from the impulse rule. ``cg`` is not used. Documents with a DTD or entity
declarations are refused (no entity expansion, no external fetches). Files are read through
:func:`~rocketsim.formats.motor_curve.read_motor_bytes` (at most 4 MiB) and the problem list
is capped like the ``.eng`` reader's (:class:`~rocketsim.formats.motor_curve.ProblemLog`).

With a ``repairs`` list (``tools/build_motor_library.py``), a mass column that contradicts
the header (``m`` above ``propWt``, below 0, or rising) is dropped and the impulse rule used
with the header's ``propWt`` instead: every ``.rse`` file of the ThrustCurve.org set says
``auto-calc-mass="1"``, i.e. the column is RockSim's own impulse-rule calculation, not a
measurement, and the header's masses are the ones other programs read. The curve repairs
are those of :func:`~rocketsim.formats.motor_curve.check_curve`.
"""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

from rocketsim.errors import InputError, Problem
from rocketsim.formats.motor_curve import (
    CurvePoint,
    ProblemLog,
    Problems,
    build_motor,
    check_curve,
    check_masses,
    decode_text,
    parse_number,
    read_motor_bytes,
)
from rocketsim.values.motor import Motor

#: Factor from each .rse attribute's file unit to SI.
RSE_UNITS: dict[str, float] = {
    "dia": 1e-3,  # mm -> m
    "len": 1e-3,  # mm -> m
    "initWt": 1e-3,  # g -> kg
    "propWt": 1e-3,  # g -> kg
    "t": 1.0,  # s
    "f": 1.0,  # N
    "m": 1e-3,  # g -> kg
}

_DECLARATION = re.compile(r"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)
# Slack on "m <= propWt": the files round m and propWt separately.
_MASS_SLACK = 1e-6


def _attribute(element: ET.Element, name: str, source: str, where: str, problems: Problems) -> float | None:
    """A required numeric attribute, converted to SI through RSE_UNITS."""
    text = element.get(name)
    if text is None:
        problems.append(Problem(source, where, f"missing attribute {name!r}"))
        return None
    value = parse_number(text.strip(), name, source, where, problems)
    return None if value is None else value * RSE_UNITS[name]


def _points(data: ET.Element, propellant: float | None, source: str, where: str,
            problems: Problems, repairs: list[str] | None) -> list[CurvePoint] | None:
    """The eng-data points of one engine, or None when any is unreadable."""
    elements = data.findall("eng-data")
    with_m = sum(1 for e in elements if e.get("m") is not None)
    mass_problems: list[Problem] = []  # faults of the m column only (mendable, see module doc)
    if 0 < with_m < len(elements):
        mass_problems.append(Problem(source, where, f"'m' is given on {with_m} of {len(elements)} eng-data points; "
                                                    "give it on all or none"))
    points: list[CurvePoint] = []
    previous_m: float | None = None
    ok = True
    for index, element in enumerate(elements, start=1):
        at = f"{where} eng-data[{index}]"
        t = _attribute(element, "t", source, at, problems)
        f = _attribute(element, "f", source, at, problems)
        m = _attribute(element, "m", source, at, mass_problems) if with_m == len(elements) else None
        if m is not None:
            if m < 0.0:
                mass_problems.append(Problem(source, at, f"m must be >= 0 g, got {m / RSE_UNITS['m']:g}"))
            elif propellant is not None and m > propellant * (1.0 + _MASS_SLACK):
                mass_problems.append(Problem(source, at, f"m ({m / RSE_UNITS['m']:g} g) exceeds propWt "
                                                         f"({propellant / RSE_UNITS['propWt']:g} g)"))
            elif previous_m is not None and m > previous_m * (1.0 + _MASS_SLACK):
                mass_problems.append(Problem(source, at, "m must not increase during the burn"))
            previous_m = m
        if t is None or f is None:
            ok = False
            continue
        points.append(CurvePoint(t, f, at, m))
    if mass_problems and repairs is not None:
        first = mass_problems[0]
        repairs.append(f"mass column 'm' dropped ({len(mass_problems)} fault(s), first at {first.where}: "
                       f"{first.message}); propellant burnt in proportion to impulse from propWt instead")
        return [CurvePoint(p.time_s, p.thrust_n, p.where) for p in points] if ok else None
    problems.extend(mass_problems)
    if mass_problems or (with_m == len(elements) and any(p.propellant_kg is None for p in points)):
        return None
    return points if ok else None


def _engine(element: ET.Element, index: int, source: str, path_label: str, problems: Problems,
            repairs: list[str] | None) -> Motor | None:
    """One <engine> as a Motor, or None after recording its problems."""
    start = len(problems)
    code = (element.get("code") or "").strip()
    where = f"engine[{index}]" + (f" {code!r}" if code else "")
    if not code:
        problems.append(Problem(source, where, "missing attribute 'code'"))
    diameter, length, loaded, propellant = (
        _attribute(element, name, source, where, problems) for name in ("dia", "len", "initWt", "propWt")
    )
    check_masses(diameter, length, propellant, loaded, source, where, problems)
    data = element.find("data")
    points = None
    if data is None:
        problems.append(Problem(source, where, "missing <data> element"))
    else:
        points = _points(data, propellant, source, where, problems, repairs)
        if points is not None:
            points = check_curve(points, source, f"{where} <data>", problems, repairs)
    if len(problems) > start or points is None:
        return None
    assert diameter is not None and length is not None and loaded is not None and propellant is not None
    comments_element = element.find("comments")
    comments = tuple((comments_element.text or "").strip().splitlines()) if comments_element is not None else ()
    return build_motor(
        code=code,
        manufacturer=(element.get("mfg") or "").strip(),
        diameter_m=diameter,
        length_m=length,
        loaded_mass_kg=loaded,
        propellant_mass_kg=propellant,
        points=points,
        delays=(element.get("delays") or "").strip(),
        source=path_label,
        comments=comments,
    )


def parse_rse(text: str, source: str = "<rse>", path_label: str | None = None, *,
              repairs: list[str] | None = None) -> list[Motor]:
    """The motors (``<engine>`` elements) in the text of a ``.rse`` file, in order.

    ``source`` names the input in error messages; ``path_label`` goes into each
    ``Motor.source`` (default: ``source``). Raises :class:`InputError` listing every
    problem, located by XML line or by element (``engine[1] 'K660' eng-data[4]``); the
    first 20, then how many more. ``repairs``: see the module doc.
    """
    match = _DECLARATION.search(text)
    if match:
        line = text.count("\n", 0, match.start()) + 1
        raise InputError.single(source, f"line {line}", f"<!{match.group(1).upper()} declarations are not allowed")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        line, column = exc.position
        reason = str(exc).split(":")[0]
        raise InputError.single(source, f"line {line}, column {column}", f"invalid XML: {reason}") from None
    except ValueError as exc:  # e.g. characters the parser cannot take at all
        raise InputError.single(source, "", f"invalid XML: {exc}") from None
    if root.tag != "engine-database":
        raise InputError.single(source, "", f"root element must be <engine-database>, got <{root.tag}>")
    engines = root.findall("engine-list/engine")
    if not engines:
        raise InputError.single(source, "", "no <engine> elements under <engine-database><engine-list>")
    problems = ProblemLog()
    motors: list[Motor | None] = []
    for i, engine in enumerate(engines, start=1):
        if problems.full:
            problems.stopped_at = f"engine[{i}]"
            break
        motors.append(_engine(engine, i, source, path_label or source, problems, repairs))
    if problems:
        raise problems.error()
    return [m for m in motors if m is not None]


def read_rse(path: str | os.PathLike[str], *, repairs: list[str] | None = None) -> list[Motor]:
    """The motors of a ``.rse`` file (SI units). Raises :class:`InputError` on any fault."""
    p = Path(path)
    return parse_rse(decode_text(read_motor_bytes(p)), source=p.name, path_label=str(p), repairs=repairs)
