"""docs/mission.md: generated from the schema, complete, and its examples are TOML.

* The committed file is exactly what the generator makes now (regenerate with
  ``python tools/build_mission_docs.py``): a key added to the schema without regenerating
  fails here.
* Independently of the generator's own walk, every key of every table reachable from
  ``MissionSchema`` has a row in that table's section, and every allowed value of a
  ``Literal`` key is listed.
* The generator is generic: a model it has never seen gets its keys documented.
"""

from __future__ import annotations

import re
import tomllib
import typing
from pathlib import Path

import pytest
from pydantic import BaseModel, create_model

from rocketsim.mission import schema as s
from rocketsim.mission.docs import default_path, render, sections

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "mission.md"


def _models(root: type[BaseModel]) -> list[type[BaseModel]]:
    """Every model class reachable from ``root`` (the test's own walk over the annotations)."""
    seen: list[type[BaseModel]] = []
    todo: list[typing.Any] = [root]
    while todo:
        t = todo.pop()
        if isinstance(t, type) and issubclass(t, BaseModel):
            if t in seen:
                continue
            seen.append(t)
            todo.extend(f.annotation for f in t.model_fields.values())
            continue
        todo.extend(typing.get_args(t))
    return seen


def _section(text: str, model: type[BaseModel]) -> str:
    start = text.index(f'<a id="{model.__name__.lower()}"></a>')
    end = text.find('<a id="', start + 1)
    return text[start:end if end > 0 else len(text)]


def test_the_committed_reference_is_what_the_schema_generates() -> None:
    assert default_path() == DOC
    assert DOC.read_text(encoding="utf-8") == render(), "docs/mission.md is stale: run python tools/build_mission_docs.py"


def test_every_schema_key_has_a_row_in_its_table() -> None:
    text = DOC.read_text(encoding="utf-8")
    models = _models(s.MissionSchema)
    assert s.FinSetSchema in models and s.SiteSchema in models and s.MotorSchema in models
    missing = []
    for model in models:
        section = _section(text, model)
        for name, field in model.model_fields.items():
            if f"| `{field.alias or name}` |" not in section:
                missing.append(f"{model.__name__}.{field.alias or name}")
    assert not missing, f"keys missing from docs/mission.md: {missing}"


def test_allowed_values_of_literal_keys_are_listed() -> None:
    text = DOC.read_text(encoding="utf-8")
    row = next(ln for ln in _section(text, s.AtmosphereSchema).splitlines() if ln.startswith("| `source` |"))
    for source in ("isa", "table", "f214", "metoffice", "pp", "era5", "sounding"):
        assert f'"{source}"' in row
    row = next(ln for ln in _section(text, s.LaunchSchema).splitlines() if ln.startswith("| `declination` |"))
    assert "0 ≤ x ≤ 45" in row and "| deg |" in row and "| 0.0 |" in row  # bounds, unit and default from the schema


def test_every_example_is_valid_toml_of_its_key() -> None:
    text = DOC.read_text(encoding="utf-8")
    examples = re.findall(r"^\| `([^`]+)` \|.*\| `(.+)` \|$", text, flags=re.M)
    assert len(examples) > 100
    for key, example in examples:
        parsed = tomllib.loads(example.replace("\\|", "|"))
        assert list(parsed) == [key], example


def test_the_generator_documents_a_model_it_has_never_seen() -> None:
    inner = create_model("GadgetSchema", __base__=s.Strict, spin_rate=(float, 2.5),
                         mode=(typing.Literal["a", "b"], "a"))
    root = create_model("RootSchema", __base__=s.Strict, gadget=(inner | None, None), launch=(s.LaunchSchema, s.LaunchSchema()))
    text = render(root)
    assert "## `[gadget]`" in text and "| `spin_rate` | number | 2.5 |" in text
    assert '| `mode` | text | "a" | one of "a", "b" |' in text
    assert [sec.paths[0] for sec in sections(root)] == ["", "gadget", "launch", "launch.site"]


@pytest.mark.parametrize("model", [s.FinSetSchema, s.ParachuteSchema])
def test_parts_are_documented_once_for_rockets_and_stages(model: type[BaseModel]) -> None:
    section = _section(DOC.read_text(encoding="utf-8"), model)
    assert "`rocket.parts[]`" in section and "`stages[].parts[]`" in section
