"""University of Wyoming TEXT:LIST soundings (FORMATS.md §4.3): levels equal the file's
own numbers (converted by hand below), blank cells, errors, fuzz."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.atmosphere.isa import R_AIR, geometric_altitude
from rocketsim.errors import InputError
from rocketsim.formats.sounding import parse_sounding, read_sounding

KT = 1852.0 / 3600.0


def _level(table, hght_gpm: float) -> int:
    i = np.flatnonzero(np.isclose(table.altitude_m, geometric_altitude(hght_gpm)))
    assert len(i) == 1, f"no level at HGHT {hght_gpm}"
    return int(i[0])


@pytest.mark.parametrize(
    "file, pres, hght, temp, drct, sknt",
    [
        # uwyo_72357_OUN_2011-05-22_12Z.txt rows (PRES hPa, HGHT m, TEMP °C, DRCT, SKNT)
        ("uwyo_72357_OUN_2011-05-22_12Z.txt", 966.0, 345, 22.2, 180, 7),
        ("uwyo_72357_OUN_2011-05-22_12Z.txt", 925.0, 720, 20.4, 200, 33),
        ("uwyo_72357_OUN_2011-05-22_12Z.txt", 100.0, 16410, -64.3, 200, 20),
        ("uwyo_table_only_may4_sounding.txt", 959.0, 345, 22.2, 160, 18),
        ("uwyo_table_only_may4_sounding.txt", 268.6, 10058, -49.1, 250, 70),
    ],
)
def test_levels_equal_file_values(reference: Path, file: str, pres: float, hght: float, temp: float,
                                  drct: float, sknt: float) -> None:
    table = read_sounding(reference / "weather" / "soundings" / file)
    i = _level(table, hght)
    # e.g. 925 hPa: T = 20.4 + 273.15 = 293.55 K; V = 33 kt = 16.977 m/s FROM 200°, so the air
    # moves toward 020°: east = −V sin 200° = +5.806, north = −V cos 200° = +15.953 m/s;
    # ρ = 92500/(287.053 × 293.55) = 1.0977 kg/m³; HGHT 720 gpm → 720.08 m geometric.
    v = sknt * KT
    assert table.temperature_K[i] == pytest.approx(temp + 273.15, abs=1e-9)
    assert table.wind_east_mps[i] == pytest.approx(-v * math.sin(math.radians(drct)), abs=1e-9)
    assert table.wind_north_mps[i] == pytest.approx(-v * math.cos(math.radians(drct)), abs=1e-9)
    assert table.density_kgm3[i] == pytest.approx(pres * 100 / (R_AIR * (temp + 273.15)), rel=1e-12)
    assert table.wind_up_mps[i] == 0.0


def test_hand_checked_925_hpa(reference: Path) -> None:
    table = read_sounding(reference / "weather" / "soundings" / "uwyo_72357_OUN_2011-05-22_12Z.txt")
    i = _level(table, 720)
    assert table.altitude_m[i] == pytest.approx(720.08, abs=0.01)
    assert (table.wind_east_mps[i], table.wind_north_mps[i]) == pytest.approx((5.806, 15.953), abs=1e-3)
    assert table.density_kgm3[i] == pytest.approx(1.0977, abs=1e-4)


def test_below_ground_row_skipped_and_sorted(reference: Path) -> None:
    table = read_sounding(reference / "weather" / "soundings" / "uwyo_72357_OUN_2011-05-22_12Z.txt")
    assert table.altitude_m[0] == pytest.approx(geometric_altitude(345.0))  # 1000 hPa/36 m has no TEMP
    assert np.all(np.diff(table.altitude_m) > 0)


SPED_TEXT = """Observations for Station 03808 at 12 UTC 01 Jun 2024
-----------------------------------------------------------------------------
   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SPED   THTA   THTE   THTV
    hPa     m      C      C      %    g/kg    deg    m/s     K      K      K
-----------------------------------------------------------------------------
 1013.0     88   14.0   10.0     77   7.70    270    5.0  286.1  308.0  287.5
{row2}
Station information and sounding indices
""".format(row2="".join(f"{c:>7}" for c in ("850.0", "1480", "4.0", "", "", "", "300", "12.5")))


def test_newer_layout_with_sped_and_footer() -> None:
    t = parse_sounding(SPED_TEXT, "s.txt")
    assert len(t.altitude_m) == 2
    assert t.wind_east_mps[0] == pytest.approx(5.0) and t.wind_north_mps[0] == pytest.approx(0.0, abs=1e-12)
    assert t.wind_east_mps[1] == pytest.approx(-12.5 * math.sin(math.radians(300)))


@pytest.mark.parametrize(
    "text, message",
    [
        ("no table here\n", "no sounding table found"),
        ("   PRES   HGHT   TEMP\n", "missing column(s) DRCT, SKNT or SPED"),
        (SPED_TEXT.replace("  850.0   1480", "  850.0     50"), "line 7: HGHT must increase"),
        (SPED_TEXT.replace("    270    5.0", "    999    5.0"), "line 6: DRCT must be 0–360"),
    ],
)
def test_errors(text: str, message: str) -> None:
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_sounding(text, "s.txt")


_HEAD = SPED_TEXT.split("\n")[:5]


@settings(max_examples=200, deadline=None)
@given(st.one_of(
    st.text(),
    st.lists(st.text(alphabet="0123456789.- ", max_size=80), max_size=8).map(lambda r: "\n".join(_HEAD + r)),
))
def test_fuzz_parse_or_input_error(text: str) -> None:
    try:
        table = parse_sounding(text, "fuzz.txt")
    except InputError as exc:
        assert exc.problems
        return
    assert np.all(np.isfinite(table.as_matrix())) and np.all(np.diff(table.altitude_m) > 0)
    assert np.all(table.density_kgm3 > 0)
