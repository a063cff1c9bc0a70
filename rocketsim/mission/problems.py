"""Turn pydantic validation errors into one :class:`~rocketsim.errors.Problem` per fault.

The key path is written as the user typed it (``rocket.parts[3].span``); unknown keys and
unknown names get a "did you mean" from :mod:`difflib` where one is close, and an unknown key
is followed by the keys its table does take (``[launch] takes rail_length, declination, ...``),
so the valid keys are discoverable from the error itself.
"""

from __future__ import annotations

import difflib
from typing import Any, Iterable

from pydantic import BaseModel, ValidationError

from rocketsim.errors import Problem

#: pydantic error kind → (comparison, ctx key).
_BOUNDS = {
    "greater_than": (">", "gt"),
    "greater_than_equal": (">=", "ge"),
    "less_than": ("<", "lt"),
    "less_than_equal": ("<=", "le"),
}
#: Names pydantic puts in a ``loc`` for the member of a plain union; never TOML keys.
_UNION_MEMBERS = {"datetime", "date", "str", "float", "int", "bool", "list", "dict", "tuple"}


def _is_member_tag(item: Any, tags: set[str], previous_was_index: bool) -> bool:
    if not isinstance(item, str):
        return False
    if previous_was_index and item in tags:
        return True
    return item in _UNION_MEMBERS or "[" in item


def _key(item: str) -> str:
    """A TOML key as typed: bare when it can be, else quoted (never a raw newline)."""
    if item and all(c.isalnum() or c in "_-" for c in item):
        return item
    return '"' + item.encode("unicode_escape").decode("ascii").replace('"', '\\"') + '"'


def key_path(loc: Iterable[Any], part_tags: Iterable[str] = ()) -> str:
    """Render a pydantic ``loc`` as a TOML key path, dropping discriminator and union tags."""
    tags = set(part_tags)
    out = ""
    previous_was_index = False
    for item in loc:
        if isinstance(item, int):
            out += f"[{item}]"
            previous_was_index = True
            continue
        if _is_member_tag(item, tags, previous_was_index):
            previous_was_index = False
            continue
        out += ("." if out else "") + _key(str(item))
        previous_was_index = False
    return out


def _strip_tags(loc: tuple[Any, ...], tags: set[str]) -> tuple[Any, ...]:
    out = []
    previous_was_index = False
    for item in loc:
        if not isinstance(item, int) and _is_member_tag(item, tags, previous_was_index):
            previous_was_index = False
            continue
        out.append(item)
        previous_was_index = isinstance(item, int)
    return tuple(out)


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` when a choice is close to ``word``, else ``""``."""
    close = difflib.get_close_matches(str(word), list(choices), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _show(value: Any) -> str:
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "a list"
    return str(value)


def describe(error: dict[str, Any], allowed_keys: Iterable[str]) -> str:
    """One readable sentence for one pydantic error dict."""
    kind = error["type"]
    ctx = error.get("ctx") or {}
    value = error.get("input")
    if kind == "extra_forbidden":
        return f"unknown key{did_you_mean(error['loc'][-1], allowed_keys)}"  # the valid keys are added by the caller
    if kind == "missing":
        return "missing required key"
    if kind in _BOUNDS:
        word, key = _BOUNDS[kind]
        bound = ctx.get(key)
        return f"must be {word} {bound:g}, got {_show(value)}" if isinstance(bound, (int, float)) else f"must be {word} {bound}, got {_show(value)}"
    if kind == "union_tag_invalid":
        tags = [t.strip(" '") for t in str(ctx.get("expected_tags", "")).split(",")]
        return f"unknown part type {_show(ctx.get('tag'))}{did_you_mean(ctx.get('tag'), tags)}; expected one of {', '.join(tags)}"
    if kind == "union_tag_not_found":
        return "needs a 'type' key (nose, tube, finset, ...)"
    if kind == "literal_error":
        expected = str(ctx.get("expected", ""))
        options = [o.strip(" '") for o in expected.replace(" or ", ",").split(",") if o.strip(" '")]
        return f"must be one of {', '.join(options)}, got {_show(value)}{did_you_mean(value, options)}"
    if kind in ("float_parsing", "float_type", "int_parsing", "int_type", "int_from_float"):
        wanted = "a whole number" if kind.startswith("int") else "a number"
        return f"must be {wanted}, got {_show(value)}"
    if kind == "finite_number":
        return f"must be a finite number, got {_show(value)}"
    if kind in ("bool_type", "bool_parsing"):
        return f"must be true or false, got {_show(value)}"
    if kind in ("string_type",):
        return f"must be a text string, got {_show(value)}"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f"must be a table, got {_show(value)}"
    if kind in ("list_type", "tuple_type"):
        return f"must be a list, got {_show(value)}"
    if kind in ("datetime_type", "date_type", "datetime_parsing", "date_parsing", "datetime_from_date_parsing"):
        return f"must be a TOML date-time such as 2024-06-08T12:00:00, got {_show(value)}"
    if kind in ("too_short", "too_long"):
        actual = ctx.get("actual_length")
        bound = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        word = "at least" if kind == "too_short" else "at most"
        return f"must have {word} {bound} items, got {actual}"
    if kind == "value_error":
        return str(error.get("msg", "")).removeprefix("Value error, ")
    return str(error.get("msg", kind)).lower()


def _fields_of(model: type[BaseModel]) -> list[str]:
    return [info.alias or name for name, info in model.model_fields.items()]


def _model_at(root: type[BaseModel], loc: tuple[Any, ...], data: Any, part_models: dict[str, type[BaseModel]]):
    """The schema model that owns the key at ``loc`` (``loc`` without the key itself)."""
    import typing

    model: Any = root
    node = data
    for item in loc:
        node = node[item] if isinstance(node, (dict, list)) and (isinstance(item, int) or item in node) else None
        if isinstance(item, int):
            if isinstance(node, dict) and isinstance(node.get("type"), str) and node["type"] in part_models:
                model = part_models[node["type"]]
            continue
        field = model.model_fields.get(item) if isinstance(model, type) and issubclass(model, BaseModel) else None
        if field is None:
            field = next((f for f in getattr(model, "model_fields", {}).values() if f.alias == item), None)
        if field is None:
            return None
        model = _inner_model(field.annotation, node, part_models, typing)
        if model is None:
            return None
    return model


def _inner_model(annotation: Any, node: Any, part_models: dict[str, type[BaseModel]], typing: Any):
    if isinstance(node, dict) and isinstance(node.get("type"), str) and node["type"] in part_models:
        return part_models[node["type"]]
    stack = [annotation]
    while stack:
        a = stack.pop()
        if isinstance(a, type) and issubclass(a, BaseModel):
            return a
        stack.extend(typing.get_args(a))
    return None


def validation_problems(
    exc: ValidationError,
    source: str,
    data: dict[str, Any],
    part_models: dict[str, type[BaseModel]],
    all_models: Iterable[type[BaseModel]],
    root: type[BaseModel] | None = None,
) -> list[Problem]:
    """All problems of one validation error, one per key path, in file order."""
    every_key = sorted({k for m in all_models for k in _fields_of(m)})
    tags = set(part_models)
    problems: list[Problem] = []
    seen: set[str] = set()
    for err in exc.errors():
        loc = _strip_tags(tuple(err["loc"]), tags)
        allowed: list[str] = every_key
        owner = None
        if err["type"] == "extra_forbidden":
            owner = _model_at(root, loc[:-1], data, part_models) if root is not None else None
            allowed = _fields_of(owner) if owner is not None else [k for k in every_key if k != loc[-1]]
        path = key_path(loc, part_models)
        if path in seen:
            continue  # one line per key: the first alternative of a union says enough
        seen.add(path)
        message = describe(err, allowed)
        if owner is not None:
            message += f"; {_table_name(loc[:-1], data)} takes {_key_list(allowed)}"
        problems.append(Problem(source, path, message))
    return problems


def _key_list(keys: list[str]) -> str:
    """``a, b or c`` (the keys in schema order, so related keys stay together)."""
    keys = list(dict.fromkeys(keys))
    return keys[0] if len(keys) == 1 else ", ".join(keys[:-1]) + " or " + keys[-1]


def _table_name(loc: tuple[Any, ...], data: Any) -> str:
    """How to name the table that owns a key: ``the top level``, ``[launch]``, ``a finset part``."""
    if not loc:
        return "the top level"
    node = data
    for item in loc:
        try:
            node = node[item]
        except (KeyError, IndexError, TypeError):
            node = None
            break
    if isinstance(node, dict) and isinstance(node.get("type"), str) and isinstance(loc[-1], int):
        return f"a {node['type']} part"
    return f"[{key_path(loc)}]"
