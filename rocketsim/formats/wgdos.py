"""WGDOS decoding (PP LBPACK N1 = 1), written from the format's description.

WGDOS is the UM's lossy row-wise packing (UMDP F3 / the libmo_unpack format). The stream is
a sequence of 32-bit words:

* 3 header words: total length in words (including these 3), signed ``precision``
  (accuracy = 2**precision, matches BACC), then ncols (high 16 bits) and nrows (low 16 bits);
* per row: an IBM System/360 float base value; a word whose high half holds flags
  (0x80 zeros bitmap present, 0x20 missing-data bitmap present, low 5 bits = bits per
  value) and whose low half ``nop`` is the number of words that follow for this row;
  then the bitmaps (MSB first; MDI bitmap 1 = missing, zeros bitmap 0 = zero), padded
  together to a whole word, then one unsigned n-bit integer per remaining point, padded.

Value = base + accuracy × integer; zero points are 0.0 and missing points are NaN.
The decoder is vectorised within each row (np.unpackbits + a dot product with powers of
two), so a 360×600 field decodes in a few tens of milliseconds.
"""

from __future__ import annotations

import numpy as np

__all__ = ["WgdosError", "decode_wgdos", "ibm_to_float"]


class WgdosError(ValueError):
    """The WGDOS stream is inconsistent (a corrupt or truncated field)."""


def ibm_to_float(words: np.ndarray) -> np.ndarray:
    """IBM System/360 single-precision floats (given as uint32 words) → float64.

    Bit 31 sign, bits 30–24 exponent (excess 64, base 16), bits 23–0 fraction f:
    value = (−1)^s · f/2²⁴ · 16^(e−64); 0 when f = 0 (IBM, *System/360 Principles of
    Operation*).
    """
    w = np.asarray(words, dtype=np.uint32).astype(np.int64)
    sign = np.where((w >> 31) & 1, -1.0, 1.0)
    exponent = ((w >> 24) & 0x7F) - 64
    fraction = (w & 0xFFFFFF).astype(float) / float(1 << 24)
    return sign * fraction * np.power(16.0, exponent.astype(float))


def _bits_of(words: np.ndarray) -> np.ndarray:
    """The bits of uint32 words, most significant bit of the first word first."""
    return np.unpackbits(np.ascontiguousarray(words, dtype=">u4").view(np.uint8))


def _decode_row(row_words: np.ndarray, ncols: int, nbits: int, has_mdi: bool, has_zero: bool,
                base: float, accuracy: float, row: int) -> np.ndarray:
    """Decode the bitmaps and packed integers of one row into ``ncols`` float64 values."""
    bits = _bits_of(row_words)
    offset = 0
    missing = np.zeros(ncols, dtype=bool)
    nonzero = np.ones(ncols, dtype=bool)
    if has_mdi:
        missing = bits[offset:offset + ncols].astype(bool)
        offset += ncols
    if has_zero:
        nonzero = bits[offset:offset + ncols].astype(bool)  # inverted: 0 means "value is zero"
        offset += ncols
    if offset > bits.size:
        raise WgdosError(f"row {row}: bitmaps need {offset} bits but the row has {bits.size}")
    bitmap_words = -(-offset // 32)
    present = nonzero & ~missing
    count = int(present.sum())
    data_words = -(-(count * nbits) // 32)
    if bitmap_words + data_words != row_words.size:
        raise WgdosError(
            f"row {row}: {bitmap_words} bitmap + {data_words} data words do not match its "
            f"declared {row_words.size} words"
        )
    values = np.zeros(ncols, dtype=float)
    if nbits > 0 and count > 0:
        start = bitmap_words * 32
        packed = bits[start:start + count * nbits].reshape(count, nbits).astype(np.int64)
        weights = np.left_shift(np.int64(1), np.arange(nbits - 1, -1, -1, dtype=np.int64))
        values[present] = base + accuracy * (packed @ weights).astype(float)
    else:
        values[present] = base
    values[missing] = np.nan
    return values


def decode_wgdos(words: np.ndarray, rows: int, cols: int) -> np.ndarray:
    """Decode a WGDOS stream (uint32 words, already in native order) to a (rows, cols) array.

    ``rows``/``cols`` are LBROW/LBNPT from the PP header; the stream's own sizes must agree.
    The stream may be shorter than the record (LBLREC pads to an even word count): its
    first word is trusted. Missing points come back as NaN. Raises :class:`WgdosError`.
    """
    w = np.asarray(words, dtype=np.uint32)
    if w.size < 3:
        raise WgdosError("WGDOS stream shorter than its 3-word header")
    total = int(w[0])
    if total < 3 or total > w.size:
        raise WgdosError(f"WGDOS length word says {total} words but the record holds {w.size}")
    precision = int(w[1].astype(np.int64)) - (1 << 32) if int(w[1]) >= 1 << 31 else int(w[1])
    if not -128 <= precision <= 127:
        raise WgdosError(f"implausible WGDOS precision {precision}")
    accuracy = 2.0 ** precision
    ncols, nrows = int(w[2]) >> 16, int(w[2]) & 0xFFFF
    if ncols != cols or nrows != rows:
        raise WgdosError(f"WGDOS grid {nrows}x{ncols} does not match the header's {rows}x{cols}")
    if 3 + 2 * rows > total:
        raise WgdosError(f"WGDOS stream of {total} words is too short for {rows} rows")
    out = np.empty((rows, cols), dtype=float)
    pos = 3
    for row in range(rows):
        if pos + 2 > total:
            raise WgdosError(f"WGDOS stream ends before row {row}")
        base = float(ibm_to_float(w[pos:pos + 1])[0])
        flags, nop = int(w[pos + 1]) >> 16, int(w[pos + 1]) & 0xFFFF
        pos += 2
        if pos + nop > total:
            raise WgdosError(f"row {row} declares {nop} words, past the end of the WGDOS stream")
        out[row] = _decode_row(w[pos:pos + nop], cols, flags & 0x1F, bool(flags & 0x20),
                               bool(flags & 0x80), base, accuracy, row)
        pos += nop
    return out
