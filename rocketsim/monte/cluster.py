"""Monte Carlo runs on a Dask cluster: 10⁵–10⁶ runs with bounded client memory (docs/monte-carlo.md).

The rows are the local runner's: :class:`rocketsim.monte.runner.RunJob` flies them and
:mod:`rocketsim.monte.runsfile` writes them, so ``runs.csv`` is byte for byte the file
``run_monte_carlo`` writes for the same mission, model, seed and n, whatever the cluster
size or chunk size (run i's numbers depend only on (seed, i)).

* ``scheduler``: ``"local"`` / ``"local:N"`` starts a :class:`distributed.LocalCluster` of
  N single-threaded worker processes here (default 2); anything else is a scheduler
  address (``tcp://host:8786``) of a running cluster (``dask scheduler`` + ``dask worker``,
  dask-jobqueue, Kubernetes), or an existing ``distributed.Client``.
* The job (prepared mission with its derived tables, uncertainty model, seed; ~50 kB)
  goes to the cluster once, as the result of one small task that every chunk depends on:
  a worker fetches it from a peer when it first needs it and keeps it in memory, and the
  chunks get a reference, not a pickle. Not ``client.scatter``: scattered data dies with
  the workers holding it ("lost scattered data, which can't be recovered"), a task's
  result is recomputed by the scheduler. The flight kernel is numba-compiled (or loaded
  from numba's cache) once per worker process, on its first run, and stays loaded.
* Runs go out in chunks of ``chunk_size`` (default :data:`DEFAULT_CHUNK`). At most
  ``max_in_flight`` chunks beyond the first unwritten one are submitted, so the reorder
  buffer and the futures the client holds are bounded, not proportional to n.
* Chunks are written in index order as they finish and flushed. A lost worker's chunks
  are re-run by the scheduler (``retries``); if the scheduler connection drops, or a
  chunk keeps failing, or the caller interrupts, every finished chunk (buffered ones
  too) is on disk and :class:`ClusterError` (or the interruption) propagates;
  ``resume=True`` then flies only the missing runs and rewrites the file in index order
  (after checking the run's settings against its sidecar, :mod:`rocketsim.monte.runmeta`).
* Dask is imported only here, when this runner is used.
"""

from __future__ import annotations

import logging
import math
import os
import re
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rocketsim.errors import InputError, RocketsimError
from rocketsim.flight.fly import PreparedMission
from rocketsim.monte.runner import Progress, RunJob, StreamedRuns, plan_runs
from rocketsim.monte.runsfile import OrderedWriter, open_for_append, rewrite_in_order
from rocketsim.monte.uncertainty import UncertaintyModel

#: Runs per task: a few hundred keeps the scheduler's per-task cost (~1 ms) far below a
#: chunk's flying time (~4 ms a run).
DEFAULT_CHUNK = 200
#: Local cluster size for ``"local"`` without ``:N``.
DEFAULT_LOCAL_WORKERS = 2
#: How often the scheduler re-runs a chunk whose worker died (on top of Dask's own
#: ``allowed-failures``) before the run stops.
RETRIES = 3
INSTALL_HINT = "pip install 'rocketsim[cluster]'"


class ClusterError(RocketsimError):
    """The cluster was lost mid-run (scheduler connection dropped, a chunk kept failing).
    Every finished run is in runs.csv; ``resume=True`` continues."""


def import_distributed():
    """``distributed``, or an :class:`InputError` saying how to install it."""
    try:
        import distributed
    except ImportError:
        raise InputError.single("--scheduler", "", f"needs Dask distributed, which is not installed: {INSTALL_HINT}") from None
    return distributed


#: A Dask scheduler address: an optional protocol, a host, and a port (Dask needs the port).
_ADDRESS = re.compile(r"^(?:(?P<proto>[a-z][a-z0-9+.-]*)://)?(?P<host>\[[0-9A-Fa-f:.]+\]|[^\s/:\[\]]+):(?P<port>\d{1,5})/?$")
_PROTOCOLS = {"tcp", "tls", "ucx", "ws", "wss"}


def parse_scheduler(text: str) -> tuple[str, Any]:
    """``("local", N)`` for ``local`` / ``local:N``, else ``("address", text)`` for a
    well-formed ``[PROTOCOL://]HOST:PORT``; an InputError naming --scheduler otherwise
    (checked before any work, so a typo is one line, not a connection timeout)."""
    given, text = text, text.strip()
    if text == "local" or text.startswith("local:"):
        count = text.partition(":")[2] or str(DEFAULT_LOCAL_WORKERS)
        if not count.isdigit() or int(count) < 1:
            raise InputError.single("--scheduler", "", f"'local:N' needs a worker count N >= 1, got {text!r}")
        return "local", int(count)
    if not text:
        raise InputError.single("--scheduler", "", "is empty; give tcp://HOST:PORT or local[:N]")
    match = _ADDRESS.match(text)
    if match is None or not 1 <= int(match["port"]) <= 65535 or (match["proto"] or "tcp") not in _PROTOCOLS:
        raise InputError.single("command line", "--scheduler",
                                f"expected tcp://HOST:PORT (a Dask scheduler's address) or local:N, got {given!r}")
    return "address", text


@contextmanager
def connect(scheduler: Any, timeout_s: float = 30.0) -> Iterator[Any]:
    """A ``distributed.Client`` for ``scheduler`` (see the module docstring), closed on
    exit unless the caller passed their own client."""
    distributed = import_distributed()
    if isinstance(scheduler, distributed.Client):
        yield scheduler
        return
    kind, value = parse_scheduler(str(scheduler))
    cluster = None
    try:
        if kind == "local":
            cluster = distributed.LocalCluster(n_workers=value, threads_per_worker=1, processes=True,
                                               dashboard_address=None, silence_logs=logging.ERROR)
            client = distributed.Client(cluster)
        else:
            client = distributed.Client(value, timeout=timeout_s)
    except (OSError, TimeoutError) as exc:
        if cluster is not None:
            cluster.close()
        raise InputError.single("--scheduler", "", f"cannot connect to the Dask scheduler {value}: {exc}") from None
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _job(job: RunJob) -> RunJob:
    """The task whose result every chunk depends on: the job itself."""
    return job


def _run_chunk(job: RunJob, indices: list[int]) -> list[list[str]]:
    """The task: fly a chunk on a worker (module level, so workers import it by name)."""
    return [row for _, row in job.run_chunk(indices)]


class _Window:
    """Chunks submitted so far, never more than ``limit`` past the first unwritten one."""

    def __init__(self, client, job_ref, todo: np.ndarray, size: int, limit: int, pending) -> None:
        self.client, self.job_ref, self.todo, self.size, self.limit = client, job_ref, todo, size, limit
        self.count = math.ceil(len(todo) / size)
        self.submitted = 0
        self.pending = pending  # distributed.as_completed
        self.live: dict[str, tuple[int, Any]] = {}  # key -> (chunk number, future)
        self.token = uuid.uuid4().hex[:12]

    def fill(self, written: int) -> None:
        while self.submitted < self.count and self.submitted < written + self.limit:
            k = self.submitted
            indices = self.todo[k * self.size : (k + 1) * self.size].tolist()
            future = self.client.submit(_run_chunk, self.job_ref, indices, key=f"rocketsim-monte-{self.token}-{k}",
                                        pure=False, retries=RETRIES)
            self.live[future.key] = (k, future)
            self.pending.add(future)
            self.submitted += 1


def _cancel_quietly(client, futures) -> None:
    try:
        client.cancel(list(futures))
    except Exception:  # noqa: BLE001 - the connection may be gone already; nothing left to save
        pass


@dataclass
class _Tally:
    """Runs finished and failed so far (those read back on resume included)."""

    n: int
    resumed: int
    failed: int
    finished: int = 0
    start: float = field(default_factory=time.perf_counter)

    def __post_init__(self) -> None:
        self.finished = self.resumed

    def add(self, rows: list[list[str]]) -> None:
        self.finished += len(rows)
        self.failed += sum(r[2] != "ok" for r in rows)

    def progress(self) -> Progress:
        return Progress(self.finished, self.n, self.failed, self.resumed, time.perf_counter() - self.start)


def _open_window(client, job: RunJob, todo: np.ndarray, size: int, max_in_flight: int | None) -> _Window:
    """Ship the job to the cluster once (a task every chunk depends on) and an empty window."""
    distributed = import_distributed()
    threads = sum(client.nthreads().values()) or 1
    limit = max_in_flight or max(8, 4 * threads)
    job_ref = client.submit(_job, job, key=f"rocketsim-monte-job-{uuid.uuid4().hex[:12]}", pure=False, retries=RETRIES)
    return _Window(client, job_ref, todo, size, limit, distributed.as_completed())


def _write_as_completed(client, window: _Window, writer: OrderedWriter, tally: _Tally, path: Path,
                        progress: Callable[[Progress], None] | None) -> None:
    """Submit the chunks (never more than the window ahead) and write each as it completes,
    in chunk order. On any failure or interruption the buffered chunks are written too,
    the chunks still running are cancelled, and the exception (a task or connection
    failure as :class:`ClusterError`) propagates."""
    try:
        window.fill(0)
        for future in window.pending:
            k, _ = window.live.pop(future.key)
            try:
                rows = future.result()
            except Exception as exc:  # noqa: BLE001 - any task or connection failure
                raise ClusterError(f"the Dask cluster failed after {tally.finished} of {tally.n} runs "
                                   f"({type(exc).__name__}: {exc}); the finished runs are in {path}") from exc
            future.release()
            writer.add(k, rows)
            tally.add(rows)
            if progress is not None:
                progress(tally.progress())
            window.fill(writer.written)
    except BaseException:
        writer.drain()
        _cancel_quietly(client, [f for _, f in window.live.values()])
        raise


def run_monte_carlo_cluster(
    prepared: PreparedMission,
    model: UncertaintyModel,
    *,
    n: int,
    seed: int,
    runs_csv: str | os.PathLike[str],
    scheduler: Any = "local",
    ballistic_failure: bool = False,
    resume: bool = False,
    chunk_size: int | None = None,
    max_in_flight: int | None = None,
    progress: Callable[[Progress], None] | None = None,
) -> StreamedRuns:
    """Fly runs 0…n−1 on a Dask cluster, streaming ``runs_csv``; the rows stay on disk.

    Same arguments and the same file as :func:`rocketsim.monte.runner.run_monte_carlo`,
    plus ``scheduler``, ``chunk_size`` (runs per task) and ``max_in_flight`` (chunks
    submitted ahead of the first unwritten one; default 4 per worker thread, at least 8).
    """
    if chunk_size is not None and chunk_size < 1:
        raise InputError.single("--chunk-size", "", f"must be >= 1, got {chunk_size}")
    import_distributed()  # the install hint before any work
    plan = plan_runs(prepared, model, n, seed, runs_csv, ballistic_failure, resume)
    tally = _Tally(n, plan.resumed, plan.failed)
    with connect(scheduler) as client:
        window = _open_window(client, plan.job, np.flatnonzero(~plan.done), chunk_size or DEFAULT_CHUNK, max_in_flight)
        with open_for_append(plan.path, plan.columns, appending=plan.resumed > 0, end=plan.end) as handle:
            _write_as_completed(client, window, OrderedWriter(handle, range(window.count)), tally, plan.path, progress)
    if plan.resumed:
        rewrite_in_order(plan.path, plan.columns, seed, n)
    return StreamedRuns(plan.columns, plan.legs, n, seed, plan.nominal, plan.path, plan.resumed, tally.failed)
