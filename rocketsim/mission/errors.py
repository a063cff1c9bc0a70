"""Turn pydantic validation errors into one :class:`~rocketsim.errors.Problem` per fault.

The key path is written as the user typed it (``rocket.parts[3].span``); unknown keys and
unknown names get a "did you mean" from :mod:`difflib` where one is close.
"""

from __future__ import annotations

import difflib
from typing import Any, Iterable

from pydantic import BaseModel, ValidationError

from rocketsim.errors import Problem

_BOUND_WORDS = {"gt": ">", "ge": ">=", "lt": "<", "le": "<="}


def key_path(loc: Iterable[Any], part_tags: Iterable[str] = ()) -> str:
    """Render a pydantic ``loc`` as a TOML key path, dropping discriminator tags."""
    tags = set(part_tags)
    out = ""
    previous_was_index = False
    for item in loc:
        if isinstance(item, int):
            out += f"[{item}]"
            previous_was_index = True
            continue
        if previous_was_index and item in tags:
            previous_was_index = False
            continue
        out += ("." if out else "") + str(item)
        previous_was_index = False
    return out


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


def _lookup(data: Any, loc: tuple[Any, ...]) -> Any:
    node = data
    for item in loc:
        try:
            node = node[item]
        except (KeyError, IndexError, TypeError):
            return None
    return node


def describe(error: dict[str, Any], allowed_keys: Iterable[str]) -> str:
    """One readable sentence for one pydantic error dict."""
    kind = error["type"]
    ctx = error.get("ctx") or {}
    value = error.get("input")
    if kind == "extra_forbidden":
        return f"unknown key{did_you_mean(error['loc'][-1], allowed_keys)}"
    if kind == "missing":
        return "missing required key"
    if kind in _BOUND_WORDS:
        return f"must be {_BOUND_WORDS[kind]} {ctx.get(kind)}, got {_show(value)}"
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
    if kind == "value_error":
        return str(error.get("msg", "")).removeprefix("Value error, ")
    return str(error.get("msg", kind)).lower()


def _fields_of(model: type[BaseModel]) -> list[str]:
    return [info.alias or name for name, info in model.model_fields.items()]


def validation_problems(
    exc: ValidationError,
    source: str,
    data: dict[str, Any],
    part_models: dict[str, type[BaseModel]],
    all_models: Iterable[type[BaseModel]],
) -> list[Problem]:
    """All problems of one validation error, deduplicated, in file order."""
    every_key = sorted({k for m in all_models for k in _fields_of(m)})
    problems: list[Problem] = []
    seen: set[str] = set()
    for err in exc.errors():
        loc = tuple(err["loc"])
        allowed: list[str] = every_key
        # An unknown key inside a part: suggest from that part type's own keys.
        if err["type"] == "extra_forbidden" and len(loc) >= 3:
            parent = _lookup(data, tuple(x for x in loc[:-1] if x not in part_models))
            if isinstance(parent, dict) and parent.get("type") in part_models:
                allowed = _fields_of(part_models[parent["type"]])
        line = str(Problem(source, key_path(loc, part_models), describe(err, allowed)))
        if line not in seen:
            seen.add(line)
            problems.append(Problem(source, key_path(loc, part_models), describe(err, allowed)))
    return problems
