"""Benchmark of the motor guide: every 54 mm motor of the library on missions/clv2s1_k660.toml.

Prints:
* the wall time of ``run_guide`` over every fitting motor with ``--jobs`` processes (all
  cores by default), the kernel already compiled;
* the time of one motor's row in this process (load the curve, place it, build the
  configuration, fly, read the figures): the median over ``--sample`` motors, in ms;
* the wall time of a whole ``rocketsim guide`` process (writes guide.csv and guide.png).

On a machine shared with other work the wall times rise with the load; the per-flight
figure is the one to compare between machines.

Run: python benchmarks/bench_guide.py [--jobs J] [--sample N]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MISSION = REPO / "missions" / "clv2s1_k660.toml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    parser.add_argument("--sample", type=int, default=40, help="motors timed one by one in this process")
    args = parser.parse_args()

    from rocketsim.flight.fly import fly, prepare
    from rocketsim.guide import run_guide
    from rocketsim.guide.runner import GuideJob, Selection, candidates, default_jobs, find_mount, mission_atmosphere
    from rocketsim.mission.loader import load_mission
    from rocketsim.motors.library import catalogue

    mission = load_mission(MISSION)
    entries = catalogue().entries
    fly(prepare(mission))  # compile or load the kernel
    jobs = args.jobs or default_jobs()
    start = time.perf_counter()
    result = run_guide(mission, entries, jobs=jobs)
    wall = time.perf_counter() - start
    n = len(result.rows)

    mount = find_mount(mission)
    chosen = tuple(candidates(entries, mount, Selection()))
    job = GuideJob(mission, mount, mission_atmosphere(mission), chosen)
    step = max(1, len(chosen) // args.sample)
    times = []
    for number in range(0, len(chosen), step):
        t = time.perf_counter()
        job.row(number)
        times.append(time.perf_counter() - t)
    per_flight_ms = 1000.0 * statistics.median(times)

    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "rocketsim.cli", "guide", str(MISSION), "-o", tmp, "-q"], check=True,
                       cwd=REPO)
        process = time.perf_counter() - t

    print(f"{n} motors of {mount.diameter_mm:g} mm on {MISSION.name}: {wall:.2f} s with {jobs} process(es) "
          f"({1000.0 * wall / n:.1f} ms of wall time per motor), {len(result.safe)} safe")
    print(f"one motor's row in this process: {per_flight_ms:.1f} ms (median of {len(times)})")
    print(f"whole `rocketsim guide` process (warm, writes guide.csv and guide.png): {process:.2f} s")


if __name__ == "__main__":
    main()
