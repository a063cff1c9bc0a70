"""``rocketsim init [FILE] [--force]``: a commented template mission that flies as written.

The template is the CLV2 single-stage rocket on a Cesaroni K660 (the shipped
``missions/clv2s1_k660.toml``: parts from the CRS design CLV2s1.xml, S. Box 2008), with a
comment on every key saying what it is, its unit and its default, so a flyer can start
from it and change one thing at a time. It is written atomically and never over an
existing file unless ``--force`` is given. A test flies it as written. The text is
:func:`rocketsim.mission.template.template_text`.
"""

from __future__ import annotations

from pathlib import Path

import typer

from rocketsim.cli.common import DEFAULT_MISSION, EXIT_INPUT, Printer, fail, force_option, json_option, quiet_option
from rocketsim.mission.template import template_text


def init(
    file: Path = typer.Argument(DEFAULT_MISSION, help="Mission file to write (default ./mission.toml)."),
    force: bool = force_option("overwrite an existing file"),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
) -> None:
    """Write a commented template mission that flies as written."""
    from rocketsim.atomic import atomic_write_text

    say = Printer(as_json=as_json, quiet=quiet)
    if file.is_dir():
        raise fail(EXIT_INPUT, f"{file}: is a folder; give the mission file to write (e.g. {file / 'mission.toml'})")
    if file.exists() and not force:
        raise fail(EXIT_INPUT, f"{file}: already exists; use --force to overwrite it")
    folder = file.parent if str(file.parent) else Path(".")
    if not folder.is_dir():
        raise fail(EXIT_INPUT, f"{file}: the folder {folder} does not exist")
    try:
        atomic_write_text(file, template_text(file.name))
    except OSError as exc:
        raise fail(EXIT_INPUT, f"{file}: cannot write ({exc.strerror or exc})") from None
    say.line(f"wrote {file}; fly it with: rocketsim fly {file}")
    say.json({"mission_file": str(file)})


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command()(init)
