"""The atmosphere-table CSV (docs/atmosphere.md): round trip, every rejection with file and line,
the atomic writer, and a hypothesis fuzz (any text → a table or an InputError)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.atmosphere.isa import isa_table
from rocketsim.atmosphere.table import COLUMNS, AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.formats.atmosphere_csv import (
    parse_atmosphere_csv,
    read_atmosphere_csv,
    write_atmosphere_csv,
)

HEADER = ",".join(COLUMNS)


def _messages(text: str) -> list[str]:
    with pytest.raises(InputError) as info:
        parse_atmosphere_csv(text, "atm.csv")
    return [str(p) for p in info.value.problems]


def test_round_trip_is_exact(tmp_path: Path) -> None:
    table = isa_table(top_m=5000.0, step_m=333.3)
    table = AtmosphereTable(
        table.altitude_m, table.altitude_m * 1e-3, -np.ones_like(table.altitude_m) / 3, np.zeros_like(table.altitude_m),
        table.density_kgm3, table.temperature_K,
    )
    path = write_atmosphere_csv(table, tmp_path / "a.csv")
    assert path.read_text().splitlines()[0] == HEADER
    back = read_atmosphere_csv(path)
    np.testing.assert_array_equal(back.as_matrix(), table.as_matrix())
    assert back.source == str(path)


def test_columns_in_any_order_comments_and_blank_lines() -> None:
    text = "# from a balloon\n\ntemperature_K,density_kgm3,altitude_m,wind_up_mps,wind_north_mps,wind_east_mps\n" \
           "288,1.2,0,0,2,1\n\n280,1.1,1000,0.5,3,4\n"
    t = parse_atmosphere_csv(text, "x")
    assert list(t.altitude_m) == [0.0, 1000.0]
    assert list(t.wind_east_mps) == [1.0, 4.0] and list(t.wind_north_mps) == [2.0, 3.0]
    assert list(t.wind_up_mps) == [0.0, 0.5] and list(t.temperature_K) == [288.0, 280.0]


def test_unknown_and_missing_columns() -> None:
    msgs = _messages("altitude_m,wind_east_mps,wind_up_mps,density_kgm3,temp_K\n0,0,0,1.2,288\n")
    assert msgs[0].startswith("atm.csv: line 1: unknown column 'temp_K' (did you mean 'temperature_K'?)")
    assert any("missing column 'wind_north_mps'" in m for m in msgs)
    assert not any("missing column 'temperature_K'" in m for m in msgs)  # optional (ISA fills it)


def test_non_numeric_cell_names_line() -> None:
    msgs = _messages(f"{HEADER}\n0,0,0,0,1.2,288\n100,0,abc,0,1.2,288\n")
    assert msgs == ["atm.csv: line 3: wind_north_mps: not a number: 'abc'"]


def test_non_increasing_altitude() -> None:
    msgs = _messages(f"{HEADER}\n0,0,0,0,1.2,288\n100,0,0,0,1.2,288\n100,0,0,0,1.1,287\n")
    assert msgs == ["atm.csv: line 4: altitude_m must increase, got 100 after 100"]


@pytest.mark.parametrize(
    "row, message",
    [
        ("0,0,0,0,0,288", "density_kgm3: must be > 0, got 0"),
        ("0,0,0,0,1.2,-3", "temperature_K: must be > 0, got -3"),
    ],
)
def test_non_positive_density_or_temperature(row: str, message: str) -> None:
    assert _messages(f"{HEADER}\n{row}\n") == [f"atm.csv: line 2: {message}"]


def test_wrong_cell_count_nan_and_empty() -> None:
    assert _messages(f"{HEADER}\n0,0,0,0,1.2\n") == ["atm.csv: line 2: expected 6 cells, got 5"]
    assert "must be finite" in _messages(f"{HEADER}\n0,nan,0,0,1.2,288\n")[0]
    assert "no data rows" in _messages(HEADER + "\n")[0]
    assert "empty file" in _messages("")[0]


def test_all_problems_reported_at_once() -> None:
    assert len(_messages(f"{HEADER}\n0,x,0,0,1.2,288\n1,0,0,0,-1,288\n")) == 2


def test_missing_file_is_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot read"):
        read_atmosphere_csv(tmp_path / "nope.csv")


def test_writer_is_atomic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "t.csv"
    target.write_text("old\n")
    import rocketsim.atomic as atomic  # the writer goes through the shared atomic writer

    def boom(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", boom)
    with pytest.raises(OSError):
        write_atmosphere_csv(isa_table(top_m=1000.0), target)
    assert target.read_text() == "old\n"  # untouched
    assert [p.name for p in tmp_path.iterdir()] == ["t.csv"]  # no temporary left behind


_cells = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10, 10**5).map(str),
    st.text(max_size=5),
)


@settings(max_examples=200, deadline=None)
@given(st.one_of(
    st.text(),
    st.lists(st.lists(_cells, min_size=0, max_size=7).map(",".join), max_size=6).map(lambda rows: HEADER + "\n" + "\n".join(rows)),
))
def test_fuzz_parse_or_input_error(text: str) -> None:
    try:
        table = parse_atmosphere_csv(text, "fuzz.csv")
    except InputError as exc:
        assert exc.problems and all(p.source == "fuzz.csv" for p in exc.problems)
        return
    assert np.all(np.diff(table.altitude_m) > 0)
    assert np.all(table.density_kgm3 > 0) and np.all(table.temperature_K > 0)
    assert np.all(np.isfinite(table.as_matrix()))


# --- optional columns: wind-only tables, ISA fills density and temperature -----------------

#: US Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), Table I at geometric
#: altitude: (z m, T K, ρ kg/m³), as printed (5 significant figures).
USSA_1976 = [(0.0, 288.15, 1.2250), (1000.0, 281.651, 1.1117), (5000.0, 255.676, 0.73643), (10000.0, 223.252, 0.41351)]


def test_wind_only_table_gets_the_standard_atmosphere() -> None:
    from rocketsim.formats.atmosphere_csv import fill_note, parse_atmosphere_csv_filled

    rows = "\n".join(f"{z:g},{i + 1},{-i}" for i, (z, _, _) in enumerate(USSA_1976))
    table, filled = parse_atmosphere_csv_filled("altitude_m,wind_east_mps,wind_north_mps\n" + rows + "\n", "w.csv")
    assert filled == ("wind_up_mps", "density_kgm3", "temperature_K")
    np.testing.assert_array_equal(table.wind_east_mps, [1, 2, 3, 4])
    np.testing.assert_array_equal(table.wind_north_mps, [0, -1, -2, -3])
    np.testing.assert_array_equal(table.wind_up_mps, 0.0)
    for k, (_, t, rho) in enumerate(USSA_1976):
        assert table.temperature_K[k] == pytest.approx(t, abs=0.001)  # Table I rounds T to 1 mK
        assert table.density_kgm3[k] == pytest.approx(rho, rel=5e-5)  # and ρ to 5 figures
    note = fill_note("w.csv", filled)
    assert note.startswith("w.csv: no wind_up_mps, density_kgm3, temperature_K columns") and "ISA" in note


def test_temperature_without_density_uses_the_ideal_gas_at_standard_pressure() -> None:
    from rocketsim.formats.atmosphere_csv import parse_atmosphere_csv_filled

    table, filled = parse_atmosphere_csv_filled("altitude_m,wind_east_mps,wind_north_mps,temperature_K\n0,0,0,300\n"
                                                "1000,0,0,290\n", "t.csv")
    assert filled == ("wind_up_mps", "density_kgm3")
    # By hand: ρ = p/(R T), R = R*/M0 = 8.31432/0.0289644 = 287.0531 J/(kg K);
    # z = 0: p = 101325 Pa (the standard's sea level), ρ = 101325/(287.0531·300) = 1.176612;
    # z = 1000 m: p = 89876 Pa (USSA-1976 Table I), ρ = 89876/(287.0531·290) = 1.079643.
    assert table.density_kgm3[0] == pytest.approx(1.176612, rel=2e-6)
    assert table.density_kgm3[1] == pytest.approx(1.079643, rel=5e-5)  # Table I's p has 5 figures
    np.testing.assert_array_equal(table.temperature_K, [300.0, 290.0])


def test_density_without_temperature_takes_the_isa_temperature() -> None:
    from rocketsim.formats.atmosphere_csv import parse_atmosphere_csv_filled

    table, filled = parse_atmosphere_csv_filled("altitude_m,wind_east_mps,wind_north_mps,density_kgm3\n0,0,0,1.3\n", "d.csv")
    assert filled == ("wind_up_mps", "temperature_K")
    assert table.density_kgm3[0] == 1.3 and table.temperature_K[0] == pytest.approx(288.15)


def test_a_full_table_fills_nothing() -> None:
    from rocketsim.formats.atmosphere_csv import fill_note, parse_atmosphere_csv_filled

    _, filled = parse_atmosphere_csv_filled(f"{HEADER}\n0,0,0,0,1.2,288\n", "f.csv")
    assert filled == () and fill_note("f.csv", filled) is None


# --- encodings ---------------------------------------------------------------------------------

WIND_ONLY = "# wind at the field\naltitude_m,wind_east_mps,wind_north_mps\n0,1,2\n500,3,4\n"


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "utf-16", "utf-32"])
def test_unicode_encodings_with_a_byte_order_mark_read_the_same(tmp_path: Path, encoding: str) -> None:
    path = tmp_path / "w.csv"
    path.write_bytes(WIND_ONLY.replace("field", "field, 5 °C").encode(encoding))  # Python's utf-16/32 write a BOM
    table = read_atmosphere_csv(path)
    np.testing.assert_array_equal(table.wind_north_mps, [2.0, 4.0])


@pytest.mark.parametrize("data, line", [
    ("# 5 °C at the field\naltitude_m,wind_east_mps,wind_north_mps\n0,1,2\n".encode("latin-1"), "line 1"),
    ("altitude_m,wind_east_mps,wind_north_mps\n0,1,2\n".encode("utf-16-le"), "line 1"),  # no BOM
    (b"altitude_m,wind_east_mps,wind_north_mps\n0,1,2\n\xff\xfe\x00garbage\n", "line 3"),
])
def test_other_encodings_are_one_clean_error_naming_the_line(tmp_path: Path, data: bytes, line: str) -> None:
    path = tmp_path / "bad.csv"
    path.write_bytes(data)
    with pytest.raises(InputError) as info:
        read_atmosphere_csv(path)
    (problem,) = info.value.problems
    assert problem.source == str(path) and problem.where == line and "not UTF-8" in problem.message
