"""Containers and XML from outside: ZIP, gzip, truncation, bombs, encodings, entities.

Every bad input must be one clean :class:`InputError` naming the file — never another
exception — and a document declaring a DTD or entity is refused after decoding, in any
encoding (a UTF-16 ``.rkt`` once passed a byte search and expanded 82 kB into 6 MB).
Both importers share the XML layer, so each case runs through the OpenRocket and the
Rocksim parser.
"""

from __future__ import annotations

import codecs
import gzip
import io
import time
import zipfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ork_docs import simple
from rocketsim.errors import InputError
from rocketsim.importers.ork import parse_ork_bytes
from rocketsim.importers.ork_container import unpack
from rocketsim.importers.ork_xml import MAX_XML_BYTES, safe_xml_root
from rocketsim.importers.rkt import parse_rkt_bytes
from rocketsim.importers.design import import_design

DESIGN = simple()


def _zip(entries: list[tuple[str, bytes]], method: int = zipfile.ZIP_DEFLATED) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", method) as z:
        for name, data in entries:
            z.writestr(name, data)
    return buf.getvalue()


def _error(call) -> InputError:
    with pytest.raises(InputError) as info:
        call()
    return info.value


def test_the_three_containers_give_the_same_design() -> None:
    xml = DESIGN.encode()
    plain = parse_ork_bytes(xml, "d.ork")
    for data, kind in ((_zip([("rocket.ork", xml), ("/datafiles/textures/balsa.jpg", b"\xff\xd8")]), "zip"),
                       (gzip.compress(xml), "gzip"), (xml, "xml")):
        design = parse_ork_bytes(data, "d.ork")
        assert design.container == kind
        assert [c.name for c in design.rocket.children[0].children] == [c.name for c in plain.rocket.children[0].children]


def test_zip_entries_are_never_extracted(tmp_path: Path, ork_dir: Path, monkeypatch) -> None:
    # parallel_booster_staging holds entries named "/datafiles/textures/…": reading it must
    # not write anything anywhere (the archive is read in memory).
    monkeypatch.chdir(tmp_path)
    before = set(Path("/").iterdir())
    design = parse_ork_bytes((ork_dir / "parallel_booster_staging.ork").read_bytes(), "p.ork")
    assert design.container == "zip" and not any(tmp_path.iterdir())
    assert set(Path("/").iterdir()) == before


@pytest.mark.parametrize(("data", "message"), [
    (_zip([("preview.png", b"x"), ("rocket.ork", DESIGN.encode())]), "first entry is not a design"),
    (_zip([]), "ZIP container is empty"),
    (b"PK\x03\x04garbage", "broken ZIP container"),
    (b"\x1f\x8b\x08\x00garbage", "broken gzip container"),
    (b"", "the file is empty"),
    (b"<openrocket version='1.10'><rocket>", "broken XML"),
    (b"<html/>", "not an OpenRocket design"),
])
def test_bad_containers_are_one_clean_error(data: bytes, message: str) -> None:
    problem = _error(lambda: parse_ork_bytes(data, "bad.ork")).problems[0]
    assert problem.source == "bad.ork" and message in str(problem)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_truncated_archives_fail_cleanly(data) -> None:
    xml = DESIGN.encode() * 1
    archive = data.draw(st.sampled_from([_zip([("rocket.ork", xml)]), gzip.compress(xml), _zip([("rocket.ork", xml)], zipfile.ZIP_STORED)]))
    cut = data.draw(st.integers(0, len(archive) - 1))
    try:
        parse_ork_bytes(archive[:cut], "cut.ork")
    except InputError as exc:
        assert exc.problems and all(p.source == "cut.ork" for p in exc.problems)


def test_a_damaged_entry_fails_its_checksum() -> None:
    archive = bytearray(_zip([("rocket.ork", DESIGN.encode())], zipfile.ZIP_STORED))
    at = archive.index(b"<openrocket") + 20
    archive[at] ^= 0x01  # one flipped bit in the stored document
    assert "damaged" in str(_error(lambda: parse_ork_bytes(bytes(archive), "crc.ork")).problems[0])


@pytest.mark.parametrize("kind", ["zip", "gzip"])
def test_decompression_bombs_stop_at_the_cap(kind: str) -> None:
    # 200 MB of zeros compress to ~200 kB; reading stops at the cap (64 MB) with an error,
    # whatever the archive's header claims, and quickly.
    bomb_size = MAX_XML_BYTES * 3
    raw = io.BytesIO()
    if kind == "zip":
        with zipfile.ZipFile(raw, "w", zipfile.ZIP_DEFLATED) as z, z.open("rocket.ork", "w", force_zip64=True) as f:
            for _ in range(bomb_size // (1 << 20)):
                f.write(bytes(1 << 20))
    else:
        with gzip.GzipFile(fileobj=raw, mode="wb") as f:
            for _ in range(bomb_size // (1 << 20)):
                f.write(bytes(1 << 20))
    start = time.perf_counter()
    problem = _error(lambda: unpack(raw.getvalue(), "bomb.ork")).problems[0]
    assert "decompresses to more than" in problem.message
    assert time.perf_counter() - start < 10.0


ENTITY_DOC = ('<?xml version="1.0" encoding="{enc}"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]>'
              "<{root}>&b;</{root}>")
#: (codec, byte-order mark): every way XML 1.0 Appendix F lets a document say its encoding.
ENCODINGS = [("utf-8", b""), ("utf-8", codecs.BOM_UTF8), ("utf-16-le", codecs.BOM_UTF16_LE), ("utf-16-be", codecs.BOM_UTF16_BE),
             ("utf-16-le", b""), ("utf-16-be", b""), ("utf-32-le", codecs.BOM_UTF32_LE), ("utf-32-be", codecs.BOM_UTF32_BE),
             ("utf-32-le", b""), ("utf-32-be", b""), ("latin-1", b""), ("cp1252", b""), ("iso-8859-15", b"")]


@pytest.mark.parametrize(("codec", "bom"), ENCODINGS, ids=[f"{c}{'-bom' if b else ''}" for c, b in ENCODINGS])
@pytest.mark.parametrize("root", ["openrocket", "RockSimDocument"])
def test_entity_declarations_are_refused_in_every_encoding(codec: str, bom: bytes, root: str) -> None:
    declared = codec.replace("-le", "").replace("-be", "") if bom else codec
    data = bom + ENTITY_DOC.format(enc=declared, root=root).encode(codec)
    parse = parse_ork_bytes if root == "openrocket" else parse_rkt_bytes
    problem = _error(lambda: parse(data, "evil.xml")).problems[0]
    assert problem.source == "evil.xml" and "refused" in problem.message and "DOCTYPE" in problem.message


def test_the_issue_15_utf16_entity_bomb_is_refused(tmp_path: Path) -> None:
    # An ~82 kB UTF-16 .rkt whose nested entities would expand to megabytes: refused, and
    # never expanded (the import returns at once with one line).
    levels = "".join(f'<!ENTITY e{i} "{"&e%d;" % (i - 1) * 10 if i else "x" * 100}">' for i in range(5))
    text = f'<?xml version="1.0" encoding="UTF-16"?><!DOCTYPE RockSimDocument [{levels}]><RockSimDocument>&e4;</RockSimDocument>'
    path = tmp_path / "bomb.rkt"
    body = text.encode("utf-16-le")
    path.write_bytes(codecs.BOM_UTF16_LE + body + "\n".encode("utf-16-le") * ((82_000 - len(body)) // 2))
    problem = _error(lambda: import_design(path)).problems[0]
    assert problem.source == "bomb.rkt" and "refused" in problem.message


@settings(max_examples=150, deadline=None)
@given(codec=st.sampled_from([c for c, _ in ENCODINGS]), with_bom=st.booleans(), declare=st.booleans(),
       keyword=st.sampled_from(["DOCTYPE", "doctype", "ENTITY", "ELEMENT", "ATTLIST"]), space=st.sampled_from(["", " ", "\n"]))
def test_declarations_fuzzed_across_encodings(codec: str, with_bom: bool, declare: bool, keyword: str, space: str) -> None:
    boms = {"utf-8": codecs.BOM_UTF8, "utf-16-le": codecs.BOM_UTF16_LE, "utf-16-be": codecs.BOM_UTF16_BE,
            "utf-32-le": codecs.BOM_UTF32_LE, "utf-32-be": codecs.BOM_UTF32_BE}
    bom = boms.get(codec, b"") if with_bom else b""
    head = f'<?xml version="1.0" encoding="{codec}"?>' if declare else ""
    text = f"{head}<!{space}{keyword} x [<!ENTITY a 'b'>]><openrocket/>"
    try:
        data = bom + text.encode(codec)
    except UnicodeEncodeError:
        return
    with pytest.raises(InputError) as info:
        safe_xml_root(data, "f.ork")
    assert info.value.problems[0].source == "f.ork"


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=400))
def test_arbitrary_bytes_are_a_clean_error_or_a_document(data: bytes) -> None:
    try:
        parse_ork_bytes(data, "noise.ork")
    except InputError as exc:
        assert exc.problems and all(p.source == "noise.ork" for p in exc.problems)


def test_declared_encodings_are_honoured() -> None:
    # A Latin-1 design with a degree sign in a name reads as that name (no mojibake), and an
    # unknown declared encoding is one clean line.
    text = simple().replace("<name>Tube</name>", "<name>Tube 90°</name>").replace('encoding="utf-8"', 'encoding="ISO-8859-1"')
    design = parse_ork_bytes(text.encode("latin-1"), "l.ork")
    assert design.rocket.children[0].children[1].name == "Tube 90°"
    bad = text.replace("ISO-8859-1", "klingon")
    assert "unknown encoding" in str(_error(lambda: parse_ork_bytes(bad.encode("latin-1"), "k.ork")).problems[0])


def test_deep_nesting_is_refused() -> None:
    deep = "<openrocket>" + "<a>" * 300 + "</a>" * 300 + "</openrocket>"
    assert "nested more than" in str(_error(lambda: parse_ork_bytes(deep.encode(), "deep.ork")).problems[0])
