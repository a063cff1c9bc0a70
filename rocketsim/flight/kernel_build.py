"""Ahead-of-time compilation of the flight kernel into an extension module (numba.pycc).

A numba-JIT kernel loaded from numba's cache still costs every process about half a
second: loading any compiled function initialises numba's CPU target (its typing and
lowering registries, and a probe of SciPy's BLAS), and ``import numba`` costs as much again.
An extension module compiled ahead of time by ``numba.pycc`` from the same functions
holds the same machine code behind a plain C entry point: importing it takes a few
milliseconds and needs neither numba nor LLVM (docs/performance.md has the figures).

The module exports the integrator's two entry points, :func:`rocketsim.flight.integrator.integrate`
and :func:`~rocketsim.flight.integrator.diagnostics`, with the one signature each that the
flight code calls them with (:data:`INTEGRATE_SIGNATURE`, :data:`DIAGNOSTICS_SIGNATURE`;
``tests/flight/test_compiled_kernel.py`` holds them equal to the JIT's own). Its file name
carries :func:`kernel_key`, a hash of the kernel's sources and of the numba, llvmlite, numpy
and Python versions, so an edited kernel or an upgraded numba is never served a stale
module. This module imports numba; :mod:`rocketsim.flight.kernel` (which loads the result)
does not.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import shutil
import sys
import sysconfig
import tempfile
import warnings
from importlib import metadata
from pathlib import Path

import rocketsim

#: Name the extension module is compiled under (its ``PyInit_`` symbol); the file on disk
#: is named by :func:`kernel_file_name`.
MODULE_NAME = "_rocketsim_flight_kernel"

#: Every module whose functions are compiled into the kernel, relative to the package:
#: the integrator, the dynamics, the table look-ups, the index layout and the aerodynamic
#: helpers the dynamics call (``tests/flight/test_compiled_kernel.py`` checks that this
#: list names every module that defines kernel code), and this module (the exported
#: signatures).
KERNEL_SOURCES = (
    "flight/kernel_build.py",
    "flight/integrator.py",
    "flight/dynamics.py",
    "flight/tables.py",
    "flight/layout.py",
    "aero/compressibility.py",
    "aero/buildup/incidence.py",
    "aero/interface.py",
)

#: The extension modules' file-name suffix on this interpreter (``.cpython-311-x86_64-linux-gnu.so``).
EXT_SUFFIX = sysconfig.get_config_var("EXT_SUFFIX") or ".so"

#: Distributions whose versions change the machine code.
_TOOLCHAIN = ("numba", "llvmlite", "numpy")


def kernel_key() -> str:
    """Hex digest naming one build: the kernel's sources, the toolchain's versions, the
    interpreter and the platform. Cheap (a few files read; numba is not imported)."""
    digest = hashlib.sha256()
    package = Path(rocketsim.__file__).parent
    for relative in KERNEL_SOURCES:
        digest.update(relative.encode())
        digest.update((package / relative).read_bytes())
    for name in _TOOLCHAIN:
        digest.update(f"{name}={metadata.version(name)}".encode())
    digest.update(f"{sys.implementation.cache_tag}|{sysconfig.get_platform()}".encode())
    return digest.hexdigest()[:20]


def kernel_file_name(key: str) -> str:
    """File name of the build ``key``: ``kernel-<key><extension suffix>``."""
    return f"kernel-{key}{EXT_SUFFIX}"


def cache_folders() -> tuple[Path, ...]:
    """Where a build is looked for and written, in order: the package's own
    ``flight/__pycache__`` (beside numba's cache of the same functions), then the user's
    cache folder (``$XDG_CACHE_HOME/rocketsim`` or ``~/.cache/rocketsim``), for an install
    whose package folder is read-only."""
    user = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "rocketsim"
    return (Path(__file__).parent / "__pycache__", user)


def compiler_available() -> bool:
    """True when the build can run: a C compiler on the PATH (pycc compiles a small C
    wrapper with it) and setuptools (which drives that compiler)."""
    compiler = any(shutil.which(name) for name in (os.environ.get("CC", ""), "cc", "gcc", "clang") if name)
    return compiler and importlib.util.find_spec("setuptools") is not None


def _signatures():
    """The two exported functions' numba signatures (built here: they need numba)."""
    from numba import types

    a1, a2, a3 = (types.Array(types.float64, n, "C") for n in (1, 2, 3))
    i8, f8 = types.int64, types.float64
    # integrate(kind, t0, y0, t_end, h0, rtol, atol, h_max, events, stops, p, timetable,
    #           drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre,
    #           aero_cd, atmos, canopies, max_steps, t_fine, fine) -> (ts, ys, status, event, steps)
    integrate = types.Tuple((a1, a2, i8, i8, i8))(
        i8, f8, a1, f8, f8, f8, a1, f8, a2, a1, a1, a2, a1, a1, a2, a2, a2, a2, a1, a3, a2, a2, i8, f8, f8)
    # diagnostics(kind, ts, ys, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd,
    #             mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies) -> (dys, diags)
    diagnostics = types.UniTuple(a2, 2)(i8, a1, a2, a1, a2, a1, a1, a2, a2, a2, a2, a1, a3, a2, a2)
    return integrate, diagnostics


def argument_dimensions() -> dict[str, tuple[int, ...]]:
    """Per exported function, each argument's array dimension (0: a scalar): what
    :mod:`rocketsim.flight.kernel` checks before a call, since the compiled entry points
    do not check their arguments' types."""
    from numba import types

    out = {}
    for name, signature in zip(("integrate", "diagnostics"), _signatures()):
        out[name] = tuple(a.ndim if isinstance(a, types.Array) else 0 for a in signature.args)
    return out


def build_kernel(folder: Path, key: str) -> Path:
    """Compile the kernel into ``folder`` as :func:`kernel_file_name` (``key``); returns its
    path. About as long as numba's first JIT compilation of the same functions (tens of
    seconds). Written under a temporary name and renamed, so a process that loads it never
    sees half a file and two processes building at once both leave a whole one. This
    interpreter's other builds in ``folder`` are removed (they belong to older sources)."""
    # numba marks pycc "pending deprecation" (a replacement is being developed); the day it
    # is gone this import fails and the flight falls back to the JIT (rocketsim.flight.kernel).
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        from numba.pycc import CC

    from rocketsim.flight import integrator

    integrate_signature, diagnostics_signature = _signatures()
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / kernel_file_name(key)
    with tempfile.TemporaryDirectory(dir=folder, prefix=".kernel-build-") as work:
        cc = CC(MODULE_NAME)
        cc.output_dir = work
        cc.output_file = "kernel" + EXT_SUFFIX
        cc.verbose = False
        cc.export("integrate", integrate_signature)(integrator.integrate.py_func)
        cc.export("diagnostics", diagnostics_signature)(integrator.diagnostics.py_func)
        cc.compile()
        os.replace(Path(work) / cc.output_file, target)
    for old in folder.glob("kernel-*"):
        # Only this interpreter's older builds: another Python sharing the folder keeps its own.
        if old != target and old.name.endswith(EXT_SUFFIX):
            old.unlink(missing_ok=True)
    return target
