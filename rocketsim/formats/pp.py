"""Met Office PP files (UM Documentation Paper F3), read from scratch with numpy.

Layout (UMDP F3): a Fortran sequential unformatted file; each field is two
records, each wrapped in equal 4-byte length markers:

    [256] 45 int32 + 19 float32 header words [256]   [L] data + extra data [L]

Byte order is detected from the first marker (big-endian normally; little-endian exists).
Words are 32-bit; files written with 64-bit words are refused. Supported packing: LBPACK
N1 = 0/2 (plain 32-bit) and 1 (WGDOS, :mod:`rocketsim.formats.wgdos`) with N2 = 0.

:func:`read_pp` returns :class:`PPField` objects; :func:`read_pp_atmosphere` finds the
UM fields by STASH code (LBUSER4; manual §2.1) and builds the launch-site atmosphere table
through :mod:`rocketsim.atmosphere.nwp_profile`.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import cftime
import numpy as np

from rocketsim.atmosphere.nwp_profile import FieldSnapshot, HorizontalGrid, build_profile
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.formats.wgdos import WgdosError, decode_wgdos
from rocketsim.values.mission import Site

__all__ = ["PPField", "INT_WORDS", "REAL_WORDS", "read_pp", "read_pp_atmosphere", "STASH_ROLES"]

#: Names of header words 1–45 (integers), UMDP F3 order.
INT_WORDS: tuple[str, ...] = (
    "LBYR", "LBMON", "LBDAT", "LBHR", "LBMIN", "LBDAY",
    "LBYRD", "LBMOND", "LBDATD", "LBHRD", "LBMIND", "LBDAYD",
    "LBTIM", "LBFT", "LBLREC", "LBCODE", "LBHEM", "LBROW", "LBNPT", "LBEXT", "LBPACK",
    "LBREL", "LBFC", "LBCFC", "LBPROC", "LBVC", "LBRVC", "LBEXP", "LBEGIN", "LBNREC",
    "LBPROJ", "LBTYP", "LBLEV", "LBRSVD1", "LBRSVD2", "LBRSVD3", "LBRSVD4", "LBSRCE",
    "LBUSER1", "LBUSER2", "LBUSER3", "LBUSER4", "LBUSER5", "LBUSER6", "LBUSER7",
)
#: Names of header words 46–64 (reals), UMDP F3 order.
REAL_WORDS: tuple[str, ...] = (
    "BRSVD1", "BRSVD2", "BRSVD3", "BRSVD4", "BDATUM", "BACC", "BLEV", "BRLEV", "BHLEV",
    "BHRLEV", "BPLAT", "BPLON", "BGOR", "BZY", "BDY", "BZX", "BDX", "BMDI", "BMKS",
)
_HEADER_BYTES = 4 * (len(INT_WORDS) + len(REAL_WORDS))  # 256
_CALENDARS = {1: "proleptic_gregorian", 2: "360_day", 4: "365_day"}
_PACKINGS = {3: "GRIB", 4: "run-length encoding"}

#: STASH code (section·1000 + item) → role in the profile (manual §2.1 table 2).
STASH_ROLES: Mapping[int, str] = MappingProxyType({
    2: "u", 3: "v", 407: "p_rho", 408: "p_theta", 409: "p_surface", 16004: "temperature",
    4: "theta", 33: "orography",
})


@dataclass(frozen=True, eq=False)
class PPField:
    """One PP field.

    ``header`` maps the 64 F3 word names (``LBUSER4``, ``BLEV``, ...) to values; ``data`` is
    (LBROW, LBNPT), row 0 at ``y[0]``, x fastest; real fields are float64 with BMDI points
    set to NaN (and BDATUM added), integer/logical fields int32. ``x``/``y`` are the
    column/row coordinates in degrees (rotated when the pole is not the true pole),
    ``extra`` the extra-data vectors by IB code, ``source`` the file name, ``index`` the
    0-based position of the field in the file.
    """

    header: Mapping[str, float]
    data: np.ndarray
    x: np.ndarray
    y: np.ndarray
    extra: Mapping[int, np.ndarray]
    source: str
    index: int

    @property
    def stash(self) -> int:
        """STASH code section·1000 + item (LBUSER4)."""
        return int(self.header["LBUSER4"])

    @property
    def pole(self) -> tuple[float, float]:
        """True (latitude, longitude) of the grid's north pole in degrees (BPLAT, BPLON)."""
        return float(self.header["BPLAT"]), float(self.header["BPLON"])

    @property
    def calendar(self) -> str:
        """cftime calendar name from LBTIM.IC (default proleptic Gregorian)."""
        return _CALENDARS.get(int(self.header["LBTIM"]) % 10, "proleptic_gregorian")

    def _time(self, first: bool) -> cftime.datetime | None:
        names = INT_WORDS[0:6] if first else INT_WORDS[6:12]
        yr, mon, day, hr, mi, sec_or_day = (int(self.header[n]) for n in names)
        if yr == mon == day == hr == mi == 0:
            return None
        sec = sec_or_day if int(self.header["LBREL"]) >= 3 else 0
        try:
            return cftime.datetime(yr, mon, day, hr, mi, sec, calendar=self.calendar)
        except (ValueError, TypeError, OverflowError) as exc:
            raise InputError.single(self.source, f"field {self.index + 1}",
                                    f"invalid date {yr}-{mon}-{day} {hr}:{mi}:{sec}: {exc}") from None

    @property
    def validity_time(self) -> cftime.datetime | None:
        """Validity time (UTC): T1, or T2 (end of the period) for means (LBTIM.IB = 2)."""
        ib = (int(self.header["LBTIM"]) // 10) % 10
        return self._time(first=ib != 2)

    @property
    def reference_time(self) -> cftime.datetime | None:
        """Forecast reference (data) time T2 for forecasts (LBTIM.IB = 1), else None."""
        ib = (int(self.header["LBTIM"]) // 10) % 10
        return self._time(first=False) if ib == 1 else None

    @property
    def level_height(self) -> float:
        """Hybrid-height "a" term in m (BLEV, for LBVC = 65)."""
        return float(self.header["BLEV"])

    @property
    def sigma(self) -> float:
        """Hybrid-height "b" term (BHLEV, for LBVC = 65)."""
        return float(self.header["BHLEV"])

    def altitude(self, orography_m: np.ndarray | float) -> np.ndarray:
        """Altitude ASL in m of this hybrid-height level over model orography z_s.

        z = a + b·z_s with a = BLEV and b = BHLEV; only for LBVC = 65.
        """
        if int(self.header["LBVC"]) != 65:
            raise InputError.single(self.source, f"field {self.index + 1}",
                                    f"LBVC={int(self.header['LBVC'])} is not hybrid height (65)")
        return self.level_height + self.sigma * np.asarray(orography_m, dtype=float)


# ---------------------------------------------------------------------------- framing


def _byte_order(raw: bytes, name: str) -> str:
    """'>' or '<' from the first record marker (must be 256); refuses 64-bit words."""
    if len(raw) < 4:
        raise InputError.single(name, "", "not a PP file: shorter than one record marker")
    if int.from_bytes(raw[:4], "big", signed=True) == _HEADER_BYTES:
        return ">"
    if int.from_bytes(raw[:4], "little", signed=True) == _HEADER_BYTES:
        return "<"
    if len(raw) >= 8 and 512 in (int.from_bytes(raw[:8], "big"), int.from_bytes(raw[:8], "little")):
        raise InputError.single(name, "", "PP file written with 64-bit words: not supported")
    raise InputError.single(name, "", "not a PP file: first record marker is not 256 in either byte order")


def _records(raw: bytes, order: str, name: str) -> list[tuple[int, memoryview]]:
    """Split the file into (offset, payload) records, checking both markers of each."""
    view = memoryview(raw)
    out: list[tuple[int, memoryview]] = []
    pos, end = 0, len(raw)
    byteorder = "big" if order == ">" else "little"
    while pos < end:
        if end - pos < 4:
            raise InputError.single(name, f"byte {pos}", "truncated record marker at the end of the file")
        length = int.from_bytes(raw[pos:pos + 4], byteorder, signed=True)
        if length < 0 or pos + 8 + length > end:
            raise InputError.single(name, f"byte {pos}",
                                    f"record of {length} bytes runs past the end of the file (truncated?)")
        trailer = int.from_bytes(raw[pos + 4 + length:pos + 8 + length], byteorder, signed=True)
        if trailer != length:
            raise InputError.single(name, f"byte {pos}",
                                    f"record markers disagree ({length} vs {trailer}): corrupt file")
        out.append((pos, view[pos + 4:pos + 4 + length]))
        pos += 8 + length
    return out


# ---------------------------------------------------------------------------- fields


def _parse_header(payload: memoryview, order: str, name: str, where: str) -> dict[str, float]:
    if len(payload) != _HEADER_BYTES:
        raise InputError.single(name, where, f"header record has {len(payload)} bytes, expected 256")
    ints = np.frombuffer(payload, dtype=f"{order}i4", count=45)
    reals = np.frombuffer(payload, dtype=f"{order}f4", count=19, offset=180)
    header: dict[str, float] = {k: int(v) for k, v in zip(INT_WORDS, ints)}
    header.update({k: float(v) for k, v in zip(REAL_WORDS, reals)})
    return header


def _parse_extra(words: np.ndarray, ints: np.ndarray, name: str, where: str) -> dict[int, np.ndarray]:
    """Extra-data blocks: code IA·1000 + IB, then IA words (UMDP F3). Floats by IB."""
    extra: dict[int, np.ndarray] = {}
    pos = 0
    while pos < words.size:
        code = int(ints[pos])
        ia, ib = divmod(code, 1000)
        if code <= 0 or pos + 1 + ia > words.size:
            raise InputError.single(name, where, f"bad extra-data block code {code} at word {pos}")
        extra[ib] = words[pos + 1:pos + 1 + ia].astype(float)
        pos += 1 + ia
    return extra


def _axis(start: float, step: float, n: int, bmdi: float, vector: np.ndarray | None,
          label: str, name: str, where: str) -> np.ndarray:
    """x_i = BZX + BDX·(i+1) (or y with BZY/BDY); from extra data when the step is 0 or BMDI."""
    if step != 0.0 and step != bmdi and np.isfinite(step):
        return start + step * np.arange(1, n + 1, dtype=float)
    if vector is None or vector.size != n:
        raise InputError.single(name, where, f"{label} spacing is {step} and the extra data has no "
                                             f"{label} vector of {n} values")
    return vector.astype(float)


def _decode_data(payload: memoryview, header: dict[str, float], order: str, name: str,
                 where: str) -> tuple[np.ndarray, dict[int, np.ndarray]]:
    rows, cols, lbext = int(header["LBROW"]), int(header["LBNPT"]), int(header["LBEXT"])
    lbpack = int(header["LBPACK"])
    n1, n2 = lbpack % 10, (lbpack // 10) % 10
    if rows <= 0 or cols <= 0 or rows * cols > 50_000_000:
        raise InputError.single(name, where, f"implausible grid size LBROW={rows} LBNPT={cols}")
    if n2 != 0:
        raise InputError.single(name, where, f"LBPACK={lbpack}: land/sea-mask compression is not supported")
    if n1 not in (0, 1, 2):
        raise InputError.single(name, where, f"LBPACK={lbpack}: {_PACKINGS.get(n1, 'unknown')} packing "
                                             "is not supported")
    nwords = len(payload) // 4
    if len(payload) % 4 or lbext < 0 or lbext > nwords:
        raise InputError.single(name, where, f"data record of {len(payload)} bytes cannot hold LBEXT={lbext}")
    words = np.frombuffer(payload, dtype=f"{order}u4", count=nwords)
    extra = _parse_extra(words[nwords - lbext:].view(f"{order}f4"), words[nwords - lbext:].view(f"{order}i4"),
                         name, where) if lbext else {}
    body = words[:nwords - lbext]
    if n1 == 1:
        try:
            data = decode_wgdos(body.astype(np.uint32), rows, cols)
        except WgdosError as exc:
            raise InputError.single(name, where, f"corrupt WGDOS data: {exc}") from None
    else:
        if body.size < rows * cols:
            raise InputError.single(name, where, f"data record holds {body.size} words, "
                                                 f"the {rows}x{cols} grid needs {rows * cols}")
        kind = "i4" if abs(int(header["LBUSER1"])) in (2, 3) else "f4"
        data = body[:rows * cols].view(f"{order}{kind}").reshape(rows, cols)
        if kind == "i4":
            return data.astype(np.int32), extra
        with np.errstate(invalid="ignore"):  # signalling NaNs in corrupt files
            data = data.astype(float)
        data[data == np.float32(header["BMDI"])] = np.nan
    if header["BDATUM"] != 0.0:
        data = data + header["BDATUM"]
    return data, extra


def read_pp(path: Path | str) -> list[PPField]:
    """Read every field of a PP file (UMDP F3), in file order.

    Raises :class:`InputError` naming the file and field for anything unreadable: a missing
    file, wrong byte-order marker, truncated record, mismatched markers, a header record
    that is not 256 bytes, an unsupported packing, inconsistent WGDOS data.
    """
    path = Path(path)
    name = path.name
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError.single(name, "", f"cannot read PP file: {exc.strerror or exc}") from None
    order = _byte_order(raw, name)
    records = _records(raw, order, name)
    if len(records) % 2:
        raise InputError.single(name, f"byte {records[-1][0]}", "header record without its data record (truncated?)")
    fields: list[PPField] = []
    for i in range(0, len(records), 2):
        where = f"field {i // 2 + 1}"
        header = _parse_header(records[i][1], order, name, where)
        data, extra = _decode_data(records[i + 1][1], header, order, name, where)
        bmdi = header["BMDI"]
        x = _axis(header["BZX"], header["BDX"], data.shape[1], bmdi, extra.get(1), "x", name, where)
        y = _axis(header["BZY"], header["BDY"], data.shape[0], bmdi, extra.get(2), "y", name, where)
        fields.append(PPField(MappingProxyType(header), data, x, y, MappingProxyType(extra), name, i // 2))
    return fields


# ---------------------------------------------------------------------------- atmosphere


def _level_key(field: PPField) -> int:
    """Sort key of a model level: LBLEV, with 9999 (surface/base) as level 0 as iris does."""
    lblev = int(field.header["LBLEV"])
    return 0 if lblev == 9999 else lblev


def _stack(role: str, fields: list[PPField]) -> FieldSnapshot:
    """One snapshot from the fields of one role at one validity time (levels ascending)."""
    fields = sorted(fields, key=_level_key)
    first = fields[0]
    levels = [_level_key(f) for f in fields]
    if len(set(levels)) != len(levels):
        raise InputError.single(first.source, f"field {first.index + 1}",
                                f"STASH {first.stash} has two fields for the same level at {first.validity_time}")
    for f in fields[1:]:
        if f.data.shape != first.data.shape or not (np.array_equal(f.x, first.x) and np.array_equal(f.y, first.y)) \
                or f.pole != first.pole:
            raise InputError.single(f.source, f"field {f.index + 1}",
                                    f"STASH {f.stash} level {_level_key(f)} is on a different grid from level "
                                    f"{levels[0]}")
    hybrid = all(int(f.header["LBVC"]) == 65 for f in fields)
    return FieldSnapshot(
        role=role,
        source=first.source if len({f.source for f in fields}) == 1 else "+".join(sorted({f.source for f in fields})),
        time=None if role == "orography" else first.validity_time,
        data=np.stack([np.asarray(f.data, dtype=float) for f in fields]),
        grid=HorizontalGrid(first.x, first.y, *first.pole),
        level_height_m=np.array([f.level_height for f in fields]) if hybrid else None,
        sigma=np.array([f.sigma for f in fields]) if hybrid else None,
    )


def read_pp_atmosphere(files: tuple[Path, ...] | list[Path], time: datetime, site: Site) -> AtmosphereTable:
    """Atmosphere table at ``site`` and ``time`` (UTC) from UM PP files (manual §2.1).

    Fields are found by STASH code (:data:`STASH_ROLES`): 00002 u and 00003 v
    (grid-relative, rho levels), 00407 p on rho levels, 00408 p on theta levels, 00409
    surface pressure, 16004 temperature; 00004 θ may replace 16004 and 00033 orography
    enables hybrid-height altitudes (otherwise hydrostatic, see
    :mod:`rocketsim.atmosphere.nwp_profile`). Other fields are ignored, but a file holding
    none of these codes is refused. Raises :class:`InputError`.
    """
    if not files:
        raise InputError.single("pp", "files", "no PP files given")
    groups: dict[tuple[str, object], list[PPField]] = {}
    for path in files:
        fields = read_pp(path)
        used = [f for f in fields if f.stash in STASH_ROLES]
        if not used:
            found = ", ".join(str(s) for s in sorted({f.stash for f in fields})) or "none"
            raise InputError.single(Path(path).name, "", "no field has a STASH code this reader uses "
                                    f"({', '.join(f'{s:05d}' for s in STASH_ROLES)}); found {found}")
        for f in used:
            role = STASH_ROLES[f.stash]
            if role != "orography" and f.validity_time is None:
                raise InputError.single(f.source, f"field {f.index + 1}", f"STASH {f.stash} has no validity time")
            key = (role, None if role == "orography" else f.validity_time)
            groups.setdefault(key, []).append(f)
    orography = [k for k in groups if k[0] == "orography"]
    snapshots = [_stack(role, fs) for (role, _), fs in groups.items() if role != "orography"]
    if orography:
        snapshots.append(_stack("orography", groups[orography[0]][:1]))
    label = "pp: " + ", ".join(Path(p).name for p in files)
    return build_profile(snapshots, time, site, label)
