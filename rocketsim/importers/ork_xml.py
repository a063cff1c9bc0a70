"""Safe XML for outside design files (OpenRocket ``.ork`` and Rocksim ``.rkt``).

A design file is decoded to text FIRST, with the encoding found the way the XML 1.0
specification (Appendix F) says: a byte-order mark (UTF-8, UTF-16 LE/BE, UTF-32 LE/BE),
else the zero-byte pattern of ``<?`` in UTF-16/UTF-32 without a mark, else the
``encoding="…"`` of the XML declaration (default UTF-8). Only then is the text searched
for markup declarations: a ``<!DOCTYPE``, ``<!ENTITY`` (or any other ``<!`` that is not a
comment or CDATA section) is refused, whatever the encoding, so entity expansion ("billion
laughs") and external entities cannot happen. Neither format ever uses a DTD
(neither OpenRocket's nor Rocksim's files declare one).

The parser is then given exactly the text that was checked, re-encoded as UTF-8 with the
XML declaration removed, so it cannot decode the bytes differently from the check. Every
fault is an :class:`~rocketsim.errors.InputError` naming the file (and line, column).
"""

from __future__ import annotations

import codecs
import re
import xml.etree.ElementTree as ET

from rocketsim.errors import InputError
from rocketsim.formats.textdecode import BOMS

#: Largest XML document accepted, in bytes (the biggest real design here is 1.5 MB).
MAX_XML_BYTES = 64 * 1024 * 1024

#: Deepest element nesting accepted (real designs nest about 12 deep).
MAX_DEPTH = 200

# (byte-order mark, codec), UTF-32 marks first: the shared table of the text decoder.
_BOMS = BOMS
# XML 1.0 Appendix F.1: the first four bytes of "<?xm" (or "<" + anything) without a mark.
_ZERO_PATTERNS: tuple[tuple[bytes, str], ...] = (
    (b"\x00\x00\x00\x3c", "utf-32-be"),
    (b"\x3c\x00\x00\x00", "utf-32-le"),
    (b"\x00\x3c\x00\x3f", "utf-16-be"),
    (b"\x3c\x00\x3f\x00", "utf-16-le"),
)
_EBCDIC_DECL = b"\x4c\x6f\xa7\x94"  # "<?xm" in EBCDIC
_DECLARED = re.compile(r"""^\s*<\?xml[^>]*?encoding\s*=\s*["']([A-Za-z][A-Za-z0-9._\-]*)["']""")
_DECLARATION = re.compile(r"^\s*<\?xml[^>]*\?>")
# Any markup declaration: "<!" not starting a comment ("<!--") or a CDATA section.
_MARKUP_DECL = re.compile(r"<!(?!--)(?!\[CDATA\[)\s*([A-Za-z]*)")


def detect_encoding(data: bytes) -> tuple[str, int]:
    """The codec name and the length of the byte-order mark to skip (XML 1.0 App. F)."""
    for bom, name in _BOMS:
        if data.startswith(bom):
            # A UTF-16 LE mark followed by two zero bytes is the UTF-32 LE mark (listed first).
            return name, len(bom)
    for pattern, name in _ZERO_PATTERNS:
        if data.startswith(pattern):
            return name, 0
    if len(data) >= 2 and data[0] == 0 and data[1] != 0:
        return "utf-16-be", 0
    if len(data) >= 2 and data[0] != 0 and data[1] == 0:
        return "utf-16-le", 0
    head = data[:512]
    if head.startswith(_EBCDIC_DECL):
        head_text = head.decode("cp037", errors="replace")
        default = "cp037"
    else:
        head_text = head.decode("latin-1")
        default = "utf-8"
    match = _DECLARED.match(head_text)
    return (match.group(1).lower() if match else default), 0


def decode_xml(data: bytes, source: str) -> str:
    """The document as text (see the module docstring). Raises InputError."""
    if len(data) > MAX_XML_BYTES:
        raise InputError.single(source, "", f"refused: the XML document is {len(data) / 1e6:.0f} MB, more than "
                                f"{MAX_XML_BYTES // 2**20} MB (no real design is that large)")
    name, skip = detect_encoding(data)
    try:
        codec = codecs.lookup(name)
    except LookupError:
        raise InputError.single(source, "", f"broken XML: unknown encoding {name[:40]!r}") from None
    if codec.name in ("utf-16", "utf-32"):  # the declaration names the family: its mark was read above
        codec = codecs.lookup(codec.name + "-le" if skip == 0 and data[1:2] == b"\x00" else codec.name + "-be")
    try:
        text = codec.decode(data[skip:])[0]
    except UnicodeDecodeError as exc:
        raise InputError.single(source, "", f"broken XML: not valid {codec.name} text at byte {exc.start + skip}") from None
    except (ValueError, TypeError) as exc:  # a codec that cannot decode bytes (e.g. 'rot13')
        raise InputError.single(source, "", f"broken XML: cannot decode with {codec.name} ({exc})") from None
    return text.lstrip("\ufeff")


def refuse_declarations(text: str, source: str) -> None:
    """Refuse DOCTYPE/ENTITY (any markup declaration) in decoded text."""
    match = _MARKUP_DECL.search(text)
    if match:
        line = text.count("\n", 0, match.start()) + 1
        what = match.group(1).upper() or "markup"
        raise InputError.single(source, f"line {line}",
                                f"refused: the XML declares a {what} (design files never use a DTD or entities)")


def _depth_ok(root: ET.Element) -> bool:
    stack = [(root, 1)]
    while stack:
        elem, depth = stack.pop()
        if depth > MAX_DEPTH:
            return False
        stack.extend((child, depth + 1) for child in elem)
    return True


def safe_xml_root(data: bytes, source: str) -> ET.Element:
    """Decode, refuse declarations, parse: the document's root element. Raises InputError."""
    text = decode_xml(data, source)
    refuse_declarations(text, source)
    body = _DECLARATION.sub("", text, count=1)
    try:
        root = ET.fromstring(body.encode("utf-8", errors="surrogatepass"))
    except ET.ParseError as exc:
        line, column = getattr(exc, "position", (0, 0))
        raise InputError.single(source, f"line {line}, column {column}", f"broken XML ({exc})") from None
    except (ValueError, UnicodeError) as exc:  # lone surrogates and other text expat cannot take
        raise InputError.single(source, "", f"broken XML ({exc})") from None
    if not _depth_ok(root):
        raise InputError.single(source, "", f"refused: elements nested more than {MAX_DEPTH} deep")
    return root
