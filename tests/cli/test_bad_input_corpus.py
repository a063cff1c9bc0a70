"""The command-line bad-input corpus (tests/cli/corpus/cases.toml).

Every case: exit 2, exactly the expected error lines on stderr (one per problem, each naming
the file or ``command line`` and the key or line), no traceback, nothing on stdout, and
nothing flown (no results in the output folder). Before these checks several of these ended as
"internal error" exit 1 (``--scheduler bogus``, ``--top nan``, a Latin-1 ``--boundary``,
arrays nested 5000 deep) or were accepted (``--cd-mult nan``, ``-j 100000``).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app

REPO = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).parent / "corpus"
CASES = tomllib.loads((CORPUS / "cases.toml").read_text(encoding="utf-8"))["case"]


def _args(case: dict, out: Path) -> list[str]:
    subs = {"{corpus}": str(CORPUS), "{mission}": str(REPO / "missions" / "clv2s1_k660.toml"), "{out}": str(out)}
    args = []
    for a in case["args"]:
        for key, value in subs.items():
            a = a.replace(key, value)
        args.append(a)
    return args


def test_the_corpus_is_documented() -> None:
    names = [c["name"] for c in CASES]
    assert len(names) == len(set(names)) and len(names) >= 30
    readme = (CORPUS / "README.md").read_text(encoding="utf-8")
    for path in CORPUS.iterdir():
        if path.name not in ("README.md", "cases.toml") and path.suffix == ".csv":
            assert f"`{path.name}`" in readme or f"`{path.stem}.csv` (+ `.toml`)" in readme, path.name
        used = any(path.name in " ".join(c["args"]) for c in CASES)
        assert used or path.name in ("README.md", "cases.toml") or path.suffix == ".csv", f"{path.name} is in no case"


def _import_every_module_that_binds_fly() -> None:
    """Import, before ``fly`` is patched, the modules that bind it by name at import time
    (``from rocketsim.flight.fly import fly``): imported first under the patch, they would
    keep the patched function for every later test in the session."""
    import importlib

    for name in ("rocketsim.monte.runner", "rocketsim.guide.runner", "rocketsim.compare.run",
                 "rocketsim.compare.fit", "rocketsim.cli.fly_cmd", "rocketsim.deliver.solver"):
        importlib.import_module(name)


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_bad_input_exit_2_one_clean_line(case: dict, tmp_path: Path, monkeypatch) -> None:
    import rocketsim.deliver.solver as solver
    import rocketsim.flight.fly as fly_mod

    _import_every_module_that_binds_fly()

    def never(*args, **kwargs):
        raise AssertionError("flew despite the bad input")

    if not case.get("prepares"):
        monkeypatch.setattr(fly_mod, "fly", never)
        monkeypatch.setattr(solver, "deliver", never)
    out = tmp_path / "out"
    result = CliRunner().invoke(app, _args(case, out), env={"COLUMNS": "200", "NO_COLOR": "1"})
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert "Traceback" not in result.output
    assert result.exit_code == 2, result.output
    assert result.stdout == ""
    lines = [ln for ln in result.stderr.splitlines() if ln.strip()]
    assert len(lines) == len(case["expect"]), lines
    for line, expected in zip(lines, case["expect"]):
        assert expected in line, (expected, line)
    assert not (out / "summary.json").exists()


def test_the_fly_binding_list_is_complete() -> None:
    # Every module that binds fly by name must be imported before the patch above.
    import inspect
    import re

    import rocketsim

    root = Path(inspect.getfile(rocketsim)).parent
    binders = {".".join(("rocketsim", *p.relative_to(root).with_suffix("").parts))
               for p in root.rglob("*.py")
               if re.search(r"^\s*from rocketsim\.flight\.fly import[^\n]*\bfly\b", p.read_text(), re.M)}
    listed = set(re.findall(r'"(rocketsim\.[a-z_.]+)"', inspect.getsource(_import_every_module_that_binds_fly)))
    assert binders <= listed, binders - listed
