"""Draw a command's figures in a forked helper process that imports matplotlib meanwhile.

A warm ``rocketsim fly`` spends about 0.5 s importing matplotlib (and its 3-D toolkit) and
0.3–0.4 s drawing its two figures; a 500-run ``monte`` spends as long again drawing its
four. Forking a helper before the work starts lets the import overlap the flying on the
machine's other core (``benchmarks/bench_fly.py`` measures the whole ``fly`` process;
``rocketsim fly`` forks its helper in the entry point, :mod:`rocketsim.cli.early_worker`).
The folder writers (:func:`rocketsim.output.fly_folder.write_fly_outputs`, the Monte
Carlo's and the delivery's) take a started worker; without one they draw in their own
process.

The parent later sends the work down a pipe as jobs (:mod:`rocketsim.output.worker_jobs`):
each is ``(function, args)``, a module-level function that writes one file atomically,
pickled with its arguments.
* ``first`` jobs run in the helper;
* ``also`` jobs run at the same time in a second process (two figures at once on two
  cores), which the helper forks as soon as it has imported the modules both draw with
  (``shared``, then frozen for the collector), before its own slower ones (``preload``:
  for ``fly`` the 3-D toolkit), and which reads its jobs from a pipe of its own, so that
  it starts drawing the moment the parent sends them;
* a split job is one file drawn by both: its lead runs first in the helper and hands its
  part to its rest in the second process over a pipe between the two (``fly``'s
  ``flight.png``, :mod:`rocketsim.output.flight_png_parts`);
* ``then`` jobs run after both.

If fork is unavailable, or anything fails, the parent does all the work itself (a split
job whole), so a problem shows up exactly as it would without the helper. The helper
never prints: it leaves with ``os._exit``.

The payload is sent with its length first: processes the parent forks later (the Monte
Carlo workers) inherit the pipe's write end, so the helper cannot wait for end-of-file.
"""

from __future__ import annotations

import gc
import importlib
import os
import pickle
import select
import signal
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType

from rocketsim.output.worker_jobs import Job, Link, SplitJob, message, plan, receive, run_jobs

#: What ``fly``'s helper imports while the parent works: first the modules both of its
#: processes draw with (:data:`FLY_SHARED`: flight.png's), then, once the second process
#: is forked, the helper's own (:data:`FLY_FIGURES`: trajectory.png's 3-D plot). The Monte Carlo names its own,
#: :data:`rocketsim.monte.files.MONTE_FIGURES`.
FLY_SHARED = ("rocketsim.output.flight_plot",)
FLY_FIGURES = ("rocketsim.output.plots",)

def _second(read_fd: int, helper: int, link: Link) -> None:
    """The second process: run the ``also`` jobs the parent sends (``link``: the end its
    jobs read the helper's parts from), then leave; leave at once if the ``helper`` (pid)
    is gone first (the parent stopped it: nothing will come, and processes the parent
    forked later may keep the pipe open)."""
    status = 1
    try:
        while not select.select([read_fd], [], [], 0.25)[0]:
            if os.getppid() != helper:
                return
        jobs = receive(read_fd)
        if jobs:
            run_jobs(jobs, link)
        status = 0
    finally:
        os._exit(status)


def _child(read_fd: int, also_fd: int, shared: Sequence[str], preload: Sequence[str]) -> None:
    code = 1
    try:
        for module in shared:  # what both processes draw with, imported once
            importlib.import_module(module)
        # Everything imported so far is shared with the second process: frozen, the
        # collector of either process never walks it, so never writes to (and so copies)
        # the pages it shares (gc.freeze's purpose; a throw-away warm-up figure drawn here
        # instead cost the second process more than it saved it, measured).
        gc.freeze()
        helper = os.getpid()
        link_read, link_write = os.pipe()  # the helper's parts of split jobs, to the second
        pid = os.fork()
        if pid == 0:
            os.close(read_fd)
            os.close(link_write)
            _second(also_fd, helper, Link(link_read))
        os.close(also_fd)
        os.close(link_read)
        link = Link(link_write)
        jobs = None
        try:
            for module in preload:  # the helper's own slow imports, while the parent works
                importlib.import_module(module)
            jobs = receive(read_fd)
            if jobs is not None:
                first, then = jobs
                run_jobs(first, link)
        finally:  # never leave the second process running on: the parent may redo its work
            link.close()  # (a second process waiting for a part that never came sees the end)
            ok = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == 0
        if jobs is not None and ok:
            run_jobs(then)
        code = 0 if ok else 1
    except BaseException:  # noqa: BLE001 - any failure: the parent redoes the work and reports it
        code = 1
    finally:
        os._exit(code)


class PlotWorker:
    """Context manager forking the helper. ``shared``: the modules both of its processes
    import before the second is forked; ``preload``: those the helper imports after.

    ``run(first, also, then)`` has the helper run the jobs (or waits for what ``submit``
    sent); ``worker.write(result, path, target)`` is ``fly``'s ``PlotWriter`` for
    ``trajectory.png``.
    """

    def __init__(self, preload: Sequence[str] = FLY_FIGURES, shared: Sequence[str] = FLY_SHARED) -> None:
        self._preload = tuple(preload)
        self._shared = tuple(shared)
        self._pid: int | None = None
        self._links: tuple[Link, Link] | None = None  # the jobs' pipes to the helper, to its second process
        self._submitted = False
        self._serial: tuple = ()  # the same work done in this process (when the helper cannot)
        self._sent = False  # the payload went down the pipe
        self._started = False  # forked (or found it cannot fork)

    def __enter__(self) -> "PlotWorker":
        return self.start()

    def start(self) -> "PlotWorker":
        """Fork the helper (once: a worker started early, before its ``with``, is not
        forked again when the ``with`` enters it)."""
        if self._started:
            return self
        self._started = True
        if hasattr(os, "fork"):
            read_fd, write_fd = os.pipe()
            also_read, also_write = os.pipe()
            pid = os.fork()
            if pid == 0:
                os.close(write_fd)
                os.close(also_write)
                _child(read_fd, also_read, self._shared, self._preload)
            os.close(read_fd)
            os.close(also_read)
            self._pid, self._links = pid, (Link(write_fd), Link(also_write))
        return self

    def submit(self, first: Sequence[Job | SplitJob], also: Sequence[Job | SplitJob] = (),
               then: Sequence[Job] = ()) -> None:
        """Send the jobs to the helper without waiting for them (see :meth:`run`); a
        :class:`~rocketsim.output.worker_jobs.SplitJob` is drawn by both processes."""
        (helper, second, after), self._serial = plan(first, also, then)
        self._submitted = True
        if self._pid is None or self._links is None:
            return
        try:
            to_second = message(second)
            to_helper = message((helper, after))
        except (pickle.PicklingError, TypeError, AttributeError):
            return  # the helper gets nothing and exits; run() then does the work here
        self._sent = True
        self._links[1].send_message(to_second)
        self._links[0].send_message(to_helper)

    def run(self, first: Sequence[Job | SplitJob] = (), also: Sequence[Job | SplitJob] = (),
            then: Sequence[Job] = ()) -> bool:
        """Have the helper run the jobs and wait for it (when :meth:`submit` already sent
        them, the arguments are ignored); run them here if the helper cannot (a split
        job's ``whole``). True when the helper did the work."""
        if not self._submitted:
            self.submit(first, also, then)
        if self._reap() and self._sent:
            return True
        run_jobs(self._serial)
        return False

    def submit_trajectory(self, result, path: Path, target: tuple[float, float] | None = None,
                          also: Sequence[Job | SplitJob] = (), then: Sequence[Job] = ()) -> None:
        """``fly``: send ``trajectory.png`` of ``result`` (and the other jobs) at once. The
        helper gets the flight's positions and names only (TrajectoryData), so it never
        imports the flight's modules."""
        from rocketsim.output.trajectory_data import trajectory_data
        from rocketsim.output.trajectory_png import write_trajectory_png

        self.submit([(write_trajectory_png, (trajectory_data(result), Path(path), target))], also, then)

    def write(self, result, path: Path, target: tuple[float, float] | None = None,
              also: Sequence[Job | SplitJob] = (), then: Sequence[Job] = ()) -> Path:
        """``fly``'s ``PlotWriter``: draw ``trajectory.png`` (and the ``also``/``then``
        jobs), or wait for what :meth:`submit_trajectory` sent."""
        if not self._submitted:
            self.submit_trajectory(result, path, target, also, then)
        self.run()
        return Path(path)

    def _reap(self) -> bool:
        for link in self._links or ():
            link.close()  # (an end nothing was sent down closes unsent: the helper sees the end)
        self._links = None
        if self._pid is None:
            return False
        _, status = os.waitpid(self._pid, 0)
        self._pid = None
        return os.waitstatus_to_exitcode(status) == 0

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        if self._pid is not None and not self._sent:
            # Nothing was handed over (the command failed first, or had no figures): stop
            # the helper rather than wait for it (a forked worker may hold the pipe open).
            try:
                os.kill(self._pid, signal.SIGKILL)
            except OSError:
                pass
        self._reap()
