"""``rocketsim motors``: search the motor library (shipped ``motors/``, ``$ROCKETSIM_MOTOR_PATH``
and ``./motors``) by name pattern, impulse class, diameter, maker and impulse range.

One row per motor (its chosen curve; ``--all`` adds the other curves of each motor), with
file, manufacturer, code and designation, total impulse, average thrust (ThrustCurve.org's:
the total impulse over the burn time between the moments the thrust crosses 5 % of its
peak, :attr:`rocketsim.values.motor.Motor.average_thrust_n`), burn time (to the last point),
diameter, length, delays, masses and data source. ``--json`` prints the rows as one JSON
list alone on stdout; ``--quiet`` prints nothing there; ``--plot DIR`` writes one PNG per
motor found (and ``thrust_curves.png`` comparing them when 2 to 8 are found), for at most
:data:`MAX_PLOTS` motors. Unreadable motor files in a user's folder are skipped with a
warning on stderr. Bad options exit 2 with one line. The search is
:func:`rocketsim.motors.search.search`, the figures :mod:`rocketsim.output.motor_plot`'s.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli.common import EXIT_INPUT, Printer, fail, guarded, json_option, quiet_option

#: Most motors ``--plot`` draws at once (each PNG takes ~0.2 s; hundreds help nobody).
MAX_PLOTS = 40


def _check_options(klass: str | None, diameter: float | None, maker: str | None, low: float | None,
                   high: float | None) -> tuple[str | None, str | None]:
    """The class and maker key asked for; a bad option exits 2 with one line."""
    from rocketsim.formats.motor_makers import MAKERS, is_known_maker, maker_key
    from rocketsim.formats.motor_names import CLASSES

    wanted_class = None
    if klass is not None:
        wanted_class = klass.strip().upper()
        if wanted_class not in CLASSES[:18]:  # 1/8A ... O
            raise fail(EXIT_INPUT, f"rocketsim motors: --class: {klass!r} is not an impulse class "
                                   f"(one of {', '.join(CLASSES[:18])})")
    for option, value in (("--diameter", diameter), ("--min-impulse", low), ("--max-impulse", high)):
        if value is not None and not (math.isfinite(value) and value >= 0.0 and (option != "--diameter" or value > 0)):
            raise fail(EXIT_INPUT, f"rocketsim motors: {option}: must be a {'positive' if option == '--diameter' else 'non-negative'} "
                                   f"number, got {value:g}")
    if low is not None and high is not None and low > high:
        raise fail(EXIT_INPUT, f"rocketsim motors: --min-impulse ({low:g} N·s) is above --max-impulse ({high:g} N·s)")
    key = None
    if maker is not None:
        if not is_known_maker(maker):
            names = ", ".join(m.name for m in MAKERS.values())
            raise fail(EXIT_INPUT, f"rocketsim motors: --maker: unknown manufacturer {maker!r} (known: {names})")
        key = maker_key(maker)
    return wanted_class, key


def _nothing_found(pattern: str | None, klass: str | None, diameter: float | None, maker: str | None,
                   low: float | None, high: float | None, cat) -> str:
    """The line saying that nothing matched, naming only the options the user typed
    (exit 0, like an empty ``--json`` list: :func:`rocketsim.motors.search.nothing_found`)."""
    from rocketsim.motors.search import nothing_found

    asked = [f"{flag} {value:g}" if isinstance(value, float) else f"{flag} {value}"
             for flag, value in (("--class", klass), ("--diameter", diameter), ("--maker", maker),
                                 ("--min-impulse", low), ("--max-impulse", high)) if value is not None]
    return nothing_found(pattern, asked, [f.folder for f in cat.folders])


#: Columns of the listing in display order: (header, justify). :data:`PRIORITY` says which
#: go first when the terminal is too narrow for all (``--json`` always has every field).
COLUMNS = (("make", "left"), ("code", "left"), ("designation", "left"), ("I N·s", "right"), ("F̄ N", "right"),
           ("burn s", "right"), ("Ø mm", "right"), ("L mm", "right"), ("delays", "left"), ("full kg", "right"),
           ("prop kg", "right"), ("data", "left"), ("file", "left"), ("curve", "left"))
PRIORITY = ("code", "make", "I N·s", "Ø mm", "L mm", "burn s", "delays", "F̄ N", "file", "full kg", "prop kg",
            "data", "curve", "designation")
#: With ``--all`` the curves of one motor must be told apart: their file and role first.
PRIORITY_ALL = ("code", "make", "I N·s", "file", "curve", "burn s", "Ø mm", "L mm", "data", "delays", "F̄ N",
                "full kg", "prop kg", "designation")


def _cells(e) -> dict[str, str]:
    return {"make": e.manufacturer, "code": e.code, "designation": e.designation, "I N·s": f"{e.total_impulse_ns:.1f}",
            "F̄ N": f"{e.average_thrust_n:.1f}", "burn s": f"{e.burn_time_s:.2f}", "Ø mm": f"{e.diameter_mm:g}",
            "L mm": f"{e.length_mm:g}", "delays": e.delays or "–", "full kg": f"{e.loaded_mass_kg:.4g}",
            "prop kg": f"{e.propellant_mass_kg:.4g}", "data": e.data_source or "–", "file": e.file,
            "curve": "chosen" if e.chosen else "alternate"}


def _table(rows, show_curve: bool, hidden: int, width: int):
    """The listing as a rich table no wider than ``width``: columns dropped by :data:`PRIORITY`."""
    from rich import box
    from rich.cells import cell_len
    from rich.table import Table

    cells = [_cells(e) for e in rows]
    # each column: its widest cell, rich's padding of one space either side, a separator
    needed = {name: max([cell_len(name)] + [cell_len(c[name]) for c in cells]) + 3 for name, _ in COLUMNS}
    shown: set[str] = set()
    total = 1  # the table's last edge
    for name in PRIORITY_ALL if show_curve else PRIORITY:
        if name == "curve" and not show_curve:
            continue
        if total + needed[name] <= width or not shown:
            shown.add(name)
            total += needed[name]
    caption = ["I total impulse, F̄ average thrust (I over the burn between 5 % of peak thrust, as ThrustCurve.org "
               "states it), burn: to the curve's last point, Ø diameter, L length, full = loaded mass, prop = propellant",
               "data: ThrustCurve.org's source (cert, mfr, user)"]
    if hidden:
        caption.append(f"{hidden} more curves of these motors with --all")
    left_out = [name for name, _ in COLUMNS if name not in shown and (name != "curve" or show_curve)]
    if left_out:
        caption.append(f"not shown in this width: {', '.join(left_out)} (--json has every field)")
    table = Table(show_header=True, header_style="bold", box=box.SIMPLE_HEAD, caption="; ".join(caption))
    columns = [(name, justify) for name, justify in COLUMNS if name in shown]
    for name, justify in columns:
        table.add_column(name, justify=justify, no_wrap=True)
    for c in cells:
        table.add_row(*(c[name] for name, _ in columns))
    return table


def motors(
    pattern: Optional[str] = typer.Argument(None, help="Shell-style filter on code, designation, file or 'maker code', "
                                                       "e.g. 'K*' (default: every motor)."),
    klass: Optional[str] = typer.Option(None, "--class", help="Impulse class: A … O, or 1/2A, 1/4A, 1/8A."),
    diameter: Optional[float] = typer.Option(None, "--diameter", help="Motor diameter in mm (±1 mm), e.g. 54."),
    maker: Optional[str] = typer.Option(None, "--maker", help="Manufacturer, any spelling: Cesaroni, CTI, AT, AMW…"),
    min_impulse: Optional[float] = typer.Option(None, "--min-impulse", help="Smallest total impulse, N·s."),
    max_impulse: Optional[float] = typer.Option(None, "--max-impulse", help="Largest total impulse, N·s."),
    every_curve: bool = typer.Option(False, "--all", help="List every curve of each motor, not only its chosen one."),
    plot: Optional[Path] = typer.Option(None, "--plot", help=f"Write thrust-curve PNGs into this folder "
                                                              f"(at most {MAX_PLOTS} motors)."),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
) -> None:
    """Search the motor library: shipped motors/, $ROCKETSIM_MOTOR_PATH and ./motors."""
    from rocketsim.motors.library import catalogue
    from rocketsim.motors.search import MotorQuery, search

    say = Printer(as_json=as_json, quiet=quiet)
    wanted_class, key = _check_options(klass, diameter, maker, min_impulse, max_impulse)
    with guarded(plot):
        local = Path("motors")
        cat = catalogue([local] if local.is_dir() else None)
        for skipped in cat.skipped:
            say.warn(f"skipped unreadable motor file {skipped.summary()}")
        result = search(cat.entries, MotorQuery(pattern, wanted_class, key, diameter, min_impulse, max_impulse,
                                                every_curve))
        rows = list(result.rows)
        if plot is not None and rows:
            motors_found = len({(e.folder, e.motor) for e in rows})
            if len(rows) > MAX_PLOTS:
                raise fail(EXIT_INPUT, f"rocketsim motors: --plot: {len(rows)} curves of {motors_found} motors match; "
                                       f"narrow the search to at most {MAX_PLOTS} (a pattern, --class, --diameter, "
                                       "--maker, an impulse range)")
            from rocketsim.output.motor_plot import write_motor_plots  # matplotlib: only when drawing

            written = write_motor_plots(rows, plot)
        else:
            written = []
    say.json([e.record() for e in rows])
    if rows:
        from rocketsim.cli.common import console

        say.table(_table(rows, every_curve, 0 if every_curve else result.matched - len(rows), console.width))
    else:
        say.line(_nothing_found(pattern, klass, diameter, maker, min_impulse, max_impulse, cat))
    for path in written:
        say.line(f"wrote {path}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(motors)
