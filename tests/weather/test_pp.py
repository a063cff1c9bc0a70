"""PP reader (UMDP F3 / FORMATS.md §1) on the real samples, plus the PP → table chain."""

from __future__ import annotations

import time
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.atmosphere.rotated_pole import eqtoll, lltoeq, wind_rotation_coefficients
from rocketsim.errors import InputError
from rocketsim.formats.pp import INT_WORDS, REAL_WORDS, PPField, read_pp, read_pp_atmosphere
from rocketsim.values.mission import Site

R, KAPPA = 287.05, 287.05 / 1005.0


def _pp(reference: Path, name: str) -> Path:
    return reference / "weather" / "pp" / name


# ----------------------------------------------------------------------- a small PP writer


def write_pp(path: Path, fields: list[tuple[dict[str, float], np.ndarray]], order: str = ">") -> Path:
    """Write unpacked real fields (header dict by F3 name, data (rows, cols)) as a PP file."""
    out = bytearray()
    for header, data in fields:
        ints = np.array([int(header.get(n, 0)) for n in INT_WORDS], dtype=f"{order}i4")
        reals = np.array([float(header.get(n, 0.0)) for n in REAL_WORDS], dtype=f"{order}f4")
        payload = np.asarray(data, dtype=f"{order}f4").tobytes()
        for record in (ints.tobytes() + reals.tobytes(), payload):
            marker = np.array([len(record)], dtype=f"{order}i4").tobytes()
            out += marker + record + marker
    path.write_bytes(bytes(out))
    return path


def _as_header(field: PPField, **changes: float) -> dict[str, float]:
    header = dict(field.header)
    header.update(changes)
    return header


# ----------------------------------------------------------------------- real samples


def test_colpex_headers(reference: Path) -> None:
    fields = read_pp(_pp(reference, "small_colpex_theta_p_alt.pp"))
    assert len(fields) == 121
    stashes = sorted({f.stash for f in fields})
    assert stashes == [4, 33, 408]
    theta1 = fields[0]
    assert theta1.stash == 4 and int(theta1.header["LBVC"]) == 65 and int(theta1.header["LBLEV"]) == 1
    assert theta1.data.shape == (83, 83)
    assert theta1.pole == pytest.approx((37.5, 177.5))
    assert str(theta1.validity_time) == "2009-09-09 22:10:00"
    assert str(theta1.reference_time) == "2009-09-09 22:00:00"
    assert theta1.level_height == pytest.approx(5.0)
    assert theta1.sigma == pytest.approx(0.999424, abs=1e-6)
    # variable-resolution grid: BDX = BDY = 0, x and y from the extra data
    assert theta1.header["BDX"] == 0.0 and theta1.header["BDY"] == 0.0
    assert theta1.x[41] == pytest.approx(359.6291, abs=1e-4)
    assert theta1.y[41] == pytest.approx(-0.0783, abs=1e-4)
    orog = next(f for f in fields if f.stash == 33)
    assert str(orog.validity_time) == "2009-09-09 17:00:00"


def test_colpex_check_values(reference: Path) -> None:
    fields = read_pp(_pp(reference, "small_colpex_theta_p_alt.pp"))
    orog = next(f for f in fields if f.stash == 33).data[41, 41]
    assert orog == pytest.approx(407.620, abs=1e-3)
    at_2210 = [f for f in fields if str(f.validity_time) == "2009-09-09 22:10:00"]
    theta = sorted((f for f in at_2210 if f.stash == 4), key=lambda f: f.header["LBLEV"])
    p = sorted((f for f in at_2210 if f.stash == 408), key=lambda f: f.header["LBLEV"])
    for k, z, pk, th in ((0, 412.39, 98525.2, 283.948), (9, 784.27, 94206.4, 286.628)):
        assert theta[k].altitude(orog)[()] == pytest.approx(z, abs=0.01)
        assert p[k].data[41, 41] == pytest.approx(pk, abs=0.1)
        assert theta[k].data[41, 41] == pytest.approx(th, abs=1e-3)


def test_uk_hires_hybrid_heights_and_extra_x(reference: Path) -> None:
    fields = read_pp(_pp(reference, "uk_hires.pp"))
    orog = next(f for f in fields if f.stash == 33)
    theta = [f for f in fields if f.stash == 4]
    assert len(theta) == 21 and theta[0].data.shape == (204, 187)
    assert int(theta[0].header["LBEXT"]) == 188 and theta[0].header["BDX"] == 0.0
    assert theta[0].x[0] == pytest.approx(357.494, abs=1e-3)
    assert theta[0].y[0] == pytest.approx(0.1443, abs=1e-4)
    heights = sorted({round(f.level_height, 3) for f in theta})
    assert heights == [5.0, 75.0, 205.0, 395.0, 645.0, 955.0, 1325.0]
    for f in theta:
        z = f.altitude(orog.data)
        np.testing.assert_allclose(z, f.header["BLEV"] + f.header["BHLEV"] * orog.data.astype(float), atol=1e-4)
    assert {str(f.validity_time) for f in theta} == {"2009-11-19 10:00:00", "2009-11-19 11:00:00",
                                                     "2009-11-19 12:00:00"}
    lat, lon = lltoeq(theta[0].y[0], theta[0].x[0], *theta[0].pole)
    assert (lat, lon) == (pytest.approx(52.5727, abs=1e-3), pytest.approx(-6.6256, abs=1e-3))


def test_wgdos_nae(reference: Path) -> None:
    path = _pp(reference, "nae.20100104-06_0001.pp")
    start = time.perf_counter()
    fields = read_pp(path)
    assert time.perf_counter() - start < 1.0  # four 360x600 WGDOS fields
    by_stash = {f.stash: f for f in fields}
    assert sorted(by_stash) == [1201, 1208, 1235, 2201]
    f1201, f2201 = by_stash[1201], by_stash[2201]
    assert f1201.data.shape == (360, 600) and int(f1201.header["LBPACK"]) == 1
    assert f1201.header["BACC"] == -6.0
    assert np.nanmin(f1201.data) == 0.0 and np.nanmax(f1201.data) == 552.578125
    assert np.nanmean(f1201.data) == pytest.approx(130.847, abs=1e-3)
    assert np.nanmin(f2201.data) == -229.5 and np.nanmax(f2201.data) == 46.484375
    assert str(f1201.validity_time) == "2010-01-06 12:05:00"
    assert str(f1201.reference_time) == "2010-01-04 06:00:00"
    # every value is base + k·2^-6: a multiple of 1/64 here
    assert np.all(np.mod(f1201.data * 64.0, 1.0) == 0.0)


def test_wgdos_structured_p407(reference: Path) -> None:
    fields = read_pp(_pp(reference, "structured_small_p407_wgdos.pp"))
    assert len(fields) == 6 and all(f.stash == 407 for f in fields)
    first = fields[0].data
    assert first.shape == (30, 40)
    assert np.min(first) == pytest.approx(101081.875, abs=1e-3)
    assert np.max(first) == pytest.approx(102688.209, abs=1e-3)
    assert np.mean(first) == pytest.approx(101983.153, abs=1e-3)
    assert fields[0].calendar == "360_day"


def test_little_endian(reference: Path) -> None:
    path = _pp(reference, "qrparm.orog.little_endian.pp")
    fields = read_pp(path)
    assert [f.stash for f in fields] == [33, 34, 35, 36, 37, 17, 18]
    assert fields[0].pole == pytest.approx((45.0, 248.0))
    assert fields[0].data.shape == (110, 160)
    assert fields[0].header["BDY"] < 0 and fields[0].y[0] > fields[0].y[-1]
    assert fields[0].validity_time is None
    # The first field decoded here by hand (UMDP F3): a 4-byte record length, the 64-word
    # header (45 integers, then 19 reals; LBROW = word 18, LBNPT = word 19, LBPACK = word 21,
    # BPLAT/BPLON = real words 11/12), the length again; then the data record. LBPACK = 0:
    # plain 32-bit reals, here little-endian.
    raw = path.read_bytes()
    n_head = int(np.frombuffer(raw[:4], "<i4")[0])
    ints = np.frombuffer(raw[4:4 + 45 * 4], "<i4")
    reals = np.frombuffer(raw[4 + 45 * 4:4 + n_head], "<f4")
    assert n_head == 256 and (ints[17], ints[18], ints[20], ints[41]) == (110, 160, 0, 33)
    assert (reals[10], reals[11]) == (45.0, 248.0)
    start = 4 + n_head + 4
    n_data = int(np.frombuffer(raw[start:start + 4], "<i4")[0])
    data = np.frombuffer(raw[start + 4:start + 4 + n_data], "<f4").reshape(110, 160)
    np.testing.assert_array_equal(fields[0].data, data)
    assert np.nanmax(fields[0].data) == pytest.approx(6029.095, abs=1e-3)  # = data.max() above


def test_other_samples_parse(reference: Path) -> None:
    lake = read_pp(_pp(reference, "wind_speed_lake_victoria.pp"))
    assert [f.stash for f in lake] == [3225, 3226] and lake[0].x[0] > 360.0
    air = read_pp(_pp(reference, "air_temp.pp"))
    assert air[0].stash == 16203 and int(air[0].header["LBVC"]) == 8 and air[0].header["BLEV"] == 1000.0
    ukv = read_pp(_pp(reference, "ukVpmslont_first_field.pp"))
    assert ukv[0].data.shape == (928, 744) and ukv[0].x[-1] > 360.0
    u = [f for f in read_pp(_pp(reference, "time_varying_hybrid_height_2160-11.pp")) if f.stash == 2]
    assert len(u) == 5 and u[0].x[0] == 0.0 and u[0].calendar == "360_day"


# ----------------------------------------------------------------------- PP → table


def _colpex_winds(tmp_path: Path, colpex: list[PPField], u: float, v: float) -> Path:
    """u (STASH 2) and v (3) on rho levels (a, b from the theta levels' lower bounds), at the
    colpex times and on its grid, constant in space."""
    theta = [f for f in colpex if f.stash == 4]
    out = []
    for f in theta:
        a, b = f.header["BRLEV"], f.header["BHRLEV"]
        for stash, value in ((2, u), (3, v)):
            header = _as_header(f, LBUSER4=stash, LBFC=56 if stash == 2 else 57, BLEV=a, BHLEV=b, LBEXT=0,
                                BZX=f.x[0] - 0.01, BDX=0.01, BZY=f.y[0] - 0.01, BDY=0.01)
            out.append((header, np.full(f.data.shape, value)))
    return write_pp(tmp_path / "winds.pp", out)


def _colpex_site(colpex: list[PPField], altitude: float = 0.0) -> Site:
    lat, lon = lltoeq(colpex[0].y[41], colpex[0].x[41], *colpex[0].pole)
    return Site(float(lat), float(lon), altitude)


def test_colpex_table(reference: Path, tmp_path: Path) -> None:
    colpex_path = _pp(reference, "small_colpex_theta_p_alt.pp")
    colpex = read_pp(colpex_path)
    winds = _colpex_winds(tmp_path, colpex, 7.0, -3.0)
    site = _colpex_site(colpex)
    table = read_pp_atmosphere((colpex_path, winds), datetime(2009, 9, 9, 22, 10), site)
    # Check values of reference/weather/README.md ("small_colpex_theta_p_alt.pp", 22:10 UTC,
    # point 41, 41), and by hand from its θ and p with T = θ(p/1e5)^κ, κ = 287.05/1005:
    #   level 1: θ 283.948 K, p 98525.2 Pa → T = 283.948·0.985252^0.285622 = 282.746 K,
    #            ρ = p/(R T) = 98525.2/(287.05·282.746) = 1.21393 kg/m³, z = 412.39 m
    #   level 10: θ 286.628 K, p 94206.4 Pa → T = 281.783 K, ρ = 1.16468 kg/m³, z = 784.27 m
    for th, p, t, rho in ((283.948, 98525.2, 282.746, 1.21393), (286.628, 94206.4, 281.783, 1.16468)):
        assert th * (p / 1e5) ** KAPPA == pytest.approx(t, abs=1.5e-3)
        assert p / (R * th * (p / 1e5) ** KAPPA) == pytest.approx(rho, abs=1e-5)
    assert table.altitude_m.size == 10 and np.all(np.diff(table.altitude_m) > 0)
    assert table.altitude_m[0] == pytest.approx(412.39, abs=0.02)
    assert table.temperature_K[0] == pytest.approx(282.746, abs=2e-3)
    assert table.density_kgm3[0] == pytest.approx(1.21393, abs=2e-5)
    assert table.altitude_m[-1] == pytest.approx(784.27, abs=0.02)
    assert table.temperature_K[-1] == pytest.approx(281.783, abs=2e-3)
    assert table.density_kgm3[-1] == pytest.approx(1.16468, abs=2e-5)
    y, x = eqtoll(site.latitude, site.longitude, 37.5, 177.5)
    c1, c2 = wind_rotation_coefficients(y, x, 37.5, 177.5)
    np.testing.assert_allclose(table.wind_east_mps, c1 * 7.0 + c2 * 3.0, atol=1e-9)
    np.testing.assert_allclose(table.wind_north_mps, -3.0 * c1 + 7.0 * c2, atol=1e-9)
    assert np.all(table.wind_up_mps == 0.0)


def test_colpex_time_interpolation_and_pad_cut(reference: Path, tmp_path: Path) -> None:
    colpex_path = _pp(reference, "small_colpex_theta_p_alt.pp")
    colpex = read_pp(colpex_path)
    winds = _colpex_winds(tmp_path, colpex, 5.0, 0.0)
    site = _colpex_site(colpex, altitude=500.0)
    table = read_pp_atmosphere((colpex_path, winds), datetime(2009, 9, 9, 22, 15), site)
    # by hand at level 10: θ linear in time, ln p linear in time, T = θ (p/p0)^κ
    def level10(stamp: str, stash: int) -> float:
        f = next(f for f in colpex if f.stash == stash and int(f.header["LBLEV"]) == 10
                 and str(f.validity_time) == stamp)
        return float(f.data[41, 41])
    th = 0.5 * (level10("2009-09-09 22:10:00", 4) + level10("2009-09-09 22:20:00", 4))
    p = np.sqrt(level10("2009-09-09 22:10:00", 408) * level10("2009-09-09 22:20:00", 408))
    t = th * (p / 1e5) ** KAPPA
    assert table.temperature_K[-1] == pytest.approx(t, abs=1e-3)
    assert table.density_kgm3[-1] == pytest.approx(p / (R * t), rel=1e-5)
    assert table.altitude_m[0] == pytest.approx(500.0)  # the pad row, nothing below it
    assert table.altitude_m[1] > 500.0


def test_pp_atmosphere_errors(reference: Path, tmp_path: Path) -> None:
    colpex_path = _pp(reference, "small_colpex_theta_p_alt.pp")
    colpex = read_pp(colpex_path)
    winds = _colpex_winds(tmp_path, colpex, 5.0, 0.0)
    site = _colpex_site(colpex)
    with pytest.raises(InputError, match="outside the data's valid times"):
        read_pp_atmosphere((colpex_path, winds), datetime(2009, 9, 9, 23, 30), site)
    with pytest.raises(InputError, match="outside the grid"):
        read_pp_atmosphere((colpex_path, winds), datetime(2009, 9, 9, 22, 10), Site(40.0, 10.0))
    with pytest.raises(InputError, match=r"nae.*STASH code"):
        read_pp_atmosphere((colpex_path, _pp(reference, "nae.20100104-06_0001.pp")),
                           datetime(2009, 9, 9, 22, 10), site)
    with pytest.raises(InputError, match="no u wind"):
        read_pp_atmosphere((colpex_path,), datetime(2009, 9, 9, 22, 10), site)
    with pytest.raises(InputError, match="latitude and longitude"):
        read_pp_atmosphere((colpex_path, winds), datetime(2009, 9, 9, 22, 10), Site())


# ----------------------------------------------------------------------- broken files


def test_broken_files(reference: Path, tmp_path: Path) -> None:
    raw = _pp(reference, "wind_speed_lake_victoria.pp").read_bytes()
    cases = {
        "truncated": (raw[:-10], "truncated"),
        "markers": (raw[:260] + b"\x00\x00\x00\x01" + raw[264:], "markers disagree|runs past"),
        "header": (b"\x00\x00\x00\xfc" + raw[4:256] + b"\x00\x00\x00\xfc" + raw[264:], "not a PP file"),
        "short_header": (np.array([252], ">i4").tobytes() + raw[4:256] + np.array([252], ">i4").tobytes()
                         + raw[264:], "not a PP file"),
        "bits64": (np.array([512], ">i8").tobytes() + b"\x00" * 512 + np.array([512], ">i8").tobytes(),
                   "64-bit"),
        "empty": (b"", "shorter than one record marker"),
        "header_only": (raw[:264], "without its data record"),
    }
    for name, (content, message) in cases.items():
        path = tmp_path / f"{name}.pp"
        path.write_bytes(content)
        with pytest.raises(InputError, match=message) as info:
            read_pp(path)
        assert f"{name}.pp" in str(info.value)
    with pytest.raises(InputError, match="cannot read"):
        read_pp(tmp_path / "absent.pp")


def test_unsupported_packing_and_bad_grid(reference: Path, tmp_path: Path) -> None:
    field = read_pp(_pp(reference, "wind_speed_lake_victoria.pp"))[0]
    for changes, message in (({"LBPACK": 3}, "GRIB"), ({"LBPACK": 120}, "land/sea"),
                             ({"LBROW": 0}, "implausible grid"), ({"LBNPT": 100}, "needs")):
        path = write_pp(tmp_path / "bad.pp", [(_as_header(field, **changes), field.data)])
        with pytest.raises(InputError, match=message):
            read_pp(path)


# ----------------------------------------------------------------------- fuzzing


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=2048))
def test_fuzz_random_bytes(tmp_path: Path, data: bytes) -> None:
    path = tmp_path / "random.pp"
    path.write_bytes(data)
    try:
        read_pp(path)
    except InputError:
        pass


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(which=st.sampled_from(["wind_speed_lake_victoria.pp", "structured_small_p407_wgdos.pp"]),
       edits=st.lists(st.tuples(st.integers(0, 30000), st.integers(0, 255)), max_size=8),
       cut=st.one_of(st.none(), st.integers(0, 30000)))
def test_fuzz_mutated_real_files(reference: Path, tmp_path: Path, which: str,
                                 edits: list[tuple[int, int]], cut: int | None) -> None:
    raw = bytearray(_pp(reference, which).read_bytes())
    for pos, value in edits:
        raw[pos % len(raw)] = value
    if cut is not None:
        raw = raw[:cut % (len(raw) + 1)]
    path = tmp_path / "mutated.pp"
    path.write_bytes(bytes(raw))
    try:
        fields = read_pp(path)
        for f in fields:
            assert f.data.shape == (int(f.header["LBROW"]), int(f.header["LBNPT"]))
            _ = (f.validity_time, f.reference_time)  # decode or raise InputError
    except InputError:
        pass


def test_registered_in_build_atmosphere(reference: Path, tmp_path: Path) -> None:
    from rocketsim.mission.atmosphere import build_atmosphere
    from rocketsim.values.mission import AtmosphereSpec

    colpex_path = _pp(reference, "small_colpex_theta_p_alt.pp")
    colpex = read_pp(colpex_path)
    winds = _colpex_winds(tmp_path, colpex, 7.0, -3.0)
    spec = AtmosphereSpec(source="pp", files=(colpex_path, winds), time=datetime(2009, 9, 9, 22, 10))
    table = build_atmosphere(spec, _colpex_site(colpex, altitude=300.0))
    assert table.altitude_m[0] == pytest.approx(300.0)  # extended down to the pad by build.py
    assert table.altitude_m[-1] > 80_000.0
    assert np.any(np.isclose(table.altitude_m, 412.39, atol=0.02))


def test_wgdos_bitmaps_by_hand() -> None:
    """A hand-made WGDOS row with both bitmaps (the samples have neither MDI nor zero maps
    with missing points): values [missing, 0, 10+0.5·3, 10+0.5·0, 10+0.5·7]."""
    from rocketsim.formats.wgdos import decode_wgdos, ibm_to_float

    assert ibm_to_float(np.array([0x41A00000, 0xC1A00000, 0], dtype=np.uint32)).tolist() == [10.0, -10.0, 0.0]
    bitmaps = 0b10000_10111 << 22  # MDI map (1 = missing), then zeros map (0 = zero)
    packed = 0b011_000_111 << 23  # three 3-bit integers
    words = np.array([7, 0xFFFFFFFF, (5 << 16) | 1, 0x41A00000, (0xA3 << 16) | 2, bitmaps, packed, 0],
                     dtype=np.uint32)  # trailing pad word after the stream, as LBLREC allows
    out = decode_wgdos(words, rows=1, cols=5)
    np.testing.assert_array_equal(out, [[np.nan, 0.0, 11.5, 10.0, 13.5]])
    from rocketsim.formats.wgdos import WgdosError
    bad = words.copy()
    bad[4] = (0xA3 << 16) | 3  # row claims one word more than its bitmaps and data need
    with pytest.raises(WgdosError):
        decode_wgdos(bad, rows=1, cols=5)
