"""The names of stages, stacks and legs (rocketsim.values.stage_roles), as flights carry them.

Independent checks: the toolbox's names (manual §3.2: a single stage's leg ``main``; an
unnamed two-stage rocket's ``combined``, ``upper``, ``booster``) come out of a loaded and
flown mission; a named rocket keeps its own names; a single stage flies as the N = 1 case
of the stage loop (no stack, one leg called ``main`` whatever its stage is called).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
import tomli_w

from rocketsim.flight.summary import flight_summary
from rocketsim.flight.fly import fly, prepare
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.values.stage_roles import ToolboxRole, is_lone_stage, leg_names, stack_name, toolbox_role

REPO = Path(__file__).resolve().parents[2]


def _unnamed(name: str):
    """A shipped two-stage mission with its stages' names taken out."""
    data = tomllib.loads((REPO / "missions" / f"{name}.toml").read_text())
    for stage in data["stages"]:
        stage.pop("name", None)
    return parse_mission(tomli_w.dumps(data), f"{name}.toml", REPO / "missions")


def test_roles_of_the_toolbox_names_and_none_for_the_missions_own() -> None:
    assert toolbox_role("main") is ToolboxRole.LONE_STAGE and is_lone_stage("main")
    assert toolbox_role("combined") is ToolboxRole.JOINED
    assert toolbox_role("upper") is ToolboxRole.UPPER and toolbox_role("booster") is ToolboxRole.BOOSTER
    assert toolbox_role("sustainer+booster") is None and toolbox_role(None) is None
    assert not is_lone_stage("sustainer") and not is_lone_stage(None)


def test_stack_and_leg_names() -> None:
    assert stack_name(["upper", "booster"], 1, unnamed=True) == "combined"
    assert stack_name(["upper", "booster"], 1, unnamed=False) == "upper+booster"
    assert stack_name(["a", "b", "c"], 1, unnamed=True) == "a+b"
    assert stack_name(["a", "b", "c"], 2, unnamed=True) == "a+b+c"
    assert leg_names(["core"]) == ("main",)
    assert leg_names(["dart", "booster"]) == ("dart", "booster")


def test_a_single_stage_flies_one_leg_called_main() -> None:
    mission = load_mission(REPO / "missions" / "clv2s1_k660.toml")
    result = fly(mission)
    assert [leg.name for leg in result.legs] == ["main"]
    assert result.stage_names == ("main",) and result.stack_names == ()
    assert not result.is_staged and result.stage_path("main") == [result.legs[0]]


def test_side_bodies_folded_into_one_stage_keep_its_name_on_the_configuration_only() -> None:
    text = (REPO / "tests" / "staging" / "data" / "side_boosters.toml.in").read_text().replace("{separation}", "")
    mission = parse_mission(text, "boosters.toml", REPO / "missions")
    assert [st.name for st in mission.stages] == ["core"]
    prepared = prepare(mission)
    assert list(prepared.configurations) == ["main"] and prepared.configurations["main"].name == "core"
    result = fly(prepared)
    assert [leg.name for leg in result.legs] == ["main"] and result.legs[0].config.name == "core"
    # summary.json names the stage one way: its motors and its canopies both by "core"
    summary = flight_summary(result)
    assert {m["stage"] for m in summary["motors"]} == {"core"}
    assert {d["stage"] for d in summary["deployments"]} == {"core"}


@pytest.mark.parametrize("name", ["camdart", "blackstreak"])
def test_an_unnamed_two_stage_rocket_flies_the_toolbox_legs(name: str) -> None:
    result = fly(_unnamed(name))
    assert [leg.name for leg in result.legs] == ["combined", "upper", "booster"]
    roles = [toolbox_role(leg.name) for leg in result.legs]
    assert roles == [ToolboxRole.JOINED, ToolboxRole.UPPER, ToolboxRole.BOOSTER]
    named = fly(load_mission(REPO / "missions" / f"{name}.toml"))
    assert all(toolbox_role(leg.name) in (None, ToolboxRole.BOOSTER) for leg in named.legs)
    # the same flight under either set of names
    for old, new in zip(result.legs, named.legs):
        assert old.segments[-1].t_end == new.segments[-1].t_end
