"""The shipped motors/ folder and lookup of motors by name."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np
import pytest

from rocketsim.errors import InputError
from rocketsim.formats.eng import parse_eng, read_eng, write_eng
from rocketsim.rocket.motor_library import (
    MOTOR_PATH_ENV,
    find_motor,
    list_motors,
    load_motor_file,
    motor_search_dirs,
    repo_motor_dir,
)

TABLE_1 = ["H153", "I540", "K445", "K570", "K660", "L730", "L1115", "M795", "N2500"]  # manual §1.1.3
FULL_NAMES = {"CTI": "Cesaroni", "AT": "AeroTech", "Aerotech": "AeroTech", "Cesaroni": "Cesaroni"}


@pytest.fixture(autouse=True)
def _no_motor_path(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MOTOR_PATH_ENV, raising=False)


def _reference_of(motor_file: Path) -> str:
    (motor,) = read_eng(motor_file)
    tags = [c.split(":", 1)[1].strip() for c in motor.comments if c.strip().startswith("reference:")]
    assert len(tags) == 1, motor_file.name
    return tags[0]


def test_default_dir_is_the_repo_motors_folder(repo: Path) -> None:
    # In a checkout the packaged folder rocketsim/data/motors is a link to motors/.
    assert repo_motor_dir().resolve() == (repo / "motors").resolve()
    assert [d.resolve() for d in motor_search_dirs()] == [(repo / "motors").resolve()]


def test_shipped_files_equal_the_reference_curves(repo: Path, reference: Path) -> None:
    shipped = sorted((repo / "motors").glob("*.eng"))
    covered = set()
    for path in shipped:
        ref = _reference_of(path)
        covered.add(ref)
        (mine,) = read_eng(path)
        (theirs,) = read_eng(reference / ref)
        assert path.name == f"{mine.manufacturer}_{mine.code}.eng" or path.name.endswith("_1.eng")
        assert mine.manufacturer == FULL_NAMES[theirs.manufacturer]
        for attr in ("code", "diameter_m", "length_m", "loaded_mass_kg", "propellant_mass_kg", "delays"):
            assert getattr(mine, attr) == getattr(theirs, attr), (path.name, attr)
        for attr in ("time_s", "thrust_n", "mass_kg"):
            np.testing.assert_array_equal(getattr(mine, attr), getattr(theirs, attr), err_msg=path.name)
    expected = {f"motors/{p.name}" for p in (reference / "motors").glob("*.eng")} | {"crs/motors/N2000W.eng"}
    assert covered == expected


def test_motors_readme_names_the_sources(repo: Path) -> None:
    text = (repo / "motors" / "README.md").read_text(encoding="utf-8")
    assert "ThrustCurve.org via OpenRocket" in text and "CRS" in text
    for path in (repo / "motors").glob("*.eng"):
        assert f"`{path.name}`" in text


def test_table_1_motors_and_n2000w_ship(repo: Path) -> None:
    for code in TABLE_1:
        assert find_motor(code).manufacturer == "Cesaroni", code
    n2000 = find_motor("N2000W")
    assert (n2000.manufacturer, n2000.diameter_m, n2000.length_m) == ("AeroTech", 0.098, 1.046)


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


@pytest.mark.parametrize(
    ("name", "code"),
    [("K660", "K660"), ("k660", "K660"), ("Cesaroni K660", "K660"), ("CTI K660", "K660"), ("cti  k660", "K660"),
     ("Cesaroni_K660", "K660"), ("H153", "244H153"), ("244H153", "244H153"), ("I540", "I540WT"),
     ("I540WT", "I540WT"), ("I540-WT", "I540WT"), ("L1395", "L1395-BS"), ("J350W", "J350W"),
     ("J350W-L", "J350W-L"), ("j350wl", "J350W-L"), ("AeroTech N2000W", "N2000W"), ("AT N2000W", "N2000W")],
)
def test_lookup_name_variants(name: str, code: str) -> None:
    assert find_motor(name).code == code


def test_lookup_uses_the_code_inside_the_file(repo: Path) -> None:
    # the reference's AeroTech_J350.eng holds J350W-L; shipped names follow the code inside
    assert Path(find_motor("J350W-L").source).name == "AeroTech_J350W-L.eng"
    assert find_motor("L1115").source.endswith("Cesaroni_L1115.eng")  # first of the two L1115 files


def test_ambiguous_name_lists_the_candidates() -> None:
    with pytest.raises(InputError) as info:
        find_motor("J350")
    message = info.value.problems[0].message
    assert "is ambiguous: did you mean" in message
    options = message.split("did you mean ", 1)[1].rstrip("?").split(", ")
    assert sorted(options) == ["AeroTech J350W", "AeroTech J350W-L"]


def test_unknown_name_suggests_close_matches() -> None:
    with pytest.raises(InputError) as info:
        find_motor("K600", source="mission.toml", where="rocket.motor.name")
    (problem,) = info.value.problems
    assert (problem.source, problem.where) == ("mission.toml", "rocket.motor.name")
    assert problem.message.startswith("unknown motor 'K600'; did you mean K660, K570")


def test_wrong_manufacturer_or_impulse_prefix_is_unknown() -> None:
    with pytest.raises(InputError, match="unknown motor 'AeroTech K660'"):
        find_motor("AeroTech K660")
    with pytest.raises(InputError, match="did you mean 244H153"):
        find_motor("250H153")
    with pytest.raises(InputError, match="empty"):
        find_motor("  ")


def _write(folder: Path, name: str, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


MY_K660 = "K660 54 572 0 1.0 2.0 Cesaroni\n0.5 2000\n1 0\n"


def test_search_dirs_passed_in_come_first(tmp_path: Path) -> None:
    _write(tmp_path / "mine", "whatever.eng", MY_K660)
    assert find_motor("K660", search_dirs=[tmp_path / "mine"]).total_impulse_ns == pytest.approx(1000.0)
    # the shipped K660: 2437.4 N·s, the RSE Itot and CRS's motors_index.csv (reference/motors/README.md)
    assert find_motor("K660").total_impulse_ns == pytest.approx(2437.4, abs=0.1)
    assert find_motor("N2500", search_dirs=[tmp_path / "mine", tmp_path / "missing"]).code == "N2500"


def test_env_var_folders(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    _write(tmp_path / "a", "x.eng", "ZZ99 20 100 0 0.01 0.02 Acme\n0.1 10\n0.2 0\n")
    _write(tmp_path / "b", "y.eng", MY_K660)
    monkeypatch.setenv(MOTOR_PATH_ENV, os.pathsep.join([str(tmp_path / "a"), str(tmp_path / "b")]))
    assert find_motor("zz99").manufacturer == "Acme"
    assert find_motor("K660").total_impulse_ns == pytest.approx(1000.0)
    assert motor_search_dirs([tmp_path / "a"])[:2] == [tmp_path / "a", tmp_path / "b"]  # no duplicates


def test_list_motors_and_broken_files(tmp_path: Path, repo: Path) -> None:
    shipped = list_motors()
    assert len(shipped) == len(list((repo / "motors").glob("*.eng")))
    _write(tmp_path, "broken.eng", "K660 54 572 0 1.0 2.0 CTI\n0.5 abc\n1 0\n")
    with pytest.raises(InputError, match="broken.eng: line 2: thrust must be a number"):
        list_motors([tmp_path])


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
