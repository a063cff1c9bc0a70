"""The atmosphere-table CSV (DESIGN §5): round trip, every rejection with file and line,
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
    msgs = _messages("altitude_m,wind_east_mps,wind_north_mps,wind_up_mps,density_kgm3,temp_K\n0,0,0,0,1.2,288\n")
    assert "atm.csv: line 1: unknown column 'temp_K'" in msgs[0]
    assert any("missing column 'temperature_K'" in m for m in msgs)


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
    import rocketsim.output.atomic as atomic  # the writer goes through the shared atomic writer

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
