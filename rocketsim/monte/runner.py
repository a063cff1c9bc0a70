"""Run the Monte Carlo flights in parallel processes and stream ``runs.csv`` (docs/monte-carlo.md).

* Run ``i`` draws from its own generator (:func:`rocketsim.monte.uncertainty.draw_run`), so
  a row depends only on (mission, model, seed, i): the file is the same for any ``jobs``
  and any chunking. Floats are written with ``repr`` (exact round trip).
* The parent flies the nominal flight first (warming the compiled kernel), then forks
  ``jobs`` workers (the 'fork' start method: workers inherit the prepared mission and the
  loaded kernel; nothing is pickled but the rows). Workers pull chunks of run indices from
  a queue and send rows back. A failed run (abort or exception) is a row with status
  ``failed`` and its reason; it never stops the others.
* Rows are written in index order as they arrive (a reorder buffer) and flushed. If the
  run is stopped (Ctrl-C, or the progress callback raises), the workers are told to stop
  and send what they finished; those rows, the ones still in the results queue and the
  ones still buffered are written too, the workers are gone, and the exception
  propagates: every finished run is on disk. With ``jobs == 1`` the runs fly in this
  process and Ctrl-C is deferred to the end of the run in flight (a KeyboardInterrupt inside
  the compiled kernel would otherwise surface as a ``SystemError`` and be recorded as a
  failed run); an interruption is never recorded as a failure (:func:`interrupted_by`).
* Every run records its settings in a sidecar beside the file
  (:mod:`rocketsim.monte.runmeta`); a resume with another model, flag or mission text
  is an :class:`InputError`.
* ``resume=True`` scans the existing file (a mask of the finished runs, not the rows),
  keeps its complete rows with the same seed and columns, runs only the missing indices, and finally rewrites the file (atomically) in
  index order, so it equals an uninterrupted run's file byte for byte.

The pieces a second engine needs are public: :class:`RunJob` (flies one run or a chunk
into rows), :func:`columns_for` / :func:`leg_names` (the layout) and
:mod:`rocketsim.monte.runsfile` (ordered appends, resume, reorder). The Dask runner
(:mod:`rocketsim.monte.cluster`) uses exactly these, so its rows are the same bytes.
"""

from __future__ import annotations

import csv
import math
import multiprocessing as mp
import os
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rocketsim.errors import InputError
from rocketsim.flight.fly import FlightResult, PreparedMission, fly
from rocketsim.monte.accumulate import column_prefix
from rocketsim.monte.runmeta import run_settings, start_run
from rocketsim.monte.uncertainty import RunDraw, UncertaintyModel, draw_run, motor_keys
from rocketsim.monte.runsfile import (  # csv_line and read_runs: public names kept here (see __all__)
    OrderedWriter, csv_line, open_for_append, read_runs, rewrite_in_order, scan_runs,
)
from rocketsim.monte.rowfields import N_LEG_FIELDS, leg_fields as _leg_fields, num as _num
from rocketsim.monte.pools import Batch, ForkPool, SerialPool, chunk_indices, interrupted_by  # noqa: F401 (interrupted_by re-exported)
from rocketsim.monte.wind import profile
from rocketsim.rocket.staging import leg_names as staging_leg_names

__all__ = ["COMMON_COLUMNS", "LEG_COLUMNS", "Progress", "RunJob", "StreamedRuns", "columns_for", "run_columns",
           "csv_line", "default_jobs", "leg_names", "read_runs", "run_monte_carlo"]

COMMON_COLUMNS: tuple[str, ...] = (
    "index", "seed", "status", "reason", "warnings",
    "cd_mult", "cna_mult", "cp_arm_mult", "thrust_mult", "drogue_mult", "main_mult",
    "declination_deg", "wind_east_pad_mps", "wind_north_pad_mps",
)
LEG_COLUMNS: tuple[str, ...] = (
    "apogee_time_s", "apogee_x_m", "apogee_y_m", "apogee_alt_m",
    "landing_time_s", "landing_x_m", "landing_y_m", "landing_distance_m",
    "landing_vertical_speed_mps", "max_opening_airspeed_mps",
)
assert len(LEG_COLUMNS) == N_LEG_FIELDS  # the columns and the fields rowfields writes


def leg_names(prepared: PreparedMission) -> tuple[str, ...]:
    """The legs a row reports: ``("main",)``, or each stage's name, top first, when staged
    (``("upper", "booster")`` for an unnamed two-stage rocket)."""
    return staging_leg_names(prepared.mission)


def extra_columns(prepared: PreparedMission) -> tuple[str, ...]:
    """Columns of the draws beyond the toolbox's, only when the mission has them: every
    motor's thrust multiplier when there are several motors, the motors that failed to light
    and the stages whose ejection charge failed when ``[monte]`` gives those probabilities
    (``;``-separated lists)."""
    settings = prepared.mission.monte or {}
    extra = []
    if len(motor_keys(prepared.mission)) > 1:
        extra.append("motor_thrust_mults")
    if float(settings.get("ignition_failure") or 0.0) > 0.0:
        extra.append("unlit_motors")
    if float(settings.get("ejection_failure") or 0.0) > 0.0:
        extra.append("failed_ejections")
    return tuple(extra)


def run_columns(prepared: PreparedMission) -> tuple[str, ...]:
    """The runs.csv header of ``prepared``'s Monte Carlo."""
    return columns_for(leg_names(prepared), extra_columns(prepared))


def columns_for(legs: Sequence[str], extra: Sequence[str] = ()) -> tuple[str, ...]:
    """runs.csv header: the common columns, the extra draws, then the per-leg ones
    (prefixed by the stage's name when staged)."""
    return COMMON_COLUMNS + tuple(extra) + tuple(column_prefix(leg) + c for leg in legs for c in LEG_COLUMNS)


@dataclass(frozen=True)
class Progress:
    """What the progress callback receives: runs finished of ``total`` (including those
    read back on resume), how many failed, and seconds since this call started."""

    done: int
    total: int
    failed: int
    resumed: int
    elapsed_s: float


@dataclass(frozen=True, eq=False)
class StreamedRuns:
    """Finished runs kept only on disk (bounded memory at any n): ``runs_csv`` holds rows
    0…n−1 in index order; the statistics stream over :meth:`iter_rows`."""

    columns: tuple[str, ...]
    legs: tuple[str, ...]
    n: int
    seed: int
    nominal: FlightResult
    runs_csv: Path
    resumed: int = 0
    failed: int = 0

    def iter_rows(self) -> Iterator[list[str]]:
        """The rows of runs.csv in index order, streamed from the file."""
        with open(self.runs_csv, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            next(reader, None)
            yield from reader

    def column(self, name: str) -> np.ndarray:
        """One column over the runs in index order, as floats (empty → NaN); n floats in memory."""
        j = self.columns.index(name)
        return np.fromiter((float(r[j]) if r[j] != "" else math.nan for r in self.iter_rows()), dtype=float, count=self.n)

    def ok(self) -> np.ndarray:
        """Boolean mask (index order) of the runs that flew to the ground."""
        j = self.columns.index("status")
        return np.fromiter((r[j] == "ok" for r in self.iter_rows()), dtype=bool, count=self.n)


@dataclass(frozen=True, eq=False)
class RunJob:
    """What a worker needs to fly any run: inherited through fork by the local runner,
    pickled once per worker by the Dask one. A row depends only on (job, index)."""

    prepared: PreparedMission
    model: UncertaintyModel
    seed: int
    legs: tuple[str, ...]
    ballistic_failure: bool
    extra: tuple[str, ...] = ()

    def run(self, index: int) -> list[str]:
        launch = self.prepared.mission.launch
        status, reason, result = "ok", "", None
        try:
            draw = draw_run(self.model, self.seed, index, launch.declination, self.prepared.mission)
        except Exception as exc:  # noqa: BLE001 - recorded in the row, the other runs go on
            if interrupted_by(exc):
                raise KeyboardInterrupt from None
            return self._row(RunDraw(index, declination_deg=launch.declination), None, "failed", f"draw: {type(exc).__name__}: {exc}")
        try:
            atmosphere = draw.atmosphere(self.prepared.atmosphere, launch.site.altitude)
            result = fly(self.prepared, ballistic_failure=self.ballistic_failure, perturbation=draw.perturbation,
                         atmosphere=atmosphere, declination_deg=draw.declination_deg)
            if result.abort:
                status, reason = "failed", result.abort
        except Exception as exc:  # noqa: BLE001 - a kernel or table error fails this run only
            if interrupted_by(exc):  # Ctrl-C inside the kernel: an interruption, not a failed run
                raise KeyboardInterrupt from None
            status, reason = "failed", f"{type(exc).__name__}: {exc}"
        return self._row(draw, result, status, reason)

    def run_chunk(self, indices: Iterable[int]) -> list[tuple[int, list[str]]]:
        """Fly the runs ``indices``: [(index, row), ...]."""
        return [(int(i), self.run(int(i))) for i in indices]

    def _row(self, draw: RunDraw, result: FlightResult | None, status: str, reason: str) -> list[str]:
        pad_e = pad_n = 0.0
        if draw.wind_x is not None and draw.wind_y is not None:
            pad_e, pad_n = float(profile(draw.wind_x, [0.0])[0]), float(profile(draw.wind_y, [0.0])[0])
        codes = sorted({w.code for w in result.warnings}) if result is not None else []
        p = draw.perturbation
        row = [str(draw.index), str(self.seed), status, reason, ";".join(codes),
               _num(p.cd_mult), _num(p.cna_mult), _num(p.cp_arm_mult), _num(p.thrust_mult),
               _num(p.drogue_mult), _num(p.main_mult), _num(draw.declination_deg), _num(pad_e), _num(pad_n)]
        row += [draw.extra_field(name) for name in self.extra]
        for leg in self.legs:
            row += _leg_fields(result, leg) if result is not None else [""] * len(LEG_COLUMNS)
        return row


@dataclass(frozen=True, eq=False)
class RunPlan:
    """What both runners (local processes, Dask) settle before flying: the file and its
    columns, which runs a resume finds done, the nominal flight and the per-run job."""

    path: Path
    columns: tuple[str, ...]
    legs: tuple[str, ...]
    done: np.ndarray
    resumed: int
    failed: int
    end: int
    nominal: FlightResult
    job: RunJob


def plan_runs(prepared: PreparedMission, model: UncertaintyModel, n: int, seed: int, runs_csv: str | Path,
              ballistic_failure: bool, resume: bool) -> RunPlan:
    """Check ``n``, read back a resumed ``runs_csv``, record the run settings beside it, and
    fly the nominal flight (which also loads the compiled kernel)."""
    if n < 1:
        raise InputError.single(prepared.mission.source_label, "monte.n", f"must be >= 1, got {n}")
    path = Path(runs_csv)
    legs = leg_names(prepared)
    extra = extra_columns(prepared)
    columns = columns_for(legs, extra)
    done, failed, end = scan_runs(path, columns, seed, n) if resume else (np.zeros(n, dtype=bool), 0, 0)
    resumed = int(done.sum())
    start_run(path, run_settings(prepared, model, seed=seed, n=n, ballistic_failure=ballistic_failure), resumed > 0)
    try:
        nominal = fly(prepared, ballistic_failure=ballistic_failure)
    except Exception as exc:
        if interrupted_by(exc):  # Ctrl-C while the kernel flew the nominal
            raise KeyboardInterrupt from None
        raise
    job = RunJob(prepared, model, seed, legs, ballistic_failure, extra)
    return RunPlan(path, columns, legs, done, resumed, failed, end, nominal, job)


def default_jobs() -> int:
    """All the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def run_monte_carlo(
    prepared: PreparedMission,
    model: UncertaintyModel,
    *,
    n: int,
    seed: int,
    runs_csv: str | os.PathLike[str],
    jobs: int | None = None,
    ballistic_failure: bool = False,
    resume: bool = False,
    chunk_size: int | None = None,
    progress: Callable[[Progress], None] | None = None,
) -> StreamedRuns:
    """Fly runs 0…n−1 (run 0 nominal), writing ``runs_csv`` as they finish.

    ``jobs`` processes (default all cores; 1 = in this process). ``progress`` is called
    after every chunk; an exception it raises stops the runs like Ctrl-C does (finished
    rows kept) and propagates. Returns the runs as :class:`StreamedRuns`: the rows stay in
    ``runs_csv`` (those read back on resume included), so memory is bounded at any n.
    """
    jobs = max(1, jobs or default_jobs())
    if "fork" not in mp.get_all_start_methods():
        jobs = 1  # without fork the workers could not inherit the prepared mission
    plan = plan_runs(prepared, model, n, seed, runs_csv, ballistic_failure, resume)  # flies the nominal before forking
    path, columns, legs, resumed, failed, end = plan.path, plan.columns, plan.legs, plan.resumed, plan.failed, plan.end
    nominal, job = plan.nominal, plan.job
    todo = np.flatnonzero(~plan.done).tolist()
    chunks = chunk_indices(todo, jobs, chunk_size)
    finished = resumed
    start = time.perf_counter()
    with open_for_append(path, columns, appending=resumed > 0, end=end) as handle:
        writer = OrderedWriter(handle, todo)
        pool = SerialPool(job, chunks) if jobs == 1 or len(chunks) == 1 else ForkPool(job, chunks, min(jobs, len(chunks)))

        def write(batch: Batch) -> None:
            nonlocal failed, finished
            for index, row in batch:
                writer.add(index, [row])
                finished += 1
                failed += row[2] != "ok"

        batches = pool.batches()
        try:
            for batch in batches:
                write(batch)
                if progress is not None:
                    progress(Progress(finished, n, failed, resumed, time.perf_counter() - start))
        except BaseException:
            for batch in pool.stop():  # runs finished but not yet read: on disk too
                write(batch)
            writer.drain()
            raise
        finally:
            batches.close()
            pool.stop()
    if resumed:  # restore index order: the same bytes as an uninterrupted run
        rewrite_in_order(path, columns, seed, n)
    return StreamedRuns(columns, legs, n, seed, nominal, path, resumed, failed)
