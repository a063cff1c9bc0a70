"""``rocketsim atmosphere [MISSION] -o table.csv``: the atmosphere table a mission flies
through, as a CSV (the atmosphere table's header, docs/atmosphere.md) plus ``atmosphere.png``
beside it.

Without ``-o`` both go to the command's own folder, ``out/<stem>-atmosphere/``, under the
folder rules every folder command follows (:mod:`rocketsim.output.folders`: a marker
naming the command and mission, a lock while writing, a refusal of a folder holding
another command's or mission's results unless ``--force``), never into fly's
``out/<stem>/``. ``-o FILE`` names the CSV as before (no folder claimed).

The files are :func:`rocketsim.output.atmosphere_files.write_atmosphere_outputs`' (the table
exactly the one ``fly`` uses: any source, extended to 86 km, with the optional constant
wind). The plot's default range ends at 15 km ASL or where the source's own
data ends, whichever is lower (see :mod:`rocketsim.output.atmosphere_plot`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli.common import (
    input_notes,
    DEFAULT_MISSION, EXIT_INPUT, Printer, check_option, claim_output, fail, force_option, guarded, json_option,
    output_dir, quiet_option,
)

PNG_NAME = "atmosphere.png"
CSV_NAME = "atmosphere.csv"
#: Highest --top accepted: the table ends at 86 km (the US Standard Atmosphere's top).
MAX_TOP_M = 86_000.0


def atmosphere(
    mission: Path = typer.Argument(DEFAULT_MISSION, help="Mission TOML file."),
    output: Optional[Path] = typer.Option(
        None, "-o", "--output",
        help="CSV to write (default out/<mission stem>-atmosphere/atmosphere.csv); atmosphere.png goes beside it."
    ),
    top: Optional[float] = typer.Option(None, "--top", help="Top of the plot, m above mean sea level."),
    force: bool = force_option("write into a default folder holding other results"),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
) -> None:
    """Write the atmosphere table the mission uses (CSV) and a plot of it (atmosphere.png)."""
    import numpy as np  # here, not at module level: `rocketsim --help` need not load numpy

    from rocketsim.mission.loader import load_mission
    from rocketsim.output.atmosphere_files import source_label, write_atmosphere_outputs
    from rocketsim.output.atmosphere_plot import wind_from_deg
    from rocketsim.output.folders import check_file_output

    say = Printer(as_json=as_json, quiet=quiet)
    csv_path = output if output is not None else output_dir(mission, None, "atmosphere") / CSV_NAME
    if csv_path.is_dir():
        raise fail(EXIT_INPUT, f"{csv_path}: is a folder; give the CSV file to write (-o table.csv)")
    png_path = csv_path.parent / PNG_NAME
    with guarded(csv_path):
        check_option(top, "--top", low=-1000.0, high=MAX_TOP_M)
        loaded = load_mission(mission)
        for line in input_notes(loaded):
            say.note(line)
        if output is None:  # the command's own folder, claimed before reading the weather
            with claim_output(mission, None, "atmosphere", force) as folder:
                files = write_atmosphere_outputs(loaded, csv_path, png_path, top)
                folder.record([csv_path, png_path])
        else:
            check_file_output(csv_path)  # before reading the weather: an unwritable output is exit 2 now
            files = write_atmosphere_outputs(loaded, csv_path, png_path, top)
    table, source_top, site = files.table, files.source_top_m, files.pad_altitude_m

    east, north, _, rho, temp = table.sample(site)
    speed = float(np.hypot(east, north))
    wind_from = float(wind_from_deg(east, north))
    wind = f"{speed:.1f} m/s from {wind_from:.0f}°" if speed >= 0.05 else "calm"
    z = table.altitude_m
    extended = f" (source data to {source_top:.0f} m; ISA-based above)" if source_top < z[-1] - 1.0 else ""
    for line in (
        f"{source_label(loaded)}: {z.size} levels, {z[0]:.0f} to {z[-1]:.0f} m ASL{extended}",
        f"at the pad ({site:.0f} m ASL): wind {wind}, {temp - 273.15:.1f} °C, {rho:.3f} kg/m³",
        f"wrote {csv_path} and {png_path}",
    ):
        say.line(line)
    say.json({
        "mission_file": str(mission), "source": loaded.atmosphere.source, "table": str(csv_path), "plot": str(png_path),
        "levels": int(z.size), "altitude_min_m": float(z[0]), "altitude_max_m": float(z[-1]),
        "source_top_m": float(source_top),
        "pad": {"altitude_asl_m": float(site), "wind_speed_mps": speed, "wind_from_deg": wind_from if speed >= 0.05 else None,
                "temperature_K": float(temp), "density_kgm3": float(rho)},
    })


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(atmosphere)
