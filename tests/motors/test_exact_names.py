"""A motor name finds a library motor only by an exact name (motors/README.md, "Finding a
motor"): its code, its designation (with or without the delay), its common name, with or
without the maker; near misses are refused with the nearest names, and ambiguous names offer
names that work.

Independent checks: the names of the brief, the motor names every shipped and reference
mission uses (read from the TOML files here), and the whole library (every code with a
letter appended that is no code must be refused)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from rocketsim.errors import InputError
from rocketsim.formats.motor_names import normalise
from rocketsim.motors.library import catalogue, find_entry, suggest


@pytest.mark.parametrize(("name", "nearest"), [
    ("K660W", "Cesaroni K660"), ("K660 blah", "Cesaroni K660"), ("Cesaroni K660 Skidmark", "Cesaroni K660"),
    ("L1115W", "Cesaroni L1115"), ("cti k660x", "Cesaroni K660"),
])
def test_near_misses_are_refused_with_the_nearest_names(name: str, nearest: str) -> None:
    with pytest.raises(InputError) as info:
        find_entry(name, source="mission.toml", where="rocket.motor.name")
    (problem,) = info.value.problems
    assert (problem.source, problem.where) == ("mission.toml", "rocket.motor.name")
    assert problem.message.startswith(f"unknown motor {name!r}; did you mean ")
    assert nearest in problem.message and "\n" not in problem.message


@pytest.mark.parametrize(("name", "file"), [
    ("Estes C6", "Estes_C6.eng"), ("AeroTech H128W", "AeroTech_H128W.eng"), ("Cesaroni K660", "Cesaroni_K660.eng"),
    ("K660", "Cesaroni_K660.eng"), ("244H153", "Cesaroni_244H153.eng"), ("H128", "AeroTech_H128W.eng"),
    ("2437K660-17A", "Cesaroni_K660.eng"), ("2437K660", "Cesaroni_K660.eng"),  # designation, also without delay
    ("K1050W", "AeroTech_K1050W.eng"),  # the reload: designation K1050W (the K1050W-SU's files also say K1050W)
    ("AeroTech K1050W-SU", "AeroTech_K1050W_1.eng"), ("Apogee E6", "Apogee_E6.eng"),
])
def test_exact_names_are_accepted(name: str, file: str) -> None:
    assert find_entry(name).file == file


def _motor_names(doc: object) -> list[str]:
    """Every motor name in a mission document (``motor = {name}``, ``motors = [{name}]``)."""
    found: list[str] = []
    if isinstance(doc, dict):
        for key, value in doc.items():
            if key in ("motor", "motors"):
                for m in value if isinstance(value, list) else [value]:
                    if isinstance(m, dict) and isinstance(m.get("name"), str):
                        found.append(m["name"])
            else:
                found += _motor_names(value)
    elif isinstance(doc, list):
        for item in doc:
            found += _motor_names(item)
    return found


def test_every_shipped_and_reference_mission_motor_name_is_still_found(repo: Path, reference: Path) -> None:
    files = sorted((repo / "missions").glob("*.toml")) + sorted((reference / "flights").glob("*/mission.toml"))
    names = {n for f in files for n in _motor_names(tomllib.loads(f.read_text(encoding="utf-8")))}
    assert {"K660", "L1115", "N2000W", "Cesaroni K570"} <= names
    for name in sorted(names):
        find_entry(name)


def test_a_code_with_a_letter_more_is_refused_unless_it_is_a_name(repo: Path) -> None:
    # Over the whole library: code + "Q" (no propellant suffix ends in Q) names nothing, so
    # it must be refused; before, any code "agreeing" with a motor's was accepted.
    cat = catalogue()
    names = {normalise(n) for e in cat.entries for n in (e.code, e.designation, e.common_name) if n}
    tried = 0
    for e in cat.entries:
        if not e.chosen or normalise(e.code + "Q") in names:
            continue
        tried += 1
        with pytest.raises(InputError, match="unknown motor"):
            find_entry(f"{e.manufacturer} {e.code}Q")
    assert tried > 900


def test_ambiguous_names_offer_motor_names_that_each_find_one_motor() -> None:
    for name in ("G40", "C6", "J350"):
        with pytest.raises(InputError) as info:
            find_entry(name)
        message = info.value.problems[0].message
        options = message.split("did you mean ", 1)[1].rstrip("?").split(", ")
        assert len(options) >= 2
        motors = set()
        for option in options:
            assert not option.lower().endswith((".eng", ".rse")), message
            motors.add(find_entry(option).motor)
        assert len(motors) == len(options)


def test_a_relabelled_motor_is_found_by_both_names() -> None:
    # Estes' G40 is AeroTech's G40W ("[Relabeled Aerotech]" in Estes_G40.eng): one entry.
    assert find_entry("Estes G40").file == find_entry("AeroTech G40W").file == find_entry("Estes G40W").file


def test_suggest_gives_the_nearest_names() -> None:
    assert suggest("K66O")[0] == "Cesaroni K660"  # an O typed for a 0 first
    assert suggest("Cesaroni K66O") and all(s.startswith("Cesaroni ") for s in suggest("Cesaroni K66O"))


def test_every_ambiguous_common_name_offers_motor_names() -> None:
    # Over the whole library: a common name several motors share lists one name per motor,
    # each finding that motor alone, and none of them a curve's file name.
    cat = catalogue()
    stems = {e.file.rsplit(".", 1)[0].lower() for e in cat.entries}
    ambiguous = 0
    for common in sorted({e.common_name for e in cat.entries if e.common_name}):
        try:
            find_entry(common)
            continue
        except InputError as exc:
            message = exc.problems[0].message
        assert "is ambiguous: did you mean " in message, message
        ambiguous += 1
        options = message.split("did you mean ", 1)[1].rstrip("?").split(", ")
        assert not {o.lower() for o in options} & stems, message
        assert len({find_entry(o).motor for o in options}) == len(options), message
    assert ambiguous > 50


@pytest.mark.parametrize("name", ["Cesaroni J475BB", "K660W", "K66O", "L1115W", "Cesaroni K665BB", "J475BBX",
                                  "AMW J475BBQ", "H128X"])
def test_every_suggested_name_finds_one_motor_as_typed(name: str) -> None:
    # A hint is only useful if it can be typed back: "Cesaroni J475BB" once suggested
    # "AMW J475BB", which is itself ambiguous (AMW sells two J475 loads).
    with pytest.raises(InputError) as info:
        find_entry(name)
    message = info.value.problems[0].message
    assert "did you mean " in message, message
    options = message.split("did you mean ", 1)[1].split("?", 1)[0].split(", ")
    for option in options:
        find_entry(option)  # raises if unknown or ambiguous
