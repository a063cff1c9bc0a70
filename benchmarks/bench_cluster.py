"""Monte Carlo on Dask versus the local runner, and the client's memory.

* runs/s for ``-n 20000`` on ``--scheduler local:2`` (a LocalCluster of 2 worker
  processes) versus the local runner with ``--jobs 2``, same machine, same seed;
* peak resident memory (RSS, ``getrusage`` of the client process alone: the Dask workers
  are child processes and not counted; the in-process scheduler is) for 2·10⁴ and 10⁵
  cluster runs: the target is ≤ 400 MB and flat in n.

Each measurement runs in a fresh subprocess (so peak RSS belongs to that run only) and
includes writing summary.json and the figures from the streamed runs.csv. On a shared
2-core machine the rates are noisy; compare them within one invocation only.

Usage: ``python benchmarks/bench_cluster.py [-n 20000] [--big 100000] [--workers 2]``.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MISSION = REPO / "missions" / "clv2s1_k660.toml"


def _child(mode: str, n: int, workers: int, out: Path) -> None:
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission
    from rocketsim.monte.accumulate import SafeArea
    from rocketsim.monte.files import write_monte_outputs
    from rocketsim.monte.runner import run_monte_carlo
    from rocketsim.monte.uncertainty import uncertainty_model

    mission = load_mission(MISSION)
    prepared = prepare(mission)
    model = uncertainty_model(mission)
    start = time.perf_counter()
    if mode == "local":
        runs = run_monte_carlo(prepared, model, n=n, seed=1, runs_csv=out / "runs.csv", jobs=workers)
    else:
        from rocketsim.monte.cluster import run_monte_carlo_cluster

        runs = run_monte_carlo_cluster(prepared, model, n=n, seed=1, runs_csv=out / "runs.csv", scheduler=f"local:{workers}")
    run_s = time.perf_counter() - start
    write_monte_outputs(runs, mission, out, model.as_dict(), area=SafeArea.circle(500.0))
    total_s = time.perf_counter() - start
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: kB
    print(json.dumps({"mode": mode, "n": n, "run_s": run_s, "total_s": total_s, "rate": n / run_s, "rss_mb": rss_mb}))


def _measure(mode: str, n: int, workers: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, __file__, "--child", mode, "-n", str(n), "--workers", str(workers), "--out", tmp]
        done = subprocess.run(cmd, check=True, cwd=REPO, capture_output=True, text=True)
        return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=20_000)
    parser.add_argument("--big", type=int, default=100_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--child", choices=("local", "cluster"))
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    if args.child:
        _child(args.child, args.n, args.workers, args.out)
        return 0
    _measure("local", 50, args.workers)  # kernel cache warm
    local = _measure("local", args.n, args.workers)
    cluster = _measure("cluster", args.n, args.workers)
    big = _measure("cluster", args.big, args.workers)
    print(f"{MISSION.name}, seed 1, {args.workers} workers (shared 2-core machine: rates are noisy)")
    print(f"local runner --jobs {args.workers}:      {local['n']:>7} runs in {local['run_s']:6.1f} s = {local['rate']:6.0f} runs/s"
          f"   client peak RSS {local['rss_mb']:5.0f} MB")
    for r in (cluster, big):
        print(f"--scheduler local:{args.workers}:        {r['n']:>7} runs in {r['run_s']:6.1f} s = {r['rate']:6.0f} runs/s"
              f"   client peak RSS {r['rss_mb']:5.0f} MB (statistics + plots: {r['total_s'] - r['run_s']:.1f} s)")
    print(f"cluster / local rate: {cluster['rate'] / local['rate']:.2f}; "
          f"client RSS {big['n']} vs {cluster['n']} runs: {big['rss_mb']:.0f} vs {cluster['rss_mb']:.0f} MB (target <= 400 MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
