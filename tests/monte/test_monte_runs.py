"""Runner: reproducible for any --jobs, interrupt + resume, zero uncertainty, failures."""

from __future__ import annotations

import json

import numpy as np
import pytest

import rocketsim.monte.runner as runner_mod
from rocketsim.flight.fly import prepare
from rocketsim.mission.loader import load_mission
from rocketsim.monte.runner import run_monte_carlo
from rocketsim.monte.statistics import monte_summary
from rocketsim.monte.uncertainty import uncertainty_model, zero_model



def test_same_seed_same_file_for_any_jobs_and_chunking(prepared, model, tmp_path):
    a = run_monte_carlo(prepared, model, n=14, seed=5, runs_csv=tmp_path / "a.csv", jobs=1)
    run_monte_carlo(prepared, model, n=14, seed=5, runs_csv=tmp_path / "b.csv", jobs=2, chunk_size=3)
    text = (tmp_path / "a.csv").read_text()
    assert text == (tmp_path / "b.csv").read_text()
    assert len(text.splitlines()) == 15 and all(a.ok())
    run_monte_carlo(prepared, model, n=14, seed=6, runs_csv=tmp_path / "c.csv", jobs=2)
    assert (tmp_path / "c.csv").read_text() != text


class _Stop(Exception):
    pass


def test_interrupted_then_resumed_equals_uninterrupted(prepared, model, tmp_path):
    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=16, seed=11, runs_csv=full, jobs=1)
    part = tmp_path / "part.csv"
    calls = []

    def stop_after_two(p):
        calls.append(p.done)
        if len(calls) == 2:
            raise _Stop

    with pytest.raises(_Stop):
        run_monte_carlo(prepared, model, n=16, seed=11, runs_csv=part, jobs=2, chunk_size=2, progress=stop_after_two)
    kept = part.read_text().splitlines()
    assert len(kept) - 1 >= calls[-1]  # every finished row is on disk
    assert len(kept) - 1 < 16
    lines_full = full.read_text().splitlines()
    assert set(kept[1:]) <= set(lines_full[1:])
    # a line cut short by a hard kill is dropped and re-run
    part.write_text("\n".join(kept) + "\n" + lines_full[-1][:20])
    resumed = run_monte_carlo(prepared, model, n=16, seed=11, runs_csv=part, jobs=2, resume=True)
    assert resumed.resumed == len(kept) - 1
    assert part.read_text() == full.read_text()


def test_resume_refuses_another_seed(prepared, model, tmp_path):
    path = tmp_path / "r.csv"
    run_monte_carlo(prepared, model, n=3, seed=1, runs_csv=path, jobs=1)
    from rocketsim.errors import InputError

    with pytest.raises(InputError, match="seed 1"):
        run_monte_carlo(prepared, model, n=5, seed=2, runs_csv=path, jobs=1, resume=True)


def test_zero_uncertainty_every_run_is_nominal(prepared, tmp_path):
    runs = run_monte_carlo(prepared, zero_model(), n=6, seed=3, runs_csv=tmp_path / "z.csv", jobs=2, chunk_size=2)
    rows = list(runs.iter_rows())
    assert len(rows) == 6 and all(r[2:] == rows[0][2:] for r in rows)
    land = runs.nominal.legs[0].events[-1].position
    assert runs.column("landing_x_m")[0] == float(land[0])


def test_failures_are_recorded_and_do_not_stop_the_others(prepared, model, tmp_path, monkeypatch):
    real_fly = runner_mod.fly

    def fragile(p, **kw):  # inherited by the forked workers
        if "perturbation" in kw and kw["perturbation"].cd_mult > 1.1:
            raise FloatingPointError("injected: drag table overflow")
        return real_fly(p, **kw)

    monkeypatch.setattr(runner_mod, "fly", fragile)
    runs = run_monte_carlo(prepared, model, n=20, seed=8, runs_csv=tmp_path / "f.csv", jobs=2, chunk_size=3)
    ok = runs.ok()
    assert runs.n == len(ok) == 20 and ok[0] and 0 < (~ok).sum() < 20 and runs.failed == (~ok).sum()
    summary = monte_summary(runs, "fragile")
    assert summary["n_failed"] == (~ok).sum()
    assert all("injected" in f["reason"] for f in summary["failures"])
    assert summary["landing"]["mean_x_m"] is not None and len(summary["ellipses"]) == 3


def test_aborted_flights_are_failed_rows_and_the_summary_still_writes(repo, tmp_path):
    # weight = the motor's peak thrust: every run "never leaves the rail" (a kernel abort)
    base = prepare(load_mission(repo / "missions" / "clv2s1_k660.toml")).configurations["main"]
    extra = float(np.max(base.timetable.thrust_n)) / 9.80665 - base.liftoff_mass
    text = (repo / "missions" / "clv2s1_k660.toml").read_text()
    text = text.replace('{ type = "point_mass", mass = 1.0,', f'{{ type = "point_mass", mass = {1.0 + extra!r},')
    path = tmp_path / "heavy.toml"
    path.write_text(text)
    prep = prepare(load_mission(path))
    runs = run_monte_carlo(prep, uncertainty_model(prep.mission), n=6, seed=1, runs_csv=tmp_path / "x.csv", jobs=2)
    summary = monte_summary(runs, "heavy")
    assert summary["n_runs"] == 6 and summary["n_failed"] == 6
    assert "never leaves" in summary["failures"][0]["reason"]
    assert summary["ellipses"] == [] and summary["landing"]["mean_x_m"] is None
    json.dumps(summary, allow_nan=False)


def test_resume_after_a_row_cut_inside_its_last_number(prepared, model, tmp_path):
    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=6, seed=12, runs_csv=full, jobs=1)
    text = full.read_text()
    part = tmp_path / "part.csv"
    part.write_text(text[:-4])  # a hard kill inside run 5's last number: '…,1234.5' with no newline
    resumed = run_monte_carlo(prepared, model, n=6, seed=12, runs_csv=part, jobs=1, resume=True)
    assert resumed.resumed == 5
    assert part.read_text() == text


def test_a_raising_progress_callback_keeps_every_finished_run_and_stops_the_workers(prepared, model, tmp_path,
                                                                                     monkeypatch):
    import multiprocessing as mp
    import os
    import time

    log = tmp_path / "finished.log"
    real_run = runner_mod.RunJob.run

    def logged(self, index):  # inherited by the forked workers: each finished run adds a line
        row = real_run(self, index)
        fd = os.open(log, os.O_WRONLY | os.O_APPEND | os.O_CREAT)
        try:
            os.write(fd, f"{index}\n".encode())
        finally:
            os.close(fd)
        return row

    monkeypatch.setattr(runner_mod.RunJob, "run", logged)
    calls = []

    def slow_then_stop(p):
        calls.append(p.done)
        time.sleep(0.2)  # meanwhile the workers queue more batches
        if len(calls) == 3:
            raise _Stop

    path = tmp_path / "r.csv"
    stopped = None
    try:  # not pytest.raises: keep the traceback (and whatever its frames hold) alive, as a caller would
        run_monte_carlo(prepared, model, n=1500, seed=4, runs_csv=path, jobs=2, chunk_size=2, progress=slow_then_stop)
    except _Stop as exc:
        stopped = exc
    assert stopped is not None and stopped.__traceback__ is not None
    assert mp.active_children() == []
    finished = {int(line) for line in log.read_text().split()}
    on_disk = {int(line.split(",")[0]) for line in path.read_text().splitlines()[1:]}
    assert finished <= on_disk
    assert len(on_disk) > calls[-1]  # rows still in the queue when the callback raised were written too


def test_the_local_runner_keeps_the_rows_on_disk_not_in_memory(prepared, model, tmp_path, monkeypatch):
    from rocketsim.monte.runner import StreamedRuns

    path = tmp_path / "r.csv"
    runs = run_monte_carlo(prepared, model, n=5, seed=3, runs_csv=path, jobs=1)
    assert isinstance(runs, StreamedRuns) and runs.runs_csv == path and not hasattr(runs, "rows")
    assert [",".join(r) for r in runs.iter_rows()] == path.read_text().splitlines()[1:]

    def no_bulk_read(*args, **kwargs):
        raise AssertionError("resume read every row into memory")

    monkeypatch.setattr(runner_mod, "read_runs", no_bulk_read)
    resumed = run_monte_carlo(prepared, model, n=8, seed=3, runs_csv=path, jobs=1, resume=True)
    assert (resumed.n, resumed.resumed, resumed.failed) == (8, 5, 0) and len(resumed.column("apogee_alt_m")) == 8
