"""Output folders: who owns one, an exclusive lock while a run writes, stale-file removal (docs/outputs.md).

Rules (docs/outputs.md, "Output folders"):

* A command's folder records its owner in a small marker, ``.rocketsim.json``: the command,
  the mission file (resolved path) and its SHA-256, the time, whether the results are
  complete, and the names of the files written.
* A command replaces its own earlier results for the same mission. When it records its new
  results, the files its previous run listed that it did not write again are removed (a
  two-stage mission's ``ascent_combined.csv`` after a single-stage one, say). Files the
  marker never listed (the user's own) are never touched.
* It refuses, with an :class:`~rocketsim.errors.InputError` naming the folder and
  ``--force``, a folder holding another command's or another mission's results, or
  rocketsim results with no marker (an older version's, or copied there). With ``force`` it
  takes the folder over: the previous owner's listed files are removed when the new results
  are recorded, so the folder never ends up a mix of two runs.
* Two runs never write one folder at once: :func:`claim_folder` takes an exclusive
  ``fcntl.flock`` on ``.rocketsim.lock`` (released when the process ends, even on a crash);
  a second run refuses while the first holds it. The lock file itself stays (removing a
  lock file races with the next run that opens it). Where ``fcntl`` does not exist
  (Windows) there is no lock.
* Every "cannot write here" case (the path is a file, a read-only folder, a full disk) is
  found by :func:`claim_folder`, before any work: it creates the folder, opens the lock
  file and writes a probe file.

The library never prints: every refusal is an exception, and the CLI turns it into one line
and exit 2.
"""

from __future__ import annotations

import datetime as _dt
import fnmatch
import json
import os
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import Any

from rocketsim.filehash import file_sha256
from rocketsim.errors import InputError
from rocketsim.atomic import atomic_write_text

try:  # POSIX advisory locks; absent on Windows
    import fcntl
except ImportError:  # pragma: no cover - not on the Linux test machines
    fcntl = None  # type: ignore[assignment]

MARKER_NAME = ".rocketsim.json"
LOCK_NAME = ".rocketsim.lock"
FORMAT = 1

#: Names rocketsim writes into a folder (docs/outputs.md). A folder without a marker that holds one
#: of these holds results of unknown origin, which a run does not overwrite without --force.
RESULT_PATTERNS: tuple[str, ...] = (
    "summary.json", "runs.csv", "ascent*.csv", "descent*.csv", "flight_variables*.csv",
    "trajectory.png", "landing.png", "apogee.png", "landing.kml", "flight.png", "report.html",
    "aero.csv", "aero.png", "intab*.csv", "guide.csv", "guide.png", "compare.png",
)
# (``rocketsim atmosphere -o FILE`` writes a named file anywhere and claims no folder, so
# its files are not on this list: a folder holding one is no one's results. Without -o it
# claims its own ``out/<stem>-atmosphere/`` like the folder commands, marker and all.)


def _problem(path: Path, message: str) -> InputError:
    return InputError.single(str(path), "", message)


@dataclass(frozen=True)
class Marker:
    """What ``.rocketsim.json`` says about a folder's results."""

    command: str
    mission_file: str | None
    mission_sha256: str | None
    time: str
    complete: bool
    files: tuple[str, ...]
    details: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        from rocketsim import __version__

        return {"format": FORMAT, "rocketsim_version": __version__, "command": self.command,
                "mission_file": self.mission_file, "mission_sha256": self.mission_sha256, "time": self.time,
                "complete": self.complete, "files": list(self.files), "details": self.details}


class UnreadableMarker(Exception):
    """The marker exists but is not the JSON rocketsim writes."""


def _safe_name(name: object) -> bool:
    """A plain file name inside the folder (a marker never makes us touch anything else)."""
    return isinstance(name, str) and name not in ("", ".", "..") and "/" not in name and "\\" not in name \
        and name not in (MARKER_NAME, LOCK_NAME)


def read_marker(folder: Path) -> Marker | None:
    """The folder's marker, None when it has none; :class:`UnreadableMarker` when broken."""
    path = Path(folder) / MARKER_NAME
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise UnreadableMarker(str(exc)) from None
    if not isinstance(raw, dict) or not isinstance(raw.get("command"), str):
        raise UnreadableMarker("not a rocketsim output marker")
    files = tuple(n for n in raw.get("files") or () if _safe_name(n))
    details = raw.get("details") if isinstance(raw.get("details"), dict) else {}
    mission = raw.get("mission_file")
    return Marker(raw["command"], mission if isinstance(mission, str) else None,
                  raw.get("mission_sha256") if isinstance(raw.get("mission_sha256"), str) else None,
                  str(raw.get("time", "")), bool(raw.get("complete", False)), files, details)


def _results_present(folder: Path, names: Iterable[str] | None = None) -> list[str]:
    """The result files in ``folder``: those of ``names`` that exist, or (no names) every
    visible file matching :data:`RESULT_PATTERNS`."""
    if names is not None:
        return [n for n in names if (folder / n).is_file()]
    try:
        entries = sorted(p.name for p in folder.iterdir() if p.is_file())
    except OSError:
        return []
    return [n for n in entries if any(fnmatch.fnmatch(n, pat) for pat in RESULT_PATTERNS)]


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat()


def _resolved(mission: Path | None) -> str | None:
    return None if mission is None else str(Path(mission).resolve())


class OutputFolder:
    """A claimed output folder (use as a context manager; the lock is held until exit).

    ``previous`` is the marker found when it was claimed (None for a new or unmarked
    folder). Call :meth:`record` once the results are written.
    """

    def __init__(self, path: Path, command: str, mission: Path | None, previous: Marker | None,
                 lock_fd: int | None, inherited: tuple[str, ...]) -> None:
        self.path = path
        self.command = command
        self.mission = mission
        self.previous = previous
        self._lock_fd = lock_fd
        self._inherited = inherited  # files a previous run listed: removed unless written again
        self.recorded: Marker | None = None

    def record(self, written: Iterable[str | os.PathLike[str]], *, complete: bool = True,
               details: dict[str, Any] | None = None, remove_stale: bool = True) -> Marker:
        """Write the marker listing ``written`` (paths in this folder that exist) and remove
        the stale files: those a previous run listed that were not written again
        (``remove_stale``; otherwise they stay listed)."""
        names: list[str] = []
        for p in written:
            p = Path(p)
            if (p.parent.resolve() == self.path.resolve() and _safe_name(p.name) and p.name not in names
                    and p.is_file()):
                names.append(p.name)
        if remove_stale:
            for stale in self._inherited:
                if stale not in names:
                    try:
                        (self.path / stale).unlink()
                    except FileNotFoundError:
                        pass
                    except IsADirectoryError:
                        pass
            kept: tuple[str, ...] = ()
        else:  # still ours until a later record removes them
            kept = tuple(n for n in self._inherited if n not in names and (self.path / n).is_file())
        marker = Marker(self.command, _resolved(self.mission), file_sha256(self.mission), _now(), complete,
                        tuple(names) + kept, dict(details or {}))
        _write_marker(self.path, marker)
        self.recorded = marker
        return marker

    def release(self) -> None:
        """Drop the lock (closing the descriptor releases the flock)."""
        if self._lock_fd is not None:
            try:
                os.close(self._lock_fd)
            finally:
                self._lock_fd = None

    def __enter__(self) -> "OutputFolder":
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.release()


def _write_marker(folder: Path, marker: Marker) -> None:
    try:
        atomic_write_text(folder / MARKER_NAME, json.dumps(marker.as_dict(), indent=2) + "\n")
    except OSError as exc:
        raise _problem(folder, f"cannot write into the output folder ({exc.strerror or exc})") from None


def _make_folder(path: Path) -> None:
    if path.exists() and not path.is_dir():
        raise _problem(path, "is a file, not a folder; give an output folder with -o DIR")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _problem(path, f"cannot create the output folder ({exc.strerror or exc})") from None


def _lock(path: Path, command: str) -> int | None:
    """Open and lock ``.rocketsim.lock``; an InputError when another run holds it."""
    lock_path = path / LOCK_NAME
    try:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise _problem(path, f"cannot write into the output folder ({exc.strerror or exc})") from None
    if fcntl is None:
        return fd
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = ""
        try:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip()
        except OSError:
            pass
        os.close(fd)
        who = f" ({holder})" if holder else ""
        raise _problem(path, f"is in use by another rocketsim run{who}; two runs never write one folder at once: "
                       "wait for it to finish or use another -o") from None
    try:  # say who holds it, for the message above (best effort)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"rocketsim {command}, pid {os.getpid()}\n".encode(), 0)
    except OSError:
        pass
    return fd


def _probe(path: Path) -> None:
    """Create, write and remove a small file: a read-only folder or a full disk shows up now
    (no fsync: a full file system refuses the write itself, and a new folder's marker, written
    next, is fsynced anyway)."""
    try:
        fd, name = tempfile.mkstemp(prefix=".probe.", suffix=".tmp", dir=path)
        try:
            os.write(fd, b"rocketsim\n")
        finally:
            os.close(fd)
            os.unlink(name)
    except OSError as exc:
        raise _problem(path, f"cannot write into the output folder ({exc.strerror or exc})") from None


def check_file_output(path: str | os.PathLike[str]) -> Path:
    """Before any work, make sure the file ``path`` can be written: not a folder, its folder
    created (parents too) and writable (a probe file). Returns the path; InputError otherwise.

    For the commands whose ``-o`` names a file (``atmosphere``, ``import``, ``init``).
    """
    target = Path(path)
    if target.is_dir():
        raise _problem(target, "is a folder; give the file to write")
    folder = target.parent if str(target.parent) else Path(".")
    _make_folder(folder)
    _probe(folder)
    return target


def _refusal(path: Path, command: str, mission: Path | None, previous: Marker | None) -> str | None:
    """Why ``command`` of ``mission`` may not write into ``path`` without --force (None: it may)."""
    if previous is None:
        found = _results_present(path)
        if found:
            shown = ", ".join(found[:4]) + (", ..." if len(found) > 4 else "")
            return (f"holds rocketsim results ({shown}) with no record of the command or mission that made them; "
                    "use another -o, or --force to replace them")
        return None
    if not _results_present(path, previous.files):
        return None  # the previous results are gone: nothing to protect
    what = f"`rocketsim {previous.command}`" + (f" of {previous.mission_file}" if previous.mission_file else "")
    if previous.command != command:
        return (f"holds the results of {what}; `rocketsim {command}` does not write over another command's results: "
                "use another -o (each command has its own default folder), or --force to replace them")
    if mission is not None and previous.mission_file is not None and previous.mission_file != _resolved(mission):
        return (f"holds the results of another mission ({previous.mission_file}); use another -o, "
                "or --force to replace them")
    return None


def claim_folder(path: str | os.PathLike[str], command: str, mission: str | os.PathLike[str] | None, *,
                 force: bool = False) -> OutputFolder:
    """Create, lock and check ``path`` for ``command`` run on ``mission`` (see module docstring).

    Returns the claimed :class:`OutputFolder` (holding the lock). Raises InputError naming
    the folder when it cannot be written, is in use, or holds results it may not replace
    (unless ``force``).
    """
    folder = Path(path)
    mission_path = Path(mission) if mission is not None else None
    _make_folder(folder)
    fd = _lock(folder, command)
    try:
        _probe(folder)
        try:
            previous = read_marker(folder)
            broken = False
        except UnreadableMarker:
            previous, broken = None, True
        if broken and not force:
            raise _problem(folder, f"its {MARKER_NAME} is not the marker rocketsim writes; remove it, "
                           "or use --force to replace the folder's results")
        reason = _refusal(folder, command, mission_path, previous)
        if reason is not None and not force:
            raise _problem(folder, reason)
        inherited = previous.files if previous is not None else ()
        if previous is None and force:
            inherited = tuple(_results_present(folder))  # unmarked results taken over: replaced
        claimed = OutputFolder(folder, command, mission_path, previous, fd, tuple(inherited))
        same_owner = (previous is not None and previous.command == command
                      and previous.mission_file == _resolved(mission_path))
        if not same_owner:
            # A new owner (a fresh folder, or --force): record it now, with what it inherits,
            # so a run stopped half-way still leaves a folder that says whose it is.
            claimed.record((), complete=False, remove_stale=False)
            claimed.recorded = None
        return claimed
    except BaseException:
        os.close(fd)
        raise


def monte_refusal(previous: Marker | None, runs_csv: Path, n: int, resume: bool) -> str | None:
    """Why a Monte Carlo of ``n`` runs may not write over ``runs_csv`` without --force (None: it may).

    A finished or interrupted Monte Carlo is work a range may depend on: a fresh run does not
    replace it (``--resume`` continues or extends it, ``--force`` replaces it), and a resume
    with a smaller ``-n`` than the runs already finished does not cut them away. The counts
    come from the marker the previous run recorded (``details.runs``, ``details.finished``).
    """
    if previous is None or previous.command != "monte" or not Path(runs_csv).is_file():
        return None
    details = previous.details
    planned = details.get("runs") if isinstance(details.get("runs"), int) else None
    finished = details.get("finished") if isinstance(details.get("finished"), int) else None
    if previous.complete and finished is None:
        finished = planned
    if not resume:
        if previous.complete:
            count = f"{finished:,} runs" if finished is not None else "runs"
            return (f"holds a finished Monte Carlo of {count} ({Path(runs_csv).name}); "
                    f"add runs with --resume -n N (N >= {finished or 1}), use another -o, or --force to replace it")
        done = f" ({finished:,} of {planned:,} runs finished)" if finished is not None and planned is not None else ""
        return (f"holds an interrupted Monte Carlo{done}; continue it with --resume, "
                "or use --force to start again")
    if finished is not None and n < finished:
        return (f"holds {finished:,} finished runs; --resume -n {n} would keep only the first {n:,}: "
                f"give -n {finished} or more, or --force to cut the file to {n:,} runs")
    return None
