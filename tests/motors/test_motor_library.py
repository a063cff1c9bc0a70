"""The shipped motor library (motors/) and finding motors by name.

Independent sources: the reference files themselves (read with a tiny header parser written
here, not rocketsim's), ../shared/reference/motors/README.md (the 18 curves rocketsim shipped
before the full library, with their total impulse), and the naming examples of the brief.
"""

from __future__ import annotations

import csv
import os
import re
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.formats.eng import parse_eng, read_eng, write_eng
from rocketsim.formats.motor_index import INDEX_NAME, LOOKUP_NAME, read_index, read_lookup
from rocketsim.motors.library import (
    MOTOR_PATH_ENV,
    available_delays,
    catalogue,
    find_entry,
    find_motor,
    is_plugged,
    load_motor_file,
    motor_search_dirs,
    name_delay,
    repo_motor_dir,
)

TABLE_1 = ["H153", "I540", "K445", "K570", "K660", "L730", "L1115", "M795", "N2500"]  # manual §1.1.3

#: The 18 motors rocketsim shipped before the full library: name → (file, reference curve).
#: The missions and their published results were flown with these curves; each name must
#: still find the same one (file names kept too).
PREVIOUS = {
    "J350W-L": ("AeroTech_J350W-L.eng", "motors/thrustcurve.org/AeroTech_J350.eng"),
    "J350W": ("AeroTech_J350W.eng", "motors/thrustcurve.org/AeroTech_J350_1.eng"),
    "K550W": ("AeroTech_K550W.eng", "motors/thrustcurve.org/AeroTech_K550.eng"),
    "M1315W": ("AeroTech_M1315W.eng", "motors/thrustcurve.org/AeroTech_M1315.eng"),
    "N2000W": ("AeroTech_N2000W.eng", "crs/motors/N2000W.eng"),
    "244H153": ("Cesaroni_244H153.eng", "motors/thrustcurve.org/Cesaroni_H153.eng"),
    "I540WT": ("Cesaroni_I540WT.eng", "motors/thrustcurve.org/Cesaroni_I540.eng"),
    "K445": ("Cesaroni_K445.eng", "motors/thrustcurve.org/Cesaroni_K445.eng"),
    "K570": ("Cesaroni_K570.eng", "motors/thrustcurve.org/Cesaroni_K570.eng"),
    "K660": ("Cesaroni_K660.eng", "motors/thrustcurve.org/Cesaroni_K660.eng"),
    "L1115": ("Cesaroni_L1115.eng", "motors/thrustcurve.org/Cesaroni_L1115.eng"),
    "Cesaroni_L1115_1": ("Cesaroni_L1115_1.eng", "motors/thrustcurve.org/Cesaroni_L1115_1.eng"),
    "L1395-BS": ("Cesaroni_L1395-BS.eng", "motors/thrustcurve.org/Cesaroni_L1395.eng"),
    "L730": ("Cesaroni_L730.eng", "motors/thrustcurve.org/Cesaroni_L730.eng"),
    "M1670-BS": ("Cesaroni_M1670-BS.eng", "motors/thrustcurve.org/Cesaroni_M1670.eng"),
    "M795": ("Cesaroni_M795.eng", "motors/thrustcurve.org/Cesaroni_M795.eng"),
    "N2500": ("Cesaroni_N2500.eng", "motors/thrustcurve.org/Cesaroni_N2500.eng"),
    "N5800-CS": ("Cesaroni_N5800-CS.eng", "motors/thrustcurve.org/Cesaroni_N5800.eng"),
}


@pytest.fixture(autouse=True)
def _no_motor_path(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MOTOR_PATH_ENV, raising=False)


def _reference_of(motor_file: Path) -> str:
    (motor,) = read_eng(motor_file)
    tags = [c.split(":", 1)[1].strip() for c in motor.comments if c.strip().startswith("reference:")]
    assert len(tags) == 1, motor_file.name
    return tags[0]


def _index_rows(repo: Path) -> list[dict[str, str]]:
    with open(repo / "motors" / INDEX_NAME, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


# --- the folder ---------------------------------------------------------------------------------

def test_default_dir_is_the_repo_motors_folder(repo: Path) -> None:
    # In a checkout the packaged folder rocketsim/data/motors is a link to motors/.
    assert repo_motor_dir().resolve() == (repo / "motors").resolve()
    assert [d.resolve() for d in motor_search_dirs()] == [(repo / "motors").resolve()]


def test_index_lists_every_shipped_file_once(repo: Path) -> None:
    rows = _index_rows(repo)
    files = {p.name for p in (repo / "motors").glob("*.eng")}
    assert sorted(r["file"] for r in rows) == sorted(files)
    # one chosen curve per motor
    chosen: dict[str, int] = {}
    for r in rows:
        chosen[r["motor"]] = chosen.get(r["motor"], 0) + (r["chosen"] == "true")
    assert set(chosen.values()) == {1}


def test_index_rows_describe_their_files(repo: Path) -> None:
    # Every row against its file, read again here: header fields and the trapezoid impulse.
    for r in _index_rows(repo)[::7]:  # a seventh of them: the rule is the same for all
        (m,) = read_eng(repo / "motors" / r["file"])
        assert m.code == r["code"] and m.delays == r["delays"], r["file"]
        assert float(r["diameter_mm"]) == pytest.approx(m.diameter_m * 1000) and int(r["points"]) == len(m.time_s)
        t, f = m.time_s, m.thrust_n
        assert float(r["total_impulse_ns"]) == pytest.approx(float(np.sum((f[1:] + f[:-1]) * np.diff(t)) / 2), abs=1e-3)
        assert float(r["loaded_mass_kg"]) == m.loaded_mass_kg and float(r["propellant_mass_kg"]) == m.propellant_mass_kg
        assert _reference_of(repo / "motors" / r["file"]) == r["reference"]


def test_lookup_table_agrees_with_the_index(repo: Path) -> None:
    index = read_index(repo / "motors" / INDEX_NAME)
    lookup = read_lookup(repo / "motors" / LOOKUP_NAME)
    for name, values in lookup.columns.items():
        assert values == [(v == "true") if name == "chosen" else v for v in index.column(name)], name
    for key, rows in list(lookup.codes.items())[::50]:
        assert all(re.sub(r"[\s\-_]", "", index.rows[i][3].upper()) == key for i in rows), key


def test_shipped_curves_equal_their_reference_curves(repo: Path, reference: Path) -> None:
    # A sample over every manufacturer prefix: the shipped .eng holds the reference file's
    # points exactly (RockSim files: the (t, F) pairs; both: the header sizes and masses),
    # unless the index records a repair of the curve (header fixes such as delays do not count).
    rows = {r["reference"]: r for r in _index_rows(repo)}
    from rocketsim.formats.rse import read_rse

    checked = 0
    for ref, row in sorted(rows.items())[::11]:
        if any(k in row["repairs"] for k in ("sorted by time", "still has thrust", "mass column")) \
                or ref.startswith("crs/"):
            continue
        theirs = (read_eng if ref.endswith(".eng") else read_rse)(reference / ref)[0]
        (mine,) = read_eng(repo / "motors" / row["file"])
        np.testing.assert_array_equal(mine.time_s, theirs.time_s, err_msg=ref)
        np.testing.assert_array_equal(mine.thrust_n, theirs.thrust_n, err_msg=ref)
        assert mine.diameter_m == pytest.approx(theirs.diameter_m, rel=1e-12), ref
        assert mine.propellant_mass_kg == pytest.approx(theirs.propellant_mass_kg, rel=1e-12), ref
        checked += 1
    assert checked > 120


def test_motors_readme_states_format_sources_rule_repairs_exclusions(repo: Path) -> None:
    text = (repo / "motors" / "README.md").read_text(encoding="utf-8")
    for heading in ("## Format", "## Sources", "## Which curve a name finds", "## Repairs", "## Left out",
                    "## Delays", "## Finding a motor"):
        assert heading in text
    assert "ThrustCurve.org via OpenRocket" in text and "CRS" in text
    excluded = list(csv.DictReader(open(repo / "motors" / "excluded.csv", encoding="utf-8")))
    assert f"## Left out ({len(excluded)} reference files)" in text
    for x in excluded:
        assert f"`{x['reference']}`" in text
    repaired = {r["reference"] for r in _index_rows(repo) if "sorted by time" in r["repairs"]
                or "still has thrust" in r["repairs"] or "mass column" in r["repairs"]}
    for ref in repaired:
        assert f"`{ref}`" in text


# --- the 18 previous motors -------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(PREVIOUS))
def test_previous_names_find_the_same_curves(name: str, repo: Path) -> None:
    file, ref = PREVIOUS[name]
    entry = find_entry(name)
    assert (entry.file, entry.reference) == (file, ref)
    assert _reference_of(repo / "motors" / file) == ref


def test_table_1_motors_and_n2000w(repo: Path) -> None:
    for code in TABLE_1:
        assert find_motor(code).manufacturer == "Cesaroni", code
    n2000 = find_motor("N2000W")
    assert (n2000.manufacturer, n2000.diameter_m, n2000.length_m) == ("AeroTech", 0.098, 1.046)


def test_k660_is_the_curve_clv2_flew() -> None:
    # 2437.4 N·s: the RSE Itot and CRS's motors_index.csv (reference/motors/README.md);
    # 17 points with the implicit (0, 0); header 54 × 572 mm, 1.177 of 1.949 kg.
    m = find_motor("Cesaroni K660")
    assert m.total_impulse_ns == pytest.approx(2437.4, abs=0.05)
    assert len(m.time_s) == 17
    np.testing.assert_allclose([m.diameter_m, m.length_m, m.propellant_mass_kg, m.loaded_mass_kg],
                               [0.054, 0.572, 1.177, 1.949], rtol=1e-12)


def test_n2000w_mass_matches_crs_table(reference: Path) -> None:
    # crs/motors/N2000W.csv: CRS's own mass column, the same impulse-proportional rule
    with open(reference / "crs" / "motors" / "N2000W.csv", newline="") as handle:
        rows = [(float(r["time_s"]), float(r["thrust_N"]), float(r["mass_kg"])) for r in csv.DictReader(handle)]
    t, f, mass = (np.array(c) for c in zip(*rows))
    motor = find_motor("AeroTech N2000W")
    np.testing.assert_allclose(motor.time_s, t)
    np.testing.assert_allclose(motor.thrust_n, f)
    np.testing.assert_allclose(motor.mass_kg, mass, atol=1e-9)
    assert motor.total_impulse_ns == pytest.approx(13263.2, abs=0.1)  # motors_index.csv


# --- names --------------------------------------------------------------------------------------

@pytest.mark.parametrize(
    ("name", "file"),
    [
        # what is printed on the packet, with and without the maker, in its spellings
        ("Estes C6", "Estes_C6.eng"), ("estes c6-5", "Estes_C6.eng"), ("AeroTech H128W", "AeroTech_H128W.eng"),
        ("AT H128W-14A", "AeroTech_H128W.eng"), ("RCS H128W", "AeroTech_H128W.eng"),
        ("Cesaroni K660", "Cesaroni_K660.eng"), ("CTI K660", "Cesaroni_K660.eng"), ("cti  k660", "Cesaroni_K660.eng"),
        ("Cesaroni_K660", "Cesaroni_K660.eng"), ("K660", "Cesaroni_K660.eng"), ("2437K660-17A", "Cesaroni_K660.eng"),
        ("K660-17A", "Cesaroni_K660.eng"), ("Pro54 K660", "Cesaroni_K660.eng"),
        ("H153", "Cesaroni_244H153.eng"), ("244H153", "Cesaroni_244H153.eng"), ("I540", "Cesaroni_I540WT.eng"),
        ("I540-WT", "Cesaroni_I540WT.eng"), ("L1395", "Cesaroni_L1395-BS.eng"), ("j350wl", "AeroTech_J350W-L.eng"),
        ("AT N2000W", "AeroTech_N2000W.eng"), ("Animal Motor Works WW-38-390", "AMW_I195WT.eng"),
        ("AMW I195", "AMW_I195WT.eng"), ("Loki K350", "Loki_K350.eng"), ("Klima C6", None),
        ("Quest Micro Maxx", "Quest_MicroMaxx.eng"), ("Estes 1/2A3T", "Estes_1_2A3T.eng"),
        ("Cesaroni_L1115_1.eng", "Cesaroni_L1115_1.eng"), ("cesaroni_l1115_1", "Cesaroni_L1115_1.eng"),
    ],
)
def test_names_a_flyer_types(name: str, file: str | None) -> None:
    if file is None:  # Klima is a known maker without motors in the 2015 set
        with pytest.raises(InputError, match="Klima makes none, did you mean .*Estes C6"):
            find_entry(name)
    else:
        assert find_entry(name).file == file


def test_an_exact_code_beats_a_common_name() -> None:
    # "K570" is the code in Cesaroni's file; AMW's K570WW only shares the common name K570.
    assert find_entry("K570").manufacturer == "Cesaroni"
    assert find_entry("AMW K570").code == "K570WW"


def test_ambiguous_names_list_the_candidates_to_type() -> None:
    with pytest.raises(InputError) as info:
        find_motor("C6")
    message = info.value.problems[0].message
    assert "is ambiguous: did you mean" in message
    options = message.split("did you mean ", 1)[1].rstrip("?").split(", ")
    assert sorted(options) == ["Apogee C6", "Estes C6", "Quest C6-0", "Southern Cross C6"]
    for option in options:  # each suggestion finds one motor
        find_entry(option)
    with pytest.raises(InputError, match=r"ambiguous: did you mean AeroTech J350W-L, AeroTech J350W, Loki J350-SF"):
        find_motor("J350")


def test_unknown_names_suggest_close_matches() -> None:
    with pytest.raises(InputError) as info:
        find_motor("K6660", source="mission.toml", where="rocket.motor.name")
    (problem,) = info.value.problems
    assert (problem.source, problem.where) == ("mission.toml", "rocket.motor.name")
    assert problem.message.startswith("unknown motor 'K6660'; did you mean ")
    assert "Cesaroni K660" in problem.message


def test_wrong_manufacturer_impulse_prefix_or_maker_is_unknown() -> None:
    with pytest.raises(InputError, match="unknown motor 'AeroTech K660'; AeroTech makes none, did you mean Cesaroni K660"):
        find_motor("AeroTech K660")
    with pytest.raises(InputError, match="unknown motor '250H153'; did you mean Cesaroni 244H153"):
        find_motor("250H153")
    with pytest.raises(InputError, match="'Acme' is not a manufacturer rocketsim knows"):
        find_motor("Acme K660")
    with pytest.raises(InputError, match="empty"):
        find_motor("  ")


def test_delays(reference: Path) -> None:
    # Cesaroni K660 header "7-17"; L730 "0" with designation 2765L730-P → written P (README).
    k660, l730 = find_motor("K660"), find_motor("L730")
    assert (available_delays(k660), is_plugged(k660)) == ((7.0, 17.0), False)
    assert (available_delays(l730), is_plugged(l730)) == ((), True)
    # A motor's delays are those its files list together: AeroTech_H128.eng (the chosen,
    # certification curve) says "14", AeroTech_H128.rse says "6,10,14".
    folder = reference / "motors" / "thrustcurve.org"
    eng_field = next(line.split()[3] for line in (folder / "AeroTech_H128.eng").read_text().splitlines()
                     if line.strip() and not line.startswith(";"))
    rse_field = re.search(r'delays="([^"]*)"', (folder / "AeroTech_H128.rse").read_text()).group(1)
    assert (eng_field, rse_field) == ("14", "6,10,14")
    assert available_delays(find_motor("AeroTech H128W")) == (6.0, 10.0, 14.0)
    assert (name_delay("Estes C6-5"), name_delay("N5800-P"), name_delay("K660")) == (5.0, "P", None)


def test_lookup_is_quick() -> None:
    # motors/names.json and one curve, not the 1705 files: well under 20 ms once imported
    # (measured ~5 ms on an idle laptop; the bound leaves room for a loaded test machine).
    find_motor("K660")
    start = time.perf_counter()
    for name in ("Cesaroni K660", "Estes C6", "AeroTech H128W", "L1115", "H153"):
        find_motor(name)
    assert (time.perf_counter() - start) / 5 < 0.020


# --- users' folders -----------------------------------------------------------------------------

def _write(folder: Path, name: str, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


MY_K660 = "K660 54 572 0 1.0 2.0 Cesaroni\n0.5 2000\n1 0\n"


def test_search_dirs_passed_in_come_first(tmp_path: Path) -> None:
    _write(tmp_path / "mine", "whatever.eng", MY_K660)
    # a triangle 0 → 2000 N at 0.5 s → 0 at 1 s: ½·1 s·2000 N = 1000 N·s
    assert find_motor("K660", search_dirs=[tmp_path / "mine"]).total_impulse_ns == pytest.approx(1000.0)
    assert find_motor("K660").total_impulse_ns == pytest.approx(2437.4, abs=0.1)
    assert find_motor("N2500", search_dirs=[tmp_path / "mine", tmp_path / "missing"]).code == "N2500"
    assert find_motor("whatever", search_dirs=[tmp_path / "mine"]).total_impulse_ns == pytest.approx(1000.0)


def test_env_var_folders(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    _write(tmp_path / "a", "x.eng", "ZZ99 20 100 0 0.01 0.02 Acme\n0.1 10\n0.2 0\n")
    _write(tmp_path / "b", "y.eng", MY_K660)
    monkeypatch.setenv(MOTOR_PATH_ENV, os.pathsep.join([str(tmp_path / "a"), str(tmp_path / "b")]))
    assert find_motor("zz99").manufacturer == "Acme"
    assert find_motor("K660").total_impulse_ns == pytest.approx(1000.0)
    assert motor_search_dirs([tmp_path / "a"])[:2] == [tmp_path / "a", tmp_path / "b"]  # no duplicates


BROKEN = "K660 54 572 0 1.0 2.0 CTI\n0.5 abc\n1 0\n"


def test_a_broken_file_does_not_break_other_lookups(tmp_path: Path) -> None:
    _write(tmp_path, "broken.eng", BROKEN.replace("K660", "K9"))
    _write(tmp_path, "good.eng", "ZZ99 20 100 0 0.01 0.02 Acme\n0.1 10\n0.2 0\n")
    assert find_motor("ZZ99", search_dirs=[tmp_path]).manufacturer == "Acme"
    assert find_motor("K660", search_dirs=[tmp_path]).manufacturer == "Cesaroni"  # the shipped one
    cat = catalogue([tmp_path])
    (skipped,) = cat.skipped
    assert skipped.path.name == "broken.eng"
    assert skipped.summary().endswith("broken.eng: line 2: thrust must be a number, got 'abc'")


@pytest.mark.parametrize("name", ["K660", "Cesaroni K660", "broken", "broken.eng"])
def test_asking_for_the_broken_file_names_it(tmp_path: Path, name: str) -> None:
    # the local K660 cannot be read: do not fly the shipped K660 instead, say why
    _write(tmp_path, "broken.eng", BROKEN)
    with pytest.raises(InputError) as info:
        find_motor(name, search_dirs=[tmp_path], source="mission.toml", where="rocket.motor.name")
    lines = [p.message for p in info.value.problems]
    assert lines[0] == f"motor {name!r}: its file {tmp_path / 'broken.eng'} cannot be read (fix or remove it)"
    assert lines[1] == "broken.eng: line 2: thrust must be a number, got 'abc'"


def test_unknown_name_mentions_skipped_files(tmp_path: Path) -> None:
    _write(tmp_path, "broken.eng", BROKEN)
    with pytest.raises(InputError, match=r"1 unreadable motor file\(s\) skipped: .*broken.eng"):
        find_motor("Z99", search_dirs=[tmp_path])


def test_load_motor_file_by_extension(tmp_path: Path, reference: Path) -> None:
    assert load_motor_file(reference / "motors" / "Cesaroni_K660.rse")[0].code == "K660"
    assert load_motor_file(reference / "motors" / "Cesaroni_K660.eng")[0].manufacturer == "CTI"
    upper = _write(tmp_path, "UP.ENG", MY_K660)
    assert load_motor_file(upper)[0].code == "K660"
    with pytest.raises(InputError, match="unsupported motor file type '.txt'"):
        load_motor_file(_write(tmp_path, "m.txt", MY_K660))
    with pytest.raises(InputError, match="cannot read"):
        load_motor_file(tmp_path / "absent.eng")


def test_cache_sees_edited_files(tmp_path: Path) -> None:
    path = _write(tmp_path, "k.eng", MY_K660)
    assert load_motor_file(path)[0].total_impulse_ns == pytest.approx(1000.0)
    (motor,) = parse_eng(MY_K660.replace("2000", "4000"), "k.eng")
    write_eng(motor, path)
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))
    assert load_motor_file(path)[0].total_impulse_ns == pytest.approx(2000.0)


def test_a_damaged_library_is_an_input_error(tmp_path: Path, repo: Path) -> None:
    # a copy of the library whose lookup table is cut short: one clean line, no traceback
    folder = tmp_path / "lib"
    folder.mkdir()
    text = (repo / "motors" / LOOKUP_NAME).read_text(encoding="utf-8")
    (folder / LOOKUP_NAME).write_text(text[: len(text) // 2], encoding="utf-8")
    with pytest.raises(InputError, match=r"names.json: invalid JSON.*rebuild the library"):
        find_motor("K660", search_dirs=[folder])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(list("CKHL0123456789-_ /.ATcesaroni") + ["Estes ", "CTI ", "é", "\x00", "K660"]),
                max_size=12).map("".join))
def test_fuzz_any_name_finds_a_motor_or_says_why(name: str) -> None:
    try:
        entry = find_entry(name)
    except InputError as exc:
        assert len(exc.problems) == 1 and exc.problems[0].message
        return
    assert (repo_motor_dir() / entry.file).is_file()
