"""``runs.csv`` on disk: ordered appends, reading back for ``--resume``, the final reorder.

Shared by the local runner (:mod:`rocketsim.monte.runner`) and the Dask one
(:mod:`rocketsim.monte.cluster`), so both write the same bytes.

* Rows are CSV lines written with :func:`csv_line`; a row counts as complete only when its
  bytes are exactly what :func:`csv_line` writes for its fields (so it ends in a newline
  and no quote is left open: a quoted reason may hold a newline), it has the header's
  field count, an integer index in 0…n−1 not seen before, and the run's seed. Anything
  else (a line cut short by a hard kill) is ignored and that run is flown again.
* On resume the file is first cut back to the end of its last complete row
  (:attr:`RunsScan.end`) and only then appended to. Appending after a cut line instead
  would glue the cut onto the next row, or turn ``…,1234.5`` (cut from ``1234.5678``)
  into a "complete" row whose first copy wins over the re-flown one.
* Nothing here holds every row: :func:`scan_runs` keeps a boolean mask of the finished
  indices, :func:`rewrite_in_order` keeps two integer offsets per run and copies the
  rows' bytes into index order (one seek per row), so ``--resume`` works at any ``-n``.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import IO, NamedTuple

import numpy as np

from rocketsim.errors import InputError
from rocketsim.atomic import atomic_open


def csv_line(fields: Sequence[str]) -> str:
    """One runs.csv line (``\\n`` terminated), quoting as the csv module does."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(fields)
    return buf.getvalue()


def _file_rows(handle: IO[bytes]) -> Iterator[tuple[list[str], int, int, bool]]:
    """Every CSV record of a binary file: (fields, start byte, end byte, written whole),
    where "written whole" means its bytes are exactly :func:`csv_line` of its fields."""
    pos = [0]
    raw_lines: list[bytes] = []

    def lines() -> Iterator[str]:
        for raw in handle:
            pos[0] += len(raw)
            raw_lines.append(raw)
            yield raw.decode("utf-8", errors="replace")

    reader = csv.reader(lines())
    while True:
        start = pos[0]
        try:
            fields = next(reader)
        except StopIteration:
            return
        except csv.Error:  # a quote left open by a cut line: nothing after it is usable
            return
        raw = b"".join(raw_lines)
        raw_lines.clear()
        yield fields, start, pos[0], raw == csv_line(fields).encode("utf-8")


def complete_rows(path: str | os.PathLike[str], columns: Sequence[str], seed: int | None,
                  n: int) -> Iterator[tuple[int, list[str], int, int]]:
    """The complete rows of ``path`` in file order: (index, fields, start byte, end byte).

    A missing or empty file yields nothing; another header, or a row with another seed
    than ``seed`` (or than the first row's when ``seed`` is None), is an
    :class:`InputError`. Duplicates after the first occurrence are skipped. The
    generator's return value (``StopIteration.value``) is the byte offset just after the
    last complete row (after the header when there is none; 0 for a missing file).
    """
    try:
        handle = open(path, "rb")
    except FileNotFoundError:
        return 0
    i_seed = list(columns).index("seed")
    seen = np.zeros(n, dtype=bool)
    with handle:
        rows = _file_rows(handle)
        header = next(rows, None)
        if header is None:
            return 0
        if tuple(header[0]) != tuple(columns):
            raise InputError.single(str(path), "", "was written for another mission layout (its columns differ); "
                                    "remove it or run without --resume")
        last_end = header[2]
        for fields, start, end, complete in rows:
            if not complete or len(fields) != len(columns):
                continue
            try:
                index, row_seed = int(fields[0]), int(fields[i_seed])
            except ValueError:
                continue
            if seed is None:
                seed = row_seed
            if row_seed != seed:
                raise InputError.single(str(path), "", f"was made with seed {row_seed}, not {seed}; "
                                        "resume with the same --seed or run without --resume")
            if 0 <= index < n and not seen[index]:
                seen[index] = True
                last_end = end
                yield index, fields, start, end
    return last_end


def read_runs(path: Path, columns: Sequence[str], seed: int | None, n: int) -> tuple[int | None, dict[int, list[str]]]:
    """The complete rows of an existing runs.csv (for ``--resume``) and its seed (every row in memory)."""
    rows: dict[int, list[str]] = {}
    i_seed = list(columns).index("seed")
    for index, fields, _, _ in complete_rows(path, columns, seed, n):
        rows[index] = fields
        if seed is None:
            seed = int(fields[i_seed])
    return seed, rows


def file_seed(path: Path, columns: Sequence[str], n: int) -> int | None:
    """The seed of an existing runs.csv's first complete row (None if it has none)."""
    i_seed = list(columns).index("seed")
    for _, fields, _, _ in complete_rows(path, columns, None, n):
        return int(fields[i_seed])
    return None


class RunsScan(NamedTuple):
    """What an existing runs.csv holds: a boolean mask of the finished runs (of n), how
    many of them failed, and the byte offset just after its last complete row."""

    done: np.ndarray
    failed: int
    end: int


def scan_runs(path: Path, columns: Sequence[str], seed: int | None, n: int) -> RunsScan:
    """Which runs an existing runs.csv already holds, without keeping the rows."""
    done = np.zeros(n, dtype=bool)
    failed = 0
    i_status = list(columns).index("status")
    rows = complete_rows(path, columns, seed, n)
    while True:
        try:
            index, fields, _, _ = next(rows)
        except StopIteration as stop:
            return RunsScan(done, failed, int(stop.value))
        done[index] = True
        failed += fields[i_status] != "ok"


def _last_complete_end(path: Path, columns: Sequence[str]) -> int:
    """The byte offset just after the last row written whole with the header's field count."""
    end = 0
    with open(path, "rb") as handle:
        for fields, _, stop, whole in _file_rows(handle):
            if whole and (end == 0 or len(fields) == len(columns)):
                end = stop
    return end


def open_for_append(path: Path, columns: Sequence[str], appending: bool, end: int | None = None) -> IO[str]:
    """Open runs.csv to add rows: a fresh file with its header, or (``appending``) the old
    one for resume, first cut back to ``end`` bytes (:attr:`RunsScan.end`; scanned here
    when not given) so that nothing a hard kill left half-written stays in the file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if appending:
        if end is None:
            end = _last_complete_end(path, columns)
        with open(path, "r+b") as f:
            f.truncate(end)
        return open(path, "a", newline="", encoding="utf-8")
    handle = open(path, "w", newline="", encoding="utf-8")
    handle.write(csv_line(columns))
    return handle


def rewrite_in_order(path: Path, columns: Sequence[str], seed: int, n: int) -> None:
    """Rewrite runs.csv (atomically) as header + rows 0…n−1 in index order, dropping junk.

    Every run must be present. The result is byte for byte the file an uninterrupted run
    writes.
    """
    start = np.full(n, -1, dtype=np.int64)
    end = np.zeros(n, dtype=np.int64)
    for index, _, s, e in complete_rows(path, columns, seed, n):
        start[index], end[index] = s, e
    missing = np.flatnonzero(start < 0)
    if len(missing):
        raise RuntimeError(f"{path}: runs {missing[:5].tolist()} missing after the run; nothing rewritten")
    with open(path, "rb") as src, atomic_open(path, "wb") as dst:
        dst.write(csv_line(columns).encode("utf-8"))
        for i in range(n):
            src.seek(int(start[i]))
            dst.write(src.read(int(end[i] - start[i])))


class OrderedWriter:
    """Appends batches of rows in the order of their keys, buffering early arrivals.

    ``keys`` is the order the batches must be written in (run indices for the local
    runner, chunk numbers for the cluster one); :meth:`add` takes a key and its rows.
    """

    def __init__(self, handle: IO[str], keys: Sequence[int]) -> None:
        self.handle = handle
        self.keys = list(keys)
        self.next = 0
        self.buffer: dict[int, list[list[str]]] = {}

    @property
    def written(self) -> int:
        """How many keys have been written in order so far."""
        return self.next

    def add(self, key: int, rows: list[list[str]]) -> None:
        self.buffer[key] = rows
        while self.next < len(self.keys) and self.keys[self.next] in self.buffer:
            self.handle.write("".join(csv_line(r) for r in self.buffer.pop(self.keys[self.next])))
            self.next += 1
        self.handle.flush()

    def drain(self) -> None:
        """Write whatever is still buffered (out of order) after an interruption."""
        for key in sorted(self.buffer):
            self.handle.write("".join(csv_line(r) for r in self.buffer[key]))
        self.buffer.clear()
        self.handle.flush()
