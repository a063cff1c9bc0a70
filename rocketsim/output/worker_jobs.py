"""The jobs a plot worker's processes run, and the link between its two processes.

A job is ``(function, args)``: a module-level function that writes one file atomically,
pickled with its arguments (:mod:`rocketsim.output.plot_worker` sends them down pipes).
A :class:`SplitJob` is one file drawn by both of the worker's processes at once: its
``lead`` runs in the helper and hands a part over the :class:`Link` to its ``rest``,
which runs in the second process and writes the file; ``whole`` writes the same file
alone, where there is no helper. :data:`LINK` stands in a job's arguments for the
process's end of the link.
"""

from __future__ import annotations

import os
import pickle
import struct
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

Job = tuple  # (function, args): a picklable module-level function writing one file

HEADER = struct.Struct("<Q")  # a message's length in bytes, before its pickle


class _LinkSlot:
    """Stands in a job's arguments for the process's end of the link (:data:`LINK`);
    pickled by name, so it arrives as the same object."""

    def __reduce__(self) -> str:
        return "LINK"

    def __repr__(self) -> str:
        return "LINK"


LINK = _LinkSlot()


@dataclass(frozen=True)
class SplitJob:
    """One file drawn by both processes at once (module docstring)."""

    lead: Job
    rest: Job
    whole: Job


def read_exactly(fd: int, size: int) -> bytes | None:
    """``size`` bytes from ``fd``, or None when it ends first (the writer closed it)."""
    chunks, left = [], size
    while left:
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            return None
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def receive(fd: int) -> Any | None:
    """The value sent down ``fd`` (length, then pickle), or None if none was sent."""
    header = read_exactly(fd, HEADER.size)
    if header is None:
        return None
    payload = read_exactly(fd, HEADER.unpack(header)[0])
    return None if payload is None else pickle.loads(payload)


def message(value: Any) -> bytes:
    """``value`` as one message: its pickle's length, then the pickle."""
    payload = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
    return HEADER.pack(len(payload)) + payload


class Link:
    """The writing or the reading end of a pipe between two of the worker's processes: the
    parent's jobs to the helper and to its second process, and the helper's parts to the
    second process."""

    def __init__(self, fd: int) -> None:
        self._fd: int | None = fd
        self._sender: threading.Thread | None = None

    def send(self, value: Any) -> None:
        """Hand ``value`` to the other process (:meth:`send_message`)."""
        self.send_message(message(value))

    def send_message(self, data: bytes) -> None:
        """Write one :func:`message` without waiting for the other process to read it: a
        figure's pixels or a job list fill the pipe many times over, and the writer has its
        own work meanwhile (a thread writes; the write waits outside the interpreter's
        lock). The end is closed once written."""
        fd = self._fd
        if fd is None:
            raise RuntimeError("this end of the link is closed")
        self._fd = None

        def write() -> None:
            try:
                with os.fdopen(fd, "wb") as pipe:
                    pipe.write(data)
            except OSError:
                pass  # the reader is gone: it fails its job, and the parent redoes it

        self._sender = threading.Thread(target=write, daemon=True)
        self._sender.start()

    def receive(self) -> Any | None:
        """The value the other process sent, or None if it closed its end first."""
        if self._fd is None:
            return None
        return receive(self._fd)

    def close(self) -> None:
        """Finish sending and close this end (the reader then sees the end)."""
        if self._sender is not None:
            self._sender.join()
            self._sender = None
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


def run_jobs(jobs: Sequence[Job], link: Link | None = None) -> None:
    """Run ``jobs`` in order, ``link`` in place of :data:`LINK` in their arguments."""
    for function, args in jobs:
        function(*(link if a is LINK else a for a in args))


def plan(first: Sequence[Job | SplitJob], also: Sequence[Job | SplitJob],
         then: Sequence[Job]) -> tuple[tuple[tuple, tuple, tuple], tuple]:
    """The jobs for the helper (its own, its second process's, and those after both) and
    the jobs that do the same work in one process. A split job's lead goes first in the
    helper, before the helper's own jobs, so that its part is ready when the second
    process wants it."""
    leads, helper, second, serial = [], [], [], []
    for jobs, own in ((first, helper), (also, second)):
        for job in jobs:
            if isinstance(job, SplitJob):
                leads.append(job.lead)
                second.append(job.rest)
                serial.append(job.whole)
            else:
                own.append(job)
                serial.append(job)
    serial.extend(then)
    return (tuple(leads + helper), tuple(second), tuple(then)), tuple(serial)
