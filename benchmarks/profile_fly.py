"""Where one flight's time goes: deterministic counts and a timing split.

Counts (deterministic, so measurable on a loaded machine) come from a pure-Python run of
the kernel (``NUMBA_DISABLE_JIT=1``, set by the caller before numba is imported): every
compiled function is then a plain Python function, so wrapping the module globals the
kernel calls counts steps, derivative evaluations, table look-ups (binary searches),
event root-finding iterations and the rows of output assembly (diagnostics) exactly.

The timing split runs with the compiled kernel: the wall time of ``fly(prepared)``, of
its integrator calls, of its diagnostics passes (output assembly), and the Python rest.

Run: ``python benchmarks/bench_fly.py --profile [--mission FILE]`` (it starts this module
in a subprocess for the counts).
"""

from __future__ import annotations

import collections
import os
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MISSION = REPO / "missions" / "clv2s1_k660.toml"


def _counted(module, name: str, counts: collections.Counter, key: str):
    inner = getattr(module, name)

    def wrapper(*args, **kwargs):
        counts[key] += 1
        return inner(*args, **kwargs)

    setattr(module, name, wrapper)
    return inner


def counts(mission_path: Path) -> collections.Counter:
    """Deterministic counts of one flight (kernel in pure-Python mode)."""
    from numba import config

    assert config.DISABLE_JIT, "counts need NUMBA_DISABLE_JIT=1 before numba is imported"
    from rocketsim.flight import dynamics, integrator, kernel, tables
    from rocketsim.flight.fly import fly, prepare
    from rocketsim.mission.loader import load_mission

    c: collections.Counter = collections.Counter()
    prepared = prepare(load_mission(mission_path))
    integrate = kernel.integrate  # with the JIT disabled: the integrator's Python

    def integrate_counted(*args):
        out = integrate(*args)
        c["phases (integrator calls)"] += 1
        c["steps attempted"] += int(out[4])
        c["steps accepted (samples stored)"] += len(out[0]) - 1
        return out

    kernel.integrate = integrate_counted
    _counted(integrator, "_rhs", c, "derivative evaluations (all)")
    _counted(integrator, "_dense", c, "dense-output evaluations (events)")
    _counted(integrator, "_locate", c, "event root findings")
    _counted(integrator, "_event_value", c, "event function evaluations")
    for mod in (tables, dynamics):
        for name in ("segment", "_bracket", "row_weights"):
            if hasattr(mod, name):
                _counted(mod, name, c, "table look-ups (row searches)")
    diagnostics = kernel.diagnostics

    def diagnostics_counted(kind, ts, *rest):
        c["output assembly: diagnostics calls"] += 1
        c["output assembly: diagnostics rows"] += ts.shape[0]
        return diagnostics(kind, ts, *rest)

    kernel.diagnostics = diagnostics_counted
    fly(prepared)
    return c


def timing(mission_path: Path, repeat: int = 30) -> dict[str, float]:
    """Median wall split of ``fly(prepared)`` with the compiled kernel, ms."""
    from rocketsim.flight import kernel
    from rocketsim.flight.fly import fly, prepare
    from rocketsim.mission.loader import load_mission

    mission = load_mission(mission_path)
    prepared = prepare(mission)
    fly(prepared)
    spent = collections.Counter()

    def timed(name, fn):
        def wrapper(*args):
            t = time.perf_counter()
            out = fn(*args)
            spent[name] += time.perf_counter() - t
            return out
        return wrapper

    originals = kernel.integrate, kernel.diagnostics
    kernel.integrate = timed("integrate", originals[0])
    kernel.diagnostics = timed("diagnostics", originals[1])
    rows = collections.defaultdict(list)
    try:
        for _ in range(repeat):
            spent.clear()
            t = time.perf_counter()
            fly(prepared)
            total = time.perf_counter() - t
            rows["fly(prepared)"].append(total)
            rows["  integrator calls"].append(spent["integrate"])
            rows["  output assembly (diagnostics)"].append(spent["diagnostics"])
            rows["  Python between/around kernel calls"].append(total - spent["integrate"] - spent["diagnostics"])
            t = time.perf_counter()
            prepare(mission)
            rows["prepare (tables rebuilt)"].append(time.perf_counter() - t)
    finally:
        kernel.integrate, kernel.diagnostics = originals
    return {k: 1e3 * statistics.median(v) for k, v in rows.items()}


def main() -> None:
    mission = Path(sys.argv[1]) if len(sys.argv) > 1 else MISSION
    for key, value in sorted(counts(mission).items()):
        print(f"  {key:<40} {value:>8d}")


if __name__ == "__main__":
    main()
