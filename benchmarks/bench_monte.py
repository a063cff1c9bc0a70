"""Wall time of ``rocketsim monte missions/clv2s1_k660.toml -n 500`` (the goal: ≤ 3 s on
2 cores; formerly 5 s).

Runs the command as a subprocess (the whole process: start-up, imports, runs, plots),
once to warm the kernel cache and then ``--repeat`` times, and prints the best and median
wall times and the per-run cost (the runs' own time from a second, in-process measurement
of the runner alone, single process). Numbers are only meaningful on an otherwise idle
machine.

It also times a warm ``rocketsim fly`` of the same mission in alternation with the monte
runs and prints the ratio monte / fly (target <= 2), so that a loaded machine slows both
alike.

Usage: ``python benchmarks/bench_monte.py [-n 500] [--repeat 3] [--jobs J]``.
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


def _cli(n: int, jobs: int | None, out: Path) -> float:
    cmd = [sys.executable, "-c", "from rocketsim.cli.entry import main; main()", "monte", str(MISSION), "-n", str(n), "--seed", "1",
           "-o", str(out), "--quiet"]
    if jobs:
        cmd += ["--jobs", str(jobs)]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=REPO)
    return time.perf_counter() - start


def _fly(out: Path) -> float:
    cmd = [sys.executable, "-c", "from rocketsim.cli.entry import main; main()", "fly", str(MISSION), "-o", str(out),
           "--quiet", "--force"]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=REPO)
    return time.perf_counter() - start


def _per_run(n: int) -> float:
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission
    from rocketsim.monte.runner import run_monte_carlo
    from rocketsim.monte.uncertainty import uncertainty_model

    prepared = prepare(load_mission(MISSION))
    model = uncertainty_model(prepared.mission)
    with tempfile.TemporaryDirectory() as tmp:
        run_monte_carlo(prepared, model, n=2, seed=1, runs_csv=Path(tmp) / "w.csv", jobs=1)  # warm
        start = time.perf_counter()
        run_monte_carlo(prepared, model, n=n, seed=1, runs_csv=Path(tmp) / "r.csv", jobs=1)
        return (time.perf_counter() - start) / n


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=500)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=None)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        _cli(5, args.jobs, Path(tmp) / "warm")  # kernel cache warm
        _fly(Path(tmp) / "fly")
        walls, flies = [], []
        for i in range(args.repeat):  # alternated
            walls.append(_cli(args.n, args.jobs, Path(tmp) / f"r{i}"))
            flies.append(_fly(Path(tmp) / "fly"))
    per_run = _per_run(min(args.n, 200))
    print(f"rocketsim monte {MISSION.name} -n {args.n}: wall best {min(walls):.2f} s, "
          f"median {statistics.median(walls):.2f} s over {args.repeat} runs (target 3 s)")
    print(f"warm `rocketsim fly` of the same mission: median {statistics.median(flies):.2f} s; "
          f"monte / fly = {statistics.median(walls) / statistics.median(flies):.2f}  (target <= 2)")
    print(f"per-run cost (one process, runner only): {1e3 * per_run:.2f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
