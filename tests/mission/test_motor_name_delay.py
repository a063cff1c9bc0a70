"""The ejection delay printed in a motor's name ("Estes C6-5", as on the packet) is the
motor's delay when no ``delay`` key is given; a ``delay`` key that contradicts it is
refused (exit 2, one line naming the key) rather than one silently winning. An adjustable
delay ("K660-17A": 17 s as sold, cut shorter with Cesaroni's delay tool) takes a shorter
``delay`` as its setting, never a longer one."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from rocketsim.errors import InputError
from rocketsim.mission.loader import parse_mission

REPO = Path(__file__).resolve().parents[2]
BASE = (REPO / "missions" / "clv2s1_k660.toml").read_text()


def _with_motor(entry: str):
    text = BASE.replace('motor = { name = "K660",', "motor = { " + entry + ",", 1)
    assert text != BASE
    return parse_mission(text, "m.toml", REPO / "missions")


def _delay(mission) -> float | None:
    return mission.stages[0].motors[0].ejection_delay


def test_the_delay_in_the_name_is_the_motors_delay() -> None:
    assert _delay(_with_motor('name = "Cesaroni K660-17A"')) == 17.0
    assert _delay(_with_motor('name = "2437K660-17A"')) == 17.0


def test_a_plugged_name_is_plugged() -> None:
    assert math.isinf(_delay(_with_motor('name = "Cesaroni K660-P"')))


def test_the_same_delay_twice_is_fine_and_a_contradiction_is_refused() -> None:
    assert _delay(_with_motor('name = "Cesaroni K660-17A", delay = 17')) == 17.0
    with pytest.raises(InputError) as info:
        _with_motor('name = "Cesaroni K660-17", delay = 7')  # no "A": a fixed 17 s
    (problem,) = info.value.problems
    assert problem.where.endswith("motor.delay") and "17 s delay printed in the motor name" in problem.message


def test_an_adjustable_delay_is_cut_shorter_never_longer() -> None:
    assert _delay(_with_motor('name = "Cesaroni K660-17A", delay = 11')) == 11.0
    assert _delay(_with_motor('name = "2437K660-17A", delay = 7')) == 7.0
    for longer in ("delay = 19", 'delay = "plugged"'):
        with pytest.raises(InputError) as info:
            _with_motor(f'name = "Cesaroni K660-17A", {longer}')
        (problem,) = info.value.problems
        assert problem.where.endswith("motor.delay") and "17 s delay printed in the motor name" in problem.message


def test_a_name_without_a_delay_keeps_none() -> None:
    assert _delay(_with_motor('name = "Cesaroni K660"')) is None
