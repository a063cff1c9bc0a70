"""Repairs the library build makes, bounds on what a broken motor file can cost, and the
index files' own robustness.

Each repair is checked on a made-up curve whose repaired form is worked out by hand here,
and on the published files it exists for (../shared/reference/motors/thrustcurve.org/).
Without a ``repairs`` list the readers still refuse those files.
"""

from __future__ import annotations

import tracemalloc
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.formats.eng import parse_eng, read_eng
from rocketsim.formats.motor_curve import MAX_FILE_BYTES, MAX_POINTS, MAX_PROBLEMS, STEP_S
from rocketsim.formats.motor_index import parse_index, parse_lookup
from rocketsim.formats.rse import parse_rse, read_rse

HEADER = "T100 29 124 5-7 0.04 0.1 Test\n"
RSE = ('<engine-database><engine-list><engine code="T10" mfg="Test" dia="29." len="124." initWt="100" '
       'propWt="40" delays="5,7"><data>{points}</data></engine></engine-list></engine-database>')


def test_last_point_with_thrust_gets_a_zero_1_us_later() -> None:
    # 0 → 100 N at 1 s → 50 N at 2 s, cut off there. Repaired: (2 + 1e-6 s, 0 N) appended.
    # Impulse: ½·1·100 + ½·1·(100+50) = 125 N·s, plus the sliver ½·1e-6·50 = 2.5e-5 N·s.
    text = HEADER + "1 100\n2 50\n"
    with pytest.raises(InputError, match="last point must have thrust 0"):
        parse_eng(text, "cut.eng")
    repairs: list[str] = []
    (m,) = parse_eng(text, "cut.eng", repairs=repairs)
    np.testing.assert_allclose(m.time_s, [0.0, 1.0, 2.0, 2.0 + STEP_S])
    np.testing.assert_array_equal(m.thrust_n, [0.0, 100.0, 50.0, 0.0])
    assert m.total_impulse_ns == pytest.approx(125.0 + 2.5e-5, abs=1e-9)
    assert m.burn_time_s == pytest.approx(2.0, abs=2e-6)
    assert repairs == ["the last point (line 3: 2 s, 50 N) still has thrust; a 0 N point added 1 µs after it (burnout)"]


def test_transposed_points_are_sorted() -> None:
    # 0.5 s written after 0.6 s: sorted, the zero end stays last
    text = HEADER + "0.1 10\n0.6 30\n0.5 20\n1.0 0\n"
    with pytest.raises(InputError, match="times must increase"):
        parse_eng(text, "swap.eng")
    repairs: list[str] = []
    (m,) = parse_eng(text, "swap.eng", repairs=repairs)
    np.testing.assert_array_equal(m.time_s, [0.0, 0.1, 0.5, 0.6, 1.0])
    np.testing.assert_array_equal(m.thrust_n, [0.0, 10.0, 20.0, 30.0, 0.0])
    assert "1 point(s) out of time order sorted by time (first at line 4: 0.5 s after 0.6 s)" in repairs[0]


def test_an_out_of_order_burnout_is_not_mended() -> None:
    # Cesaroni_O5100.rse's fault: the 0 N end written before the last thrust point
    text = HEADER + "0.5 100\n0.9 0\n0.8 50\n"
    with pytest.raises(InputError, match="times must increase"):
        parse_eng(text, "end.eng", repairs=[])


def test_contradictory_mass_column_is_dropped() -> None:
    # m starts at 50 g with propWt 40 g: dropped, the impulse rule from propWt instead.
    # Triangle 0 → 10 N at 0.5 s → 0 at 1 s: half the impulse by 0.5 s, so 20 g left there;
    # total mass = 60 g dry + remaining.
    text = RSE.format(points='<eng-data t="0" f="0" m="50"/><eng-data t="0.5" f="10" m="25"/>'
                             '<eng-data t="1" f="0" m="0"/>')
    with pytest.raises(InputError, match="exceeds propWt"):
        parse_rse(text, "m.rse")
    repairs: list[str] = []
    (m,) = parse_rse(text, "m.rse", repairs=repairs)
    np.testing.assert_allclose(m.mass_kg, [0.100, 0.080, 0.060])
    assert repairs[0].startswith("mass column 'm' dropped (1 fault(s), first at engine[1] 'T10' eng-data[1]")


def test_other_faults_are_never_repaired() -> None:
    for text in (HEADER + "0.5 -3\n1 0\n", HEADER + "0.5 abc\n1 0\n", "T100 29 0 5-7 0.04 0.1 Test\n0.5 3\n1 0\n"):
        with pytest.raises(InputError):
            parse_eng(text, "x.eng", repairs=[])


# The 16 ThrustCurve.org files today's readers refuse: 13 repaired, 3 left out.
REPAIRED = {
    "AMW_I315.rse": "sorted by time", "AeroTech_J1299.rse": "sorted by time",
    "AeroTech_J825.rse": "still has thrust", "AeroTech_K270.rse": "still has thrust",
    "AeroTech_K828.rse": "still has thrust", "KBA_K1750.rse": "still has thrust", "SCR_A3.rse": "still has thrust",
    "SCR_B4.rse": "still has thrust", "Cesaroni_H400.rse": "mass column", "Cesaroni_H565.rse": "mass column",
    "Cesaroni_I170.rse": "mass column", "GR_J167.rse": "mass column", "KBA_I280.rse": "mass column",
}
LEFT_OUT = {"Cesaroni_O5100.rse": "times must increase", "Quest_Micro_Maxx.eng": "diameter must be > 0",
            "Quest_Micro_Maxx_1.eng": "diameter must be > 0"}


def test_the_refused_reference_files(reference: Path, repo: Path) -> None:
    folder = reference / "motors" / "thrustcurve.org"
    refused = []
    for path in sorted(folder.iterdir()):
        if path.suffix not in (".eng", ".rse"):
            continue
        reader = read_eng if path.suffix == ".eng" else read_rse
        try:
            reader(path)
        except InputError:
            refused.append(path.name)
    assert sorted(refused) == sorted([*REPAIRED, *LEFT_OUT])
    index = (repo / "motors" / "index.csv").read_text(encoding="utf-8")
    excluded = (repo / "motors" / "excluded.csv").read_text(encoding="utf-8")
    for name, what in REPAIRED.items():
        reader = read_eng if name.endswith(".eng") else read_rse
        repairs: list[str] = []
        reader(folder / name, repairs=repairs)
        assert any(what in r for r in repairs), name
        row = next(line for line in index.splitlines() if f"motors/thrustcurve.org/{name}," in line)
        assert what in row, name
    for name, why in LEFT_OUT.items():
        assert f"motors/thrustcurve.org/{name}" in excluded and why in excluded, name


# --- bounds -------------------------------------------------------------------------------------

def test_a_huge_broken_file_gives_a_screenful(tmp_path: Path) -> None:
    # a 10 MB broken .eng once printed 770,000 lines using 838 MB
    text = "K660 54 572 7-17 1.177 1.949 CTI\n" + "0.5 abc\n" * 1_300_000
    tracemalloc.start()
    try:
        with pytest.raises(InputError) as info:
            parse_eng(text, "big.eng")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    problems = info.value.problems
    assert len(problems) == MAX_PROBLEMS + 1
    assert problems[-1].message == "... and 980 more problems (the first 20 are shown); stopped reading at line 1002"
    assert peak < 3 * len(text) + 20e6  # the text, a copy for line splitting, and little else
    path = tmp_path / "big.eng"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError) as info:
        read_eng(path)
    (problem,) = info.value.problems
    assert problem.source == "big.eng" and "larger than 4 MiB" in problem.message
    assert path.stat().st_size > MAX_FILE_BYTES


def test_too_many_points_is_one_problem() -> None:
    text = "T 29 124 0 0.04 0.1 X\n" + "".join(f"{i * 1e-4:.4f} 10\n" for i in range(1, MAX_POINTS + 3)) + "9 0\n"
    with pytest.raises(InputError) as info:
        parse_eng(text, "long.eng")
    (problem,) = info.value.problems[:1]
    assert problem.where == f"line {MAX_POINTS + 2}" and f"more than {MAX_POINTS} data points" in problem.message


def test_a_special_file_is_not_read_whole() -> None:
    # an endless file (a mistyped path to a device): at most 4 MiB + 1 byte read
    if not Path("/dev/zero").exists():
        pytest.skip("no /dev/zero here")
    with pytest.raises(InputError, match="zero: motor file is larger than 4 MiB"):
        read_eng("/dev/zero")


# --- fuzzing the repair mode and the index files -----------------------------------------------

FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@FUZZ
@given(st.lists(st.tuples(st.floats(-1, 5, allow_nan=False), st.floats(-10, 100, allow_nan=False)), max_size=12))
def test_fuzz_repair_mode_gives_a_valid_curve_or_an_error(points: list[tuple[float, float]]) -> None:
    text = HEADER + "".join(f"{t!r} {f!r}\n" for t, f in points)
    try:
        motors = parse_eng(text, "fuzz.eng", repairs=[])
    except InputError as exc:
        assert exc.problems and all(p.source == "fuzz.eng" for p in exc.problems)
        return
    for m in motors:
        assert m.time_s[0] == 0.0 and np.all(np.diff(m.time_s) > 0) and m.thrust_n[-1] == 0.0
        assert np.all(m.thrust_n >= 0) and np.all(np.isfinite(m.mass_kg))


@FUZZ
@given(st.text(max_size=400))
def test_fuzz_index_and_lookup_text(text: str) -> None:
    for parse in (parse_index, parse_lookup):
        try:
            parsed = parse(text, Path("motors") / "x")
        except InputError as exc:
            assert exc.problems[0].source == "x"
            continue
        if parse is parse_index:
            for i in range(len(parsed)):
                try:
                    parsed.entry(i)
                except InputError:
                    pass


def test_damaged_index_rows_are_clean_errors(repo: Path) -> None:
    text = (repo / "motors" / "index.csv").read_text(encoding="utf-8")
    header, first, rest = text.split("\n", 2)
    index = parse_index("\n".join([header, first.replace(",18.0,", ",fifty,", 1), rest]), Path("motors/index.csv"))
    broken = next(i for i, row in enumerate(index.rows) if "fifty" in row)
    with pytest.raises(InputError, match=r"index.csv: line 2: diameter_mm: cannot read 'fifty'"):
        index.entry(broken)
    with pytest.raises(InputError, match="index.csv: line 1: not a motor index"):
        parse_index("file,maker\n", Path("motors/index.csv"))


def test_rse_problem_list_is_capped() -> None:
    # 200 engines, each with an unreadable diameter: the first 20 problems, then a count
    engine = '<engine code="T{i}" mfg="X" dia="x" len="100" initWt="100" propWt="40"><data>' \
             '<eng-data t="0.5" f="10"/><eng-data t="1" f="0"/></data></engine>'
    text = "<engine-database><engine-list>" + "".join(engine.format(i=i) for i in range(200)) + \
           "</engine-list></engine-database>"
    with pytest.raises(InputError) as info:
        parse_rse(text, "many.rse")
    problems = info.value.problems
    assert len(problems) == MAX_PROBLEMS + 1
    assert problems[0].where == "engine[1] 'T0'" and "dia must be a number" in problems[0].message
    assert problems[-1].message == "... and 180 more problems (the first 20 are shown)"
