"""Draw a command's figures in a forked helper process that imports matplotlib meanwhile.

A warm ``rocketsim fly`` spends about 0.5 s importing matplotlib (and its 3-D toolkit) and
about 0.4 s waking the compiled kernel; a 500-run ``monte`` spends as long again drawing
its four figures. Forking a helper before the work starts lets the import overlap the
flying on the machine's other core (the targets: a warm ``fly`` process in ≤ 1.5 s, a
500-run ``monte`` in ≤ 3 s; ``benchmarks/bench_fly.py`` measures the first). The folder
writers (:func:`rocketsim.output.fly_folder.write_fly_outputs`, the Monte Carlo's and the
delivery's) take a started worker; without one they draw in their own process. The
parent later sends the work down a pipe as jobs: each is
``(function, args)``, a module-level function that writes one file atomically, pickled
with its arguments. ``first`` jobs run in the helper; ``also`` jobs run at the same time in
a second process forked from the helper once matplotlib is imported (two figures at once on
two cores); ``then`` jobs run after both. If fork is unavailable, or anything fails, the
parent runs every job itself, so a problem shows up exactly as it would without the helper.
The helper never prints: it leaves with ``os._exit``.

The payload is sent with its length first: processes the parent forks later (the Monte
Carlo workers) inherit the pipe's write end, so the helper cannot wait for end-of-file.
"""

from __future__ import annotations

import importlib
import os
import pickle
import signal
import struct
import threading
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType

Job = tuple  # (function, args): a picklable module-level function writing one file

#: What the helper imports while the parent works: ``fly``'s figures (the Monte Carlo
#: names its own, :data:`rocketsim.monte.files.MONTE_FIGURES`).
FLY_FIGURES = ("rocketsim.output.plots", "rocketsim.output.flight_plot", "rocketsim.output.flight_files")

_HEADER = struct.Struct("<Q")  # payload length, bytes


def _run(jobs: Sequence[Job]) -> None:
    for function, args in jobs:
        function(*args)


def _read_exactly(fd: int, size: int) -> bytes | None:
    chunks, left = [], size
    while left:
        chunk = os.read(fd, min(left, 1 << 20))
        if not chunk:
            return None  # the parent closed the pipe without sending (it failed, or had nothing)
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _child(read_fd: int, preload: Sequence[str]) -> None:
    code = 1
    try:
        for module in preload:  # the slow imports, done while the parent works
            importlib.import_module(module)
        header = _read_exactly(read_fd, _HEADER.size)
        if header is None:
            code = 0
        else:
            data = _read_exactly(read_fd, _HEADER.unpack(header)[0])
            first, also, then = pickle.loads(data)
            pid = os.fork() if also else None
            if pid == 0:
                status = 1
                try:
                    _run(also)
                    status = 0
                finally:
                    os._exit(status)
            try:
                _run(first)
            finally:  # never leave the second process running on: the parent may redo its work
                ok = pid is None or os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == 0
            if ok:
                _run(then)
            code = 0 if ok else 1
    except BaseException:  # noqa: BLE001 - any failure: the parent redoes the work and reports it
        code = 1
    finally:
        os._exit(code)


class PlotWorker:
    """Context manager forking the helper; ``preload``: the modules it imports at once.

    ``run(first, also, then)`` has the helper run the jobs (or waits for what ``submit``
    sent); ``worker.write(result, path, target)`` is ``fly``'s ``PlotWriter`` for
    ``trajectory.png``.
    """

    def __init__(self, preload: Sequence[str] = FLY_FIGURES) -> None:
        self._preload = tuple(preload)
        self._pid: int | None = None
        self._write_fd: int | None = None
        self._submitted: tuple | None = None
        self._sender: threading.Thread | None = None
        self._sent = False  # the payload went down the pipe

    def __enter__(self) -> "PlotWorker":
        if hasattr(os, "fork"):
            read_fd, write_fd = os.pipe()
            pid = os.fork()
            if pid == 0:
                os.close(write_fd)
                _child(read_fd, self._preload)
            os.close(read_fd)
            self._pid, self._write_fd = pid, write_fd
        return self

    def submit(self, first: Sequence[Job], also: Sequence[Job] = (), then: Sequence[Job] = ()) -> None:
        """Send the jobs to the helper without waiting for them (see :meth:`run`)."""
        self._submitted = (tuple(first), tuple(also), tuple(then))
        if self._pid is None or self._write_fd is None:
            return
        try:
            payload = pickle.dumps(self._submitted, protocol=pickle.HIGHEST_PROTOCOL)
        except (pickle.PicklingError, TypeError, AttributeError):
            return  # the helper gets nothing and exits; run() then does the work here
        fd, self._write_fd = self._write_fd, None
        self._sent = True

        def send() -> None:
            try:
                with os.fdopen(fd, "wb") as pipe:
                    pipe.write(_HEADER.pack(len(payload)) + payload)
            except OSError:
                pass

        # A big payload fills the pipe until the helper reads it: a thread waits for that.
        self._sender = threading.Thread(target=send, daemon=True)
        self._sender.start()

    def run(self, first: Sequence[Job] = (), also: Sequence[Job] = (), then: Sequence[Job] = ()) -> bool:
        """Have the helper run the jobs and wait for it (when :meth:`submit` already sent
        them, the arguments are ignored); run them here if the helper cannot. True when
        the helper did the work."""
        if self._submitted is None:
            self.submit(first, also, then)
        first, also, then = self._submitted
        if self._reap() and self._sent:
            return True
        _run(first)
        _run(also)
        _run(then)
        return False

    def submit_trajectory(self, result, path: Path, target: tuple[float, float] | None = None,
                          also: Sequence[Job] = (), then: Sequence[Job] = ()) -> None:
        """``fly``: send ``trajectory.png`` of ``result`` (and the other jobs) at once."""
        from rocketsim.output.flight_files import write_trajectory_png

        self.submit([(write_trajectory_png, (result, Path(path), target))], also, then)

    def write(self, result, path: Path, target: tuple[float, float] | None = None,
              also: Sequence[Job] = (), then: Sequence[Job] = ()) -> Path:
        """``fly``'s ``PlotWriter``: draw ``trajectory.png`` (and the ``also``/``then``
        jobs), or wait for what :meth:`submit_trajectory` sent."""
        if self._submitted is None:
            self.submit_trajectory(result, path, target, also, then)
        self.run()
        return Path(path)

    def _reap(self) -> bool:
        if self._sender is not None:
            self._sender.join()
            self._sender = None
        if self._write_fd is not None:
            os.close(self._write_fd)
            self._write_fd = None
        if self._pid is None:
            return False
        _, status = os.waitpid(self._pid, 0)
        self._pid = None
        return os.waitstatus_to_exitcode(status) == 0

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        if self._pid is not None and not self._sent:
            # Nothing was handed over (the command failed first, or had no figures): stop
            # the helper rather than wait for it (a forked worker may hold the pipe open).
            try:
                os.kill(self._pid, signal.SIGKILL)
            except OSError:
                pass
        self._reap()
