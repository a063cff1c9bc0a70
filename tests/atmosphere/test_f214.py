"""The F214 reader (manual §2.2; FORMATS.md §4.4; crs/history/README.md).

Reproduces the toolbox's F214-level atmospheres 5230N0230W and klob1 from their F214 rows:
directions and temperatures exactly, speeds as 1.1508 × stored (the toolbox used the mph
factor 0.447; 0.514444/0.447 = 1.1509), density against an independent physical
calculation — NOT the stored column, which is the straight line 1.2208 − 1e-4·h and is
up to 13 % off at 24 000 ft (crs/history/README.md).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rocketsim.atmosphere.isa import R_AIR, isa
from rocketsim.errors import InputError
from rocketsim.formats.f214 import HEADER, parse_f214, read_f214

HEAD = ",".join(HEADER)

# 5230N0230W rows as published (crs/history/README.md): kft, FROM deg, kt, °C
ROWS_5230N0230W = [(24, 330, 25, -28), (18, 330, 20, -17), (10, 280, 10, -4), (5, 240, 2, 3),
                   (2, 330, 10, 8), (1, 340, 10, 12), (0, 340, 0, 12)]


def _csv(rows: list[tuple[float, float, float, float]]) -> str:
    return HEAD + "\n" + "\n".join(f"{a * 1000:g},{d:g},{s:g},{t:g}" for a, d, s, t in rows) + "\n"


def test_one_row_by_hand() -> None:
    # 5000 ft, wind FROM 270° at 25 kt, −5 °C, alone on the form:
    #   z = 5000 × 0.3048 = 1524.0 m
    #   V = 25 × 1852/3600 = 12.8611 m/s; from 270° the air moves toward 090°:
    #   east = −V sin 270° = +12.8611, north = −V cos 270° = 0
    #   T = −5 + 273.15 = 268.15 K
    #   p: ISA lapse 6.5 K/km below the row gives T_MSL = 268.15 + 9.906 = 278.056 K; the
    #   hypsometric equation over H = 1523.63 m' with mean 1/T of the linear profile,
    #   ln(278.056/268.15)/9.906 = 1/273.08 K: p = 101325·exp(−9.80665·1523.63/(287.053·273.08))
    #   = 101325·exp(−0.190609) = 83 734 Pa; ρ = 83734/(287.053·268.15) = 1.0878 kg/m³
    #   (FORMATS.md's original method, p_ISA(z)/(R T) = 84311/(287.05·268.15) = 1.0953).
    t = parse_f214(HEAD + "\n5000,270,25,-5\n", "f.csv")
    assert list(t.altitude_m) == [1524.0]
    assert t.wind_east_mps[0] == pytest.approx(12.86111, abs=1e-5)
    assert t.wind_north_mps[0] == pytest.approx(0.0, abs=1e-12)
    assert t.temperature_K[0] == pytest.approx(268.15, abs=1e-12)
    assert t.density_kgm3[0] == pytest.approx(1.0878, abs=2e-4)


def test_formats_example_045_10kt() -> None:
    t = parse_f214(HEAD + "\n0,45,10,15\n", "f.csv")
    assert (t.wind_east_mps[0], t.wind_north_mps[0]) == pytest.approx((-3.638, -3.638), abs=5e-4)
    # a single 0 ft row at 15 °C with QNH 1013.25 hPa is ISA sea level
    assert t.density_kgm3[0] == pytest.approx(1.2250, abs=1e-4)


def test_rows_sorted_and_densified() -> None:
    t = parse_f214(_csv(ROWS_5230N0230W), "f.csv")
    assert np.all(np.diff(t.altitude_m) > 0) and np.max(np.diff(t.altitude_m)) <= 250.0 + 1e-9
    for kft, *_ in ROWS_5230N0230W:
        assert np.any(np.isclose(t.altitude_m, kft * 304.8))


def _crs_xml(path: Path) -> dict[str, np.ndarray]:
    root = ET.parse(path).getroot()
    return {c.tag.lower(): np.array([float(x) for x in c.text.split(",")]) for c in root if c.tag != "Name"}


def _rows_from_xml(x: dict[str, np.ndarray]) -> list[tuple[float, float, float, float]]:
    """F214 rows behind a toolbox XML: CRS stores the FROM vector, so the FROM direction
    is atan2(Xwind, Ywind); knots = |stored| / 0.447; altitudes were ft × 0.30488."""
    rows = []
    for z, xw, yw, theta in zip(x["altitude"], x["xwind"], x["ywind"], x["theta"]):
        speed_kt = math.hypot(xw, yw) / 0.447
        direction = math.degrees(math.atan2(xw, yw)) % 360.0 if speed_kt > 1e-9 else 0.0
        rows.append((round(z / 0.30488) / 1000.0, direction, round(speed_kt, 6), round(theta - 273.15, 6)))
    return rows


def _independent_density(z_rows: np.ndarray, t_rows: np.ndarray) -> np.ndarray:
    """Density at the rows by a separate calculation: dp/dz = −g(z) p/(R T(z)) with
    g = g0 (r0/(r0+z))², T linear in geometric z, midpoint steps of ~1 m from 101325 Pa."""
    z = np.linspace(0.0, z_rows[-1], int(z_rows[-1]) + 1)
    mid = 0.5 * (z[1:] + z[:-1])
    g = 9.80665 * (6356766.0 / (6356766.0 + mid)) ** 2
    lnp = np.concatenate([[0.0], np.cumsum(-g * np.diff(z) / (R_AIR * np.interp(mid, z_rows, t_rows)))])
    return 101325.0 * np.exp(np.interp(z_rows, z, lnp)) / (R_AIR * t_rows)


@pytest.mark.parametrize("name", ["5230N0230W", "klob1"])
def test_reproduces_toolbox_f214_atmospheres(reference: Path, name: str) -> None:
    stored = _crs_xml(reference / "crs" / "history" / "atmospheres" / f"{name}.xml")
    rows = ROWS_5230N0230W[::-1] if name == "5230N0230W" else _rows_from_xml(stored)
    if name == "5230N0230W":  # the README's rows are what the XML holds
        assert [r[0] for r in _rows_from_xml(stored)] == [r[0] for r in rows]
    table = parse_f214(_csv(rows), name)
    at_rows = np.array([np.flatnonzero(np.isclose(table.altitude_m, kft * 304.8))[0] for kft, *_ in rows])
    # wind: the air's velocity is −stored, and 1.1508 × faster
    assert table.wind_east_mps[at_rows] == pytest.approx(-1.1508 * stored["xwind"], abs=0.1)
    assert table.wind_north_mps[at_rows] == pytest.approx(-1.1508 * stored["ywind"], abs=0.1)
    assert table.temperature_K[at_rows] == pytest.approx(stored["theta"], abs=1e-9)
    independent = _independent_density(table.altitude_m[at_rows], stored["theta"])
    assert table.density_kgm3[at_rows] == pytest.approx(independent, rel=0.02)
    # and the ISA-pressure method of FORMATS.md §4.4, a second physical estimate
    p_isa = isa(table.altitude_m[at_rows])[1]
    assert table.density_kgm3[at_rows] == pytest.approx(p_isa / (R_AIR * stored["theta"]), rel=0.02)


def test_msl_pressure_scales_density() -> None:
    a = parse_f214(_csv(ROWS_5230N0230W), "f")
    b = parse_f214(_csv(ROWS_5230N0230W), "f", msl_pressure_Pa=99000.0)
    assert b.density_kgm3 == pytest.approx(a.density_kgm3 * 99000.0 / 101325.0)


@pytest.mark.parametrize(
    "text, message",
    [
        ("altitude_ft,direction_deg,speed_kt\n0,0,0\n", "line 1: header must be"),
        (HEAD + "\n0,0,0,12\n0,10,5,12\n", "line 3: altitude repeats line 2"),
        (HEAD + "\n0,370,0,12\n", "line 2: direction_deg: 370 is outside"),
        (HEAD + "\n0,0,-1,12\n", "line 2: speed_kt: -1 is outside"),
        (HEAD + "\n0,0,5,warm\n", "line 2: temperature_C: not a number: 'warm'"),
        (HEAD + "\n0,0,5\n", "line 2: expected 4 cells, got 3"),
        (HEAD + "\n", "no data rows"),
    ],
)
def test_errors_name_file_and_line(text: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        parse_f214(text, "form.csv")
    assert any(message in str(p) and str(p).startswith("form.csv") for p in info.value.problems)


def test_read_f214_file(tmp_path: Path) -> None:
    path = tmp_path / "form.csv"
    path.write_text(_csv(ROWS_5230N0230W))
    assert read_f214(path).source == str(path)
    with pytest.raises(InputError):
        read_f214(tmp_path / "missing.csv")


_cells = st.one_of(st.floats().map(repr), st.integers(-5000, 90000).map(str), st.text(max_size=4))


@settings(max_examples=200, deadline=None)
@given(st.one_of(
    st.text(),
    st.lists(st.lists(_cells, max_size=5).map(",".join), max_size=6).map(lambda r: HEAD + "\n" + "\n".join(r)),
))
def test_fuzz_parse_or_input_error(text: str) -> None:
    try:
        table = parse_f214(text, "fuzz.csv")
    except InputError as exc:
        assert exc.problems
        return
    assert np.all(np.isfinite(table.as_matrix())) and np.all(np.diff(table.altitude_m) > 0)
    assert np.all(table.density_kgm3 > 0)
