"""``rocketsim deliver [MISSION] --target X,Y [--target-latlon LAT,LON] [--tolerance 10]
[--max-iter 20] [--max-declination 20] [-o DIR] [--strict] [--force] [--json] [--quiet]``: the rail setting that lands the rocket
(the upper stage of a staged mission) on a target (manual §3.6–3.7).

Each flight of the search is printed as it finishes; the final setting's flight is
written into ``out/<stem>-deliver/`` (or ``-o DIR``; claimed before the first flight) by
:func:`rocketsim.deliver.files.write_deliver_outputs`: like ``rocketsim fly``'s, with
``declination_deg``, ``bearing_deg``, ``iterations`` and ``miss_distance_m`` added to
``summary.json`` and the target marked on ``trajectory.png``. A target that cannot be reached exits 4 with the closest landing found.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import typer
from rich.table import Table

from rocketsim.cli.result_tables import units_option
from rocketsim.cli.common import (
    input_notes,
    DEFAULT_MISSION,
    EXIT_DELIVERY,
    EXIT_INPUT,
    Printer,
    check_option,
    claim_output,
    fail,
    force_option,
    guarded,
    json_option,
    note_first_compile,
    out_option,
    output_dir,
    quiet_option,
    strict_exit,
    strict_option,
    warning_lines,
)
from rocketsim.errors import InputError

#: Most flights a search may take (each is a full flight; more is a typo).
MAX_ITER = 1000


def parse_pair(text: str, option: str) -> tuple[float, float]:
    """``"300,-120"`` → (300.0, -120.0); an InputError naming ``option`` otherwise."""
    parts = [p.strip() for p in text.split(",")]
    try:
        if len(parts) != 2:
            raise ValueError
        a, b = float(parts[0]), float(parts[1])
        if not (math.isfinite(a) and math.isfinite(b)):
            raise ValueError
    except ValueError:
        raise InputError.single("command line", option, f"expected two numbers separated by a comma, got {text!r}") from None
    return a, b


def _target_from_latlon(loaded, text: str) -> tuple[float, float]:
    from rocketsim.deliver.target import target_from_latlon

    lat, lon = parse_pair(text, "--target-latlon")
    return target_from_latlon(loaded, lat, lon)


def _line(n: int, it) -> str:
    if math.isnan(it.miss):
        where = "did not land"
    else:
        where = f"landing ({it.landing_x:8.1f}, {it.landing_y:8.1f}) m, miss {it.miss:8.1f} m"
    return f"flight {n:2d}: declination {it.declination:6.2f}°, bearing {it.bearing:6.1f}° → {where}"


def history_table(history, target: tuple[float, float], title: str) -> Table:
    """One row per flight of the search."""
    table = Table(title=title, header_style="bold")
    for col in ("flight", "declination (°)", "bearing (°)", "landing east (m)", "landing north (m)", "miss (m)"):
        table.add_column(col, justify="right")
    for n, it in enumerate(history, 1):
        landed = not math.isnan(it.miss)
        table.add_row(str(n), f"{it.declination:.2f}", f"{it.bearing:.1f}",
                      f"{it.landing_x:.1f}" if landed else "—", f"{it.landing_y:.1f}" if landed else "—",
                      f"{it.miss:.1f}" if landed else "did not land")
    table.caption = f"target ({target[0]:.1f}, {target[1]:.1f}) m east, north of the pad"
    return table


def deliver(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    target: Optional[str] = typer.Option(None, "--target", help="Target X,Y in m east,north of the pad, e.g. 300,-120."),
    target_latlon: Optional[str] = typer.Option(None, "--target-latlon", help="Target LAT,LON in degrees (needs the site's coordinates)."),
    tolerance: float = typer.Option(10.0, "--tolerance", help="Landing within this distance of the target, m."),
    max_iter: int = typer.Option(20, "--max-iter", help="Most flights to try."),
    max_declination: float = typer.Option(20.0, "--max-declination", help="Largest rail declination allowed, degrees."),
    out: Optional[Path] = out_option("deliver"),
    strict: bool = strict_option(),
    force: bool = force_option(),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
    units: str = units_option(),
) -> None:
    """Find the rail declination and bearing that land the rocket (upper stage) on a target."""
    from rocketsim.deliver.solver import deliver as solve
    from rocketsim.errors import DeliveryError
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission

    say = Printer(as_json=as_json, quiet=quiet)
    if (target is None) == (target_latlon is None):
        raise fail(EXIT_INPUT, "command line: give the target with exactly one of --target X,Y or --target-latlon LAT,LON")
    folder_path = output_dir(mission, out, "deliver")
    with guarded(folder_path):
        from rocketsim.deliver.files import write_deliver_outputs
        from rocketsim.output.units import check_units

        units = check_units(units)
        check_option(tolerance, "--tolerance", low=0.0, low_open=True)
        check_option(max_iter, "--max-iter", low=1, high=MAX_ITER)
        check_option(max_declination, "--max-declination", low=0.0, low_open=True, high=45.0)
        goal = parse_pair(target, "--target") if target is not None else None
        loaded = load_mission(mission)
        for line in input_notes(loaded):
            say.note(line)
        if goal is None:
            goal = _target_from_latlon(loaded, target_latlon)
            say.line(f"target {target_latlon} is ({goal[0]:.1f}, {goal[1]:.1f}) m east, north of the pad")
        # Claimed before the first flight: an output folder that cannot be written (or holds
        # other results) is exit 2 now, not after every iteration has flown.
        with claim_output(mission, out, "deliver", force) as folder:
            prepared = prepare(loaded)  # reads the motor and atmosphere files: bad input stops here
            note_first_compile(not say.chatty)
            flights: list = []

            def show(it) -> None:
                flights.append(it)
                say.line(_line(len(flights), it))

            try:
                result = solve(prepared, goal, tolerance_m=tolerance, max_iter=max_iter,
                               max_declination_deg=max_declination, callback=show)
            except DeliveryError as exc:
                say.table(history_table(flights, goal, f"{loaded.name}: not delivered"))
                raise fail(EXIT_DELIVERY, f"delivery failed: {exc}") from None
            summary, written = write_deliver_outputs(result, loaded, folder.path, goal, units=units)
            folder.record(written)
    for line in warning_lines(summary.get("warnings", ())):
        say.warn(line)
    say.json(summary)
    say.table(history_table(result.history, goal, f"{loaded.name}: delivered"))
    # From summary.json's (rounded) values, so the line and the file never disagree in the last digit.
    say.line(f"rail setting: declination {summary['declination_deg']:.2f}°, bearing {summary['bearing_deg']:.1f}° → "
             f"landing ({result.landing[0]:.1f}, {result.landing[1]:.1f}) m, {summary['miss_distance_m']:.1f} m from "
             f"the target after {summary['iterations']} flights")
    if units != "si":  # the rail setting and the flight with feet beside metres (the report has both too)
        from rocketsim.cli.result_tables import rich_table
        from rocketsim.output.result_rows import delivery_table, flight_table, site_altitude_known

        say.table(rich_table(delivery_table(summary, units), "rail setting"))
        say.table(rich_table(flight_table(summary, units, site_altitude_known(loaded.launch.site)), "flight"))
    say.line(f"outputs in {folder_path}/")
    if strict:
        strict_exit(summary.get("warnings", ()))


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(deliver)
