"""Benchmark of `rocketsim fly` on missions/clv2s1_k660.toml (the goals, so a warm `fly` stays
fast: 5 ms per flight and 1.5 s per warm process, docs/performance.md; the build-up
aerodynamics keep the per-flight figure as it was before them, 1.5 ms when measured on an
idle machine).

Prints:
* the median time of one library flight (`fly(prepared)`) with the kernel compiled;
* the median time of a full flight from the mission object (tables and atmosphere built
  each time), and of one whose configurations are rebuilt with the atmosphere kept (a
  perturbed geometry);
* the median wall time of a whole warm `rocketsim fly` process (writes every output).

and the ratio of that wall time to the import floor (`python -c "import numba,
matplotlib.pyplot"` in the same interpreter), the two timed in alternation so that a
loaded machine slows both alike (target: <= 1.25). Beside it, the ratio to a second floor
that any process flying a numba-JIT kernel pays: the same imports plus one call of a
one-line ``@njit(cache=True)`` function loaded from numba's cache (loading it initialises
numba's CPU target: its typing registries and the BLAS probe, which imports scipy.linalg).
The process flies the ahead-of-time compiled kernel (docs/performance.md), which pays
neither; the kernel line says which kernel flew.

``--profile`` prints where one flight's time goes instead (benchmarks/profile_fly.py):
deterministic counts (steps, derivative evaluations, table searches, event root
finding, output rows) from a pure-Python run of the kernel in a subprocess, then the
median wall split of a flight and of rebuilding its tables.

Run: python benchmarks/bench_fly.py [--repeat N] [--profile] [--mission FILE]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MISSION = REPO / "missions" / "clv2s1_k660.toml"


def time_library(repeat: int, path: Path = MISSION) -> tuple[float, float, float]:
    """Medians (s) of one flight of the prepared mission, of a flight from the mission
    object (every table and the atmosphere built), and of a flight whose configurations'
    tables are rebuilt while the atmosphere is kept (a perturbed geometry: a design study,
    the guide's motors, a Monte Carlo run that changes the airframe)."""
    from rocketsim.flight.fly import fly, prepare
    from rocketsim.mission.loader import load_mission

    mission = load_mission(path)
    prepared = prepare(mission)
    fly(prepared)  # compile or load the kernel
    kernel, whole, geometry = [], [], []
    for _ in range(repeat):
        t = time.perf_counter()
        fly(prepared)
        kernel.append(time.perf_counter() - t)
        t = time.perf_counter()
        fly(mission)
        whole.append(time.perf_counter() - t)
        t = time.perf_counter()
        fly(prepare(mission, prepared.atmosphere))
        geometry.append(time.perf_counter() - t)
    return statistics.median(kernel), statistics.median(whole), statistics.median(geometry)


def time_process(repeat: int) -> tuple[float, float]:
    exe = Path(sys.executable).with_name("rocketsim")
    command = [str(exe)] if exe.exists() else [sys.executable, "-m", "rocketsim.cli"]
    # "Warm" as on a machine where rocketsim is installed and has run once: numba's cache
    # and Python's bytecode written by the first run (PYTHONDONTWRITEBYTECODE, set in some
    # sandboxes, would make every process compile rocketsim's modules from source).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    floor_args = [sys.executable, "-c", "import numba, matplotlib.pyplot"]
    walls, floors, kernel_floors = [], [], []
    with tempfile.TemporaryDirectory() as out:
        one_line = Path(out) / "one_line_kernel.py"
        one_line.write_text("import numba, matplotlib.pyplot\n@numba.njit(cache=True)\n"
                            "def add_one(x):\n    return x + 1.0\nadd_one(1.0)\n")
        kernel_floor_args = [sys.executable, str(one_line)]
        args = command + ["fly", str(MISSION), "-o", out, "--quiet", "--force"]
        subprocess.run(args, check=True, env=env)  # warm the numba cache and the bytecode
        subprocess.run(floor_args, check=True, env=env)
        subprocess.run(kernel_floor_args, check=True, env=env)  # its numba cache written
        for _ in range(repeat):  # alternated: all three see the same load
            for runs, argv in ((walls, args), (floors, floor_args), (kernel_floors, kernel_floor_args)):
                t = time.perf_counter()
                subprocess.run(argv, check=True, env=env)
                runs.append(time.perf_counter() - t)
    return statistics.median(walls), statistics.median(floors), statistics.median(kernel_floors)


def profile(mission: Path) -> None:
    """Counts (a pure-Python kernel run in a subprocess) and the wall split of one flight."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    import profile_fly

    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    print(f"one flight of {mission.name}, counts (deterministic):")
    subprocess.run([sys.executable, str(REPO / "benchmarks" / "profile_fly.py"), str(mission)], check=True, env=env)
    print("wall split, medians (compiled kernel):")
    for key, value in profile_fly.timing(mission).items():
        print(f"  {key:<40} {value:8.3f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=50)
    parser.add_argument("--profile", action="store_true", help="where a flight's time goes (counts, wall split)")
    parser.add_argument("--mission", type=Path, default=MISSION)
    args = parser.parse_args()
    if args.profile:
        profile(args.mission)
        return
    from rocketsim.flight.kernel import loaded_kernel

    kernel, whole, geometry = time_library(args.repeat)
    which = "compiled ahead of time" if loaded_kernel().kind == "aot" else f"numba JIT {loaded_kernel().reason}".strip()
    print(f"per flight, prepared mission (kernel {which}): {kernel * 1e3:.2f} ms  (target <= 1.5 ms)")
    print(f"per flight, tables and atmosphere rebuilt:      {whole * 1e3:.2f} ms; "
          f"rebuilding / one flight: {(whole - kernel) / kernel:.2f}")
    print(f"per flight, geometry's tables rebuilt:          {geometry * 1e3:.2f} ms; "
          f"rebuilding / one flight: {(geometry - kernel) / kernel:.2f}  (target <= 2)")
    # At least 10 processes of each: this machine's speed drifts from minute to minute (even
    # medians of 20 ranged 1.19-1.53 on one afternoon), and a median of 5 is one slow minute.
    wall, floor, kernel_floor = time_process(max(10, args.repeat // 10))
    print(f"whole warm `rocketsim fly` process:              {wall:.2f} s   (target <= 1.5 s)")
    print(f"import floor (python -c 'import numba, matplotlib.pyplot'): {floor:.2f} s; "
          f"fly / floor = {wall / floor:.2f}  (target <= 1.25)")
    print(f"floor with one cached numba function loaded (a JIT kernel's floor): {kernel_floor:.2f} s; "
          f"fly / that floor = {wall / kernel_floor:.2f}")


if __name__ == "__main__":
    main()
