"""The flight kernel's entry points: the ahead-of-time compiled build, or numba's JIT.

:func:`integrate` and :func:`diagnostics` are :mod:`rocketsim.flight.integrator`'s
functions (their docstrings hold the contract). Each call goes to the first of:

1. the ahead-of-time build (:mod:`rocketsim.flight.kernel_build`) of the current sources,
   found in one of :func:`~rocketsim.flight.kernel_build.cache_folders`, or compiled there
   on first use when a C compiler is available (once, tens of seconds, like numba's first
   JIT compilation). Loading it takes milliseconds and imports neither numba nor LLVM;
2. numba's JIT dispatchers, when there is no C compiler, when the build fails, when
   ``NUMBA_DISABLE_JIT=1`` (the kernel then runs as plain Python, which the profile counts
   use) or when ``ROCKETSIM_KERNEL=jit`` asks for it.

Both run the same machine code from the same sources: every float comes out the same
(``tests/flight/test_compiled_kernel.py`` flies the shipped missions both ways and compares
them bit for bit). The compiled entry points do not check their arguments' types, so this
module does: each array must be float64, C-contiguous and of its expected dimension,
scalars are converted; anything else is a TypeError here rather than a crash there.

The chosen kernel is kept for the life of the process (:func:`loaded_kernel`), as numba
keeps its compiled functions.
"""

from __future__ import annotations

import functools
import importlib.machinery
import importlib.util
import os
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any, Callable

import numpy as np

from rocketsim.flight import kernel_build as kb

#: ``ROCKETSIM_KERNEL`` values: ``aot`` (the default: the compiled build, else the JIT) or
#: ``jit`` (numba's JIT dispatchers only).
KERNEL_ENV = "ROCKETSIM_KERNEL"

# Array dimension of each argument (0: a scalar), in the order of the exported signatures
# (kernel_build._signatures; tests/flight/test_compiled_kernel.py holds the two equal).
_DIMENSIONS = {
    "integrate": (0, 0, 1, 0, 0, 0, 1, 0, 2, 1, 1, 2, 1, 1, 2, 2, 2, 2, 1, 3, 2, 2, 0, 0, 0),
    "diagnostics": (0, 1, 2, 1, 2, 1, 1, 2, 2, 2, 2, 1, 3, 2, 2),
}
# Arguments 0 (kind) of both and 22 (max_steps) of integrate are integers; the other
# scalars are floats.
_INTEGER_ARGUMENTS = {"integrate": (0, 22), "diagnostics": (0,)}


@dataclass(frozen=True)
class Kernel:
    """The two entry points and where they come from: ``"aot"`` (the path of the loaded
    build) or ``"jit"`` (and why, when the compiled build was wanted but not available)."""

    integrate: Callable[..., Any]
    diagnostics: Callable[..., Any]
    kind: str
    path: Path | None = None
    reason: str = ""


def _jit(reason: str = "") -> Kernel:
    from rocketsim.flight import integrator

    return Kernel(integrator.integrate, integrator.diagnostics, "jit", reason=reason)


def _load(path: Path) -> ModuleType:
    loader = importlib.machinery.ExtensionFileLoader(kb.MODULE_NAME, str(path))
    spec = importlib.util.spec_from_file_location(kb.MODULE_NAME, path, loader=loader)
    if spec is None:
        raise ImportError(f"cannot load {path}")
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


@functools.cache
def _current_key() -> str:
    """This process's build key: its sources and toolchain do not change while it runs
    (numba does not reload them either), so the files are hashed once, not at each
    question asked before the first flight."""
    return kb.kernel_key()


def compiled_path() -> Path | None:
    """The ahead-of-time build of the current sources, if one of the cache folders holds
    it (nothing is compiled)."""
    name = kb.kernel_file_name(_current_key())
    for folder in kb.cache_folders():
        if (folder / name).is_file():
            return folder / name
    return None


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return False
    return os.access(folder, os.W_OK)


def _build() -> Path:
    key = _current_key()
    for folder in kb.cache_folders():
        if _writable(folder):
            return kb.build_kernel(folder, key)
    raise OSError("no writable cache folder: " + ", ".join(str(f) for f in kb.cache_folders()))


def wants_compiled() -> bool:
    """False when the environment asks for numba's JIT (``ROCKETSIM_KERNEL=jit``) or
    disables it (``NUMBA_DISABLE_JIT=1``: the kernel is then plain Python)."""
    return (os.environ.get(KERNEL_ENV, "aot").lower() != "jit"
            and os.environ.get("NUMBA_DISABLE_JIT", "0") in ("", "0"))


@functools.cache
def loaded_kernel() -> Kernel:
    """The kernel this process flies with (chosen once; see the module docstring)."""
    if not wants_compiled():
        return _jit()
    path = compiled_path()
    if path is None:
        if not kb.compiler_available():
            return _jit("no C compiler (or no setuptools) to build the compiled kernel")
        try:
            path = _build()
        except Exception as exc:  # any build failure leaves the JIT, which flies the same
            return _jit(f"the compiled kernel could not be built ({type(exc).__name__}: {exc})")
    try:
        module = _load(path)
    except ImportError as exc:
        return _jit(f"the compiled kernel at {path} could not be loaded ({exc})")
    return Kernel(module.integrate, module.diagnostics, "aot", path)


def kernel_ready() -> bool:
    """True when the first flight of this process will not compile anything: the compiled
    build is on disk, or (JIT) numba's cache holds the integrator."""
    if wants_compiled() and compiled_path() is not None:
        return True
    if wants_compiled() and kb.compiler_available():
        return False
    from rocketsim.flight.integrator import kernel_cached

    return kernel_cached()


def _checked(name: str, args: tuple) -> tuple:
    dims, integers = _DIMENSIONS[name], _INTEGER_ARGUMENTS[name]
    if len(args) != len(dims):
        raise TypeError(f"{name}() takes {len(dims)} arguments ({len(args)} given)")
    out = []
    for index, (value, ndim) in enumerate(zip(args, dims)):
        if ndim == 0:
            out.append(int(value) if index in integers else float(value))
            continue
        array = np.ascontiguousarray(value, dtype=np.float64)
        if array.ndim != ndim:
            raise TypeError(f"{name}() argument {index}: a {ndim}-D array expected, got {array.ndim}-D")
        out.append(array)
    return tuple(out)


def integrate(*args):
    """:func:`rocketsim.flight.integrator.integrate`, on the loaded kernel."""
    return loaded_kernel().integrate(*_checked("integrate", args))


def diagnostics(*args):
    """:func:`rocketsim.flight.integrator.diagnostics`, on the loaded kernel."""
    return loaded_kernel().diagnostics(*_checked("diagnostics", args))
