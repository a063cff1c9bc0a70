"""The layers of docs/architecture.md stay honest: a test over the import graph.

* Each package imports only from packages on lower floors (``LAYERS``, bottom first); two
  packages on one floor never import each other; no two modules import each other.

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

#: The floors of the house, bottom first (docs/architecture.md). A name is a subpackage of
#: ``rocketsim`` or one of its top-level modules.
LAYERS: tuple[frozenset[str], ...] = (
    frozenset({"__init__", "errors", "warning", "filehash", "atomic", "arrays"}),  # ground floor
    frozenset({"values"}),                 # the mission, part and motor value types
    frozenset({"body", "atmosphere"}),     # calculators on values: geometry, mass, air
    frozenset({"aero"}),                   # aerodynamic models
    frozenset({"formats"}),                # readers and writers of outside files
    frozenset({"motors"}),                 # the motor library, above its file readers
    frozenset({"mission", "rocket"}),      # loading a mission; assembling its configurations
    frozenset({"importers", "flight"}),    # .ork/.rkt → mission; flying a mission
    frozenset({"output"}),                 # files and figures of one flight
    frozenset({"monte", "deliver"}),       # studies made of many flights
    frozenset({"guide", "compare"}),       # studies built on those
    frozenset({"cli"}),                    # the command line
)


def _room(module: str) -> str:
    """The package (or top-level module) of ``rocketsim`` a dotted module name lives in."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _floor(room: str) -> int:
    return next(k for k, rooms in enumerate(LAYERS) if room in rooms)


def _module_imports(name: str, path: Path) -> set[str]:
    """The rocketsim modules ``name`` imports (``from pkg import module`` counts as the module)."""
    known = {m for m, _ in MODULES}
    out = set()
    for imported in _imports(path):
        if not imported.startswith("rocketsim"):
            continue
        parent = imported.rsplit(".", 1)[0]
        if imported in known or imported + ".__init__" in known:
            out.add(imported)
        elif parent in known or parent + ".__init__" in known:
            out.add(parent)
    out.discard(name)
    return out


def test_every_room_has_a_floor() -> None:
    rooms = {_room(m) for m, _ in MODULES}
    placed = set().union(*LAYERS)
    assert rooms <= placed, f"packages on no floor of LAYERS: {sorted(rooms - placed)}"


@pytest.mark.parametrize("name,path", MODULES, ids=[m for m, _ in MODULES])
def test_no_import_points_up_or_sideways(name: str, path: Path) -> None:
    here = _room(name)
    for imported in sorted(_module_imports(name, path)):
        there = _room(imported)
        if there == here:
            continue
        assert _floor(there) < _floor(here), (
            f"{name} (floor {_floor(here)}, {here}) imports {imported} (floor {_floor(there)}, {there})")


def test_no_two_modules_import_each_other() -> None:
    graph = {name: _module_imports(name, path) for name, path in MODULES}
    circles = sorted({tuple(sorted((a, b))) for a, found in graph.items() for b in found
                      if a in graph.get(b, ()) and not b.endswith(".__init__") and not a.endswith(".__init__")})
    assert not circles, f"modules that import each other: {circles}"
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
