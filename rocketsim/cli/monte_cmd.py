"""``rocketsim monte``: Monte Carlo dispersion (manual §3.3–3.5; docs/monte-carlo.md).

Writes ``runs.csv`` as runs finish, then ``summary.json``, ``trajectory.png``,
``landing.png``, ``apogee.png`` and ``landing.kml`` (site with latitude/longitude).
Ctrl-C stops the runs, keeps every finished row and exits 130; ``--resume`` continues
(and exits 2 naming the setting when the model, flags or mission differ from the ones
recorded in ``.runs.json`` beside runs.csv).

``--scheduler tcp://HOST:8786`` (or ``local[:N]``) flies the runs on a Dask cluster
(:mod:`rocketsim.monte.cluster`, imported only then): the same runs.csv and
figures as a local run, with the rows kept on disk rather than in memory. A lost cluster
exits 130 like an interruption, every finished run kept. ``--radius R`` or
``--boundary FILE`` adds the fraction of landings outside the safe area, with its 95 %
Wilson interval.

The decisions around the runs (seed, safe area, refusals, the interrupted-run record, exit
3) are :mod:`rocketsim.monte.study`'s; the files :func:`rocketsim.monte.files.
write_monte_folder`'s. This module parses, shows progress and results, and maps exits.
"""

from __future__ import annotations

import time
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from rocketsim.cli.result_tables import rich_table, units_option
from rocketsim.output.result_rows import monte_table, warning_share_table
from rocketsim.cli.common import (
    input_notes,
    DEFAULT_MISSION, EXIT_INTERRUPTED, EXIT_SIMULATION, Printer, check_option, claim_output, console, error_console, fail,
    force_option, guarded, is_terminal, json_option, note_first_compile, out_option, output_dir, quiet_option,
    strict_exit, strict_option, warning_lines,
)


class _Reporter:
    """Progress on the console: a rich bar on a terminal, a line every ~10 % otherwise."""

    def __init__(self, total: int, quiet: bool) -> None:
        self.quiet, self.total = quiet, total
        self.bar: Progress | None = None
        self.next_line = 0.0
        if not quiet and is_terminal():
            self.bar = Progress(TextColumn("runs"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[rate]}"),
                                TextColumn("failed {task.fields[failed]}"), TimeElapsedColumn(), TextColumn("ETA"),
                                TimeRemainingColumn(), console=console, transient=True)
            self.task = self.bar.add_task("monte", total=total, rate="", failed=0)
            self.bar.start()

    def __call__(self, p) -> None:
        fresh = p.done - p.resumed
        rate = fresh / p.elapsed_s if p.elapsed_s > 0 else 0.0
        if self.bar is not None:
            self.bar.update(self.task, completed=p.done, rate=f"{rate:,.0f} runs/s", failed=p.failed)
        elif not self.quiet and (p.done >= self.next_line or p.done == p.total):
            eta = (p.total - p.done) / rate if rate > 0 else float("nan")
            error_console.print(f"runs {p.done}/{p.total} · {rate:,.0f} runs/s · failed {p.failed} · ETA {eta:.1f} s",
                                markup=False)
            self.next_line = p.done + max(1, self.total // 10)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


#: Largest -n and --jobs accepted: beyond them a typo, not a study (10⁸ rows of runs.csv
#: are ~20 GB; more processes than this only thrash a workstation).
MAX_RUNS = 100_000_000
MAX_JOBS = 1024


def monte(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    n: int | None = typer.Option(None, "-n", "--runs", help="Number of runs (run 0 is nominal); default \\[monte] n or 500."),
    seed: int | None = typer.Option(None, "--seed", min=0, help="Random seed; default \\[monte] seed, else a fresh one (reported)."),
    jobs: int | None = typer.Option(None, "--jobs", "-j", help="Worker processes (default: all cores)."),
    cd_mult: float | None = typer.Option(None, "--cd-mult", help="σ of the drag multiplier (0.2)."),
    cp_mult: float | None = typer.Option(None, "--cp-mult", help="σ of the static-margin arm multiplier (0.1)."),
    cn_mult: float | None = typer.Option(None, "--cn-mult", help="σ of the CNα multiplier (0.1)."),
    cdd_mult: float | None = typer.Option(None, "--cdd-mult", help="σ of the main canopy Cd·S multiplier (0.1)."),
    cdp_mult: float | None = typer.Option(None, "--cdp-mult", help="σ of the other canopies' Cd·S multiplier (0.1)."),
    wind_mu: Path | None = typer.Option(None, "--wind-mu", help="Wind GP mean: 15 numbers (CSV/text)."),
    wind_sigma: Path | None = typer.Option(None, "--wind-sigma", help="Wind GP covariance: 15×15 (CSV/text)."),
    ballistic_failure: bool = typer.Option(False, "--ballistic-failure", help="No canopy opens (manual §3.5)."),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted run (or add runs) from its runs.csv."),
    scheduler: str | None = typer.Option(None, "--scheduler", help="Fly the runs on a Dask cluster: tcp://HOST:8786, "
                                         "or local:N for N local worker processes (default 2)."),
    chunk_size: int | None = typer.Option(None, "--chunk-size", help="Runs per cluster task (default 200)."),
    boundary: Path | None = typer.Option(None, "--boundary", help="Safe-area polygon: CSV of x_m,y_m (m east/north of the pad)."),
    radius: float | None = typer.Option(None, "--radius", help="Safe area: a circle of this radius (m) about the pad."),
    out: Path | None = out_option("monte"),
    strict: bool = strict_option(),
    force: bool = force_option("replace a finished Monte Carlo, or write into a folder holding other results"),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
    units: str = units_option(),
) -> None:
    """Monte Carlo dispersion: landing ellipses, apogee spread, runs.csv, plots, flight.png of the
    nominal flight and report.html."""
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission
    from rocketsim.monte.files import MONTE_FIGURES, write_monte_folder
    from rocketsim.monte.runmeta import sidecar_path
    from rocketsim.monte.study import (RunOptions, RunsInterrupted, check_replaceable, fly_runs, read_safe_area,
                                       resolve_seed, simulation_failure)
    from rocketsim.monte.uncertainty import uncertainty_model
    from rocketsim.output.plot_worker import PlotWorker

    say = Printer(as_json=as_json, quiet=quiet)
    folder_path = output_dir(mission, out, "monte")
    runs_csv = folder_path / "runs.csv"
    # The figure helper is forked first: its matplotlib import overlaps the runs.
    with guarded(folder_path), PlotWorker(preload=(), shared=MONTE_FIGURES) as plots:
        from rocketsim.output.units import check_units

        units = check_units(units)
        _check_options(n, jobs, chunk_size, radius, scheduler,
                       {"--cd-mult": cd_mult, "--cp-mult": cp_mult, "--cn-mult": cn_mult, "--cdd-mult": cdd_mult,
                        "--cdp-mult": cdp_mult})
        loaded = load_mission(mission)
        for line in input_notes(loaded):
            say.note(line)
        overrides = {"cd_mult": cd_mult, "cp_mult": cp_mult, "cn_mult": cn_mult, "cdd_mult": cdd_mult,
                     "cdp_mult": cdp_mult, "wind_mu": wind_mu, "wind_sigma": wind_sigma}
        model = uncertainty_model(loaded, overrides)
        count = n if n is not None else int((loaded.monte or {}).get("n", 500))
        area = read_safe_area(boundary, radius)
        if scheduler is not None:
            from rocketsim.monte.cluster import import_distributed

            import_distributed()  # exit 2 with the install hint before any work
        with claim_output(mission, out, "monte", force) as folder:
            if not force:
                check_replaceable(folder_path, folder.previous, runs_csv, count, resume)
            run_seed = resolve_seed(seed, loaded, runs_csv, resume, count)
            prepared = prepare(loaded)  # reads the motor and atmosphere files: bad input stops here
            note_first_compile(not say.chatty)
            reporter = _Reporter(count, not say.chatty)
            start = time.perf_counter()
            options = RunOptions(jobs=jobs, scheduler=scheduler, chunk_size=chunk_size,
                                 ballistic_failure=ballistic_failure, resume=resume)
            try:
                runs = fly_runs(prepared, model, count, run_seed, runs_csv, folder, options, progress=reporter)
            except RunsInterrupted as stop:
                reporter.stop()
                if stop.cluster is not None:
                    raise fail(EXIT_INTERRUPTED, stop.cluster, f"continue with --resume --seed {run_seed}") from None
                raise fail(EXIT_INTERRUPTED, f"interrupted: {stop.done:,} finished runs are in {runs_csv} "
                           f"(continue with --resume --seed {run_seed})") from None
            finally:
                reporter.stop()
            elapsed = time.perf_counter() - start
            summary, written = write_monte_folder(runs, loaded, folder.path, model.as_dict(), area=area, units=units,
                                                  plots=plots)
            folder.record([runs_csv, sidecar_path(runs_csv), *written],
                          details={"runs": count, "finished": count, "seed": run_seed})
    for line in warning_lines(summary.get("warnings", ())):
        say.warn(line)
    say.json(summary)
    title = f"{loaded.name}: {summary['n_runs']} runs, {summary['n_failed']} failed, seed {run_seed} ({elapsed:.1f} s)"
    say.table(rich_table(monte_table(summary, units), title))
    shares = warning_share_table(summary)
    if shares.rows:  # every run's warnings, not only the nominal's (lines above)
        say.table(rich_table(shares, "warnings raised, share of all runs"))
    if say.chatty:
        for failure in summary["failures"][:5]:
            error_console.print(f"run {failure['index']} failed: {failure['reason']}", markup=False)
    say.line(f"wrote {runs_csv} and {', '.join(p.name for p in written)} in {folder_path}")
    why = simulation_failure(summary)
    if why is not None:  # a script must not read statistics of a failed nominal flight as success
        raise fail(EXIT_SIMULATION, f"simulation failed: {why}")
    if strict:
        strict_exit(summary.get("warnings", ()))


def _check_options(n, jobs, chunk_size, radius, scheduler, sigmas: dict) -> None:
    """Every numeric option finite and in range, the scheduler address well formed (exit 2, one line)."""
    check_option(n, "-n", low=1, high=MAX_RUNS)
    check_option(jobs, "--jobs", low=1, high=MAX_JOBS)
    check_option(chunk_size, "--chunk-size", low=1, high=MAX_RUNS)
    check_option(radius, "--radius", low=0.0, low_open=True)
    for option, value in sigmas.items():
        check_option(value, option, low=0.0)
    if scheduler is not None:
        from rocketsim.monte.cluster import parse_scheduler

        parse_scheduler(scheduler)


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(monte)
