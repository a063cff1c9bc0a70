"""The module paths the docs name exist: docs/architecture.md is a map of the code, and a
map that names a file which has moved sends a newcomer to the wrong room."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "rocketsim"
DOCS = sorted((REPO / "docs").glob("*.md"))
#: ``aero/models.py``, ``flight/fly.py`` … (a package folder of rocketsim, then a module).
MODULE_PATH = re.compile(r"\b((?:[a-z_]+/)+[a-z_]+\.py)\b")


def _named_paths(text: str) -> set[str]:
    folders = {p.name for p in PACKAGE.iterdir() if p.is_dir()}
    found = set()
    for path in MODULE_PATH.findall(text):
        parts = path.split("/")
        if parts[0] == "rocketsim":
            parts = parts[1:]
        if parts and parts[0] in folders:
            found.add("/".join(parts))
    return found


@pytest.mark.parametrize("doc", DOCS, ids=[d.name for d in DOCS])
def test_every_module_a_doc_names_exists(doc: Path) -> None:
    missing = sorted(p for p in _named_paths(doc.read_text(encoding="utf-8")) if not (PACKAGE / p).is_file())
    assert not missing, f"{doc.name} names modules that do not exist: {missing}"


def test_the_architecture_map_names_modules() -> None:
    # the check above must have something to check: the map names dozens of modules
    assert len(_named_paths((REPO / "docs" / "architecture.md").read_text(encoding="utf-8"))) > 30
