"""The plot worker's jobs: where a split job's parts run, the link between the helper and
its second process, and the whole job done here when a part fails."""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest

from rocketsim.output.plot_worker import PlotWorker
from rocketsim.output.worker_jobs import LINK, Link, SplitJob, plan, run_jobs

fork_only = pytest.mark.skipif(not hasattr(os, "fork"), reason="the plot worker forks")


def _write(path: Path, text: str) -> None:
    Path(path).write_text(text, encoding="utf-8")


def _send(word: str, link: Link) -> None:
    link.send(word)


def _fail(link: Link) -> None:
    raise RuntimeError("this part fails before it sends")


def _write_received(path: Path, link: Link) -> None:
    part = link.receive()
    if part is None:
        raise RuntimeError("nothing came")
    Path(path).write_text(f"rest + {part}", encoding="utf-8")


def test_a_split_jobs_lead_runs_first_in_the_helper_and_its_rest_in_the_second() -> None:
    own, other, after = (_write, ("a", "own")), (_write, ("b", "other")), (_write, ("c", "after"))
    split = SplitJob(lead=(_send, ("x", LINK)), rest=(_write_received, ("d", LINK)), whole=(_write, ("d", "whole")))
    (helper, second, then), serial = plan([own], [other, split], [after])
    assert helper == (split.lead, own)
    assert second == (other, split.rest)
    assert then == (after,)
    assert serial == (own, other, split.whole, after)  # the same files, drawn in one process


def test_the_link_slot_arrives_as_itself_and_is_replaced_by_the_link() -> None:
    assert pickle.loads(pickle.dumps(LINK)) is LINK
    got = []
    run_jobs([(got.append, (LINK,)), (got.append, (1,))], link="the link")
    assert got == ["the link", 1]


@fork_only
def test_a_figures_pixels_cross_the_link_whole() -> None:
    pixels = np.random.default_rng(1).integers(0, 256, size=(1170, 1430, 4), dtype=np.uint8)  # 6.7 MB
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # the sender: its write outlasts the pipe's buffer many times over
        os.close(read_fd)
        status = 1
        try:
            link = Link(write_fd)
            link.send(pixels)
            link.close()
            status = 0
        finally:
            os._exit(status)
    os.close(write_fd)
    received = Link(read_fd).receive()
    assert os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == 0
    os.close(read_fd)
    assert np.array_equal(received, pixels)


@fork_only
def test_a_link_closed_without_sending_gives_nothing() -> None:
    read_fd, write_fd = os.pipe()
    Link(write_fd).close()
    assert Link(read_fd).receive() is None
    os.close(read_fd)


@fork_only
def test_the_worker_runs_both_parts_of_a_split_job(tmp_path: Path) -> None:
    target = tmp_path / "figure.txt"
    split = SplitJob(lead=(_send, ("panel", LINK)), rest=(_write_received, (target, LINK)),
                     whole=(_write, (target, "whole")))
    with PlotWorker(preload=(), shared=()) as worker:
        assert worker.run(also=[split])
    assert target.read_text(encoding="utf-8") == "rest + panel"


@fork_only
def test_a_part_that_fails_leaves_the_whole_job_done_here(tmp_path: Path) -> None:
    target = tmp_path / "figure.txt"
    split = SplitJob(lead=(_fail, (LINK,)), rest=(_write_received, (target, LINK)), whole=(_write, (target, "whole")))
    other = tmp_path / "other.txt"
    with PlotWorker(preload=(), shared=()) as worker:
        assert not worker.run(first=[(_write, (other, "other"))], also=[split])
    assert target.read_text(encoding="utf-8") == "whole"  # not waited for forever, and redone whole
    assert other.read_text(encoding="utf-8") == "other"
