"""``rocketsim import DESIGN -o mission.toml``: a Rocksim or OpenRocket design → a mission TOML.

A thin layer over :mod:`rocketsim.importers.design` (docs/commands.md): one design (Rocksim
``.rkt`` or OpenRocket ``.ork``, told apart by content), or the manual's three-file
Rocksim route (``--combined A.rkt --booster B.rkt --upper C.rkt``). ``--config`` picks an
OpenRocket motor configuration (name, id or number; default the design's selected one)
and ``--simulation`` the stored simulation whose launch settings are used (default: the
one flying the configuration). The TOML is written atomically and never over an existing
file unless ``--force`` is given; the importer's warnings go to stderr, one line each.
``--json`` prints one JSON document (the mission written, warnings, parts, motors) and
``--quiet`` nothing on stdout. Rocksim motor names given with ``--motor``/``--upper-motor``
are looked up the way the mission loader will (the shipped motors and a ``motors/`` folder
beside the written mission), so a misspelt motor fails here, not at ``fly``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli.common import EXIT_INPUT, Printer, fail, force_option, guarded, json_option, quiet_option


def _check_motor(name: str | None, option: str, output: Path) -> None:
    """Raise InputError when ``name`` is not a motor the loader will find."""
    if name is None:
        return
    from rocketsim.motors.library import find_motor

    local = output.parent / "motors"
    find_motor(name, search_dirs=[local] if local.is_dir() else None, source="rocketsim import", where=option)


def _write_new(path: Path, text: str, force: bool) -> None:
    """Write ``text`` to ``path`` atomically: over an existing file only with ``force``
    (:func:`rocketsim.atomic.atomic_write_text`), else as a new file that is never written
    over, even one appearing meanwhile (:func:`rocketsim.atomic.atomic_create_text`)."""
    from rocketsim.atomic import atomic_create_text, atomic_write_text

    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise fail(EXIT_INPUT, f"{path}: the folder {folder} does not exist")
    if not force and path.exists():
        raise fail(EXIT_INPUT, f"{path}: already exists; use --force to overwrite it")
    try:
        if force:
            atomic_write_text(path, text)
        else:
            atomic_create_text(path, text)
    except FileExistsError:
        raise fail(EXIT_INPUT, f"{path}: already exists; use --force to overwrite it") from None
    except OSError as exc:
        raise fail(EXIT_INPUT, f"{path}: cannot write the file ({exc.strerror or exc})") from None


def import_design(
    designs: Optional[list[Path]] = typer.Argument(
        None, help="Design file: OpenRocket .ork or Rocksim .rkt (or three Rocksim files: combined, booster, upper).",
        show_default=False),
    output: Path = typer.Option(..., "-o", "--output", help="Mission TOML to write.", show_default=False),
    config: Optional[str] = typer.Option(None, "--config", help="OpenRocket motor configuration: name, id or number "
                                         "(default: the design's selected one)."),
    simulation: Optional[str] = typer.Option(None, "--simulation", help="OpenRocket stored simulation (number or name) "
                                             "whose launch settings to use (default: the one flying the configuration)."),
    motor: Optional[str] = typer.Option(None, "--motor", help="Rocksim: motor name (e.g. K660); the booster's in a staged rocket."),
    motor_position: Optional[float] = typer.Option(
        None, "--motor-position", help="Rocksim: m from the nose tip to the motor's front (default: the mount's engine block or front)."
    ),
    upper_motor: Optional[str] = typer.Option(None, "--upper-motor", help="Rocksim: motor of the upper stage(s) of a staged rocket."),
    upper_motor_position: Optional[float] = typer.Option(
        None, "--upper-motor-position", help="Rocksim: m from the nose tip to the upper motor's front."
    ),
    combined: Optional[Path] = typer.Option(None, "--combined", help="Rocksim three-file route: the stacked rocket."),
    booster: Optional[Path] = typer.Option(None, "--booster", help="Rocksim three-file route: the booster alone."),
    upper: Optional[Path] = typer.Option(None, "--upper", help="Rocksim three-file route: the upper stage alone."),
    force: bool = force_option("overwrite an existing output file"),
    as_json: bool = json_option(),
    quiet: bool = quiet_option(),
) -> None:
    """Convert an OpenRocket or Rocksim design into a commented mission TOML (check its launch settings)."""
    from rocketsim.cli.common import check_option
    from rocketsim.importers.design import import_design as import_one, import_rocksim

    say = Printer(as_json=as_json, quiet=quiet)
    paths = list(designs or [])
    if not paths and not (combined or booster or upper):
        raise fail(EXIT_INPUT, "rocketsim import: give a design file (or --combined, --booster and --upper)")
    folder = output.parent if str(output.parent) else Path(".")
    if not folder.is_dir():
        raise fail(EXIT_INPUT, f"{output}: the folder {folder} does not exist")
    if not force and output.exists():
        raise fail(EXIT_INPUT, f"{output}: already exists; use --force to overwrite it")
    with guarded(output):
        check_option(motor_position, "--motor-position")
        check_option(upper_motor_position, "--upper-motor-position")
        _check_motor(motor, "--motor", output)
        _check_motor(upper_motor, "--upper-motor", output)
        if len(paths) == 1 and not (combined or booster or upper):
            result = import_one(paths[0], config=config, simulation=simulation, motor=motor, motor_position=motor_position,
                                upper_motor=upper_motor, upper_motor_position=upper_motor_position)
        else:
            if config is not None or simulation is not None:
                raise fail(EXIT_INPUT, "rocketsim import: --config and --simulation go with one OpenRocket design")
            result = import_rocksim(paths, motor, motor_position, combined=combined, booster=booster, upper=upper,
                                    upper_motor=upper_motor, upper_motor_position=upper_motor_position)
        _write_new(output, result.toml_text, force)
    for warning in result.warnings:
        say.warn(warning)
    stages = result.details.get("stages", [])
    say.line(f"wrote {output} ({f'{len(stages)} stages, ' if len(stages) > 1 else ''}{result.parts} parts, "
             f"{len(result.warnings)} warning{'' if len(result.warnings) == 1 else 's'})")
    motors = result.details.get("motors", [])
    missing = [m["name"] for m in motors if m.get("found") is False]
    if not motors:
        say.line("no motor given: add one with --motor (or edit the file) before flying it")
    elif missing:
        say.line(f"not in the motor library: {', '.join(dict.fromkeys(missing))} (placeholders in the file: edit before flying)")
    say.json({"mission": str(output), "warnings": list(result.warnings), **result.details})


def register(app: typer.Typer) -> None:
    """Add the command to the app (``import`` is a Python keyword, hence the name)."""
    app.command("import")(import_design)
