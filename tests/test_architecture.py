"""The layers of DESIGN §7 stay honest (STYLE §2): a test over the import graph.

* Only the CLI prints, uses rich or typer; nothing below it imports ``rocketsim.cli``.
* The physics (aero, rocket, atmosphere, flight) never imports the mission loader or
  schema, the CLI, or the writers.
* Output writers and plots never import the compiled kernel (``flight.dynamics``,
  ``flight.integrator``) directly; they read ``flight.layout``.
* The library never calls ``print`` or ``plt.show``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "rocketsim"


def _modules() -> list[tuple[str, Path]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        out.append((".".join(rel.parts), path))
    return out


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found.update(f"{node.module}.{a.name}" for a in node.names)
    return found


MODULES = _modules()
PHYSICS = ("rocketsim.aero", "rocketsim.rocket", "rocketsim.atmosphere", "rocketsim.flight")
FORBIDDEN_FOR_PHYSICS = ("rocketsim.cli", "rocketsim.mission.loader", "rocketsim.mission.schema", "rocketsim.output")


@pytest.mark.parametrize("name,path", MODULES, ids=[m for m, _ in MODULES])
def test_layers(name: str, path: Path) -> None:
    imports = _imports(path)
    if not name.startswith("rocketsim.cli"):
        assert not any(i.startswith("rocketsim.cli") for i in imports), f"{name} imports the CLI"
        assert not any(i.split(".")[0] in ("typer", "rich") for i in imports), f"{name} uses typer/rich"
    if name.startswith(PHYSICS):
        bad = [i for i in imports if i.startswith(FORBIDDEN_FOR_PHYSICS)]
        assert not bad, f"{name} (physics) imports {bad}"
    if name.startswith("rocketsim.output"):
        bad = [i for i in imports if i.startswith(("rocketsim.flight.dynamics", "rocketsim.flight.integrator"))]
        assert not bad, f"{name} (output) imports the kernel: {bad}"


@pytest.mark.parametrize("name,path", MODULES, ids=[m for m, _ in MODULES])
def test_library_never_prints_or_shows(name: str, path: Path) -> None:
    if name.startswith("rocketsim.cli"):
        return
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            if isinstance(func, ast.Name) and func.id == "print":
                pytest.fail(f"{name}:{node.lineno} calls print")
            if isinstance(func, ast.Attribute) and func.attr == "show":
                pytest.fail(f"{name}:{node.lineno} calls .show()")
