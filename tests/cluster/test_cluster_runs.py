"""Monte Carlo on a Dask LocalCluster: same file as the local runner, lost
workers and interruptions lose no finished chunk, ``resume`` completes the file, and the
safe-area exceedance agrees with a direct count from runs.csv."""

from __future__ import annotations

import csv
import math
import os
import signal
import threading

import numpy as np
import pytest

distributed = pytest.importorskip("distributed", reason="Dask distributed is not installed (pip install 'rocketsim[cluster]')")

from rocketsim.monte.accumulate import SafeArea  # noqa: E402
from rocketsim.monte.cluster import run_monte_carlo_cluster  # noqa: E402
from rocketsim.monte.runner import run_monte_carlo  # noqa: E402
from rocketsim.monte.statistics import monte_summary  # noqa: E402



@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        yield c


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def test_cluster_file_and_statistics_equal_the_local_runner(prepared, model, cluster, tmp_path):
    local = run_monte_carlo(prepared, model, n=45, seed=5, runs_csv=tmp_path / "local.csv", jobs=1)
    a = run_monte_carlo_cluster(prepared, model, n=45, seed=5, runs_csv=tmp_path / "a.csv",
                                scheduler=cluster.scheduler_address, chunk_size=7)
    b = run_monte_carlo_cluster(prepared, model, n=45, seed=5, runs_csv=tmp_path / "b.csv",
                                scheduler=cluster.scheduler_address, chunk_size=45, max_in_flight=1)
    text = (tmp_path / "local.csv").read_bytes()
    assert (tmp_path / "a.csv").read_bytes() == text
    assert (tmp_path / "b.csv").read_bytes() == text
    area = SafeArea.circle(250.0)
    assert monte_summary(a, "m", area=area) == monte_summary(local, "m", area=area) == monte_summary(b, "m", area=area)
    assert a.n == 45 and a.failed == 0
    # the waiver's columns and figures travel through the cluster path too
    header = _rows(tmp_path / "a.csv")[0]
    assert {"warnings", "landing_vertical_speed_mps", "max_opening_airspeed_mps"} <= set(header)
    summary = monte_summary(a, "m")
    assert summary["apogee"]["p5_m"] < summary["apogee"]["p50_m"] < summary["apogee"]["p95_m"]
    assert all(set(v) == {"runs", "share"} for v in summary["warning_counts"].values())


def _worker_pids(cluster):
    with distributed.Client(cluster) as client:
        return client.run(os.getpid)


def test_killed_worker_loses_no_finished_chunk(prepared, model, cluster, tmp_path):
    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=70, seed=9, runs_csv=full, jobs=1)
    pids = sorted(_worker_pids(cluster).values())
    seen = []

    def kill_one(p):
        seen.append(p.done)
        if len(seen) == 2:
            os.kill(pids[0], signal.SIGKILL)  # a lost worker: its chunks are re-run elsewhere

    path = tmp_path / "k.csv"
    run_monte_carlo_cluster(prepared, model, n=70, seed=9, runs_csv=path, scheduler=cluster.scheduler_address,
                            chunk_size=5, max_in_flight=3, progress=kill_one)
    assert path.read_bytes() == full.read_bytes()
    assert seen[-1] == 70
    assert pids[0] not in _worker_pids(cluster).values()  # it really died (the nanny started a new one)


class _Dropped(Exception):
    pass


def test_interrupted_cluster_run_keeps_rows_and_resume_completes_identically(prepared, model, cluster, tmp_path):
    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=60, seed=13, runs_csv=full, jobs=2)
    pids = sorted(_worker_pids(cluster).values())
    seen = []

    def kill_then_drop(p):
        seen.append(p.done)
        if len(seen) == 1:
            os.kill(pids[-1], signal.SIGKILL)
        if len(seen) == 4:
            raise _Dropped  # the client goes away mid-run

    part = tmp_path / "part.csv"
    with pytest.raises(_Dropped):
        run_monte_carlo_cluster(prepared, model, n=60, seed=13, runs_csv=part, scheduler=cluster.scheduler_address,
                                chunk_size=4, max_in_flight=4, progress=kill_then_drop)
    kept = part.read_text().splitlines()
    full_lines = full.read_text().splitlines()
    assert len(kept) - 1 >= seen[-1] and len(kept) - 1 < 60  # every finished chunk is on disk
    assert set(kept[1:]) <= set(full_lines[1:])
    part.write_text("\n".join(kept) + "\n" + full_lines[-1][:25])  # plus a line cut short by a hard kill
    resumed = run_monte_carlo_cluster(prepared, model, n=60, seed=13, runs_csv=part, resume=True,
                                      scheduler=cluster.scheduler_address, chunk_size=4)
    assert resumed.resumed == len(kept) - 1
    assert part.read_bytes() == full.read_bytes()


def test_dropped_scheduler_keeps_finished_runs_and_resume_completes(prepared, model, tmp_path):
    from rocketsim.monte.cluster import ClusterError

    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=50, seed=17, runs_csv=full, jobs=2)
    doomed = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None)
    seen = []
    closer = []

    def drop(p):
        seen.append(p.done)
        if len(seen) == 2:  # the scheduler goes down while chunks are in flight
            closer.append(threading.Thread(target=doomed.close))
            closer[0].start()

    part = tmp_path / "part.csv"
    try:
        with pytest.raises(ClusterError, match="finished runs are in"):
            run_monte_carlo_cluster(prepared, model, n=50, seed=17, runs_csv=part, scheduler=doomed.scheduler_address,
                                    chunk_size=3, max_in_flight=2, progress=drop)
    finally:
        for t in closer:
            t.join(timeout=60)
    kept = part.read_text().splitlines()
    assert seen[-1] <= len(kept) - 1 < 50
    assert set(kept[1:]) <= set(full.read_text().splitlines()[1:])
    run_monte_carlo(prepared, model, n=50, seed=17, runs_csv=part, jobs=2, resume=True)  # either engine resumes
    assert part.read_bytes() == full.read_bytes()


def test_exceedance_agrees_with_a_direct_count(prepared, model, cluster, tmp_path, repo):
    path = tmp_path / "e.csv"
    runs = run_monte_carlo_cluster(prepared, model, n=50, seed=21, runs_csv=path, scheduler=cluster.scheduler_address,
                                   chunk_size=6)
    rows = _rows(path)
    head, data = rows[0], rows[1:]
    ix, iy, ist = head.index("landing_x_m"), head.index("landing_y_m"), head.index("status")
    landed = [(float(r[ix]), float(r[iy])) for r in data if r[ist] == "ok" and r[ix] != ""]
    radius = float(np.median([math.hypot(x, y) for x, y in landed]))  # about half outside
    direct = sum(math.hypot(x, y) > radius for x, y in landed)
    e = monte_summary(runs, "m", area=SafeArea.circle(radius))["exceedance"]
    assert (e["n_landed"], e["n_outside"]) == (len(landed), direct)
    assert e["fraction"] == direct / len(landed)
    lo, hi = e["ci95"]
    assert lo < e["fraction"] < hi
    # a polygon: the box 0 <= x <= 300, -150 <= y <= 150 m, counted by hand
    box = tmp_path / "box.csv"
    box.write_text("x_m,y_m\n0,-150\n300,-150\n300,150\n0,150\n")
    outside_box = sum(not (0 < x < 300 and -150 < y < 150) for x, y in landed)
    e = monte_summary(runs, "m", area=SafeArea.from_csv(box))["exceedance"]
    assert e["n_outside"] == outside_box and e["area"]["kind"] == "polygon"


def test_cluster_resume_after_a_row_cut_inside_its_last_number(prepared, model, cluster, tmp_path):
    full = tmp_path / "full.csv"
    run_monte_carlo(prepared, model, n=8, seed=23, runs_csv=full, jobs=1)
    text = full.read_text()
    part = tmp_path / "part.csv"
    part.write_text(text[:-4])  # a hard kill inside run 7's last number
    resumed = run_monte_carlo_cluster(prepared, model, n=8, seed=23, runs_csv=part, resume=True,
                                      scheduler=cluster.scheduler_address, chunk_size=3)
    assert resumed.resumed == 7
    assert part.read_text() == text


def test_cluster_resume_refuses_another_uncertainty_model(prepared, model, cluster, tmp_path):
    from dataclasses import replace

    from rocketsim.errors import InputError

    path = tmp_path / "runs.csv"
    run_monte_carlo_cluster(prepared, model, n=4, seed=3, runs_csv=path, scheduler=cluster.scheduler_address)
    with pytest.raises(InputError, match="cn_mult"):
        run_monte_carlo_cluster(prepared, replace(model, cn_mult=0.5), n=6, seed=3, runs_csv=path, resume=True,
                                scheduler=cluster.scheduler_address)
