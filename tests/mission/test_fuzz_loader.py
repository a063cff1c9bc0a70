"""Hypothesis fuzz of the mission loader: whatever the text, ``parse_mission`` returns a
Mission or raises InputError (each problem with a message), never anything else."""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path

import tomli_w
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.mission.loader import parse_mission
from rocketsim.values.mission import Mission

REPO = Path(__file__).resolve().parents[2]
BASE_PATH = REPO / "missions" / "clv2s1_k660.toml"
BASE_TEXT = BASE_PATH.read_text(encoding="utf-8")
BASE = tomllib.loads(BASE_TEXT)

FUZZ = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def check(text: str) -> None:
    try:
        result = parse_mission(text, source="fuzz.toml", base_dir=REPO / "missions")
    except InputError as exc:
        assert exc.problems, "an InputError without problems"
        for pr in exc.problems:
            assert pr.source == "fuzz.toml"
            assert isinstance(pr.message, str) and pr.message.strip(), f"empty message in {pr!r}"
            assert isinstance(pr.where, str)
            assert "\n" not in str(pr), f"a problem must be one line: {str(pr)!r}"
        return
    assert isinstance(result, Mission)


# --- (a) random text -------------------------------------------------------------------------

KEYS = ["type", "shape", "length", "diameter", "mass", "position", "span", "parts", "motor", "name",
        "rocket", "launch", "stages", "staging", "recovery", "cd", "area", "cd_s", "source", "x"]
TOKENS = st.sampled_from(["[", "]", "[[", "]]", "{", "}", "=", ",", '"', "'", ".", "\n", " ", "#",
                          "0.5", "-1", "nan", "inf", "true", "1979-05-27", '"""', "nose", "finset"])
TOML_ISH = st.lists(st.one_of(st.sampled_from(KEYS), TOKENS, st.text(max_size=4)), max_size=40).map("".join)


@FUZZ
@given(st.one_of(st.text(max_size=300), TOML_ISH))
def test_random_text(text):
    check(text)


@FUZZ
@given(st.integers(0, len(BASE_TEXT)), st.integers(0, 40), st.text(max_size=20))
def test_spliced_real_file(start, length, insert):
    """The real mission with a slice replaced by random text (keeps most of the structure)."""
    check(BASE_TEXT[:start] + insert + BASE_TEXT[start + length:])


# --- (b) structured mutation -------------------------------------------------------------------

SCALARS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-1e3, 0.0),
    st.sampled_from([0.0, -0.0, -1.0, 1e-12, 1e308, float("nan"), float("inf"), -float("inf")]),
    st.integers(-10**6, 10**6),
    st.booleans(),
    st.text(max_size=10),
    st.sampled_from(["nose", "finset", "fin", "tube", "parachute", "drogue", "main", "K660", "K9999", "isa", "table"]),
)
# Keys without control or line-break characters: a key containing "\n" breaks the one-line
# rule (a known bug, pinned by test_key_with_newline_stays_on_one_line below).
KEY_TEXT = st.text(st.characters(blacklist_categories=("Cc", "Cs", "Zl", "Zp")), min_size=1, max_size=8)
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4),
    st.dictionaries(st.sampled_from(KEYS) | KEY_TEXT, inner, max_size=3),
), max_leaves=8)


def _paths(node, prefix=()):
    """Every (container path, key) in the document, dicts and lists alike."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.append((prefix, k))
            out += _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.append((prefix, i))
            out += _paths(v, prefix + (i,))
    return out


def _containers(node, prefix=()):
    out = []
    if isinstance(node, dict):
        out.append(prefix)
        for k, v in node.items():
            out += _containers(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _containers(v, prefix + (i,))
    return out


def _get(doc, path):
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def mutated_missions(draw):
    doc = copy.deepcopy(BASE)
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["replace", "replace", "delete", "add"]))
        if op == "add":
            table = _get(doc, draw(st.sampled_from(_containers(doc))))
            table[draw(st.sampled_from(KEYS) | KEY_TEXT)] = draw(VALUES)
            continue
        paths = _paths(doc)
        if not paths:
            break
        parent_path, key = draw(st.sampled_from(paths))
        parent = _get(doc, parent_path)
        if op == "delete":
            del parent[key]
        else:
            parent[key] = draw(VALUES)
    return doc


def _hits_known_bug(node) -> bool:
    """A table with a list or table under ``type`` crashes errors.validation_problems
    (``parent.get("type") in part_models`` on an unhashable value); pinned by
    :func:`test_unhashable_type_value_is_an_input_error` below, kept out of the fuzz so the
    fuzz can find other faults."""
    if isinstance(node, dict):
        if isinstance(node.get("type"), (list, dict)):
            return True
        return any(_hits_known_bug(v) for v in node.values())
    if isinstance(node, list):
        return any(_hits_known_bug(v) for v in node)
    return False


@FUZZ
@given(mutated_missions())
def test_mutated_real_mission(doc):
    assume(not _hits_known_bug(doc))
    text = tomli_w.dumps(doc)
    check(text)


NOSE = '{ type = "nose", shape = "conical", length = 0.4, diameter = 0.075, mass = 0.03, position = 0.0 }'


@pytest.mark.parametrize("text", [
    f'[launch]\nsite = {{ type = [] }}\n\n[rocket]\nparts = [ {NOSE} ]\n',
    f'[rocket]\nparts = [ {NOSE} ]\nmotor = {{ name = "K660", position = 0.0, type = {{ a = 1 }} }}\n',
], ids=["site.type-list", "motor.type-table"])
def test_unhashable_type_value_is_an_input_error(text):
    try:
        parse_mission(text, source="fuzz.toml", base_dir=REPO / "missions")
    except InputError as exc:
        assert any(pr.where.endswith(".type") and "unknown key" in pr.message for pr in exc.problems)
    else:
        raise AssertionError("loaded a mission with an unknown key")


def test_unmutated_base_round_trips():
    """Sanity: the dump of the untouched file loads, so mutations are what fail."""
    mission = parse_mission(tomli_w.dumps(BASE), source="fuzz.toml", base_dir=REPO / "missions")
    assert isinstance(mission, Mission)
    assert math.isclose(mission.stages[0].motors[0].position, 1.548)


def test_key_with_newline_stays_on_one_line():
    text = f'[mission]\n"a\\nb" = 1\n\n[rocket]\nparts = [ {NOSE} ]\n'
    try:
        parse_mission(text, source="fuzz.toml", base_dir=REPO / "missions")
    except InputError as exc:
        assert all("\n" not in str(pr) for pr in exc.problems), [str(pr) for pr in exc.problems]
    else:
        raise AssertionError("loaded a mission with an unknown key")
