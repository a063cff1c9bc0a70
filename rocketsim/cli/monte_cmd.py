"""``rocketsim monte``: Monte Carlo dispersion (manual §3.3–3.5; issue 5).

Writes ``runs.csv`` as runs finish, then ``summary.json``, ``trajectory.png``,
``landing.png``, ``apogee.png`` and ``landing.kml`` (site with latitude/longitude).
Ctrl-C stops the runs, keeps every finished row and exits 130; ``--resume`` continues
(and exits 2 naming the setting when the model, flags or mission differ from the ones
recorded in ``.runs.json`` beside runs.csv).

``--scheduler tcp://HOST:8786`` (or ``local[:N]``) flies the runs on a Dask cluster
(issue 9; :mod:`rocketsim.monte.cluster`, imported only then): the same runs.csv and
figures as a local run, with the rows kept on disk rather than in memory. A lost cluster
exits 130 like an interruption, every finished run kept. ``--radius R`` or
``--boundary FILE`` adds the fraction of landings outside the safe area, with its 95 %
Wilson interval.
"""

from __future__ import annotations

import json
import secrets
import time
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from rocketsim.cli.common import (
    note_first_compile,
    DEFAULT_MISSION, EXIT_INTERRUPTED, EXIT_SIMULATION, console, error_console, fail, guarded, is_terminal, output_dir,
)


def _seed(seed: int | None, mission, runs_csv: Path, resume: bool, n: int) -> int:
    """--seed, else [monte] seed, else (on --resume) the file's, else fresh entropy."""
    if seed is not None:
        return seed
    if mission.monte and mission.monte.get("seed") is not None:
        return int(mission.monte["seed"])
    if resume:
        from rocketsim.flight.fly import prepare
        from rocketsim.monte.runner import columns_for, leg_names
        from rocketsim.monte.runsfile import file_seed

        found = file_seed(runs_csv, columns_for(leg_names(prepare(mission))), n)
        if found is not None:
            return found
    return secrets.randbits(63)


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


def _results_table(summary: dict, title: str) -> Table:
    table = Table(title=title, header_style="bold")
    table.add_column("")
    stages = summary.get("stages") or {"": summary}
    for name in stages:
        table.add_column(name or "value", justify="right")
    def row(label: str, fmt) -> None:
        table.add_row(label, *(fmt(s) for s in stages.values()))
    def num(v, unit: str = " m") -> str:
        return "—" if v is None else f"{v:,.0f}{unit}"
    row("apogee mean ± sd", lambda s: f"{num(s['apogee']['mean_m'], '')} ± {num(s['apogee']['std_m'])}")
    row("landing mean (E, N)", lambda s: f"{num(s['landing']['mean_x_m'], '')}, {num(s['landing']['mean_y_m'])}")
    for k in range(3):
        def ell(s, k=k) -> str:
            if len(s["ellipses"]) <= k:
                return "—"
            e = s["ellipses"][k]
            return f"{e['semi_major_m']:,.0f} × {e['semi_minor_m']:,.0f} m @ {e['orientation_deg']:.0f}°"
        label = ("1σ", "2σ", "95 %")[k]
        prob = (39.3, 86.5, 95.0)[k]
        row(f"{label} ellipse ({prob} %)", ell)
    row("largest landing distance", lambda s: num(s["landing"]["max_distance_m"]))
    if "exceedance" in summary:
        label = summary["exceedance"]["area"]["label"]
        row(f"outside {label}", _exceedance_cell)
    return table


def _exceedance_cell(s: dict) -> str:
    e = s.get("exceedance")
    if e is None or e["fraction"] is None:
        return "—"
    lo, hi = e["ci95"]
    return (f"{100 * e['fraction']:.3g} % ({e['n_outside']:,} of {e['n_landed']:,}; "
            f"95 % CI {100 * lo:.3g}–{100 * hi:.3g} %, Wilson)")


def _safe_area(boundary: Path | None, radius: float | None):
    from rocketsim.errors import InputError
    from rocketsim.monte.accumulate import SafeArea

    if boundary is not None and radius is not None:
        raise InputError.single("--boundary/--radius", "", "give one safe area, not both")
    if boundary is not None:
        return SafeArea.from_csv(boundary)
    if radius is not None:
        return SafeArea.circle(radius)
    return None


def monte(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    n: int | None = typer.Option(None, "-n", "--runs", min=1, help="Number of runs (run 0 is nominal); default [monte] n or 500."),
    seed: int | None = typer.Option(None, "--seed", min=0, help="Random seed; default [monte] seed, else a fresh one (reported)."),
    jobs: int | None = typer.Option(None, "--jobs", "-j", min=1, help="Worker processes (default: all cores)."),
    cd_mult: float | None = typer.Option(None, "--cd-mult", min=0.0, help="σ of the drag multiplier (0.2)."),
    cp_mult: float | None = typer.Option(None, "--cp-mult", min=0.0, help="σ of the static-margin arm multiplier (0.1)."),
    cn_mult: float | None = typer.Option(None, "--cn-mult", min=0.0, help="σ of the CNα multiplier (0.1)."),
    cdd_mult: float | None = typer.Option(None, "--cdd-mult", min=0.0, help="σ of the main canopy Cd·S multiplier (0.1)."),
    cdp_mult: float | None = typer.Option(None, "--cdp-mult", min=0.0, help="σ of the other canopies' Cd·S multiplier (0.1)."),
    wind_mu: Path | None = typer.Option(None, "--wind-mu", help="Wind GP mean: 15 numbers (CSV/text)."),
    wind_sigma: Path | None = typer.Option(None, "--wind-sigma", help="Wind GP covariance: 15×15 (CSV/text)."),
    ballistic_failure: bool = typer.Option(False, "--ballistic-failure", help="No canopy opens (manual §3.5)."),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted run from its runs.csv."),
    scheduler: str | None = typer.Option(None, "--scheduler", help="Fly the runs on a Dask cluster: tcp://HOST:8786, "
                                         "or local[:N] for N local worker processes (default 2)."),
    chunk_size: int | None = typer.Option(None, "--chunk-size", min=1, help="Runs per cluster task (default 200)."),
    boundary: Path | None = typer.Option(None, "--boundary", help="Safe-area polygon: CSV of x_m,y_m (m east/north of the pad)."),
    radius: float | None = typer.Option(None, "--radius", help="Safe area: a circle of this radius (m) about the pad."),
    out: Path | None = typer.Option(None, "-o", "--out", help="Output folder (default out/<mission stem>/)."),
    as_json: bool = typer.Option(False, "--json", help="Print summary.json to stdout instead of the table."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing but errors."),
) -> None:
    """Monte Carlo dispersion: landing ellipses, apogee spread, runs.csv and plots."""
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission
    from rocketsim.monte.report import write_monte_outputs
    from rocketsim.monte.runner import run_monte_carlo
    from rocketsim.monte.uncertainty import uncertainty_model

    folder = output_dir(mission, out)
    runs_csv = folder / "runs.csv"
    reporter: _Reporter | None = None
    with guarded():
        loaded = load_mission(mission)
        note_first_compile(quiet or as_json)
        overrides = {"cd_mult": cd_mult, "cp_mult": cp_mult, "cn_mult": cn_mult, "cdd_mult": cdd_mult,
                     "cdp_mult": cdp_mult, "wind_mu": wind_mu, "wind_sigma": wind_sigma}
        model = uncertainty_model(loaded, overrides)
        count = n if n is not None else int((loaded.monte or {}).get("n", 500))
        run_seed = _seed(seed, loaded, runs_csv, resume, count)
        area = _safe_area(boundary, radius)
        prepared = prepare(loaded)
        if scheduler is not None:
            from rocketsim.monte.cluster import import_distributed, parse_scheduler

            parse_scheduler(scheduler)
            import_distributed()  # exit 2 with the install hint before any work
        reporter = _Reporter(count, quiet or as_json)
        start = time.perf_counter()
        try:
            if scheduler is None:
                runs = run_monte_carlo(prepared, model, n=count, seed=run_seed, runs_csv=runs_csv, jobs=jobs,
                                       ballistic_failure=ballistic_failure, resume=resume, progress=reporter)
            else:
                runs = _cluster_runs(prepared, model, count, run_seed, runs_csv, scheduler, ballistic_failure,
                                     resume, chunk_size, reporter)
        except KeyboardInterrupt:
            reporter.stop()
            raise fail(EXIT_INTERRUPTED, f"interrupted: the finished runs are in {runs_csv} "
                       f"(continue with --resume --seed {run_seed})") from None
        finally:
            reporter.stop()
        elapsed = time.perf_counter() - start
        summary, written = write_monte_outputs(runs, loaded, folder, model.as_dict(), area=area)
    if as_json:
        console.print_json(json.dumps(summary))
    elif not quiet:
        title = f"{loaded.name}: {summary['n_runs']} runs, {summary['n_failed']} failed, seed {run_seed} ({elapsed:.1f} s)"
        console.print(_results_table(summary, title))
        for failure in summary["failures"][:5]:
            error_console.print(f"run {failure['index']} failed: {failure['reason']}", markup=False)
        console.print(f"wrote {runs_csv} and {', '.join(p.name for p in written)} in {folder}", markup=False,
                      soft_wrap=True)
    nominal = next((f for f in summary["failures"] if f["index"] == 0), None)
    if nominal is not None or (summary["n_runs"] and summary["n_failed"] == summary["n_runs"]):
        # The unperturbed flight itself fails (or every run does): the statistics describe
        # nothing a range can use, so a script must not read this as success.
        reason = nominal["reason"] if nominal is not None else "every run failed"
        raise fail(EXIT_SIMULATION, f"simulation failed: the nominal flight (run 0) failed: {reason}")


def _cluster_runs(prepared, model, count, run_seed, runs_csv, scheduler, ballistic_failure, resume, chunk_size, reporter):
    from rocketsim.monte.cluster import ClusterError, run_monte_carlo_cluster

    try:
        return run_monte_carlo_cluster(prepared, model, n=count, seed=run_seed, runs_csv=runs_csv, scheduler=scheduler,
                                       ballistic_failure=ballistic_failure, resume=resume, chunk_size=chunk_size,
                                       progress=reporter)
    except ClusterError as exc:
        reporter.stop()
        raise fail(EXIT_INTERRUPTED, str(exc), f"continue with --resume --seed {run_seed}") from None


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(monte)
