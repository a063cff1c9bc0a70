"""``rocketsim atmosphere [MISSION] -o table.csv``: the atmosphere table a mission flies
through, as a CSV (DESIGN §5 header) plus ``atmosphere.png`` beside it.

The table is exactly :func:`rocketsim.flight.fly.mission_atmosphere` of the mission (any
source, extended to 86 km, with the optional constant wind), so what a flyer inspects is
what ``fly`` uses. The plot's default range ends at 15 km ASL or where the source's own
data ends, whichever is lower (see :mod:`rocketsim.output.atmosphere_plot`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
import typer

from rocketsim.cli.common import DEFAULT_MISSION, EXIT_INPUT, console, fail, guarded, output_dir

PNG_NAME = "atmosphere.png"


def _source_name(mission) -> str:
    """Short label of the mission's atmosphere source for the plot title."""
    spec = mission.atmosphere
    files: list[Path] = []
    if spec.file is not None:
        files = [Path(spec.file)]
    elif isinstance(spec.files, dict):
        files = [Path(p) for p in spec.files.values()]
    elif spec.files:
        files = [Path(p) for p in spec.files]
    text = f"source {spec.source}"
    if files:
        names = ", ".join(p.name for p in files[:3]) + (", ..." if len(files) > 3 else "")
        text += f" ({names})"
    if spec.time is not None:
        text += f" at {spec.time.isoformat(sep=' ')}"
    if spec.wind is not None:
        text += f" + constant wind {spec.wind.speed:g} m/s from {spec.wind.from_deg:g}°"
    return text


def atmosphere(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    output: Optional[Path] = typer.Option(
        None, "-o", "--output", help="CSV to write (default out/<mission stem>/atmosphere.csv); atmosphere.png goes beside it."
    ),
    top: Optional[float] = typer.Option(None, "--top", help="Top of the plot, m above mean sea level."),
) -> None:
    """Write the atmosphere table the mission uses (CSV) and a plot of it (atmosphere.png)."""
    from rocketsim.atmosphere.build import build_atmosphere_and_top
    from rocketsim.formats.atmosphere_csv import write_atmosphere_csv
    from rocketsim.mission.loader import load_mission
    from rocketsim.output.atmosphere_plot import atmosphere_figure, wind_from_deg
    from rocketsim.output.atomic import save_figure

    csv_path = output if output is not None else output_dir(mission, None) / "atmosphere.csv"
    if csv_path.is_dir():
        raise fail(EXIT_INPUT, f"{csv_path}: is a folder; give the CSV file to write (-o table.csv)")
    png_path = csv_path.parent / PNG_NAME
    with guarded():
        loaded = load_mission(mission)
        table, source_top = build_atmosphere_and_top(loaded.atmosphere, loaded.launch.site, loaded.source_label)
        site = loaded.launch.site.altitude
        try:
            csv_path.parent.mkdir(parents=True, exist_ok=True)
            write_atmosphere_csv(table, csv_path)
            fig = atmosphere_figure(table, site, top, source_top_m=source_top, title=_source_name(loaded))
            save_figure(fig, png_path)
        except OSError as exc:
            raise fail(EXIT_INPUT, f"{exc.filename or csv_path}: cannot write ({exc.strerror or exc})") from None

    east, north, _, rho, temp = table.sample(site)
    speed = float(np.hypot(east, north))
    wind = f"{speed:.1f} m/s from {float(wind_from_deg(east, north)):.0f}°" if speed >= 0.05 else "calm"
    z = table.altitude_m
    extended = f" (source data to {source_top:.0f} m; ISA-based above)" if source_top < z[-1] - 1.0 else ""
    for line in (
        f"{_source_name(loaded)}: {z.size} levels, {z[0]:.0f} to {z[-1]:.0f} m ASL{extended}",
        f"at the pad ({site:.0f} m ASL): wind {wind}, {temp - 273.15:.1f} °C, {rho:.3f} kg/m³",
        f"wrote {csv_path} and {png_path}",
    ):
        console.print(line, markup=False, soft_wrap=True)


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(atmosphere)
