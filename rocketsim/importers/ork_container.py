"""The ``.ork`` container: ZIP, gzip or plain XML (OpenRocket writes all three).

Detection is by content, as OpenRocket's own loader does it (``GeneralRocketLoader``): the
gzip magic ``1f 8b``, the ZIP magic ``PK``, else plain XML. Of a ZIP only the FIRST entry is
the design (its name must end in ``.ork``, ``.rkt`` or ``.cdx1``); later entries are decal
images and a preview. The archive is read in memory and never extracted (entry names
such as ``/datafiles/textures/balsa.jpg`` never touch the file system). Decompression
stops at :data:`~rocketsim.importers.ork_xml.MAX_XML_BYTES`, whatever the archive claims,
so a zip or gzip bomb costs at most that much memory. Truncated or corrupt archives are
clean :class:`~rocketsim.errors.InputError` s.
"""

from __future__ import annotations

import gzip
import io
import lzma
import struct
import zipfile
import zlib
from dataclasses import dataclass

from rocketsim.errors import InputError
from rocketsim.importers.ork_xml import MAX_XML_BYTES

_DESIGN_SUFFIXES = (".ork", ".rkt", ".cdx1")
_CHUNK = 1 << 20
#: What the standard library raises on a damaged archive (zipfile and gzip do not wrap
#: their decompressors' errors, and a damaged header can surface as struct/Value errors).
_ARCHIVE_ERRORS = (zipfile.BadZipFile, zlib.error, lzma.LZMAError, EOFError, OSError, ValueError,
                   struct.error, NotImplementedError, RuntimeError, KeyError, IndexError, OverflowError)


@dataclass(frozen=True)
class Payload:
    """The design document's bytes, the container it came in and (ZIP) the entry name."""

    data: bytes
    container: str
    entry: str | None = None


def _read_capped(stream: io.BufferedIOBase, source: str, what: str) -> bytes:
    """Read ``stream`` to its end, refusing more than MAX_XML_BYTES."""
    parts: list[bytes] = []
    total = 0
    while True:
        chunk = stream.read(_CHUNK)
        if not chunk:
            return b"".join(parts)
        total += len(chunk)
        if total > MAX_XML_BYTES:
            raise InputError.single(source, what, f"refused: decompresses to more than {MAX_XML_BYTES // 2**20} MB "
                                    "(no real design is that large; a damaged file or a zip bomb)")
        parts.append(chunk)


def _unzip(data: bytes, source: str) -> Payload:
    try:
        archive = zipfile.ZipFile(io.BytesIO(data))
        entries = archive.infolist()
    except _ARCHIVE_ERRORS as exc:
        raise InputError.single(source, "", f"broken ZIP container ({_reason(exc)})") from None
    if not entries:
        raise InputError.single(source, "", "the ZIP container is empty (no design inside)")
    first = entries[0]
    name = first.filename
    if not name.lower().endswith(_DESIGN_SUFFIXES):
        raise InputError.single(source, f"ZIP entry {name[:80]!r}",
                                "the first entry is not a design (OpenRocket reads only a first entry ending in .ork, .rkt or .cdx1)")
    try:
        with archive.open(first) as stream:
            content = _read_capped(stream, source, f"ZIP entry {name[:80]!r}")
    except InputError:
        raise
    except _ARCHIVE_ERRORS as exc:
        raise InputError.single(source, f"ZIP entry {name[:80]!r}", f"cannot be read: truncated or damaged ({_reason(exc)})") from None
    return Payload(content, "zip", name)


def _gunzip(data: bytes, source: str) -> Payload:
    try:
        with gzip.GzipFile(fileobj=io.BytesIO(data)) as stream:
            content = _read_capped(stream, source, "gzip")
    except InputError:
        raise
    except _ARCHIVE_ERRORS as exc:
        raise InputError.single(source, "", f"broken gzip container: truncated or damaged ({_reason(exc)})") from None
    return Payload(content, "gzip")


def _reason(exc: BaseException) -> str:
    text = " ".join(str(exc).split())[:120]
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def unpack(data: bytes, source: str) -> Payload:
    """The design document inside ``data`` (the raw bytes of a ``.ork`` file)."""
    if data[:2] == b"\x1f\x8b":
        return _gunzip(data, source)
    if data[:2] == b"PK":
        return _unzip(data, source)
    if not data.strip():
        raise InputError.single(source, "", "the file is empty")
    return Payload(data, "xml")
