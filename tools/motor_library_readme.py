"""The text of ``motors/README.md`` for ``tools/build_motor_library.py`` (kept apart so the
build itself stays short): format, sources, names, the choice rule, delays, repairs and
exclusions, with the build's counts."""

from __future__ import annotations

from pathlib import Path
from typing import Any

def _several(groups: dict[str, list[Any]], code: str) -> list[str]:
    """README lines describing the curves of the motors whose chosen code is ``code``."""
    lines = []
    for members in groups.values():
        if members[0].motor.code == code:
            for c in members:
                m = c.motor
                lines.append(f"| `{c.file}` | {m.code} | {'chosen' if c.chosen else 'alternate'} | "
                             f"{m.total_impulse_ns:.1f} | {m.burn_time_s:.2f} | {len(m.time_s)} | "
                             f"{c.data_source or '–'} | `{c.reference}` |")
    return lines


def readme(curves: list[Any], groups: dict[str, list[Any]], excluded: list[dict[str, object]],
           counts: dict[str, object], pinned: dict[str, str]) -> str:
    """The text of motors/README.md."""
    files = counts["reference_files"]
    assert isinstance(files, dict)
    lines = [
        "# The motor library",
        "",
        f"{counts['curves']} thrust curves of {counts['motors']} motors: the {files.get('.eng', 0) - 1} `.eng` and "
        f"{files.get('.rse', 0)} `.rse` files of ThrustCurve.org's",
        f"2015 set ({counts['repaired']} of them repaired, {counts['excluded']} left out) and the CRS AeroTech N2000W, "
        "built by `python tools/build_motor_library.py`",
        "from `../shared/reference`. The build depends only on those files: running it again gives the same",
        "bytes (a test checks it). Do not edit the files here by hand; change the tool and run it.",
        "",
        "## Format",
        "",
        "* **One RASP `.eng` file per curve**, written by `rocketsim.formats.eng.write_eng`. RASP is the",
        "  interchange format every simulator reads, so any file here can be used elsewhere, a lookup reads",
        "  one small file, and a change to one curve is a one-file diff. The whole folder is about 2 MB; a",
        "  packed single file would save little and lose all three. `.rse` curves are converted: their",
        "  RockSim mass column is RockSim's own impulse-rule calculation (every file says",
        "  `auto-calc-mass=\"1\"`), which is what rocketsim computes from a `.eng` anyway, and their `cg`",
        "  column is not used by rocketsim.",
        "  Comment lines (`;`) start with the provenance: manufacturer, code and designation, the source",
        "  repository, `reference:` the file under `../shared/reference`, the data source and contributor,",
        "  whether the curve is its motor's chosen one, and any `repaired:` or `note:` lines; then the",
        "  source file's own comments. Header: `code diameter_mm length_mm delays propellant_kg total_kg",
        "  manufacturer`, then `time_s thrust_N` pairs ending at thrust 0 (RASP implies a (0, 0) start).",
        "* **`index.csv`**: one row per curve (`rocketsim.formats.motor_index`): file, manufacturer key and",
        "  name, code, ThrustCurve.org designation, common name, impulse class, diameter and length (mm),",
        "  total impulse (N·s), average and peak thrust (N), burn time (s), loaded and propellant mass (kg),",
        "  points, delays (as written; in s, space-separated; plugged), motor id, chosen, data source, source",
        "  format, contributor, reference file, repairs and aliases (` | `-separated). `rocketsim motors` reads it",
        "  (CSV: Python's C reader takes all rows in a few ms, JSON's floats three times as long, and any",
        "  spreadsheet opens it).",
        "* **`names.json`**: the index's lookup table (file, manufacturer, code, motor id and chosen of",
        "  each row, and normalised code / designation / common name → rows), the only file besides the",
        "  one curve that `rocketsim fly` reads, never the whole folder: about 3 ms to read, against",
        "  10–15 ms for the whole index; a lookup then takes well under a millisecond.",
        "* **`excluded.csv`**: the reference files left out, with their reasons (also listed below).",
        "",
        "## Sources",
        "",
        "* **ThrustCurve.org via OpenRocket**: `github.com/openrocket/openrocket` @ `00d7e8715d10`,",
        "  `core/resources-src/datafiles/thrustcurves/thrustcurve.org/` (GPL-3.0; the comment headers",
        "  credit TRA/CAR/NAR test data), with ThrustCurve.org's `00INDEX.txt` (manufacturer, designation,",
        "  data source and contributor of 1656 of the files).",
        "* **CRS**: Cambridge Rocketry Simulator, `github.com/willat343/CambridgeRocketry_SimonBox` @ `fe10e6e`,",
        "  `Data/Motors/AerotechN2000W.xml` as converted in `../shared/reference/crs/motors/N2000W.eng`",
        "  (769 points at 0.01 s; no delays in the source, written as `0`).",
        "",
        "Manufacturers come from `00INDEX.txt` (else the file-name prefix), never from the file's own",
        "manufacturer field, which is unreliable (`CTI` inside AMW files, `AeroTech` inside Estes files).",
        "One curve is shipped under one maker only: a file the catalogue does not list whose points are",
        "a listed file's of another maker is a copy under the wrong name (the set's `Cesaroni_K1075.eng` is",
        "`AMW_K1075.eng`) and is left out; listed files of two makers with the same points and common",
        "name are one motor sold under two names (Estes' G40 is AeroTech's G40W), kept once under the",
        "maker most of their headers name, the other names finding it (`aliases` in `index.csv`); the",
        "same points under two common names are a mistake in the set, kept under the name whose average",
        "thrust they have (see Left out).",
        "A ThrustCurve.org designation is kept as a second name only when it agrees with the code in the",
        f"file (same common name) and is not the code of another motor of the same maker "
        f"({counts['designations_not_used']} curves lose theirs; see below).",
        "",
        "## Finding a motor",
        "",
        "`rocketsim motors` lists them; a mission names one with `motor = { name = \"...\" }`. A name is",
        "matched ignoring case, spaces, `-` and `_`, optionally after a manufacturer in any spelling",
        "(`Cesaroni`/`CTI`, `AeroTech`/`AT`/`RCS`, `AMW`/`Animal Motor Works`, `Gorilla`/`GR`, ...), and",
        "must be exactly one of these (nothing near is accepted: `K660W`, `K660 blah`, `L1115W` are",
        "refused with the nearest names):",
        "",
        "0. a file name here (`Cesaroni_L1115_1`, with or without `.eng`) finds exactly that curve — the",
        "   way to fly an alternate curve (or give `file = \"...\"`);",
        "1. the code in any of a motor's files (`K660`, `244H153`, `L1115-Classic`, `I540-WT` = `I540WT`):",
        "   an exact code beats a common name, so `K570` is Cesaroni's K570 although AMW's K570WW shares",
        "   the common name; a code several motors' files share names the one whose designation it is",
        "   (`K1050W`, not the `K1050W-SU`);",
        "2. its ThrustCurve.org designation (`2437K660-17A`, also without the delay: `2437K660`;",
        "   `WW-38-390`), its common name, class letter and average thrust (`H153`, `I540`), or a",
        "   relabelled motor's other name (`Estes G40`).",
        "",
        "The first level with a match decides; a folder searched earlier (a mission's `motors/`,",
        "`$ROCKETSIM_MOTOR_PATH`) wins over this one at the same level.",
        "",
        "A delay printed after the code (`Estes C6-5`, `AT H128W-14A`) is ignored for the lookup. Several",
        "motors matching (`C6`: Estes, Apogee, Quest, Southern Cross) is an error listing a name for each",
        "that finds it alone: add the manufacturer.",
        "",
        "Average thrust (`index.csv` `average_thrust_n`) is ThrustCurve.org's: the total impulse over the",
        "burn time between the moments the thrust crosses 5 % of its peak (thrustcurve.org/info/motorstats.html),",
        "the figure a designation carries (2021K261: 260 N; over the whole curve to its last point, 226 N).",
        "`burn_time_s` is the time to the curve's last point (when the flight's motor burns out).",
        "",
        "## Which curve a name finds",
        "",
        "The curves of one motor (same manufacturer and designation, or same code when there is no",
        "designation; a curve without one whose code is that of one designated motor's files is that",
        f"motor's, ranked after its own) are ranked, and the first is the **chosen** curve ({counts['motors_with_several_curves']} "
        "motors have more than one):",
        "",
        "1. the pinned curves below;",
        "2. the data source: `cert` (a certification body's measurement) before `mfr` (the manufacturer's)",
        "   before `user` (contributed), then CRS, then files the index does not list;",
        "3. a curve that needed no repair;",
        "4. more points (a finer curve);",
        "5. the `.eng` (written back unconverted) before the `.rse`;",
        "6. the reference file name.",
        "",
        "Pinned (the curves rocketsim shipped before this library, so that missions fly as they did):",
        "",
    ]
    lines += [f"* `{ref}`: {why}." for ref, why in pinned.items()]
    lines += [
        "",
        "Cesaroni L1115, whose two RASP curves looked identical in the old listing (same code, size and",
        "masses), and AeroTech N2000W:",
        "",
        "| file | code | | Itot (N·s) | burn (s) | points | data source | reference |",
        "|---|---|---|---|---|---|---|---|",
        *_several(groups, "L1115"), *_several(groups, "N2000W"),
        "",
        "## Delays",
        "",
        "`rocketsim.motors.library.available_delays(motor)` and `is_plugged(motor)` read the delays",
        "field (`rocketsim.formats.motor_delays`): RASP lists seconds separated by dashes, `0` is an",
        "ejection at burnout and `P` plugged (thrustcurve.org/info/raspformat.html); RockSim's comma lists",
        "are written with dashes and its `1000` (no ejection charge) as `P`. A `0` or empty field of a motor",
        "whose designation ends in `-P` is written `P`. Delays belong to the motor, not to one measurement",
        "of its thrust, and the files list what their contributors typed (the certification `.eng` of the",
        "AeroTech H128W says `14`, its `.rse` `6,10,14`): every curve of a motor is given the delays its",
        f"files list together ({counts['delays_shared']} curves). A Cesaroni field of exactly two delays",
        "(`7-17`, the K660's, a `-17A` reload) gives the ends of an adjustable delay, not two delays:",
        "`rocketsim.motors.library.delays_of(motor)` reads it as the range (the module doc says why).",
        "",
        f"## Repairs ({counts['repaired']} curves)",
        "",
        "The readers refuse these curves as published; `tools/build_motor_library.py` reads them with",
        "the readers' repairs (`rocketsim.formats.motor_curve.check_curve`, `rocketsim.formats.rse`), which",
        "mend only: points out of time order, when sorting keeps the zero-thrust end last (one transposed",
        "pair; the file's own mass column falls in the sorted order); a last point that still has thrust",
        "(a 0 N point 1 µs later: no impulse or burn time added); a RockSim mass column that contradicts",
        "the header (dropped; the impulse rule from the header's propellant mass instead). Each repair is",
        "a `; repaired:` comment in the curve's file and a `repairs` entry in the index; rocketsim reading",
        "the original file itself still refuses it. A repaired curve is chosen only when its motor has",
        "no other.",
        "",
    ]
    for c in curves:
        for r in c.repairs:
            lines.append(f"* `{c.reference}` → `{c.file}`: {r}")
    lines += ["", f"Header fields ({counts['codes_without_spaces']} codes, {counts['delays_written_plugged']} "
              f"delays fields of plugged motors, {counts['delays_shared']} delays fields shared within a motor "
              "(see Delays)), also as `; repaired:` comments:", ""]
    for c in curves:
        for f in c.fixes:
            if f.startswith("code "):
                lines.append(f"* `{c.reference}` → `{c.file}`: {f}")
    plugged = [f"`{Path(c.reference).name}`" for c in curves if any("says plugged" in f for f in c.fixes)]
    lines += [f"* delays `0` (or empty) written as `P` because the designation ends in `-P`: {', '.join(plugged)}."]
    lines += ["", f"## Left out ({counts['excluded']} reference files)", ""]
    for x in excluded:
        reasons = x["reasons"]
        assert isinstance(reasons, list)
        lines.append(f"* `{x['reference']}`: " + "; ".join(str(r) for r in reasons))
    lines += ["", f"## Designations not used ({counts['designations_not_used']} curves)", ""]
    for c in curves:
        for n in c.notes:
            if "designation" in n:
                lines.append(f"* `{c.reference}`: {n}")
    by_maker = counts["by_manufacturer"]
    assert isinstance(by_maker, dict)
    lines += ["", "## Motors by manufacturer", "", "| manufacturer | motors |", "|---|---|"]
    lines += [f"| {name} | {n} |" for name, n in by_maker.items()]
    return "\n".join(lines) + "\n"
