"""One curve under one maker: copies of a curve across manufacturers in the ThrustCurve.org
set, for ``tools/build_motor_library.py`` (kept apart so the build stays short). The curves
are the build's ``Curve`` records (reference, motor, maker, designation, data_source,
listed, aliases)."""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from rocketsim.formats.motor_makers import MAKERS, maker_key
from rocketsim.formats.motor_names import common_name, common_names, normalise
from rocketsim.values.motor import Motor


def prune_aliases(curves: list[Any]) -> None:
    """Keep an alias (``maker:name``) only when the name names no motor of that maker in
    the library (so that "AeroTech E15" cannot name two motors); add each alias's common name."""
    taken: set[tuple[str, str]] = set()
    for c in curves:
        for name in (c.motor.code, c.designation, common_name(c.motor.code, c.designation)):
            if name:
                taken.add((c.maker, normalise(name)))
    for c in curves:
        wanted = []
        for alias in c.aliases:
            maker, name = alias.split(":", 1)
            wanted += [alias] + [f"{maker}:{n}" for n in common_names(name)[:1]]
        c.aliases = [a for a in dict.fromkeys(wanted)
                     if (a.split(":", 1)[0], normalise(a.split(":", 1)[1])) not in taken]


def curve_key(motor: Motor) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The points of a curve, rounded (0.1 ms, 0.01 N) so that one measurement written as
    ``.eng`` and as ``.rse`` compares equal."""
    return (tuple(round(float(t), 4) for t in motor.time_s), tuple(round(float(f), 2) for f in motor.thrust_n))


def _thrust_of_name(curve: Any) -> float | None:
    """The average thrust (N) a curve's name states: the 440 of J440."""
    names = common_names(curve.designation) or common_names(curve.motor.code)
    match = re.search(r"[A-Z]([0-9.]+)$", names[0]) if names else None
    return float(match[1]) if match else None


def merge_copies(curves: list[Any], excluded: list[dict[str, object]], source_rank: dict[str, int]) -> list[Any]:
    """One entry per curve across manufacturers: copies of a curve under another maker's
    name are left out (``excluded``), and a relabelled motor keeps its other names.

    * A file ThrustCurve.org's catalogue does not list whose points equal a listed file's
      of another maker is a copy under the wrong name (the set's ``Cesaroni_K1075.eng`` is
      ``AMW_K1075.eng``): left out; the catalogue's maker stands.
    * Listed files of different makers with the same points and the same common name are
      one motor sold under two names (Estes' G40 is AeroTech's G40W, "[Relabeled
      Aerotech]"): the maker most of the files' own headers name (ties: the better data
      source) keeps the curve, and the others' names become its aliases, unless they
      already name another motor of that maker.
    * Listed files of different makers with the same points and different common names
      are a mistake in the set: the curve is kept under the name whose average thrust it
      has (ThrustCurve.org's definition, :attr:`Motor.average_thrust_n`).
    """
    groups: dict[object, list[Any]] = defaultdict(list)
    for c in curves:
        groups[curve_key(c.motor)].append(c)
    dropped: dict[int, str] = {}
    for members in groups.values():
        listed = [c for c in members if c.listed]
        if not listed or len({c.maker for c in members}) < 2:
            continue
        first = listed[0]
        for c in members:
            if not c.listed and c.maker not in {x.maker for x in listed}:
                dropped[id(c)] = (f"not in ThrustCurve.org's catalogue, and the same curve as {Path(first.reference).name}, "
                                  f"which the catalogue lists under {MAKERS[first.maker].full_name}: a copy under "
                                  "another maker's name")
        makers = {c.maker for c in listed}
        if len(makers) < 2:
            continue
        names = {_thrust_of_name(c) for c in listed}
        if len(names) > 1:
            average = first.motor.average_thrust_n
            best = min((n for n in names if n is not None), key=lambda n: abs(n - average))
            for c in listed:
                if _thrust_of_name(c) != best:
                    right = next(x for x in listed if _thrust_of_name(x) == best)
                    dropped[id(c)] = (f"the same curve as {Path(right.reference).name} ({MAKERS[right.maker].name} "
                                      f"{right.motor.code}: {average:.0f} N average thrust), not a "
                                      f"{' '.join(common_names(c.designation or c.motor.code)[:1])}: a mistake in the set")
            continue
        votes = Counter(maker_key(c.motor.manufacturer) for c in listed)
        keeper = min(makers, key=lambda m: (-votes.get(m, 0), min(source_rank.get(c.data_source, 5)
                                                                  for c in listed if c.maker == m), m))
        kept = [c for c in listed if c.maker == keeper]
        for c in listed:
            if c.maker != keeper:
                dropped[id(c)] = (f"the same curve as {Path(kept[0].reference).name}, listed under "
                                  f"{MAKERS[keeper].full_name}: one motor sold under two names, kept once (its "
                                  f"{MAKERS[c.maker].name} names find it where they name no other "
                                  f"{MAKERS[c.maker].name} motor)")
                for name in dict.fromkeys(n for n in (c.motor.code, c.designation) if n):
                    alias = f"{c.maker}:{name}"
                    if alias not in kept[0].aliases:
                        kept[0].aliases.append(alias)
    for c in curves:
        if id(c) in dropped:
            excluded.append({"reference": c.reference, "reasons": [dropped[id(c)]]})
    excluded.sort(key=lambda x: str(x["reference"]))
    return [c for c in curves if id(c) not in dropped]
