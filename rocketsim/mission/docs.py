"""Generate ``docs/mission.md``, the reference of every mission key, from the pydantic schema.

Run ``python tools/build_mission_docs.py`` (writes ``docs/mission.md``) or
``python tools/build_mission_docs.py --check`` (exit 1 when the file is out of date); the
library itself never prints, so the command-line wrapper lives in ``tools/``.

The generator is generic: it walks :class:`rocketsim.mission.schema.MissionSchema` and every
table reachable from it (nested tables, lists of tables, the part types of the ``parts``
union), so a key the schema gains appears without touching this module. For each key it
states the TOML type, whether it is required, the default, the allowed values and bounds
(from the ``Literal`` types and the ``Field`` constraints), a unit, a description and one
example. Units, descriptions and examples come from, in order: the field's own
``description``/``examples`` (and ``json_schema_extra={"unit": ...}``) in the schema, if the
schema gives them, the tables of :mod:`rocketsim.mission.docs_tables` (keyed by
``Model.key``, then by ``key`` alone), and a fallback (the default, or a value
made from the type and its bounds). ``tests/cli/test_mission_docs.py`` fails when the file
differs from what this module generates, or when any schema key is missing from it.
"""

from __future__ import annotations

import datetime as _dt
import math
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import annotated_types as at
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from rocketsim.mission import schema as s
from rocketsim.mission.docs_tables import DESCRIPTIONS, EXAMPLES, UNITS

#: Where the reference lives, relative to the repository root.
DOC_PATH = Path("docs") / "mission.md"

_TYPE_WORDS = {float: "number", int: "integer", str: "text", bool: "true/false",
               _dt.datetime: "date-time", _dt.date: "date"}


def _lookup(table: dict[str, str], model: type[BaseModel], key: str) -> str | None:
    for cls in model.__mro__:
        found = table.get(f"{cls.__name__}.{key}")
        if found is not None:
            return found
    return table.get(key)


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _origin(tp: Any) -> Any:
    return typing.get_origin(tp)


def _union_members(tp: Any) -> list[Any]:
    if _origin(tp) in (typing.Union, types.UnionType):
        return list(typing.get_args(tp))
    return [tp]


def _strip(tp: Any) -> tuple[Any, list[Any]]:
    """(type without Annotated, its constraint metadata)."""
    meta: list[Any] = []
    while _origin(tp) is typing.Annotated:
        args = typing.get_args(tp)
        tp = args[0]
        for m in args[1:]:
            meta.extend(m.metadata if isinstance(m, FieldInfo) else [m])
    return tp, meta


def _bounds(meta: list[Any]) -> str:
    """``> 0``, ``0 to 45``, ``2 items``… from annotated-types constraints."""
    lo = hi = None
    lo_open = hi_open = False
    items: list[str] = []
    for m in meta:
        if isinstance(m, at.Gt):
            lo, lo_open = m.gt, True
        elif isinstance(m, at.Ge):
            lo, lo_open = m.ge, False
        elif isinstance(m, at.Lt):
            hi, hi_open = m.lt, True
        elif isinstance(m, at.Le):
            hi, hi_open = m.le, False
        elif isinstance(m, at.MinLen):
            items.append(f"≥ {m.min_length} items")
        elif isinstance(m, at.MaxLen):
            items.append(f"≤ {m.max_length} items")
    if lo is not None and hi is not None:
        words = [f"{lo:g} {'<' if lo_open else '≤'} x {'<' if hi_open else '≤'} {hi:g}"]
    elif lo is not None:
        words = [f"{'>' if lo_open else '≥'} {lo:g}"]
    elif hi is not None:
        words = [f"{'<' if hi_open else '≤'} {hi:g}"]
    else:
        words = []
    return ", ".join(words + items)


def _literal(value: Any) -> str:
    return f'"{value}"' if isinstance(value, str) else str(value).lower() if isinstance(value, bool) else str(value)


@dataclass(frozen=True)
class _TypeInfo:
    text: str       # TOML type in words
    allowed: str    # allowed values / bounds
    optional: bool  # None allowed


def _describe(tp: Any, meta: list[Any] | None = None, refs: dict[type, str] | None = None) -> _TypeInfo:
    """The TOML type, allowed values and optionality of annotation ``tp``."""
    refs = refs or {}
    meta = list(meta or [])
    texts: list[str] = []
    allowed: list[str] = []
    tables: list[str] = []
    optional = False
    for member in _union_members(tp):
        member, extra = _strip(member)
        if member is type(None):
            optional = True
            continue
        if _origin(member) in (typing.Union, types.UnionType):  # a Union alias inside a union
            inner = _describe(member, extra, refs)
            texts.append(inner.text)
            allowed += [inner.allowed] if inner.allowed else []
            optional = optional or inner.optional
            continue
        bounds = _bounds(meta + extra)
        if _origin(member) is Literal:
            texts.append("text" if all(isinstance(v, str) for v in typing.get_args(member)) else "value")
            allowed.append("one of " + ", ".join(_literal(v) for v in typing.get_args(member)))
        elif _is_model(member):
            tables.append(refs.get(member, member.__name__))
        elif _origin(member) in (list, tuple):
            args = typing.get_args(member)
            inner = _describe(args[0], None, refs) if args else _TypeInfo("value", "", False)
            texts.append(f"list of {inner.text}")
            sub = ", ".join(x for x in (bounds, f"each {inner.allowed}" if inner.allowed else "") if x)
            if sub:
                allowed.append(sub)
            continue
        elif _origin(member) is dict:
            args = typing.get_args(member)
            inner = _describe(args[1], None, refs) if len(args) == 2 else _TypeInfo("value", "", False)
            texts.append(f"table of {inner.text}")
        else:
            texts.append(_TYPE_WORDS.get(member, getattr(member, "__name__", str(member))))
            if bounds:
                allowed.append(bounds)
    if tables:  # one table type, or a union of them (the part types): named once, linked
        texts.insert(0, f"table ({', '.join(tables)})" if len(tables) == 1 else f"table, one of: {', '.join(tables)}")
    unique = list(dict.fromkeys(texts))
    return _TypeInfo(" or ".join(unique), "; ".join(a for a in dict.fromkeys(allowed) if a), optional)


def _models_in(tp: Any) -> list[type[BaseModel]]:
    """Every model class inside annotation ``tp`` (through unions, Annotated, lists, dicts)."""
    found: list[type[BaseModel]] = []
    stack = [tp]
    while stack:
        t = stack.pop(0)
        t, _ = _strip(t)
        if _is_model(t):
            if t not in found:
                found.append(t)
            continue
        stack.extend(typing.get_args(t))
    return found


def _part_type(model: type[BaseModel]) -> str | None:
    """The ``type`` tag of a part schema (a single-value Literal ``type`` field), else None."""
    field = model.model_fields.get("type")
    if field is None:
        return None
    tp, _ = _strip(field.annotation)
    if _origin(tp) is Literal and len(typing.get_args(tp)) == 1:
        return str(typing.get_args(tp)[0])
    return None


@dataclass(frozen=True)
class Section:
    """One table of the mission file: the model, where it appears, its heading and anchor."""

    model: type[BaseModel]
    paths: tuple[str, ...]

    @property
    def anchor(self) -> str:
        return self.model.__name__.lower()

    @property
    def title(self) -> str:
        tag = _part_type(self.model)
        if tag is not None:
            return f'Part `type = "{tag}"`'
        first = self.paths[0]
        if first == "":
            return "Top level"
        if "." not in first:
            return f"`[[{first[:-2]}]]`" if first.endswith("[]") else f"`[{first}]`"
        return f"`{first}`"


def sections(root: type[BaseModel] = s.MissionSchema) -> list[Section]:
    """Every table reachable from ``root``, depth first in field order (a table, then the
    tables inside it), with the key paths where each appears (``launch.site``,
    ``stages[].motors[]``); the part types come last, in the union's order."""
    paths: dict[type[BaseModel], list[str]] = {}
    order: list[type[BaseModel]] = []

    def visit(model: type[BaseModel], path: str) -> None:
        if model in paths:
            if path not in paths[model]:
                paths[model].append(path)
            return
        paths[model] = [path]
        order.append(model)
        for name, field in model.model_fields.items():
            key = field.alias or name
            base, _ = _strip(field.annotation)
            listed = any(_origin(_strip(m)[0]) in (list, tuple) for m in _union_members(base))
            sub_path = (f"{path}.{key}" if path else key) + ("[]" if listed else "")
            for sub in _models_in(field.annotation):
                visit(sub, sub_path)

    visit(root, "")
    secs = [Section(m, tuple(paths[m])) for m in order]
    return [secs[0]] + [x for x in secs[1:] if _part_type(x.model) is None] + \
        [x for x in secs[1:] if _part_type(x.model) is not None]


@dataclass(frozen=True)
class KeyDoc:
    """One row of the reference."""

    key: str
    type: str
    required: bool
    default: str
    allowed: str
    unit: str
    description: str
    example: str


def _model_default(model: type[BaseModel], key: str) -> str | None:
    """What an absent ``[monte]`` σ means: the uncertainty model's default (manual Table 4)."""
    if model is not s.MonteSchema:
        return None
    from rocketsim.values.uncertainty import DEFAULTS

    return f"{DEFAULTS[key]:g} (manual Table 4)" if key in DEFAULTS else None


def _default(field: FieldInfo) -> tuple[bool, Any]:
    """(required, default value); a default_factory is called."""
    if field.is_required():
        return True, None
    if field.default_factory is not None:
        return False, field.default_factory()  # type: ignore[call-arg]
    return False, field.default


def _toml(value: Any) -> str:
    """A default as TOML (a table default is shown as its non-empty keys)."""
    if value is None or value is PydanticUndefined:
        return "—"
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else "—"
    if isinstance(value, BaseModel):
        return "(its defaults)"
    return str(value)


def _fallback_example(info: _TypeInfo, tp: Any) -> str:
    """A value made from the type when no table gives one."""
    for member in _union_members(tp):
        member, meta = _strip(member)
        if member is type(None):
            continue
        if _origin(member) is Literal:
            return _literal(typing.get_args(member)[0])
        if member in (float, int):
            lo = next((getattr(m, "gt", None) or getattr(m, "ge", None) for m in meta
                       if isinstance(m, (at.Gt, at.Ge))), None)
            value = (lo or 0) + 1
            return f"{value:.1f}" if member is float else str(int(value))
        if member is bool:
            return "true"
        if member is str:
            return '"..."'
        if _is_model(member):
            return _inline_table(member)
        if _origin(member) in (list, tuple):
            args = typing.get_args(member)
            return f"[ {_fallback_example(info, args[0])} ]" if args else "[]"
    return '""'


def _inline_table(model: type[BaseModel]) -> str:
    """An inline-table example of ``model``: its required keys (else its first key)."""
    keys = [(n, f) for n, f in model.model_fields.items() if f.is_required()] or list(model.model_fields.items())[:1]
    cells = []
    for name, field in keys:
        key = field.alias or name
        value = _lookup(EXAMPLES, model, key)
        if value is None:
            required, default = _default(field)
            value = _toml(default) if not required and default is not None and not isinstance(default, BaseModel) \
                else _fallback_example(_describe(field.annotation), field.annotation)
        cells.append(f"{key} = {value}")
    return "{ " + ", ".join(cells) + " }"


def key_docs(model: type[BaseModel], refs: dict[type, str]) -> list[KeyDoc]:
    """The rows of one table."""
    rows: list[KeyDoc] = []
    for name, field in model.model_fields.items():
        key = field.alias or name
        info = _describe(field.annotation, list(field.metadata), refs)
        required, default = _default(field)
        description = field.description or _lookup(DESCRIPTIONS, model, key) or ""
        examples = field.examples
        example = None
        if examples:
            example = _toml(examples[0])
        example = example or _lookup(EXAMPLES, model, key)
        if example is None:
            example = _toml(default) if default is not None and not isinstance(default, BaseModel) else \
                _fallback_example(info, field.annotation)
        unit = (field.json_schema_extra or {}).get("unit") if isinstance(field.json_schema_extra, dict) else None
        shown = "required" if required else (_model_default(model, key) if default is None else None) or _toml(default)
        rows.append(KeyDoc(key, info.text, required, shown, info.allowed,
                           unit or _lookup(UNITS, model, key) or "—", description, f"{key} = {example}"))
    return rows


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ") if text else ""


INTRO = """\
# Mission file reference

<!-- Generated by `python tools/build_mission_docs.py` from rocketsim/mission/schema.py (its parts from rocketsim/values/parts.py); do not edit by hand. -->

Every key a mission TOML file may hold, table by table: its TOML type, whether it is
required and its default, the allowed values or bounds, the unit, what it means and one
example. Values are SI (m, kg, s, N; angles in degrees). Positions are measured from the
nose tip of the complete rocket to the foremost point of the part; altitudes given for
events are above the pad, altitudes in atmosphere tables above mean sea level. Unknown keys
are errors (with a "did you mean" and the keys the table takes). `rocketsim init` writes a
commented mission that flies as written.

<a id="drag-overrides"></a>**Drag overrides.** A part with an outer surface (nose, tube,
cylinder, transition, fin set, launch lug, rail button, tube fins) may set `cd_override`:
with the build-up aerodynamics (`aero.model = "buildup"`, the default) the drag that part
owns — its skin friction, its pressure drag and the base or step drag at its aft end —
is replaced by this one drag coefficient, referred to the rocket's reference area (its
largest body cross-section, π d²/4), the same at every Mach number and with the motor on
or off. Its normal force and centre of pressure stay as computed. This is OpenRocket's
component drag override (an imported design's overrides arrive this way). The `datcom`
model ignores it, and a part with `surface = false` has no drag to replace. To replace
the whole rocket's drag use `aero.cd` or `aero.cd_mach` instead.

Tables: {toc}
"""


def _link_text(title: str) -> str:
    """A heading as Markdown link text (square brackets escaped, no code spans)."""
    return title.replace("`", "").replace("[", "\\[").replace("]", "\\]")


def render(root: type[BaseModel] = s.MissionSchema) -> str:
    """The whole reference as Markdown."""
    secs = sections(root)
    refs = {sec.model: f"[{_link_text(_part_type(sec.model) or sec.title)}](#{sec.anchor})" for sec in secs}
    toc = ", ".join(f"[{_link_text(sec.title)}](#{sec.anchor})" for sec in secs)
    out = [INTRO.replace("{toc}", toc)]
    for sec in secs:
        out.append(f'<a id="{sec.anchor}"></a>\n\n## {sec.title}\n')
        if _part_type(sec.model) is not None:
            out.append(f"An element of {', '.join(f'`{p}`' for p in sec.paths)}.\n")
        elif len(sec.paths) > 1:
            out.append(f"Also at {', '.join(f'`{p}`' for p in sec.paths[1:])}.\n")
        elif sec.paths[0] == "":
            out.append("The tables of a mission file.\n")
        doc = (sec.model.__doc__ or "").strip()
        if doc and not doc.startswith(("Usage docs", "A base class")):
            out.append(" ".join(doc.split()).replace("``", "`") + "\n")
        out.append("| key | type | default | allowed | unit | meaning | example |")
        out.append("|---|---|---|---|---|---|---|")
        for row in key_docs(sec.model, refs):
            out.append(f"| `{row.key}` | {_cell(row.type)} | {_cell(row.default)} | {_cell(row.allowed)} | "
                       f"{_cell(row.unit)} | {_cell(row.description)} | `{_cell(row.example)}` |")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def default_path() -> Path:
    """``docs/mission.md`` of the repository that holds this package."""
    return Path(__file__).resolve().parents[2] / DOC_PATH


def write_reference(path: Path | None = None) -> Path:
    """Write the reference (atomically) to ``path`` (default :func:`default_path`); returns it."""
    from rocketsim.atomic import atomic_write_text

    target = path or default_path()
    target.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write_text(target, render())


def is_current(path: Path | None = None) -> bool:
    """True when ``path`` (default :func:`default_path`) holds exactly what :func:`render` makes."""
    target = path or default_path()
    return target.is_file() and target.read_text(encoding="utf-8") == render()
