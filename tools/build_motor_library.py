"""Regenerate ``motors/`` (the shipped motor library) from the shared reference data.

Usage: ``python tools/build_motor_library.py [REFERENCE_DIR] [--out DIR]`` (default
``$ROCKETSIM_REFERENCE`` or ``../shared/reference`` beside the checkout; default output
the repository's ``motors/``). The output depends only on the reference files: running it
twice gives the same bytes.

What it does (``motors/README.md``, which it writes, says it for users):

1. Reads every ``.eng`` and ``.rse`` in ``REFERENCE/motors/thrustcurve.org/`` with
   rocketsim's own readers, in repair mode (:mod:`rocketsim.formats.motor_curve`): a file
   the readers mend is kept with its repairs recorded; a file they still refuse is left out
   with its reasons. Adds the Cambridge Rocketry Simulator's AeroTech N2000W
   (``REFERENCE/crs/motors/N2000W.eng``), the curve the BlackStreak mission was built with.
2. Gives each curve its manufacturer (ThrustCurve.org's ``00INDEX.txt``, else the file-name
   prefix; never the file's own manufacturer field, which says "CTI" inside AMW files) and
   its ThrustCurve.org designation, when that agrees with the code in the file. Ships each
   curve under one maker only (``tools/motor_library_copies.py``: a copy of a listed curve
   under another maker's name is left out; a relabelled motor is kept once, its other
   names as aliases).
3. Groups the curves of one motor (same manufacturer and designation, else same code) and
   chooses one per motor by :func:`choice_key` (:data:`PINNED` first).
4. Writes each curve as ``<Maker>_<code>.eng`` (``_1``, ``_2``... for later files with the
   same name; chosen curves are named first) with ``rocketsim.formats.eng.write_eng``, then
   ``index.csv`` and ``excluded.csv`` (:mod:`rocketsim.formats.motor_index`) and
   ``README.md``. Files it wrote before and no longer writes are removed.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import re
import sys
from collections import Counter, defaultdict
from pathlib import Path

from rocketsim.errors import InputError
from rocketsim.formats.eng import read_eng, write_eng
from rocketsim.formats.motor_delays import Delays, parse_delays
from rocketsim.formats.motor_index import (
    EXCLUDED_NAME,
    INDEX_NAME,
    LOOKUP_NAME,
    MotorEntry,
    entry_of,
    format_excluded,
    format_index,
    format_lookup,
)
from rocketsim.formats.motor_makers import MAKERS, SPELLINGS, maker_key, squeeze
from rocketsim.formats.motor_names import common_names, normalise
from rocketsim.formats.rse import read_rse
from rocketsim.values.motor import Motor

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the tools beside this script
from motor_library_copies import merge_copies, prune_aliases  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
MARKER = " written by tools/build_motor_library.py"
THRUSTCURVE = "motors/thrustcurve.org"
CRS_N2000W = "crs/motors/N2000W.eng"

#: Curves chosen whatever the rule says, with why: the curves rocketsim shipped before the
#: full library, which the missions and their published results were computed with.
PINNED: dict[str, str] = {
    CRS_N2000W: "the curve missions/blackstreak.toml was built and checked with (CRS data, 769 points)",
    f"{THRUSTCURVE}/Cesaroni_L1115.eng": "the L1115 curve missions/camdart.toml was checked with "
                                         "(the rule alone would choose Cesaroni_L1115_1.eng: 26 points, 5016.5 N·s)",
}

#: Rank of ThrustCurve.org's "Data Source" (lower is preferred): a certification body's
#: measurement, then the manufacturer's, then one contributed by a user; then the CRS
#: conversion, then files the index does not list.
SOURCE_RANK = {"cert": 0, "mfr": 1, "user": 2, "crs": 3, "": 4}

SOURCES_TEXT = {
    THRUSTCURVE: ("ThrustCurve.org via OpenRocket",
                  "github.com/openrocket/openrocket @ 00d7e8715d10, "
                  "core/resources-src/datafiles/thrustcurves/thrustcurve.org/{name}"),
    "crs/motors": ("Cambridge Rocketry Simulator data",
                   "github.com/willat343/CambridgeRocketry_SimonBox @ fe10e6e, Data/Motors/AerotechN2000W.xml "
                   "(converted to {name} in the reference set)"),
}


@dataclasses.dataclass
class Curve:
    """One curve as the build sees it."""

    reference: str  # path under the reference folder
    motor: Motor
    maker: str
    designation: str
    data_source: str
    contributor: str
    repairs: list[str]  # changes to the curve (the readers' repairs)
    notes: list[str]
    fixes: list[str] = dataclasses.field(default_factory=list)  # changes to header fields (code, delays)
    group: str = ""
    chosen: bool = False
    file: str = ""
    listed: bool = True  # in ThrustCurve.org's catalogue (00INDEX.txt)
    joined: bool = False  # no designation: joined to the one designated motor sharing its code
    aliases: list[str] = dataclasses.field(default_factory=list)  # "maker:name" of relabelled copies


def reference_dir(argument: str | None) -> Path:
    if argument:
        return Path(argument)
    env = os.environ.get("ROCKETSIM_REFERENCE")
    return Path(env) if env else REPO.parent / "shared" / "reference"


def read_thrustcurve_index(path: Path) -> dict[str, dict[str, str]]:
    """``00INDEX.txt``: file name → {"Manufacturer", "Designation", "Data Format", "Data Source", "Contributor"}."""
    entries: dict[str, dict[str, str]] = {}
    current: dict[str, str] | None = None
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        if line and not line[0].isspace() and line.endswith((".eng", ".rse")):
            current = entries.setdefault(line.strip(), {})
        elif current is not None and ":" in line and line.startswith("    "):
            key, value = line.strip().split(":", 1)
            current[key.strip()] = value.strip()
    return entries


def _maker_from_prefix(name: str) -> str:
    prefix = name.split("_", 1)[0]
    key = SPELLINGS.get(squeeze(prefix))
    if key is None:
        raise SystemExit(f"{name}: file-name prefix {prefix!r} is no manufacturer in rocketsim.formats.motor_makers")
    return key


def _read(path: Path, reference: str) -> tuple[Motor | None, list[str], list[str]]:
    """(motor, repairs, reasons it was left out)."""
    repairs: list[str] = []
    reader = read_eng if path.suffix == ".eng" else read_rse
    try:
        motors = reader(path, repairs=repairs)
    except InputError as exc:
        return None, [], [f"{p.where}: {p.message}" if p.where else p.message for p in exc.problems]
    if len(motors) != 1:
        return None, [], [f"holds {len(motors)} motors (one per file expected)"]
    return motors[0], repairs, []


def _mend_fields(motor: Motor, designation: str, repairs: list[str]) -> Motor:
    """Fields the .eng writer cannot write as they are, and delays the name contradicts."""
    code = motor.code
    if any(c.isspace() for c in code):
        code = "".join(code.split())
        repairs.append(f"code {motor.code!r} written without spaces as {code!r} (a .eng field has none)")
    delays = motor.delays
    parsed = parse_delays(delays)
    plugged_name = re.search(r"-P$", code, re.IGNORECASE) or re.search(r"-P$", designation, re.IGNORECASE)
    if delays.strip() in ("", "0") and plugged_name:
        delays = "P"
        repairs.append(f"delays {motor.delays!r} written as 'P': the designation "
                       f"{designation if re.search(r'-P$', designation, re.I) else code!r} says plugged")
    elif not parsed.unknown and parsed.known:
        delays = parsed.text()  # "6,10,14" -> "6-10-14", RockSim's "1000" -> "P"
    return dataclasses.replace(motor, code=code, delays=delays)


def _designation(index_designation: str, motor: Motor, notes: list[str]) -> str:
    """ThrustCurve.org's designation when it agrees with the code in the file, else ``""``."""
    designation = index_designation.strip()
    if not designation:
        return ""
    tokens = common_names(designation)
    code_tokens = common_names(motor.code)
    if tokens and code_tokens and code_tokens[0] not in tokens:
        notes.append(f"ThrustCurve.org designation {designation!r} not used: the file holds {motor.code!r}")
        return ""
    return designation


def collect(reference: Path) -> tuple[list[Curve], list[dict[str, object]]]:
    """Every curve of the reference set (read and mended) and the files left out."""
    index = read_thrustcurve_index(reference / THRUSTCURVE / "00INDEX.txt")
    curves: list[Curve] = []
    excluded: list[dict[str, object]] = []
    paths = sorted(p for p in (reference / THRUSTCURVE).iterdir() if p.suffix in (".eng", ".rse"))
    for path in paths + [reference / CRS_N2000W]:
        ref = str(path.relative_to(reference))
        motor, repairs, reasons = _read(path, ref)
        if motor is None:
            excluded.append({"reference": ref, "reasons": reasons})
            continue
        info = index.get(path.name, {}) if ref.startswith(THRUSTCURVE) else {}
        notes: list[str] = []
        maker = maker_key(info["Manufacturer"]) if info.get("Manufacturer") else (
            "aerotech" if ref == CRS_N2000W else _maker_from_prefix(path.name))
        if maker not in MAKERS:
            raise SystemExit(f"{ref}: manufacturer {info.get('Manufacturer')!r} is not in rocketsim.formats.motor_makers")
        own = maker_key(motor.manufacturer)
        if own in MAKERS and own != maker:
            notes.append(f"the file's manufacturer field {motor.manufacturer!r} is not {MAKERS[maker].name}; "
                         f"{'ThrustCurve.org index' if info else 'file name'} followed")
        designation = _designation(info.get("Designation", ""), motor, notes)
        fixes: list[str] = []
        motor = _mend_fields(motor, designation, fixes)
        source = "crs" if ref == CRS_N2000W else info.get("Data Source", "")
        curves.append(Curve(ref, motor, maker, designation, source, info.get("Contributor", ""), repairs, notes,
                            fixes, listed=bool(info) or ref == CRS_N2000W))
    curves = merge_copies(curves, excluded, SOURCE_RANK)
    _drop_conflicting_designations(curves)
    prune_aliases(curves)
    return curves, excluded


def _drop_conflicting_designations(curves: list[Curve]) -> None:
    """A designation that is the code of another motor of the same maker is not trusted.

    ThrustCurve.org's index calls the curves whose files say J350W-L "J350W", and those
    whose files say J350W "J350W-OLD"; as an alias "J350W" would then name two motors. Such
    curves are grouped by their own code instead.
    """
    codes: dict[tuple[str, str], set[str]] = defaultdict(set)
    for c in curves:
        if c.designation:  # a curve the index does not name (the CRS N2000W) contradicts nothing
            codes[(c.maker, normalise(c.motor.code))].add(normalise(c.designation))
    for c in curves:
        if not c.designation or normalise(c.designation) == normalise(c.motor.code):
            continue  # a designation that is the file's own code contradicts nothing
        others = codes.get((c.maker, normalise(c.designation)), set()) - {normalise(c.designation)}
        if others:
            c.notes.append(f"ThrustCurve.org designation {c.designation!r} not used: it is the code of another "
                           f"{MAKERS[c.maker].name} motor's files")
            c.designation = ""


def choice_key(curve: Curve) -> tuple[object, ...]:
    """Order of preference among the curves of one motor (first is chosen): pinned; the
    motor's own curves before those joined to it by their code (:func:`choose`); then by data source (cert, mfr, user, CRS, unlisted); a curve that needed no repair; more
    points; the RASP file (written back unconverted); the reference file name."""
    return (curve.reference not in PINNED, curve.joined, SOURCE_RANK.get(curve.data_source, 5), bool(curve.repairs),
            -len(curve.motor.time_s), not curve.reference.endswith(".eng"), curve.reference)


def choose(curves: list[Curve]) -> dict[str, list[Curve]]:
    """Group the curves by motor and mark the chosen one of each; groups by id, each best first."""
    groups: dict[str, list[Curve]] = defaultdict(list)
    by_code: dict[tuple[str, str], set[str]] = defaultdict(set)
    for c in curves:
        if c.designation:
            by_code[(c.maker, normalise(c.motor.code))].add(f"{c.maker}/{normalise(c.designation)}")
    for c in curves:
        c.group = f"{c.maker}/{normalise(c.designation or c.motor.code)}"
        owners = by_code.get((c.maker, normalise(c.motor.code)), set())
        if not c.designation and len(owners) == 1 and c.group not in owners:
            # a curve without a designation whose code is that of one designated motor's
            # files is another curve of that motor (else "AeroTech M1780" would name two)
            (c.group,) = owners
            c.joined = True
            c.notes.append(f"no ThrustCurve.org designation: a curve of the motor whose files share its code "
                           f"{c.motor.code!r} ({c.group})")
        groups[c.group].append(c)
    for members in groups.values():
        members.sort(key=choice_key)
        for i, c in enumerate(members):
            c.chosen = i == 0
        _share_delays(members)
    return dict(sorted(groups.items()))


def _share_delays(members: list[Curve]) -> None:
    """Give every curve of a motor the delays any of its files lists.

    Delays belong to the motor (the reload or kit), not to one measurement of its thrust, and
    the files list what their contributors typed: the certification .eng of the AeroTech
    H128W says "14", its .rse "6,10,14". A curve whose own list is shorter than the union
    gets the union, with a note; 252 of the 1002 motors have curves that disagree.
    """
    if len(members) < 2:
        return
    parsed = [parse_delays(c.motor.delays) for c in members]
    seconds = sorted(set().union(*(d.seconds for d in parsed)))
    union = Delays(tuple(seconds), any(d.plugged for d in parsed))
    if not union.known:
        return
    for c, own in zip(members, parsed):
        if (own.seconds, own.plugged) != (union.seconds, union.plugged):
            c.fixes.append(f"delays {c.motor.delays!r} written as {union.text()!r}: the delays the "
                           f"{len(members)} curves of this motor list together")
            c.motor = dataclasses.replace(c.motor, delays=union.text())


def _file_stem(curve: Curve) -> str:
    maker = re.sub(r"[^A-Za-z0-9]", "", MAKERS[curve.maker].name)
    code = re.sub(r"[^A-Za-z0-9.+\-_]", "_", curve.motor.code.replace("/", "_"))
    return f"{maker}_{code}"


def name_files(groups: dict[str, list[Curve]]) -> None:
    """``<Maker>_<code>.eng``, chosen curves first so that they get the plain names."""
    taken: set[str] = set()
    ordered = [m[0] for m in groups.values()] + [c for m in groups.values() for c in m[1:]]
    for c in ordered:
        stem, n = _file_stem(c), 0
        name = f"{stem}.eng"
        while name.lower() in taken:
            n += 1
            name = f"{stem}_{n}.eng"
        taken.add(name.lower())
        c.file = name


def _comments(curve: Curve) -> tuple[str, ...]:
    folder = THRUSTCURVE if curve.reference.startswith(THRUSTCURVE) else "crs/motors"
    label, origin = SOURCES_TEXT[folder]
    name = Path(curve.reference).name
    lines = [
        f" {MAKERS[curve.maker].name} {curve.motor.code}"
        + (f" ({curve.designation})" if curve.designation else "") + f": {label}",
        f" source: {origin.format(name=name)}",
        f" reference: {curve.reference}",
        f" data source: {curve.data_source or 'not in the ThrustCurve.org index'}"
        + (f", contributed by {curve.contributor}" if curve.contributor else ""),
        MARKER + ("; the chosen curve of this motor" if curve.chosen else "; an alternate curve of this motor"),
    ]
    lines += [f" repaired: {r}" for r in curve.repairs + curve.fixes] + [f" note: {n}" for n in curve.notes]
    return tuple(lines) + tuple(c for c in curve.motor.comments if c.strip())


def entry(curve: Curve, folder: Path) -> MotorEntry:
    """The index row of a written curve, from the file as written (read back), so the index
    describes exactly what ships."""
    (motor,) = read_eng(folder / curve.file)
    motor = dataclasses.replace(motor, manufacturer=MAKERS[curve.maker].name)
    return entry_of(motor, curve.file, folder, maker=curve.maker, designation=curve.designation, motor=curve.group,
                    chosen=curve.chosen, data_source=curve.data_source,
                    source_format={".eng": "RASP", ".rse": "RockSim"}[Path(curve.reference).suffix]
                    if curve.data_source != "crs" else "CRS", contributor=curve.contributor,
                    reference=curve.reference, repairs=tuple(curve.repairs + curve.fixes),
                    aliases=tuple(curve.aliases))


def write_library(curves: list[Curve], groups: dict[str, list[Curve]], excluded: list[dict[str, object]],
                  out: Path) -> list[MotorEntry]:
    """Write every curve, the index and the README into ``out``; remove stale files."""
    out.mkdir(parents=True, exist_ok=True)
    written = set()
    entries = []
    for members in groups.values():
        for c in members:
            motor = dataclasses.replace(c.motor, manufacturer=MAKERS[c.maker].name, comments=_comments(c))
            write_eng(motor, out / c.file)
            written.add(c.file)
            entries.append(entry(c, out))
    entries.sort(key=lambda e: e.file.lower())
    for old in out.glob("*.eng"):
        if old.name not in written and MARKER in old.read_text(encoding="utf-8", errors="replace"):
            old.unlink()
    counts = _counts(curves, groups, excluded)
    (out / INDEX_NAME).write_text(format_index(entries), encoding="utf-8")
    (out / LOOKUP_NAME).write_text(format_lookup(entries), encoding="utf-8")
    (out / EXCLUDED_NAME).write_text(format_excluded([(str(x["reference"]), list(x["reasons"]))  # type: ignore[arg-type]
                                                      for x in excluded]), encoding="utf-8")
    from motor_library_readme import readme  # tools/, beside this script

    (out / "README.md").write_text(readme(curves, groups, excluded, counts, PINNED), encoding="utf-8")
    return entries


def _counts(curves: list[Curve], groups: dict[str, list[Curve]], excluded: list[dict[str, object]]) -> dict[str, object]:
    files = Counter(Path(c.reference).suffix for c in curves) + Counter(Path(str(x["reference"])).suffix for x in excluded)
    return {
        "reference_files": dict(sorted(files.items())),
        "curves": len(curves),
        "motors": len(groups),
        "motors_with_several_curves": sum(1 for m in groups.values() if len(m) > 1),
        "repaired": sum(1 for c in curves if c.repairs),
        "codes_without_spaces": sum(1 for c in curves if any(f.startswith("code ") for f in c.fixes)),
        "delays_written_plugged": sum(1 for c in curves if any("says plugged" in f for f in c.fixes)),
        "delays_shared": sum(1 for c in curves if any("list together" in f for f in c.fixes)),
        "excluded": len(excluded),
        "designations_not_used": sum(1 for c in curves if any("designation" in n for n in c.notes)),
        "pinned": len(PINNED),
        "by_manufacturer": dict(sorted(Counter(MAKERS[m[0].maker].name for m in groups.values()).items())),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reference", nargs="?", help="the shared reference folder")
    parser.add_argument("--out", type=Path, default=REPO / "motors", help="output folder (default motors/)")
    args = parser.parse_args(argv)
    reference = reference_dir(args.reference)
    curves, excluded = collect(reference)
    groups = choose(curves)
    name_files(groups)
    entries = write_library(curves, groups, excluded, args.out)
    for c in curves:
        for r in c.repairs:
            sys.stderr.write(f"warning: {c.reference}: repaired: {r}\n")
    for x in excluded:
        sys.stderr.write(f"warning: {x['reference']}: left out: {'; '.join(str(r) for r in x['reasons'])}\n")  # type: ignore[union-attr]
    repaired = sum(1 for c in curves if c.repairs)
    fixed = sum(1 for c in curves if c.fixes)
    sys.stdout.write(f"read {sum(1 for _ in curves) + len(excluded)} reference files; wrote {len(entries)} curves of "
                     f"{len(groups)} motors ({repaired} curves repaired, {fixed} with header fields fixed), index.csv, "
                     f"names.json, excluded.csv and README.md to {args.out}; {len(excluded)} reference files left out\n")


if __name__ == "__main__":
    main()
