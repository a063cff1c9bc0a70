"""The ahead-of-time compiled kernel flies exactly as numba's JIT of the same sources.

Truth here is the JIT kernel itself (whose physics the rest of the suite checks): the
compiled build must give every sample of every phase bit for bit, on every shipped
mission, nominal and ballistic. The rest checks the plumbing a crash would hide behind:
the exported signatures are the ones the flight code calls the JIT with, the argument
checks stop what the compiled entry points cannot, the build is keyed by every source
compiled into it, and a process that flies with the build loads neither numba nor SciPy.
"""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import rocketsim
from rocketsim.flight import kernel
from rocketsim.flight import kernel_build as kb
from rocketsim.flight.fly import fly, prepare
from rocketsim.mission.loader import load_mission

REPO = Path(__file__).resolve().parents[2]
MISSIONS = ("clv2s1_k660", "clv2s1_l730", "camdart", "blackstreak", "three_stage")
PACKAGE = Path(rocketsim.__file__).parent


def _compiled() -> kernel.Kernel:
    loaded = kernel.loaded_kernel()
    if loaded.kind != "aot":
        pytest.skip(f"no compiled kernel in this environment ({loaded.reason or 'the JIT was asked for'})")
    return loaded


def _samples(use: kernel.Kernel, monkeypatch) -> list[np.ndarray]:
    monkeypatch.setattr(kernel, "loaded_kernel", lambda: use)
    out = []
    for name in MISSIONS:
        mission = load_mission(REPO / "missions" / f"{name}.toml")
        for ballistic in (False, True):
            result = fly(mission, ballistic_failure=ballistic)
            for leg in result.legs:
                for segment in leg.segments:
                    out += [segment.t, segment.y, *segment.diagnostics()]
    return out


def test_the_compiled_kernel_flies_every_shipped_mission_bit_for_bit_as_the_jit(monkeypatch) -> None:
    compiled = _compiled()
    aot = _samples(compiled, monkeypatch)
    jit = _samples(kernel._jit(), monkeypatch)
    assert len(aot) == len(jit) > 3 * len(MISSIONS)
    for a, j in zip(aot, jit):
        assert a.shape == j.shape
        assert np.array_equal(a, j), "the compiled kernel differs from the JIT"


def test_the_exported_signatures_are_the_ones_the_flight_code_calls_the_jit_with(monkeypatch) -> None:
    from rocketsim.flight import integrator

    monkeypatch.setattr(kernel, "loaded_kernel", kernel._jit)
    for name in ("clv2s1_k660", "camdart"):
        fly(prepare(load_mission(REPO / "missions" / f"{name}.toml")))
    integrate, diagnostics = kb._signatures()
    assert integrator.integrate.signatures == [integrate.args]
    assert integrator.diagnostics.signatures == [diagnostics.args]
    for dispatcher, exported in ((integrator.integrate, integrate), (integrator.diagnostics, diagnostics)):
        assert dispatcher.overloads[exported.args].signature.return_type == exported.return_type


def test_the_argument_checks_match_the_exported_signatures() -> None:
    from numba import types

    assert kb.argument_dimensions() == kernel._DIMENSIONS
    for name, signature in zip(("integrate", "diagnostics"), kb._signatures()):
        integers = tuple(i for i, a in enumerate(signature.args) if a == types.int64)
        assert integers == kernel._INTEGER_ARGUMENTS[name]


def test_arguments_the_compiled_entry_points_cannot_take_are_refused_or_converted() -> None:
    dims = kernel._DIMENSIONS["diagnostics"]
    args = [np.zeros((1,) * d) if d else 3 for d in dims]
    checked = kernel._checked("diagnostics", tuple(args))
    assert all(isinstance(a, int if d == 0 and i == 0 else (float if d == 0 else np.ndarray))
               for i, (a, d) in enumerate(zip(checked, dims)))
    strided = np.zeros((4, 6))[:, ::2]
    args[2] = strided.astype(np.float32)
    converted = kernel._checked("diagnostics", tuple(args))[2]
    assert converted.dtype == np.float64 and converted.flags.c_contiguous and np.array_equal(converted, strided)
    args[2] = np.zeros(3)  # a 1-D array where the samples' 2-D array belongs
    with pytest.raises(TypeError, match="argument 2: a 2-D array expected"):
        kernel._checked("diagnostics", tuple(args))
    with pytest.raises(TypeError, match="takes 15 arguments"):
        kernel._checked("diagnostics", tuple(args[:-1]))


def _defines_kernel_code(path: Path) -> bool:
    """A module whose functions the kernel compiles: it decorates with njit or lists
    KERNEL_FUNCTIONS."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and node.id in ("njit", "KERNEL_FUNCTIONS"):
            return True
        if isinstance(node, ast.Attribute) and node.attr == "njit":
            return True
    return False


def test_the_build_key_covers_every_module_compiled_into_the_kernel() -> None:
    defining = {p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py") if _defines_kernel_code(p)}
    assert defining, "no kernel module found: the scan is broken"
    assert defining <= set(kb.KERNEL_SOURCES)
    assert all((PACKAGE / relative).is_file() for relative in kb.KERNEL_SOURCES)


def test_the_build_key_changes_with_a_source_or_the_toolchain(monkeypatch) -> None:
    key = kb.kernel_key()
    assert kb.kernel_key() == key and key in kb.kernel_file_name(key)
    monkeypatch.setattr(kb, "KERNEL_SOURCES", kb.KERNEL_SOURCES[:-1])
    assert kb.kernel_key() != key
    monkeypatch.undo()
    real = kb.metadata.version
    monkeypatch.setattr(kb.metadata, "version", lambda name: "0.0" if name == "numba" else real(name))
    assert kb.kernel_key() != key


def test_without_a_compiler_or_when_asked_the_jit_flies(monkeypatch) -> None:
    choose = kernel.loaded_kernel.__wrapped__
    monkeypatch.setattr(kernel, "compiled_path", lambda: None)
    monkeypatch.setattr(kb, "compiler_available", lambda: False)
    chosen = choose()
    assert chosen.kind == "jit" and "no C compiler" in chosen.reason
    monkeypatch.undo()
    monkeypatch.setenv(kernel.KERNEL_ENV, "jit")
    assert choose().kind == "jit" and choose().reason == ""
    assert not kernel.wants_compiled()


def test_a_flight_with_the_compiled_kernel_loads_neither_numba_nor_scipy() -> None:
    # (nor numpy.ma, which numpy 2's np.unique imports on its first call: 10 ms of a fly)
    _compiled()
    code = (
        "import sys\n"
        "from rocketsim.mission.loader import load_mission\n"
        "from rocketsim.flight.fly import fly\n"
        "from rocketsim.flight.summary import flight_summary\n"
        f"flight_summary(fly(load_mission({str(REPO / 'missions' / 'clv2s1_k660.toml')!r})))\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('numba', 'llvmlite', 'scipy') or m == 'numpy.ma'))\n"
    )
    env = {**os.environ, "PYTHONPATH": str(PACKAGE.parent)}
    env.pop(kernel.KERNEL_ENV, None)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    assert out.stdout.strip() == "[]", out.stdout
