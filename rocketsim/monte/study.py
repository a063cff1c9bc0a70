"""A Monte Carlo study's decisions around the runs: which seed, which safe area, whether a
folder's earlier runs may be replaced or continued, what an interrupted study leaves
behind, and when the result counts as a failed simulation (docs/monte-carlo.md).

:func:`fly_runs` flies the runs on this machine (:func:`rocketsim.monte.runner.
run_monte_carlo`) or on a Dask cluster (:mod:`rocketsim.monte.cluster`, imported only then)
and turns a Ctrl-C or a lost cluster into :class:`RunsInterrupted`, after recording in the
folder's marker how many runs are done, so that ``--resume`` continues them.
"""

from __future__ import annotations

import secrets
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rocketsim.errors import InputError, RocketsimError
from rocketsim.flight.fly import PreparedMission
from rocketsim.monte.accumulate import SafeArea
from rocketsim.monte.runmeta import sidecar_path
from rocketsim.monte import runner  # its run_monte_carlo looked up when called (a test may replace it)
from rocketsim.monte.runner import Progress, StreamedRuns, run_columns
from rocketsim.monte.uncertainty import UncertaintyModel
from rocketsim.output.folders import Marker, OutputFolder, monte_refusal
from rocketsim.values.mission import Mission


def resolve_seed(seed: int | None, mission: Mission, runs_csv: Path, resume: bool, n: int) -> int:
    """The study's seed: ``seed`` (``--seed``), else the mission's ``[monte] seed``, else (when
    resuming) the one runs.csv was made with, else fresh entropy (63 bits)."""
    if seed is not None:
        return seed
    if mission.monte and mission.monte.get("seed") is not None:
        return int(mission.monte["seed"])
    if resume:
        from rocketsim.flight.fly import prepare
        from rocketsim.monte.runsfile import file_seed

        found = file_seed(runs_csv, run_columns(prepare(mission)), n)
        if found is not None:
            return found
    return secrets.randbits(63)


def read_safe_area(boundary: Path | None, radius: float | None) -> SafeArea | None:
    """The safe area: a polygon from ``boundary`` (CSV of x_m,y_m, m east/north of the pad),
    or a circle of ``radius`` m about the pad, or None; an InputError when both are given
    or the file is not plain UTF-8."""
    from rocketsim.formats.textdecode import read_text

    if boundary is not None and radius is not None:
        raise InputError.single("--boundary/--radius", "", "give one safe area, not both")
    if boundary is not None:
        # SafeArea reads UTF-8 only: any other encoding (or a binary file) is one clean line
        # naming the file here, rather than a UnicodeDecodeError inside it.
        text = read_text(boundary, str(boundary), "boundary file")
        if text != boundary.read_bytes().decode("utf-8", errors="replace"):
            raise InputError.single(str(boundary), "", "is not plain UTF-8 (it has a byte-order mark); "
                                    "save the boundary file as UTF-8 without one")
        return SafeArea.from_csv(boundary)
    if radius is not None:
        return SafeArea.circle(radius)
    return None


def check_replaceable(folder: Path, previous: Marker | None, runs_csv: Path, n: int, resume: bool) -> None:
    """An InputError naming ``folder`` when its earlier Monte Carlo may not be replaced (a fresh
    run over finished or interrupted runs) or cut short (``--resume`` with fewer runs than are
    done) without ``--force`` (:func:`rocketsim.output.folders.monte_refusal`)."""
    reason = monte_refusal(previous, runs_csv, n, resume)
    if reason is not None:
        raise InputError.single(str(folder), "", reason)


def record_interrupted(folder: OutputFolder, prepared: PreparedMission, runs_csv: Path, seed: int, n: int) -> int:
    """After an interruption: the folder's marker says the Monte Carlo is unfinished, with how
    many runs are done (so a fresh run refuses to replace them and ``--resume`` continues).
    Returns that count (0 when runs.csv cannot be read)."""
    from rocketsim.monte.runsfile import scan_runs

    try:
        done = int(scan_runs(runs_csv, run_columns(prepared), seed, n).done.sum())
    except (OSError, InputError):
        done = 0
    folder.record([runs_csv, sidecar_path(runs_csv)], complete=False, remove_stale=False,
                  details={"runs": n, "finished": done, "seed": seed})
    return done


class RunsInterrupted(RocketsimError):
    """The runs stopped before the end (Ctrl-C, or the cluster was lost); every finished run
    is in runs.csv and the folder's marker says so. ``done``: the runs finished; ``cluster``:
    the cluster's message when it was lost (None for an interruption)."""

    def __init__(self, done: int, seed: int, cluster: str | None = None) -> None:
        super().__init__(cluster or f"interrupted after {done} runs")
        self.done, self.seed, self.cluster = done, seed, cluster


@dataclass(frozen=True)
class RunOptions:
    """How the runs are flown: ``jobs`` local worker processes (None: every core), or on the
    Dask ``scheduler`` (``local[:N]`` or an address) in tasks of ``chunk_size`` runs."""

    jobs: int | None = None
    scheduler: str | None = None
    chunk_size: int | None = None
    ballistic_failure: bool = False
    resume: bool = False


def fly_runs(prepared: PreparedMission, model: UncertaintyModel, n: int, seed: int, runs_csv: Path,
             folder: OutputFolder, options: RunOptions = RunOptions(),
             progress: Callable[[Progress], None] | None = None) -> StreamedRuns:
    """Fly runs 0…n−1 into ``runs_csv`` (in ``folder``, claimed by the caller); a Ctrl-C or a
    lost cluster records the unfinished study in the folder and raises :class:`RunsInterrupted`."""
    try:
        if options.scheduler is None:
            return runner.run_monte_carlo(prepared, model, n=n, seed=seed, runs_csv=runs_csv, jobs=options.jobs,
                                   ballistic_failure=options.ballistic_failure, resume=options.resume,
                                   progress=progress)
        from rocketsim.monte.cluster import ClusterError, run_monte_carlo_cluster

        try:
            return run_monte_carlo_cluster(prepared, model, n=n, seed=seed, runs_csv=runs_csv,
                                           scheduler=options.scheduler, ballistic_failure=options.ballistic_failure,
                                           resume=options.resume, chunk_size=options.chunk_size, progress=progress)
        except ClusterError as exc:
            record_interrupted(folder, prepared, runs_csv, seed, n)
            raise RunsInterrupted(0, seed, str(exc)) from None
    except KeyboardInterrupt:
        raise RunsInterrupted(record_interrupted(folder, prepared, runs_csv, seed, n), seed) from None


def simulation_failure(summary: Mapping[str, Any]) -> str | None:
    """Why the study counts as a failed simulation (exit 3), or None: the unperturbed flight
    (run 0) failed, or every run did; the statistics then describe nothing a range can use."""
    nominal = next((f for f in summary["failures"] if f["index"] == 0), None)
    if nominal is None and not (summary["n_runs"] and summary["n_failed"] == summary["n_runs"]):
        return None
    reason = nominal["reason"] if nominal is not None else "every run failed"
    return f"the nominal flight (run 0) failed: {reason}"
