"""Imported OpenRocket designs against OpenRocket's own stored t = 0 masses and CG.

Oracle: the first ``<datapoint>`` of each stored simulation (``ork_reference``; README
"Check values"): ``Mass`` (lift-off, motors included), ``Motor mass`` and ``CG location``,
each rounded by OpenRocket to 3 decimals. ``Mass − Motor mass`` is OpenRocket's airframe.

Tolerances: 1 % (an import must reproduce OpenRocket's mass to that) plus the stored
rounding: each stored figure is known to ±0.0005 (half its last digit), so the airframe
difference to ±0.001 kg. The
imported mission is checked as the loader reads it (rocketsim's own mass model of the
written parts), so the TOML as written reproduces OpenRocket's mass, not only the
importer's internal sum. Motors: the library's loaded masses (``find_motor``), which
are ThrustCurve's figures, the same source OpenRocket's database uses.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ork_reference import DESIGNS, REFERENCE_DIR, ROUNDING, reference_cases, stored_simulations
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission
from rocketsim.body.mass import airframe_mass_properties
from rocketsim.rocket.staging import stage_airframe

CASES = [s for s in reference_cases(REFERENCE_DIR) if s.mass is not None]


def _mission(path: Path, index: int, tmp: Path):
    result = import_openrocket(path, simulation=index)
    return result, parse_mission(result.toml_text, source="imported.toml", base_dir=tmp)


def _airframe(mission) -> tuple[float, float]:
    mass = moment = 0.0
    for stage in mission.stages:
        props = stage_airframe(stage)  # its parts, a side-booster set's copies, its pods
        mass += props.mass
        moment += props.mass * props.cg
    return mass, moment


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.label)
def test_airframe_mass_is_openrockets(ork_dir: Path, tmp_path: Path, case) -> None:
    result, mission = _mission(ork_dir / f"{case.design}.ork", case.index, tmp_path)
    stored = case.mass - case.motor_mass
    mass, _ = _airframe(mission)
    slack = 0.01 * stored + 2 * ROUNDING
    assert abs(mass - stored) <= slack, f"{mass:.4f} kg vs OpenRocket {stored:.3f} ± {slack:.4f}"
    assert result.details["airframe_mass_kg"] == pytest.approx(mass, rel=1e-6)  # what --json reports is what flies


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.label)
def test_liftoff_mass_and_cg_are_openrockets(ork_dir: Path, tmp_path: Path, case) -> None:
    # Lift-off: airframe + every motor at its loaded mass, at its own middle (a .eng curve
    # carries no CG; OpenRocket's RSE data may put it a little off-centre).
    _, mission = _mission(ork_dir / f"{case.design}.ork", case.index, tmp_path)
    mass, moment = _airframe(mission)
    for stage in mission.stages:
        for mount in stage.motors:
            w = mount.motor.loaded_mass_kg * mount.count
            mass += w
            moment += w * (mount.position + mount.motor.length_m / 2.0)
    assert abs(mass - case.mass) <= 0.01 * case.mass + ROUNDING
    # CG: within 3 mm (+ rounding) of OpenRocket's on rockets 0.33–2.1 m long. The largest
    # gap found is 2.1 mm (rasaero_01 sim 1, G74W: a motor-CG difference); 3 mm is 0.1 %
    # of the CLV2-size rockets and far below what would show a misplaced part (a fin set
    # a few cm out moves it ~5 mm on the small ones).
    cg = moment / mass
    assert abs(cg - case.cg) <= 0.003 + ROUNDING, f"CG {cg:.4f} m vs OpenRocket {case.cg:.3f}"


def test_every_stored_simulation_is_a_case(ork_dir: Path) -> None:
    # The table above covers every stored, up-to-date simulation that carries data rows
    # (simplerocket's five are 'outdated' and have none: README).
    counted = sum(len([s for s in stored_simulations(ork_dir.parent, d) if s.usable]) for d in DESIGNS)
    assert counted == len(CASES) == 29


def test_overrides_become_rocketsim_overrides(ork_dir: Path, tmp_path: Path) -> None:
    # dual_parachute_deployment: a whole-stage override of 1.3607771088 kg with
    # overridesubcomponentsmass true (README): the stage's airframe mass is exactly that,
    # written as [rocket] overrides.mass; the parts keep their own masses (for the inertia).
    result, mission = _mission(ork_dir / "dual_parachute_deployment.ork", 1, tmp_path)
    stage = mission.stages[0]
    assert stage.overrides.mass == pytest.approx(1.3607771088, rel=1e-9)
    assert sum(p.mass for p in stage.parts) < 1.3607771088  # the parts sum to less: the override rules
    assert airframe_mass_properties(stage.parts, stage.overrides).mass == pytest.approx(1.3607771088, rel=1e-9)


def test_zero_override_transition_adds_no_mass(ork_dir: Path, tmp_path: Path) -> None:
    # base_drag_hack_short_wide: the "base drag hack" transition has overridemass 0 and
    # overridecg 0 (README): it must not become structure, but stays a transition part.
    result, mission = _mission(ork_dir / "base_drag_hack_short_wide.ork", 1, tmp_path)
    hack = [p for p in mission.stages[0].parts if p.name == "Base-Drag Hack Transition"]
    assert [p.type for p in hack] == ["transition"] and hack[0].mass == 0.0
    assert not any(p.name.startswith("Base-Drag Hack Transition") and p.mass > 0 for p in mission.stages[0].parts)
    # ... and its drag override Cd 0 is the part's own (cd_override: no friction, pressure or base)
    assert hack[0].cd_override == 0.0
