"""``rocketsim guide [MISSION] [--class K] [--diameter 54] [--maker NAME] [--apogee 3000] [-o DIR]``.

The motor guide: the mission flown on every library motor (the shipped library and
``$ROCKETSIM_MOTOR_PATH``) that fits its mount (:mod:`rocketsim.guide`), one console row
per motor, ``guide.csv`` and ``guide.png`` in ``out/<stem>-guide/``. ``--strict`` exits 5
when no motor is safe; exit 3 when every motor's flight failed.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli.common import (
    DEFAULT_MISSION, EXIT_SIMULATION, EXIT_STRICT, Printer, check_option, claim_output, console, error_console, fail,
    force_option, guarded, input_notes, is_terminal, json_option, note_first_compile, out_option,
    output_dir, quiet_option, strict_option,
)
from rocketsim.errors import InputError
from rocketsim.formats.motor_delays import parse_delays

#: Largest --jobs accepted (as monte).
MAX_JOBS = 1024


def _selection(klass: str | None, maker: str | None, diameter: float | None):
    """The --class, --maker and --diameter asked for; an InputError (exit 2, one line) when bad."""
    from rocketsim.formats.motor_makers import MAKERS, is_known_maker, maker_key
    from rocketsim.formats.motor_names import CLASSES
    from rocketsim.guide import Selection

    wanted = None
    if klass is not None:
        wanted = klass.strip().upper()
        if wanted not in CLASSES[:18]:
            raise InputError.single("command line", "--class", f"{klass!r} is not an impulse class "
                                    f"(one of {', '.join(CLASSES[:18])})")
    key = None
    if maker is not None:
        if not is_known_maker(maker):
            names = ", ".join(m.name for m in MAKERS.values())
            raise InputError.single("command line", "--maker", f"unknown manufacturer {maker!r} (known: {names})")
        key = maker_key(maker)
    check_option(diameter, "--diameter", low=0.0, low_open=True)
    return Selection(wanted, key, diameter)


class _Progress:
    """Progress on the console (not with --json or --quiet): a rich bar on a terminal, a
    plain line on stderr every quarter otherwise (as monte does)."""

    def __init__(self, chatty: bool) -> None:
        self.chatty, self.bar, self.next_line = chatty, None, 0
        if chatty and is_terminal():
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            self.bar = Progress(TextColumn("motors"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                                console=console, transient=True)
            self.task = self.bar.add_task("guide", total=None)
            self.bar.start()

    def __call__(self, done: int, total: int) -> None:
        if self.bar is not None:
            self.bar.update(self.task, completed=done, total=total)
        elif self.chatty and (done >= self.next_line or done == total):
            error_console.print(f"motors {done}/{total}", markup=False)
            self.next_line = done + max(1, total // 4)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


def _f(value: float | None, digits: int = 0) -> str:
    return "–" if value is None or not math.isfinite(value) else f"{value:,.{digits}f}"


#: Console columns (header, justify) in display order; :data:`PRIORITY` says which stay when
#: the terminal is too narrow for all (guide.csv and --json always have every figure).
COLUMNS = (("#", "right"), ("motor", "left"), ("I N·s", "right"), ("apogee m", "right"), ("v max m/s", "right"),
           ("Mach", "right"), ("rail m/s", "right"), ("T/W", "right"), ("margin cal", "right"), ("delay s", "right"),
           ("landing m", "right"), ("safety", "left"))
PRIORITY = ("motor", "apogee m", "safety", "I N·s", "T/W", "rail m/s", "delay s", "margin cal", "Mach", "v max m/s",
            "landing m", "#")


def _cells(rank: int, r) -> dict[str, str]:
    cells = {"#": str(rank), "motor": r.label, "I N·s": _f(r.total_impulse_ns)}
    if r.status != "ok":
        return {**cells, "safety": f"{r.status}: {r.reason}"}
    sold = _f(r.delay_s, 0) if r.delay_s is not None else "–"
    if r.delay_s is not None and parse_delays(r.delays, r.manufacturer).adjustable:
        sold += " adj."  # a setting inside the file's range, not a delay on a list
    return {**cells, "apogee m": _f(r.apogee_m), "v max m/s": _f(r.max_speed_mps), "Mach": _f(r.max_mach, 2),
            "rail m/s": _f(r.rail_exit_speed_mps, 1), "T/W": _f(r.thrust_to_weight, 1),
            "margin cal": _f(r.rail_exit_margin_cal, 2), "delay s": f"{_f(r.optimum_delay_s, 1)} → {sold}",
            "landing m": _f(r.landing_distance_m), "safety": ", ".join(r.codes()) or "ok"}


def guide_table(result, title: str, width: int):
    """The console table, one row per motor in the guide's order, no wider than ``width``
    (columns left out by :data:`PRIORITY`, named in the caption); unsafe rows in red."""
    from rich import box
    from rich.cells import cell_len
    from rich.table import Table

    cells = [_cells(k, r) for k, r in enumerate(result.rows, start=1)]
    needed = {name: max([cell_len(name)] + [cell_len(c.get(name, "–")) for c in cells]) + 3 for name, _ in COLUMNS}
    needed["safety"] = min(needed["safety"], 24)  # the one column that may wrap
    shown: set[str] = set()
    total = 1
    for name in PRIORITY:
        if total + needed[name] <= width or not shown:
            shown.add(name)
            total += needed[name]
    caption = ["T/W: initial thrust (first 0.5 s) over lift-off weight", "margin at rail exit",
               "delay: optimum (burnout to apogee) → nearest sold"]
    left_out = [name for name, _ in COLUMNS if name not in shown]
    if left_out:
        caption.append(f"not shown in this width: {', '.join(left_out)} (guide.csv and --json have them)")
    table = Table(title=title, header_style="bold", box=box.SIMPLE_HEAD, caption="; ".join(caption))
    columns = [(name, justify) for name, justify in COLUMNS if name in shown]
    for name, justify in columns:
        table.add_column(name, justify=justify, no_wrap=name != "safety")
    for c, r in zip(cells, result.rows):
        table.add_row(*(c.get(name, "–") for name, _ in columns), style=None if r.safe else "red")
    return table


def guide(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    klass: Optional[str] = typer.Option(None, "--class", help="Only this impulse class: A … O."),
    diameter: Optional[float] = typer.Option(None, "--diameter", help="Motor diameter in mm instead of the mount "
                                             "tube's (an adapter), e.g. 38."),
    maker: Optional[str] = typer.Option(None, "--maker", help="Only this manufacturer, any spelling: Cesaroni, AT…"),
    apogee: Optional[float] = typer.Option(None, "--apogee", help="Target apogee above the pad, m: rank the motors "
                                           "by closeness to it."),
    jobs: Optional[int] = typer.Option(None, "--jobs", "-j", help="Worker processes (default: all cores)."),
    out: Optional[Path] = out_option("guide"),
    strict: bool = strict_option(),
    force: bool = force_option(),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
) -> None:
    """Fly the mission on every library motor that fits its mount: apogee, speeds, T/W, margin,
    delays, landing and safety warnings per motor (guide.csv, guide.png)."""
    say = Printer(as_json=as_json, quiet=quiet)
    folder_path = output_dir(mission, out, "guide")
    with guarded(folder_path):
        from rocketsim.guide import find_mount, run_guide
        from rocketsim.guide.files import guide_document, simulation_failure, strict_failure, write_guide_outputs
        from rocketsim.mission.loader import load_mission
        from rocketsim.motors.library import catalogue

        selection = _selection(klass, maker, diameter)
        check_option(apogee, "--apogee", low=0.0, low_open=True)
        check_option(jobs, "--jobs", low=1, high=MAX_JOBS)
        loaded = load_mission(mission)
        for line in input_notes(loaded):
            say.note(line)
        find_mount(loaded, selection.diameter_mm)  # a mission the guide cannot fit motors to: exit 2 now
        cat = catalogue()
        for skipped in cat.skipped:
            say.warn(f"skipped unreadable motor file {skipped.summary()}")
        with claim_output(mission, out, "guide", force) as folder:
            note_first_compile(not say.chatty)
            progress = _Progress(say.chatty)
            try:
                result = run_guide(loaded, cat.entries, selection=selection, target_apogee_m=apogee, jobs=jobs,
                                   progress=progress)
            finally:
                progress.stop()
            written = write_guide_outputs(result, folder.path)
            folder.record(written, details={"motors": len(result.rows), "safe": len(result.safe)})
    say.json(guide_document(result, written))
    target = f", ranked by closeness to {apogee:,.0f} m" if apogee is not None else ", by apogee"
    count = f"{len(result.rows)} motor{'s' if len(result.rows) != 1 else ''}"
    say.table(guide_table(result, f"{loaded.name}: {count} of {result.mount.diameter_mm:g} mm"
                                  f"{target} ({len(result.safe)} safe, {result.elapsed_s:.1f} s)",
                          console.width))
    say.line(f"outputs in {folder_path}/")
    failed = simulation_failure(result)
    if failed is not None:
        raise fail(EXIT_SIMULATION, f"simulation failed: {failed}")
    unsafe = strict_failure(result)
    if strict and unsafe is not None:
        raise fail(EXIT_STRICT, unsafe)
    if not result.safe:
        say.warn("no motor flies without a safety warning")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(guide)
