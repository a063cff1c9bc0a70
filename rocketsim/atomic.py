"""Atomic file writes: an interrupted run never leaves a half-written file (docs/outputs.md).

Every writer goes through :func:`atomic_open`: the content is written to a temporary file
in the target's own folder (so the final rename never crosses a file system), flushed and
fsynced, then moved over the target with :func:`os.replace`, which is atomic on POSIX and
Windows. If anything fails before the rename, the temporary file is removed and the
target is left exactly as it was (absent, or its previous content). An OS error while
writing (a full disk, a read-only folder) is re-raised naming the target file.
"""

from __future__ import annotations

import errno
import io
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

#: Permission bits of a newly created file (a replaced file keeps its own).
NEW_FILE_MODE = 0o644

_MODES = {"w": "w", "wt": "w", "wb": "wb"}


def _fsync_dir(folder: Path) -> None:
    """Make the rename durable (POSIX); silently skipped where folders cannot be opened."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextmanager
def atomic_open(path: str | os.PathLike[str], mode: str = "w", encoding: str = "utf-8") -> Iterator[IO[Any]]:
    """Open ``path`` for writing so that it appears complete or not at all.

    ``mode`` is ``"w"`` (text, ``encoding``, ``\\n`` line ends) or ``"wb"`` (bytes). The
    file object writes to a temporary sibling ``.<name>.<random>.tmp``; on a clean exit
    it is fsynced and renamed over ``path``; on an exception it is deleted and the
    exception propagates.
    """
    if mode not in _MODES:
        raise ValueError(f"atomic_open: mode must be 'w' or 'wb', got {mode!r}")
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    try:
        file_mode = target.stat().st_mode & 0o7777
    except FileNotFoundError:
        file_mode = NEW_FILE_MODE
    try:
        fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise _naming(exc, target) from exc
    tmp = Path(tmp_name)
    handle: IO[Any] | None = None
    try:
        if _MODES[mode] == "wb":
            handle = os.fdopen(fd, "wb")
        else:
            handle = os.fdopen(fd, "w", encoding=encoding, newline="\n")
        with handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, file_mode)
        os.replace(tmp, target)
    except BaseException as exc:
        if handle is None:  # fdopen failed: the raw descriptor is still ours to close
            os.close(fd)
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and not isinstance(exc, BrokenPipeError):
            raise _naming(exc, target) from exc
        raise
    _fsync_dir(folder)


def _naming(exc: OSError, target: Path) -> OSError:
    """``exc`` naming the file being written (a full disk's ENOSPC from ``write`` names
    none, or names the temporary file), so the CLI's exit-2 line says which output failed."""
    if exc.filename == str(target):
        return exc
    return OSError(exc.errno, exc.strerror or str(exc), str(target))  # same subclass for the errno


def atomic_write_text(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "w", encoding=encoding) as f:
        f.write(text)
    return Path(path)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "wb") as f:
        f.write(data)
    return Path(path)


def atomic_create_text(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically as a NEW file; returns the path.

    Unlike :func:`atomic_write_text`, which replaces the target, the last step is a hard
    link from the complete temporary sibling, which fails with :class:`FileExistsError` if
    ``path`` exists, so a file that appears meanwhile is not overwritten either. Where the
    file system has no hard links it falls back to an existence check and a rename.
    """
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", encoding=encoding, newline="\n") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, NEW_FILE_MODE)
        try:
            os.link(tmp, target)
        except FileExistsError:
            raise
        except OSError:  # no hard links on this file system
            if target.exists():
                raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), str(target)) from None
            os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    _fsync_dir(folder)
    return target
