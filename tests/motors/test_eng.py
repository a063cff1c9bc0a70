"""RASP .eng reader and writer: reference curves, hand calculations, errors, fuzzing."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.formats.eng import ENG_UNITS, format_eng, parse_eng, read_eng, write_eng
from rocketsim.formats.motor_curve import STEP_S
from rocketsim.values.motor import Motor, impulse_and_mass


def reference_table(reference: Path) -> dict[str, dict[str, float]]:
    """The .eng rows of reference/motors/README.md: pts, Itot eng, burn, peak by file."""
    rows: dict[str, dict[str, float]] = {}
    for line in (reference / "motors" / "README.md").read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        names = re.findall(r"`([^`]+\.eng)`", cells[0]) if cells else []
        if len(cells) >= 8 and names:
            rows[names[0]] = {"pts": int(cells[3]), "itot": float(cells[4]), "burn": float(cells[5]),
                              "peak": float(cells[6])}
    return rows


def test_reference_table_lists_every_eng(reference: Path) -> None:
    table = reference_table(reference)
    assert set(table) == {p.name for p in (reference / "motors").glob("*.eng")}
    assert len(table) == 17


def test_total_impulse_of_every_reference_motor_to_the_readme_rounding(reference: Path) -> None:
    # "Itot eng" column: trapezoid rule with the implicit (0,0) start, reference/motors/README.md.
    # The README rounds Itot and peak to whole N·s / N and burn to 0.01 s, so each must agree
    # to half a unit of that last place (was 1 % and 0.5 %: 24 N·s of slack on a K660).
    for name, row in reference_table(reference).items():
        (motor,) = read_eng(reference / "motors" / name)
        assert motor.total_impulse_ns == pytest.approx(row["itot"], abs=0.5), name
        assert motor.burn_time_s == pytest.approx(row["burn"], abs=0.005 + 1e-9), name
        assert motor.peak_thrust_n == pytest.approx(row["peak"], abs=0.5), name
        # the file's points, plus the (0, 0) start when the first point is later
        implicit = 0 if motor.thrust_n[0] > 0 else 1
        assert len(motor.time_s) == row["pts"] + implicit, name


def test_k660_header_and_implicit_start(reference: Path) -> None:
    # K660  54.0 572.00 7-17 1.17700 1.94900 CTI ; first point 0.07 s 1078.90 N
    (m,) = read_eng(reference / "motors" / "Cesaroni_K660.eng")
    assert (m.code, m.manufacturer, m.delays) == ("K660", "CTI", "7-17")
    assert m.diameter_m == pytest.approx(0.054) and m.length_m == pytest.approx(0.572)
    assert (m.propellant_mass_kg, m.loaded_mass_kg) == (1.177, 1.949)
    assert (m.time_s[0], m.thrust_n[0]) == (0.0, 0.0)
    assert (m.time_s[1], m.thrust_n[1]) == (0.07, 1078.90)
    assert m.mass_kg[0] == pytest.approx(1.949) and m.mass_kg[-1] == pytest.approx(1.949 - 1.177)
    assert np.all(np.diff(m.mass_kg) <= 0)
    assert m.source.endswith("Cesaroni_K660.eng")


def test_tab_separated_header_and_crlf(reference: Path) -> None:
    (m,) = read_eng(reference / "motors" / "Cesaroni_L1115.eng")  # tabs, CRLF line ends
    assert (m.code, m.diameter_m, m.length_m, m.propellant_mass_kg, m.loaded_mass_kg) == (
        "L1115", 0.075, 0.621, 2.39, 4.40)
    assert "   Cesaroni Pro75 5015L1115" in m.comments


def test_first_point_at_t0_is_kept(reference: Path) -> None:
    (m,) = read_eng(reference / "motors" / "Cesaroni_L730.eng")  # starts "0.00 81.36"
    assert (m.time_s[0], m.thrust_n[0]) == (0.0, 81.36)
    assert len(m.time_s) == 25


def test_repeated_time_is_a_step(reference: Path) -> None:
    # L730 ends "3.77 45.38 / 3.77 0.00": kept as a step STEP_S wide, grid strictly increasing
    (m,) = read_eng(reference / "motors" / "Cesaroni_L730.eng")
    assert np.all(np.diff(m.time_s) > 0)
    assert m.time_s[-2] == 3.77 and m.time_s[-1] == pytest.approx(3.77 + STEP_S)
    assert (m.thrust_n[-2], m.thrust_n[-1]) == (45.38, 0.0)


def test_impulse_and_mass_by_hand() -> None:
    # Triangle: 0 N at 0 s, 100 N at 1 s, 0 N at 2 s. Impulse = ½·2 s·100 N = 100 N·s.
    # By 1 s half of it (50 N·s) is delivered, so half the propellant (0.5 of 1.0 kg) is left.
    # By 0.5 s: ½·0.5 s·50 N = 12.5 N·s, so 1.0·(1 − 12.5/100) = 0.875 kg is left.
    t = np.array([0.0, 0.5, 1.0, 2.0])
    f = np.array([0.0, 50.0, 100.0, 0.0])
    remaining, impulse = impulse_and_mass(t, f, 1.0)
    assert impulse == pytest.approx(100.0)
    np.testing.assert_allclose(remaining, [1.0, 0.875, 0.5, 0.0])


def test_parsed_mass_is_dry_plus_remaining_propellant() -> None:
    # Same triangle, file form: implicit (0,0) start; 0.4 kg propellant of 1.0 kg total.
    (m,) = parse_eng("TRI 50 300 0 0.4 1.0 Test\n0.5 50\n1 100\n2 0\n", "tri.eng")
    np.testing.assert_allclose(m.time_s, [0.0, 0.5, 1.0, 2.0])
    np.testing.assert_allclose(m.mass_kg, [1.0, 0.6 + 0.4 * 0.875, 0.6 + 0.2, 0.6])
    assert m.total_impulse_ns == pytest.approx(100.0)
    assert m.diameter_m == pytest.approx(50 * ENG_UNITS["diameter"]) == 0.05


def test_several_motors_per_file_with_comments() -> None:
    text = "; first\nA1 10 50 0 0.01 0.02 X\n0.1 5\n0.2 0\n; second\nB2 12 60 3-5 0.02 0.03 Y\n0.5 4\n1.0 0\n"
    a, b = parse_eng(text, "two.eng")
    assert (a.code, a.comments, b.code, b.comments, b.delays) == ("A1", (" first",), "B2", (" second",), "3-5")
    assert b.burn_time_s == 1.0


def test_arrays_are_read_only(reference: Path) -> None:
    (m,) = read_eng(reference / "motors" / "Cesaroni_K660.eng")
    with pytest.raises(ValueError):
        m.thrust_n[1] = 0.0


def _motor(**kw: object) -> Motor:
    base = dict(code="T100", manufacturer="Test", diameter_m=0.029, length_m=0.124, loaded_mass_kg=0.1,
                propellant_mass_kg=0.04, time_s=np.array([0.0, 0.1, 0.7, 1.3]),
                thrust_n=np.array([0.0, 210.5, 95.25, 0.0]), mass_kg=np.array([0.1, 0.09, 0.07, 0.06]),
                delays="5-7", comments=(" made up", ""))
    base.update(kw)
    return Motor(**base)  # type: ignore[arg-type]


def test_round_trip_reference_files(reference: Path, tmp_path: Path) -> None:
    for path in sorted((reference / "motors").glob("*.eng")):
        (m,) = read_eng(path)
        write_eng(m, tmp_path / "out.eng")
        (again,) = read_eng(tmp_path / "out.eng")
        for attr in ("code", "manufacturer", "diameter_m", "length_m", "loaded_mass_kg", "propellant_mass_kg",
                     "delays", "comments"):
            assert getattr(again, attr) == getattr(m, attr), (path.name, attr)
        for attr in ("time_s", "thrust_n", "mass_kg"):
            np.testing.assert_array_equal(getattr(again, attr), getattr(m, attr), err_msg=path.name)


def test_writer_omits_implicit_start_and_is_atomic(tmp_path: Path) -> None:
    m = _motor()
    text = format_eng(m)
    assert text.splitlines() == ["; made up", ";", "T100 29 124 5-7 0.04 0.1 Test", "   0.1 210.5",
                                 "   0.7 95.25", "   1.3 0"]
    write_eng(m, tmp_path / "t.eng")
    assert [p.name for p in tmp_path.iterdir()] == ["t.eng"]  # no temporary left behind
    (again,) = read_eng(tmp_path / "t.eng")
    np.testing.assert_array_equal(again.time_s, m.time_s)


def test_writer_normalises_rocksim_fields() -> None:
    text = format_eng(_motor(manufacturer="Cesaroni Technology Inc.", delays="6,10,14", comments=()))
    assert text.splitlines()[0] == "T100 29 124 6-10-14 0.04 0.1 Cesaroni_Technology_Inc."
    with pytest.raises(ValueError):
        format_eng(_motor(code="bad code"))


HEADER = "K660 54 572 7-17 1.177 1.949 CTI\n"


@pytest.mark.parametrize(
    ("text", "where", "fragment"),
    [
        (HEADER + "0.07 1078\n0.5 abc\n1 0\n", "line 3", "thrust must be a number, got 'abc'"),
        (HEADER + "x 1078\n1 0\n", "line 2", "time must be a number, got 'x'"),
        (HEADER + "0.07 nan\n1 0\n", "line 2", "thrust must be a number, got 'nan'"),
        (HEADER + "0.07 1e999\n1 0\n", "line 2", "thrust must be finite"),
        ("K660 54 572 7-17 1.177 CTI\n0.07 1078\n1 0\n", "line 1", "header must have 7 fields"),
        ("K660 -54 572 7-17 1.177 1.949 CTI\n0.07 1078\n1 0\n", "line 1", "diameter must be > 0"),
        ("K660 54 0 7-17 1.177 1.949 CTI\n0.07 1078\n1 0\n", "line 1", "length must be > 0"),
        ("K660 54 572 7-17 0 1.949 CTI\n0.07 1078\n1 0\n", "line 1", "propellant mass must be > 0"),
        ("K660 54 572 7-17 2.5 1.949 CTI\n0.07 1078\n1 0\n", "line 1", "exceeds the total mass"),
        (HEADER + "0.5 1078\n0.4 900\n1 0\n", "line 3", "times must increase"),
        (HEADER + "-0.1 1078\n1 0\n", "line 2", "time must be >= 0"),
        (HEADER + "0.07 -5\n1 0\n", "line 2", "thrust must be >= 0"),
        (HEADER + "1 0\n", "line 1", "at least 2 points"),
        (HEADER + "0.5 100\n1 50\n", "line 3", "last point must have thrust 0"),
        (HEADER + "0.5 0\n1 0\n", "line 1", "no thrust"),
        (HEADER + "0.5 100 7\n1 0\n", "line 2", "expected 2 fields"),
        ("0.5 100\n", "line 1", "before the motor header"),
        ("; only a comment\n", "", "no motor header"),
    ],
)
def test_malformed_input_names_file_and_line(text: str, where: str, fragment: str) -> None:
    with pytest.raises(InputError) as info:
        parse_eng(text, "K660.eng")
    assert any(p.source == "K660.eng" and p.where == where and fragment in p.message for p in info.value.problems), (
        [str(p) for p in info.value.problems])


def test_error_message_format() -> None:
    with pytest.raises(InputError) as info:
        parse_eng(HEADER + "0.1 100\n0.2 200\n0.3 abc\n1 0\n", "K660.eng")
    assert str(info.value) == "K660.eng: line 4: thrust must be a number, got 'abc'"


def test_all_problems_reported_at_once() -> None:
    with pytest.raises(InputError) as info:
        parse_eng("K660 54 -1 7-17 1.177 1.949 CTI\n0.1 x\n0.2 1e999\n1 0\n", "K660.eng")
    assert [p.where for p in info.value.problems] == ["line 1", "line 2", "line 3"]


def test_unreadable_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="missing.eng: cannot read"):
        read_eng(tmp_path / "missing.eng")
    with pytest.raises(InputError, match="cannot read"):
        read_eng(tmp_path)  # a folder


def _either_parses_or_input_error(text: str) -> None:
    try:
        motors = parse_eng(text, "fuzz.eng")
    except InputError as exc:
        assert exc.problems and all(p.source == "fuzz.eng" for p in exc.problems)
        return
    for m in motors:
        assert m.time_s[0] == 0.0 and np.all(np.diff(m.time_s) > 0) and np.all(m.thrust_n >= 0)
        assert np.all(np.isfinite(m.mass_kg)) and len(m.mass_kg) == len(m.time_s)


FUZZ = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@FUZZ
@given(st.lists(st.sampled_from(list("0123456789.-+eE ;\t\r\nKPCTIabc,") + ["nan", "inf", "1e999", " 1.5 "]),
                max_size=150).map("".join))
def test_fuzz_random_text(text: str) -> None:
    _either_parses_or_input_error(text)


@FUZZ
@given(st.text(max_size=200))
def test_fuzz_any_unicode(text: str) -> None:
    _either_parses_or_input_error(text)


@FUZZ
@given(data=st.data())
def test_fuzz_mutated_reference_files(reference: Path, data: st.DataObject) -> None:
    files = sorted((reference / "motors").glob("*.eng"))
    text = data.draw(st.sampled_from(files)).read_text(encoding="utf-8")
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 8)))
        text = text[:i] + data.draw(st.text(alphabet="0123456789.- \t\n;xe", max_size=6)) + text[j:]
    _either_parses_or_input_error(text)
