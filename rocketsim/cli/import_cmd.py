"""``rocketsim import DESIGN.rkt [...] -o mission.toml``: Rocksim designs → a mission TOML.

A thin layer over :func:`rocketsim.mission.importer.import_rocksim` (manual §1.1, issue 8):
one design (single or multi-stage), or the manual's three-file route
(``--combined A.rkt --booster B.rkt --upper C.rkt``). The TOML is written atomically and
never over an existing file unless ``--force`` is given; the importer's warnings go to
stderr, one line each. Motor names given with ``--motor``/``--upper-motor`` are looked up
the way the mission loader will look them up (the shipped ``motors/`` and a ``motors/``
folder beside the written mission), so a misspelt motor fails here, not at ``fly``.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Optional

import typer

from rocketsim.cli.common import EXIT_INPUT, console, error_console, fail, guarded


def _check_motor(name: str | None, option: str, output: Path) -> None:
    """Raise InputError when ``name`` is not a motor the loader will find."""
    if name is None:
        return
    from rocketsim.rocket.motor_library import find_motor

    local = output.parent / "motors"
    find_motor(name, search_dirs=[local] if local.is_dir() else None, source="rocketsim import", where=option)


def _write_new(path: Path, text: str, force: bool) -> None:
    """Write ``text`` to ``path`` atomically (temporary sibling, fsync, then rename).

    Without ``force`` the final step is a hard link, which fails if ``path`` exists, so a
    file that appears meanwhile is not overwritten either; where hard links are not
    supported it falls back to an existence check and a rename.
    """
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise fail(EXIT_INPUT, f"{path}: the folder {folder} does not exist")
    if not force and path.exists():
        raise fail(EXIT_INPUT, f"{path}: already exists; use --force to overwrite it")
    try:
        _link_or_replace(path, folder, text, force)
    except OSError as exc:
        raise fail(EXIT_INPUT, f"{path}: cannot write the file ({exc.strerror or exc})") from None


def _link_or_replace(path: Path, folder: Path, text: str, force: bool) -> None:
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, 0o644)
        if force:
            os.replace(tmp, path)
            return
        try:
            os.link(tmp, path)
        except FileExistsError:
            raise fail(EXIT_INPUT, f"{path}: already exists; use --force to overwrite it") from None
        except OSError:  # no hard links on this file system
            if path.exists():
                raise fail(EXIT_INPUT, f"{path}: already exists; use --force to overwrite it") from None
            os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def import_design(
    designs: Optional[list[Path]] = typer.Argument(
        None, help="Rocksim .rkt design (one file; or three: combined, booster, upper).", show_default=False
    ),
    output: Path = typer.Option(..., "-o", "--output", help="Mission TOML to write.", show_default=False),
    motor: Optional[str] = typer.Option(None, "--motor", help="Motor name (e.g. K660); the booster's in a staged rocket."),
    motor_position: Optional[float] = typer.Option(
        None, "--motor-position", help="m from the nose tip to the motor's front (default: the mount's engine block or front)."
    ),
    upper_motor: Optional[str] = typer.Option(None, "--upper-motor", help="Motor of the upper stage(s) of a staged rocket."),
    upper_motor_position: Optional[float] = typer.Option(
        None, "--upper-motor-position", help="m from the nose tip to the upper motor's front."
    ),
    combined: Optional[Path] = typer.Option(None, "--combined", help="Three-file route: the stacked rocket."),
    booster: Optional[Path] = typer.Option(None, "--booster", help="Three-file route: the booster alone."),
    upper: Optional[Path] = typer.Option(None, "--upper", help="Three-file route: the upper stage alone."),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing output file."),
) -> None:
    """Convert a Rocksim design into a commented mission TOML (check its launch settings)."""
    from rocketsim.mission.importer import import_rocksim

    paths = list(designs or [])
    if not paths and not (combined or booster or upper):
        raise fail(EXIT_INPUT, "rocketsim import: give a design file (or --combined, --booster and --upper)")
    folder = output.parent if str(output.parent) else Path(".")
    if not folder.is_dir():
        raise fail(EXIT_INPUT, f"{output}: the folder {folder} does not exist")
    if not force and output.exists():
        raise fail(EXIT_INPUT, f"{output}: already exists; use --force to overwrite it")
    with guarded():
        _check_motor(motor, "--motor", output)
        _check_motor(upper_motor, "--upper-motor", output)
        result = import_rocksim(
            paths,
            motor,
            motor_position,
            combined=combined,
            booster=booster,
            upper=upper,
            upper_motor=upper_motor,
            upper_motor_position=upper_motor_position,
        )
        _write_new(output, result.toml_text, force)
    for warning in result.warnings:
        error_console.print(f"warning: {warning}", markup=False, soft_wrap=True)
    n_parts = sum(len(s.parts) for s in result.stages)
    stages = f"{len(result.stages)} stages, " if len(result.stages) > 1 else ""
    console.print(
        f"wrote {output} ({stages}{n_parts} parts, {len(result.warnings)} warning"
        f"{'' if len(result.warnings) == 1 else 's'})",
        markup=False,
        soft_wrap=True,
    )
    if motor is None:
        console.print("no motor given: add one with --motor (or edit the file) before flying it", markup=False, soft_wrap=True)


def register(app: typer.Typer) -> None:
    """Add the command to the app (``import`` is a Python keyword, hence the name)."""
    app.command("import")(import_design)
