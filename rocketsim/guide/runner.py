"""``run_guide(mission) -> GuideResult``: fly a mission on every library motor that fits it.

Each motor's flight is the mission with that motor in place of its own
(:func:`rocketsim.guide.mount.with_motor`), prepared and flown exactly as ``rocketsim fly``
flies a mission (the same configuration builder, atmosphere and :func:`~rocketsim.flight.fly.fly`),
so a row's apogee is the one ``fly`` gives the mission written with that motor. A flight
that fails (never leaves the rail, an integrator failure, an exception in the tables) is a
row saying so; it never stops the others.

Parallel runs follow the Monte Carlo runner's pattern (:mod:`rocketsim.monte.runner`): the
parent flies the first motor (loading the compiled kernel), then forks ``jobs`` workers
that inherit the prepared state; they pull chunks of motor numbers from a queue and send
rows back. Rows depend only on (mission, motor), so the result is the same for any ``jobs``.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.flight.fly import PreparedMission, fly, mission_atmosphere, prepare
from rocketsim.formats.motor_index import MotorEntry
from rocketsim.guide.mount import Mount, find_mount, fits, guided_stage, placement_notes, placement_problem, with_motor
from rocketsim.guide.rows import GuideRow, row_of_flight, sort_rows
from rocketsim.values.mission import Mission
from rocketsim.monte.pools import ForkPool, chunk_indices, interrupted_by
from rocketsim.monte.runner import default_jobs
from rocketsim.rocket.staging import leg_names, stage_configuration


@dataclass(frozen=True)
class Selection:
    """What narrows the motors: impulse class letter (``"K"``), maker key (``"cesaroni"``),
    and the diameter in mm that replaces the mount's."""

    impulse_class: str | None = None
    maker: str | None = None
    diameter_mm: float | None = None


@dataclass(frozen=True, eq=False)
class GuideResult:
    """The rows (sorted), the mount they were fitted to, what selected them, the target
    apogee (m, None: sorted by apogee) and the seconds the flights took."""

    mission: Mission
    mount: Mount
    selection: Selection
    rows: tuple[GuideRow, ...]
    target_apogee_m: float | None
    elapsed_s: float

    @property
    def safe(self) -> tuple[GuideRow, ...]:
        """The rows that flew safely."""
        return tuple(r for r in self.rows if r.safe)


def candidates(entries: Sequence[MotorEntry], mount: Mount, selection: Selection) -> list[MotorEntry]:
    """The chosen curve of every library motor that fits ``mount`` and the selection, by
    total impulse."""
    found = [e for e in entries if e.chosen and fits(e.diameter_mm, mount)
             and (selection.impulse_class is None or e.impulse_class == selection.impulse_class)
             and (selection.maker is None or e.maker == selection.maker)]
    return sorted(found, key=lambda e: (e.total_impulse_ns, e.manufacturer, e.code, e.file))


@dataclass(frozen=True, eq=False)
class GuideJob:
    """What a worker needs to fly any motor: the mission, its mount, the atmosphere built
    once and the motors (inherited through fork)."""

    mission: Mission
    mount: Mount
    atmosphere: AtmosphereTable
    entries: tuple[MotorEntry, ...]
    #: Single-stage configurations already built, by the nozzle the build-up sees (see
    #: :meth:`prepared`); this process's own, filled as motors are flown.
    built: dict = field(default_factory=dict)

    def prepared(self, mission: Mission) -> PreparedMission:
        """``mission`` (this job's, with another motor) prepared as ``fly`` prepares it.

        A single stage's aerodynamic tables depend on its motor only through the nozzle
        (case diameter and aft end, :func:`rocketsim.aero.buildup.nozzles_from_mounts`), and
        every motor's aft end is the same here: a configuration already built for that
        nozzle takes the new motor with ``Configuration.with_motors`` (a new mass and thrust
        time table, the same aerodynamics), which is what building it afresh gives, in a
        tenth of the time.
        """
        if mission.is_staged:
            return prepare(mission, self.atmosphere)
        from rocketsim.aero.buildup import nozzles_from_mounts
        from rocketsim.rocket.ignition import lit_motors

        key = nozzles_from_mounts(mission.stages[0].motors)
        config = self.built.get(key)
        if config is None:
            config = self.built[key] = stage_configuration(mission, 0)
        else:
            config = config.with_motors(lit_motors(mission, {}, [0]))
        return PreparedMission(mission, {leg_names(mission)[0]: config}, self.atmosphere)

    def run(self, number: int) -> GuideRow:
        """:meth:`row`, by the name the process pool calls (:mod:`rocketsim.monte.pools`)."""
        return self.row(number)

    def row(self, number: int) -> GuideRow:
        """The row of motor ``number`` (an index into ``entries``)."""
        from rocketsim.motors.library import load_entry

        entry = self.entries[number]
        base = GuideRow(entry.file, entry.manufacturer, entry.designation or entry.code, entry.code,
                        entry.impulse_class, entry.diameter_mm, entry.length_mm, entry.total_impulse_ns,
                        position_m=float("nan"), delays=entry.delays)
        try:
            motor = load_entry(entry)
            mission, position = with_motor(self.mission, motor, self.mount)
            base = replace(base, position_m=position)
            _, stage = guided_stage(mission)
            problem = placement_problem(motor, position, stage)
            if problem is not None:
                return replace(base, status="refused", reason=problem)
            result = fly(self.prepared(mission))
            return row_of_flight(base, result, stage.motors[0], stage.name,
                                 tuple(placement_notes(motor, self.mount, position, stage)))
        except InputError as exc:  # the motor file or its tables: this motor only
            return replace(base, status="failed", reason="; ".join(str(p) for p in exc.problems))
        except Exception as exc:  # noqa: BLE001 - a kernel or table error fails this motor only
            if interrupted_by(exc):  # Ctrl-C inside the compiled kernel: stop, not a failed row
                raise KeyboardInterrupt from None
            return replace(base, status="failed", reason=f"{type(exc).__name__}: {exc}")


def _fork_rows(job: GuideJob, numbers: list[int], jobs: int, done: Callable[[int, GuideRow], None]) -> None:
    """Fly ``numbers`` in ``jobs`` forked workers (Monte Carlo's pool), calling ``done`` for
    each row as it comes; on Ctrl-C or an error the workers are stopped."""
    size = max(1, min(8, len(numbers) // (jobs * 4) or 1))
    pool = ForkPool(job, chunk_indices(numbers, jobs, size), jobs)
    try:
        for batch in pool.batches():
            for n, row in batch:
                done(n, row)
    finally:
        pool.stop()


def run_guide(
    mission: Mission,
    entries: Sequence[MotorEntry] | None = None,
    *,
    selection: Selection = Selection(),
    target_apogee_m: float | None = None,
    jobs: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> GuideResult:
    """Fly ``mission`` on every motor of ``entries`` (the library's index entries; default the
    shipped library and ``$ROCKETSIM_MOTOR_PATH``) that fits its mount and ``selection``; rows sorted by apogee (or by closeness to
    ``target_apogee_m``). ``jobs`` processes (default all cores; 1 = this process);
    ``progress(done, total)`` is called after each motor. InputError when the mission
    cannot be guided (a cluster, an air-start, no mount) or no motor fits.
    """
    mount = find_mount(mission, selection.diameter_mm)
    if entries is None:
        from rocketsim.motors.library import catalogue

        entries = catalogue().entries
    chosen = candidates(entries, mount, selection)
    if not chosen:
        wanted = [f"{mount.diameter_mm:g} mm"] + [f"class {selection.impulse_class}"] * bool(selection.impulse_class) \
            + [f"maker {selection.maker}"] * bool(selection.maker)
        raise InputError.single(mission.source_label, "rocket.motor", f"no library motor fits ({', '.join(wanted)})")
    # The atmosphere is built once: every motor flies the same air (a weather file is read once).
    job = GuideJob(mission, mount, mission_atmosphere(mission), tuple(chosen))
    rows: list[GuideRow | None] = [None] * len(chosen)
    count = 0
    start = time.perf_counter()

    def done(n: int, row: GuideRow) -> None:
        nonlocal count
        rows[n] = row
        count += 1
        if progress is not None:
            progress(count, len(chosen))

    jobs = max(1, jobs or default_jobs())
    done(0, job.row(0))  # in this process first: the compiled kernel is loaded before any fork
    rest = list(range(1, len(chosen)))
    if jobs == 1 or len(rest) < 2 or "fork" not in mp.get_all_start_methods():
        for n in rest:
            done(n, job.row(n))
    else:
        _fork_rows(job, rest, min(jobs, len(rest)), done)
    elapsed = time.perf_counter() - start
    return GuideResult(mission, mount, selection, sort_rows(rows, target_apogee_m), target_apogee_m, elapsed)
