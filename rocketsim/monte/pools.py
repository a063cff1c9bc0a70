"""The process pools that fly a Monte Carlo's chunks of runs: one process, or forked
workers reading a task queue (Linux/macOS ``fork``: the prepared mission and its tables are
inherited, not pickled). Both hand back each chunk's CSV rows as it finishes, so the caller
streams them to ``runs.csv``; both defer or stop on Ctrl-C without recording an
interruption as a failed run (:func:`interrupted_by`).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import signal
import time
from collections.abc import Iterator, Sequence
from typing import Any, Protocol


class RunJob(Protocol):
    """What a pool runs: ``run(index)`` flies run ``index`` and returns its row (the Monte
    Carlo's :class:`rocketsim.monte.runner.RunJob`, the guide's motor job)."""

    def run(self, index: int) -> Any: ...


def chunk_indices(indices: Sequence[int], jobs: int, chunk_size: int | None) -> list[list[int]]:
    size = chunk_size or max(1, min(25, len(indices) // (jobs * 8) or 1))
    return [list(indices[k : k + size]) for k in range(0, len(indices), size)]


#: Seconds the workers get, once told to stop, to send the runs they finished and exit
#: (each finishes at most the run it is flying) before they are terminated.
STOP_GRACE_S = 10.0

Batch = list[tuple[int, list[str]]]


def _worker(job: RunJob, tasks, results, stop) -> None:  # runs in a forked child
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops us
    while not stop.is_set():
        chunk = tasks.get()
        if chunk is None:
            return
        batch: Batch = []
        for index in chunk:
            if stop.is_set():  # told to stop: send what is finished, leave the rest
                break
            batch.append((int(index), job.run(int(index))))
        results.put(batch)


def interrupted_by(exc: BaseException) -> bool:
    """True when ``exc`` is, or was caused by, a Ctrl-C.

    A KeyboardInterrupt raised while the compiled kernel runs reaches Python as a
    ``SystemError: CPUDispatcher(...) returned a result with an exception set`` whose cause
    is the KeyboardInterrupt (CPython's ``_Py_CheckFunctionResult`` chains it). Such an
    error is an interruption, never a failed run.
    """
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__  # type: ignore[assignment]
    return False


class DeferredInterrupt:
    """While active (main thread only), the first Ctrl-C only sets :attr:`hit`; the run being
    flown finishes and the caller stops before the next one. A second Ctrl-C raises at once.

    The serial runner flies in this process: a KeyboardInterrupt raised inside the numba
    kernel would surface as a SystemError, be recorded as that run's failure and the runs
    would go on. Deferring it keeps every finished run whole and stops cleanly.
    """

    def __init__(self) -> None:
        self.hit = False
        self._previous = None
        self._installed = False

    def _handler(self, signum, frame) -> None:  # noqa: ANN001 - signal handler signature
        if self.hit:  # asked twice: stop now
            raise KeyboardInterrupt
        self.hit = True

    def __enter__(self) -> "DeferredInterrupt":
        import threading

        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handler)
            self._installed = True
        return self

    def __exit__(self, *exc_info) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False


class SerialPool:
    """The runs in this process, one chunk at a time (``jobs == 1``).

    Ctrl-C is deferred (:class:`DeferredInterrupt`): the run in flight finishes, its
    chunk's finished rows are yielded, and then KeyboardInterrupt is raised, so the caller
    writes every finished row and stops.
    """

    def __init__(self, job: RunJob, chunks: list[list[int]]) -> None:
        self.job, self.chunks = job, chunks

    def batches(self) -> Iterator[Batch]:
        with DeferredInterrupt() as interrupt:
            for chunk in self.chunks:
                batch: Batch = []
                for index in chunk:
                    batch.append((int(index), self.job.run(int(index))))
                    if interrupt.hit:
                        break
                if batch:
                    yield batch
                if interrupt.hit:
                    raise KeyboardInterrupt

    def stop(self) -> list[Batch]:
        return []


class ForkPool:
    """``jobs`` forked workers pulling chunks from a queue and sending rows back.

    :meth:`stop` is how the runs end early (Ctrl-C, a raising progress callback): the
    workers are told to stop, finish the run they are flying and send what they have;
    every batch that reaches the results queue is returned to be written. A worker still
    busy after :data:`STOP_GRACE_S` is terminated (what it had not sent is lost).
    """

    def __init__(self, job: RunJob, chunks: list[list[int]], jobs: int) -> None:
        ctx = mp.get_context("fork")
        self.count = len(chunks)
        self.tasks, self.results, self.halt = ctx.Queue(), ctx.Queue(), ctx.Event()
        for chunk in chunks:
            self.tasks.put(chunk)
        for _ in range(jobs):
            self.tasks.put(None)
        self.workers = [ctx.Process(target=_worker, args=(job, self.tasks, self.results, self.halt), daemon=True)
                        for _ in range(jobs)]
        self.closed = False
        for w in self.workers:
            w.start()

    def batches(self) -> Iterator[Batch]:
        for _ in range(self.count):
            while True:
                try:
                    batch = self.results.get(timeout=0.5)
                    break
                except queue.Empty:
                    if not any(w.is_alive() for w in self.workers):
                        raise RuntimeError("every worker process exited early") from None
            yield batch
        for w in self.workers:
            w.join(timeout=5.0)

    def stop(self) -> list[Batch]:
        """Stop the workers (if still running) and return the batches they sent meanwhile."""
        if self.closed:
            return []
        self.closed = True
        self.halt.set()
        late: list[Batch] = []
        try:
            deadline = time.monotonic() + STOP_GRACE_S
            # Keep reading while they exit: a worker whose results are still in its queue's
            # pipe buffer cannot exit until they are read.
            while any(w.is_alive() for w in self.workers) and time.monotonic() < deadline:
                try:
                    late.append(self.results.get(timeout=0.05))
                except queue.Empty:
                    pass
            if not any(w.is_alive() for w in self.workers):  # every sender is gone: each message is whole
                while True:
                    try:
                        late.append(self.results.get_nowait())
                    except queue.Empty:
                        break
        finally:  # also on a second Ctrl-C meanwhile; a terminated worker may leave half a message, read no more
            for w in self.workers:
                if w.is_alive():
                    w.terminate()
            for w in self.workers:
                w.join(timeout=5.0)
            for q in (self.tasks, self.results):
                q.close()
                q.cancel_join_thread()
        return late
