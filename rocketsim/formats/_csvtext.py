"""Line-numbered CSV rows for the text readers (atmosphere table, F214)."""

from __future__ import annotations

import csv


def data_lines(text: str) -> list[tuple[int, list[str]]]:
    """(1-based line number, stripped cells) of every line that is neither blank nor a
    ``#`` comment. Each line is one record (quoted newlines are not supported)."""
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        cells = next(csv.reader([line]), [])
        rows.append((number, [c.strip() for c in cells]))
    return rows
