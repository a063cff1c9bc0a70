"""Refuse a truncated NetCDF file before reading it.

netCDF-C opens a classic-format file whose data section was cut short and hands back fill
values (or zeros) for the missing bytes: an ERA5 file cut in a download reads as a
"complete" atmosphere with a landing hundreds of metres off. Both containers record how
long the file must be, so :func:`check_complete` compares that with the file's size:

* **Classic, 64-bit offset and 64-bit data (CDF-1, CDF-2, CDF-5)**: the header lists every
  variable's shape, type and data offset ``begin``, and the number of records (Unidata,
  *The NetCDF Classic Format Specification*, netCDF-C documentation "File Format
  Specifications"). The file must reach, for every variable, ``begin`` + its data (record
  variables: ``begin + (numrecs − 1)·recsize`` + one record of it). Sizes are taken
  without the trailing 4-byte padding, so a file is never refused for padding alone.
* **NetCDF-4 (HDF5)**: the superblock's "end of file address" (HDF5 File Format
  Specification, Version 3.0, §II.A "Disk Format: Level 0A — Format Signature and
  Superblock", versions 0–3) is where the file must end, relative to the base address.

A file that is neither (no CDF or HDF5 signature) is left to the reader, which says it
cannot open it.
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

from rocketsim.errors import InputError

#: nc_type → bytes per value (CDF-1/2 types 1–6; CDF-5 adds 7–11).
_TYPE_SIZE = {1: 1, 2: 1, 3: 2, 4: 4, 5: 4, 6: 8, 7: 1, 8: 2, 9: 4, 10: 8, 11: 8}
_NC_DIMENSION, _NC_VARIABLE, _NC_ATTRIBUTE = 10, 11, 12
_STREAMING = 0xFFFFFFFF
_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
#: The HDF5 superblock sits at 0 or after a user block of 512·2ⁿ bytes.
_HDF5_OFFSETS = (0, 512, 1024, 2048, 4096, 8192, 16384, 32768, 65536)
_HEADER_LIMIT = 64 * 1024 * 1024  # read at most this much header (a sane header is far smaller)


class _Truncated(Exception):
    """The header itself ends early."""


class _Reader:
    """Big-endian reads over the header bytes (CDF headers are big-endian, XDR)."""

    def __init__(self, data: bytes, version: int) -> None:
        self.data, self.pos = data, 4
        self.wide = version == 5          # CDF-5: counts, lengths, dim ids and vsize are 64-bit
        self.offset64 = version in (2, 5)  # CDF-2 and CDF-5: begin is 64-bit

    def _take(self, n: int) -> bytes:
        if n < 0 or self.pos + n > len(self.data):
            raise _Truncated
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out

    def u32(self) -> int:
        return struct.unpack(">I", self._take(4))[0]

    def count(self) -> int:
        return struct.unpack(">Q", self._take(8))[0] if self.wide else self.u32()

    def offset(self) -> int:
        return struct.unpack(">Q", self._take(8))[0] if self.offset64 else self.u32()

    def name(self) -> None:
        n = self.count()
        self._take(n + (-n % 4))

    def skip_attributes(self) -> None:
        tag, n = self.u32(), self.count()
        if tag == 0 and n == 0:
            return
        if tag != _NC_ATTRIBUTE:
            raise ValueError("not an attribute list")
        for _ in range(n):
            self.name()
            nc_type, nelems = self.u32(), self.count()
            size = _TYPE_SIZE.get(nc_type)
            if size is None:
                raise ValueError(f"unknown attribute type {nc_type}")
            length = nelems * size
            self._take(length + (-length % 4))


def _classic_end(data: bytes, version: int) -> int | None:
    """The least size (bytes) a classic-format file with this header must have, or None
    when the record count is unknown (a file still being streamed)."""
    r = _Reader(data, version)
    numrecs = r.count()
    if not r.wide and numrecs == _STREAMING:
        return None
    tag, ndims = r.u32(), r.count()
    dims: list[int] = []
    if not (tag == 0 and ndims == 0):
        if tag != _NC_DIMENSION:
            raise ValueError("not a dimension list")
        for _ in range(ndims):
            r.name()
            dims.append(r.count())
    r.skip_attributes()
    tag, nvars = r.u32(), r.count()
    variables: list[tuple[bool, int, int]] = []  # (is record variable, bytes of data (one record), begin)
    if not (tag == 0 and nvars == 0):
        if tag != _NC_VARIABLE:
            raise ValueError("not a variable list")
        for _ in range(nvars):
            r.name()
            ids = [r.count() for _ in range(r.count())]
            r.skip_attributes()
            nc_type = r.u32()
            r.count()  # vsize: capped at 2³²−1 for big variables, so recomputed below
            begin = r.offset()
            if any(i >= len(dims) for i in ids) or nc_type not in _TYPE_SIZE:
                raise ValueError("inconsistent header")
            record = bool(ids) and dims[ids[0]] == 0
            values = 1
            for i in ids[1:] if record else ids:
                values *= dims[i]
            variables.append((record, values * _TYPE_SIZE[nc_type], begin))
    end = r.pos  # the header alone
    records = [v for v in variables if v[0]]
    # One record holds every record variable's slab, each padded to 4 bytes, except when a
    # single record variable is the only one (then no padding: the spec's special case).
    recsize = records[0][1] if len(records) == 1 else sum(size + (-size % 4) for _, size, _ in records)
    for record, size, begin in variables:
        if record:
            if numrecs > 0:
                end = max(end, begin + (numrecs - 1) * recsize + size)
        else:
            end = max(end, begin + size)
    return end


def _hdf5_end(handle, file_size: int) -> tuple[int, int] | None:
    """(superblock position, least file size) of an HDF5 file; None if no signature found."""
    for base in _HDF5_OFFSETS:
        if base + 8 > file_size:
            return None
        handle.seek(base)
        if handle.read(8) != _HDF5_SIGNATURE:
            continue
        head = handle.read(64)
        if len(head) < 8:  # every superblock version holds its sizes within 8 bytes of the signature
            return base, file_size + 1
        version = head[0]
        if version in (0, 1):
            size_o = head[5]
            at = 16 if version == 0 else 20  # past versions, sizes, K values, flags (v1: + 4)
        elif version in (2, 3):
            size_o = head[1]
            at = 4
        else:
            return None  # a future superblock: leave it to the reader
        if size_o not in (2, 4, 8):
            return None  # not a superblock this check understands: the reader decides
        if len(head) < at + 3 * size_o:
            return base, file_size + 1  # the superblock itself is cut off
        fmt = {2: "<H", 4: "<I", 8: "<Q"}[size_o]
        words = [struct.unpack(fmt, head[at + k * size_o: at + (k + 1) * size_o])[0] for k in range(3)]
        base_address, eof_address = words[0], words[2]  # v0/1: base, free-space, EOF; v2/3: base, extension, EOF
        undefined = (1 << (8 * size_o)) - 1
        if eof_address == undefined:
            return None
        return base, (base_address if base_address != undefined else base) + eof_address
    return None


def check_complete(path: str | os.PathLike[str], source: str | None = None, where: str = "") -> None:
    """Raise :class:`InputError` when the NetCDF file ``path`` is shorter than its header says.

    ``source`` and ``where`` name the file and key in the message (default: the path).
    Files that are neither classic NetCDF nor HDF5 pass (the reader refuses them itself).
    """
    label = source or str(path)
    try:
        size = os.stat(path).st_size
        with open(path, "rb") as handle:
            magic = handle.read(4)
            if magic[:3] == b"CDF" and magic[3:] in (b"\x01", b"\x02", b"\x05"):
                handle.seek(0)
                data = handle.read(min(size, _HEADER_LIMIT))
                try:
                    need = _classic_end(data, magic[3])
                except _Truncated:
                    need = size + 1  # the header itself is cut off
                except (ValueError, struct.error):
                    return  # not a header this check understands: the reader decides
                kind = "NetCDF classic"
            else:
                found = _hdf5_end(handle, size)
                if found is None:
                    return
                need, kind = found[1], "NetCDF-4/HDF5"
    except OSError:
        return  # a missing or unreadable file is the reader's to report
    if need is not None and size < need:
        raise InputError.single(label, where, f"is truncated: the {kind} header says the file is at least {need:,} "
                                f"bytes, but it has {size:,} (an interrupted download or copy?); fetch it again")


def is_complete(path: str | os.PathLike[str]) -> bool:
    """True when :func:`check_complete` passes."""
    try:
        check_complete(Path(path))
    except InputError:
        return False
    return True
