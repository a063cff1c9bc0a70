"""Staging cases beyond the shipped timings (found in review; each failed before its fix).

* Overrides that restate a stage's own computed airframe must not change the stack (the
  stack is the parallel-axis sum of the stage airframes plus the carried upper motor).
* Separating before the booster burns out: the booster keeps its remaining propellant, so
  stage masses still add up to the stack's and momentum is conserved.
* The stack reaching apogee before the separation time: the stages part at apogee and the
  upper motor's ignition delay counts from then (its motor still fires).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.legs import mass_at
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.values.mission import MassOverrides
from rocketsim.body.mass import airframe_mass_properties
from rocketsim.rocket.staging import stack_name, staged_configurations

REPO = Path(__file__).resolve().parents[2]
BLACKSTREAK = REPO / "missions" / "blackstreak.toml"


def _with_stage_overrides(mission, index: int, overrides: MassOverrides):
    stages = list(mission.stages)
    stages[index] = replace(stages[index], overrides=overrides)
    return replace(mission, stages=tuple(stages))


@pytest.mark.parametrize("index", [0, 1])
@pytest.mark.parametrize("keys", [("cg",), ("ixx",), ("mass", "cg", "ixx", "izz")])
def test_overrides_equal_to_the_computed_airframe_change_nothing(index: int, keys: tuple[str, ...]) -> None:
    mission = load_mission(BLACKSTREAK)
    own = airframe_mass_properties(mission.stages[index].parts, None)
    overrides = MassOverrides(**{k: getattr(own, k) for k in keys})
    stack = stack_name(mission, 1)
    plain = staged_configurations(mission)[stack].timetable
    restated = staged_configurations(_with_stage_overrides(mission, index, overrides))[stack].timetable
    np.testing.assert_allclose(restated.mass_kg, plain.mass_kg, rtol=1e-12)
    np.testing.assert_allclose(restated.cg_m, plain.cg_m, rtol=1e-9)
    np.testing.assert_allclose(restated.ixx, plain.ixx, rtol=1e-9)


def test_separation_during_the_booster_burn_keeps_mass_and_momentum() -> None:
    text = BLACKSTREAK.read_text().replace("separation_time = 8.68", "separation_time = 3.0")
    prepared = prepare(parse_mission(text, "early.toml", REPO / "missions"))
    result = fly(prepared)
    stack, upper, booster = result.stack_names[0], *result.stage_names
    t_sep = result.leg(stack).event(EventKind.SEPARATION).time_s
    configs = {n: result.leg(n).config for n in (stack, upper, booster)}
    assert t_sep < 7.0  # the N2000W burns ~7.7 s
    m_c = mass_at(configs[stack], t_sep)
    assert mass_at(configs[upper], t_sep) + mass_at(configs[booster], t_sep) == pytest.approx(m_c, rel=1e-9)
    p_stack = result.leg(stack).segments[-1].y_end[7:10]
    p_stages = result.leg(upper).segments[0].y[0, 7:10] + result.leg(booster).segments[0].y[0, 7:10]
    np.testing.assert_allclose(p_stages, p_stack, rtol=1e-9)
    # The booster, still burning, climbs well above its separation altitude.
    assert result.leg(booster).event(EventKind.APOGEE).position[2] > 2.0 * result.leg(stack).event(
        EventKind.SEPARATION).position[2]
    # ... and the early separation is reported (docs/safety.md).
    assert any(w.code == "separation_before_burnout" for w in result.warnings)


def test_upper_motor_lights_after_an_early_apogee_separation() -> None:
    text = BLACKSTREAK.read_text().replace("separation_time = 8.68", "separation_time = 200.0")
    result = fly(parse_mission(text, "late.toml", REPO / "missions"))
    assert any(w.code == "separation_at_apogee" for w in result.warnings)
    separation = result.leg(result.stack_names[0]).events[-1]
    assert separation.kind == EventKind.SEPARATION
    upper = result.leg(result.stage_names[0])
    # The sustainer's N2000W (13 kN·s into ~22 kg) fires at the separation: the stage
    # gains several hundred m/s, where an unlit stage would only fall.
    speeds = np.concatenate([np.linalg.norm(seg.velocity(), axis=1) for seg in upper.segments if seg.kind == 6])
    assert speeds.max() > float(np.linalg.norm(separation.velocity)) + 300.0
    # Its apogee is the highest point it reached: never below where it was set free.
    assert upper.event(EventKind.APOGEE).position[2] >= separation.position[2] - 1e-6
    assert upper.event(EventKind.GROUND) is not None
