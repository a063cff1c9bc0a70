"""What every command shares: options, printing, output folders, errors and exit codes (docs/commands.md).

How a command uses this module (every command: fly, monte, deliver, info, motors, import,
atmosphere, init)::

    from rocketsim.cli.common import (DEFAULT_MISSION, Printer, check_option, claim_output, force_option,
                                      guarded, json_option, out_option, quiet_option, strict_exit,
                                      strict_option, warning_lines)

    def info(mission: Path = typer.Argument(DEFAULT_MISSION, ...),
             out: Path | None = out_option("info"),        # -o DIR (folder commands; default out/<stem>-info/)
             as_json: bool = json_option(),                # --json
             quiet: bool = quiet_option(),                 # --quiet / -q
             force: bool = force_option()) -> None:        # --force (folder rules)
        say = Printer(as_json=as_json, quiet=quiet)
        with guarded(output_dir(mission, out, "info")):   # InputError → exit 2, one line each, ...
            check_option(value, "--top", low=0.0)          # numeric options: finite and in range, one line
            loaded = load_mission(mission)
            with claim_output(mission, out, "info", force) as folder:   # lock + marker + probe, BEFORE the work
                written = write_things(folder.path)
                folder.record(written)                    # marker lists the files; stale ones removed
        for line in warning_lines(summary["warnings"]):   # {code, message} dicts or strings
            say.warn(line)                                 # "warning: ..." on stderr, always (even --quiet)
        say.note("...")                                    # "note: ..." on stderr, not with --quiet
        say.table(rich_table)                              # stdout, not with --json or --quiet
        say.line("outputs in ...")                         # likewise
        say.json(document)                                 # with --json: ONE JSON document, alone on stdout
        if strict:                                         # strict: bool = strict_option()
            strict_exit(summary["warnings"])               # exit 5 when there is a warning

A command whose ``-o`` names a file (import, atmosphere) calls
``rocketsim.output.folders.check_file_output(path)`` before its work instead of
``claim_output``.

Rules the helpers enforce: with ``--json`` stdout carries exactly one JSON document (tables and
lines are suppressed; warnings, notes and errors go to stderr); with ``--quiet`` stdout is
empty and only warnings and errors reach stderr (``--quiet`` wins over ``--json``).
Non-finite floats become ``null`` so the JSON is valid.

:func:`guarded` is the only place that turns the library's exceptions into console lines and
exit codes: InputError → 2 (one line per problem, never a traceback; an output that cannot be
written is exit 2 too, naming the path), SimulationError → 3, DeliveryError → 4,
Ctrl-C → 130 (also when it arrives inside the numba kernel), anything else → 1 with a
one-line "this is a bug" message (set ROCKETSIM_DEBUG=1 for the traceback).

Broken pipes (``rocketsim fly … | head -1``): :func:`install_pipe_guard` (called by ``main``)
makes a closed stdout or stderr drop the rest of the output silently; the command still
finishes its work (files written) and exits with its own code — a reader that stops early
never turns a good run into a failure, and there is never a traceback.
"""

from __future__ import annotations

import errno
import json
import math
import os
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import typer
from rich.console import Console

from rocketsim.output.json_values import json_finite
from rocketsim.errors import DeliveryError, InputError, SimulationError

EXIT_OK = 0
EXIT_BUG = 1
EXIT_INPUT = 2
EXIT_SIMULATION = 3
EXIT_DELIVERY = 4
EXIT_STRICT = 5
EXIT_INTERRUPTED = 130

DEFAULT_MISSION = Path("mission.toml")

console = Console(highlight=False)
error_console = Console(stderr=True, highlight=False)

#: The default output folder of each folder command, after ``out/<mission stem>`` (docs/outputs.md).
FOLDER_SUFFIX = {"fly": "", "monte": "-monte", "deliver": "-deliver", "info": "-info", "atmosphere": "-atmosphere"}


# --- options shared by every command --------------------------------------------------------

def json_option() -> Any:
    """``--json``: the command's results as one JSON document alone on stdout (a flag; it
    wins over ``--quiet``, which then only silences the notes and progress on stderr)."""
    return typer.Option(False, "--json",
                        help="Print the results as one JSON document, alone on stdout (also with --quiet).")


def quiet_option() -> Any:
    """``--quiet`` / ``-q``: nothing on stdout; errors and warnings still on stderr."""
    return typer.Option(False, "--quiet", "-q",
                        help="Print nothing on stdout but the --json document if asked for; no notes or progress "
                             "(errors and warnings still go to stderr).")


def force_option(what: str = "write into an output folder holding other results") -> Any:
    """``--force``: do what the folder rules would refuse."""
    return typer.Option(False, "--force", help=f"{what[0].upper()}{what[1:]}.")


def strict_option() -> Any:
    """``--strict``: exit 5 when the results carry a safety warning (docs/safety.md)."""
    return typer.Option(False, "--strict", help="Exit 5 when there is a safety warning (results are still written).")


def out_option(command: str) -> Any:
    """``-o DIR`` / ``--out DIR`` of a folder command, its default named in the help."""
    suffix = FOLDER_SUFFIX.get(command, f"-{command}")
    return typer.Option(None, "-o", "--out", help=f"Output folder (default out/<mission stem>{suffix}/).")


def check_option(value: float | int | None, option: str, *, low: float | None = None, high: float | None = None,
                 low_open: bool = False) -> None:
    """Raise an InputError (exit 2, one line) when a numeric option is not finite or out of range.

    Click's own ``min=``/``max=`` checks print a usage box over several lines and let NaN
    through (``nan < 0`` is false), so commands check their numbers with this instead.
    """
    if value is None:
        return
    shown = f"{value:g}" if isinstance(value, float) else str(value)
    if isinstance(value, float) and not math.isfinite(value):
        raise InputError.single("command line", option, f"must be a finite number, got {shown}")
    if low is not None and (value <= low if low_open else value < low):
        raise InputError.single("command line", option, f"must be {'>' if low_open else '>='} {low:g}, got {shown}")
    if high is not None and value > high:
        raise InputError.single("command line", option, f"must be <= {high:g}, got {shown}")


# --- printing -------------------------------------------------------------------------------

def emit_json(doc: Any) -> None:
    """Write ``doc`` to stdout as one indented JSON document and a newline (nothing else)."""
    sys.stdout.write(json.dumps(json_finite(doc), indent=2, ensure_ascii=False, allow_nan=False, default=str) + "\n")
    sys.stdout.flush()


class Printer:
    """Console output that obeys ``--json`` and ``--quiet``.

    ``line``/``table`` go to stdout only in the normal mode; ``note`` (progress-like remarks)
    goes to stderr unless quiet; ``warn`` goes to stderr always; ``json`` prints the
    document whenever ``--json`` was given: with ``--json --quiet`` the document is still
    the whole of stdout (a script asked for it), and ``--quiet`` silences the notes.
    """

    def __init__(self, as_json: bool = False, quiet: bool = False) -> None:
        self.as_json = as_json
        self.quiet = quiet

    @property
    def chatty(self) -> bool:
        """True when tables and lines go to stdout (neither --json nor --quiet)."""
        return not (self.as_json or self.quiet)

    def line(self, text: str) -> None:
        """One plain line on stdout (no rich markup), normal mode only."""
        if self.chatty:
            console.print(text, markup=False, highlight=False, soft_wrap=True)

    def table(self, renderable: Any) -> None:
        """A rich renderable (a Table) on stdout, normal mode only."""
        if self.chatty:
            console.print(renderable)

    def note(self, text: str) -> None:
        """``note: text`` on stderr (what the tool assumed, e.g. ISA filling a table's
        missing columns); suppressed by --quiet only (stderr never disturbs --json)."""
        if not self.quiet:
            error_console.print(f"note: {text}", markup=False, highlight=False, soft_wrap=True)

    def warn(self, text: str) -> None:
        """``warning: text`` on stderr, in every mode."""
        error_console.print(f"warning: {text}", markup=False, highlight=False, soft_wrap=True)

    def json(self, doc: Any) -> None:
        """The results document, with --json (also with --quiet: see the class)."""
        if self.as_json:
            emit_json(doc)


def warning_lines(warnings: Any) -> list[str]:
    """Console lines of a summary's ``warnings``: ``{code, message}`` dicts or plain strings."""
    lines: list[str] = []
    for w in warnings or ():
        if isinstance(w, dict):
            code, message = w.get("code"), w.get("message", "")
            lines.append(f"{code}: {message}" if code else str(message))
        else:
            lines.append(str(w))
    return lines


def strict_exit(warnings: Any) -> None:
    """With ``--strict``: raise exit 5 when ``warnings`` (a summary's list) holds a safety
    warning (:func:`rocketsim.output.exit_policy.strict_failure`; other notes pass)."""
    from rocketsim.output.exit_policy import strict_failure

    message = strict_failure(warnings)
    if message is not None:
        raise fail(EXIT_STRICT, message)


def input_notes(mission: Any) -> list[str]:
    """Notes about what the tool fills in for the mission's inputs: an atmosphere table
    without density, temperature or vertical wind (ISA / 0 are used; docs/atmosphere.md)."""
    spec = mission.atmosphere
    if spec is None or spec.source != "table" or spec.file is None:
        return []
    from rocketsim.formats.atmosphere_csv import fill_note, filled_columns

    note = fill_note(Path(spec.file).name, filled_columns(spec.file))
    return [note] if note else []


def fail(code: int, *lines: str) -> "typer.Exit":
    """Print ``lines`` to stderr and return the Exit to raise."""
    for line in lines:
        error_console.print(line, markup=False, soft_wrap=True)
    return typer.Exit(code)


#: errno values that mean "this output cannot be written" (not a bug): exit 2 naming the path.
_OUTPUT_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM, errno.EISDIR,
                  errno.ENOTDIR, errno.EEXIST, errno.EFBIG, errno.ENAMETOOLONG, errno.ENOENT, errno.EIO}
_WRITE_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM, errno.EFBIG, errno.EIO}


@contextmanager
def guarded(output: Path | None = None) -> Iterator[None]:
    """Run a command body, mapping library errors to messages and exit codes.

    ``output`` (the folder or file being written) is named when an OS error about writing
    carries no file name of its own (a full disk during a write, say).
    """
    try:
        yield
    except typer.Exit:
        raise
    except InputError as exc:
        raise fail(EXIT_INPUT, *(str(p) for p in exc.problems)) from None
    except SimulationError as exc:
        raise fail(EXIT_SIMULATION, f"simulation failed: {exc}") from None
    except DeliveryError as exc:
        raise fail(EXIT_DELIVERY, str(exc)) from None
    except KeyboardInterrupt:
        raise fail(EXIT_INTERRUPTED, "interrupted") from None
    except BrokenPipeError:
        raise  # the pipe guard of main() handles it quietly
    except OSError as exc:
        if exc.errno in _OUTPUT_ERRNOS or exc.filename is not None:
            where = exc.filename or output or "output"
            what = "cannot write" if exc.errno in _WRITE_ERRNOS else "cannot use it"
            raise fail(EXIT_INPUT, f"{where}: {what} ({exc.strerror or exc})") from None
        raise fail(EXIT_BUG, _bug_line(exc)) from None
    except Exception as exc:  # noqa: BLE001 - the last line of defence: a bug, reported in one line
        if _caused_by_interrupt(exc):  # Ctrl-C inside the numba kernel surfaces as a SystemError
            raise fail(EXIT_INTERRUPTED, "interrupted") from None
        raise fail(EXIT_BUG, _bug_line(exc)) from None


def _caused_by_interrupt(exc: BaseException | None) -> bool:
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def _bug_line(exc: BaseException) -> str:
    if os.environ.get("ROCKETSIM_DEBUG"):
        traceback.print_exc()
    return f"internal error (a bug in rocketsim, please report it): {type(exc).__name__}: {exc}"


# --- output folders -------------------------------------------------------------------------

def default_output(mission_path: Path, command: str) -> Path:
    """The default folder of ``command``: ``out/<stem>/`` (fly), ``out/<stem>-monte/``, ..."""
    return Path("out") / f"{mission_path.stem}{FOLDER_SUFFIX.get(command, '-' + command)}"


def output_dir(mission_path: Path, out: Path | None, command: str = "fly") -> Path:
    """``-o DIR`` or the command's default folder (:func:`default_output`)."""
    return out if out is not None else default_output(mission_path, command)


@contextmanager
def claim_output(mission_path: Path, out: Path | None, command: str, force: bool) -> Iterator[Any]:
    """Claim the command's output folder for the duration of the block (the folder rules of
    docs/outputs.md).

    Yields a :class:`rocketsim.output.folders.OutputFolder`: ``.path`` is the folder;
    call ``.record(paths_written)`` when the results are complete (writes the marker and
    removes the command's stale files). Refusals (another command's or mission's results,
    a folder in use by another run, a path that cannot be written) are InputErrors, so
    inside :func:`guarded` they exit 2 with one line naming the folder and ``--force``.
    Call it before any flying: every unwritable-output case is found here.
    """
    from rocketsim.output.folders import claim_folder

    folder = claim_folder(output_dir(mission_path, out, command), command, mission_path, force=force)
    with folder:
        yield folder


# --- process-level behaviour ----------------------------------------------------------------

class _PipeSafe:
    """A text stream that turns a broken pipe into silence (see module docstring)."""

    def __init__(self, stream: Any) -> None:
        self._stream = stream
        self.broken = False

    def _drop(self) -> None:
        # Point the descriptor at /dev/null so Python's own buffered bytes and later
        # writes go nowhere instead of raising again at exit.
        self.broken = True
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, self._stream.fileno())
            os.close(devnull)
        except (OSError, ValueError):
            pass

    def write(self, text: str) -> int:
        if self.broken:
            return len(text)
        try:
            return self._stream.write(text)
        except BrokenPipeError:
            self._drop()
            return len(text)

    def flush(self) -> None:
        if self.broken:
            return
        try:
            self._stream.flush()
        except BrokenPipeError:
            self._drop()

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


def install_pipe_guard() -> None:
    """Wrap ``sys.stdout`` and ``sys.stderr`` so a closed pipe drops output quietly."""
    for name in ("stdout", "stderr"):
        stream = getattr(sys, name)
        if stream is not None and not isinstance(stream, _PipeSafe):
            setattr(sys, name, _PipeSafe(stream))


def is_terminal() -> bool:
    """True when stdout is an interactive terminal (progress bars) rather than a pipe."""
    try:
        return sys.stdout.isatty()
    except (AttributeError, ValueError):
        return False


def note_first_compile(quiet: bool) -> None:
    """Say so on stderr when the flight kernel must be compiled (first run after install)."""
    from rocketsim.flight.kernel import kernel_ready

    if not quiet and not kernel_ready():
        error_console.print("compiling the flight kernel (first run after install, about 30 s; later runs start at once)…",
                            markup=False)
