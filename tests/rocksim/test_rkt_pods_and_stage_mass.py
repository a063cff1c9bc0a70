"""Rocksim external pods as the mission's pods, and Rocksim's whole-stage known mass.

* Pods: two ``ExternalPod``s that are the same body (a 20 mm nose and tube, one each side)
  become one set of 2 pods on their own axis (their drag, normal force and mass fly); a
  lone pod stays point masses of its stage at its parts' CGs (Rocksim's stored ``CalcMass``
  and ``CalcCG`` of each part: hand sums below).
* Stage mass: ``UseKnownMass`` 1 with ``Stage3Mass``/``Stage3CG`` (g, mm from the stage's
  front) replaces the stage's computed mass and CG (Rocksim's "use known mass/CG" of a
  stage); with ``UseKnownMass`` 0 the stored values are Rocksim's leftovers and the parts'
  own masses stand.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rocketsim.flight.fly import prepare
from rocketsim.importers.rkt import parse_rkt_bytes
from rocketsim.importers.design import import_rocksim
from rocketsim.mission.loader import parse_mission
from rocketsim.values.parts import Nose, PointMass, Tube

NOSE = ("<NoseCone><Name>n</Name><Len>300</Len><BaseDia>100</BaseDia><ShapeCode>1</ShapeCode>"
        "<CalcMass>200</CalcMass><CalcCG>180</CalcCG></NoseCone>")


def _pod(name: str, angle: float, radial: float = 60.0, tube_len: float = 200.0) -> str:
    """A pod 100 mm behind the main tube's front: a 60 mm nose (10 g, CG 40 mm) and a tube
    (20 g, CG at its middle), 20 mm across."""
    return (f"<ExternalPod><Name>{name}</Name><Xb>100</Xb><LocationMode>0</LocationMode><RadialLoc>{radial}</RadialLoc>"
            f"<RadialAngle>{angle}</RadialAngle><CalcMass>0</CalcMass><AttachedParts>"
            "<NoseCone><Name>pod nose</Name><Len>60</Len><BaseDia>20</BaseDia><ShapeCode>0</ShapeCode><Xb>0</Xb>"
            "<CalcMass>10</CalcMass><CalcCG>40</CalcCG></NoseCone>"
            f"<BodyTube><Name>pod tube</Name><Len>{tube_len}</Len><OD>20</OD><ID>19</ID><Xb>60</Xb><LocationMode>0</LocationMode>"
            f"<CalcMass>20</CalcMass><CalcCG>{tube_len / 2}</CalcCG></BodyTube>"
            "</AttachedParts></ExternalPod>")


def _design(pods: str, stage_mass: str = "") -> str:
    return ("<RockSimDocument><FileVersion>4</FileVersion><DesignInformation><RocketDesign><Name>t</Name>"
            f"<StageCount>1</StageCount>{stage_mass}<Stage3Parts>{NOSE}"
            "<BodyTube><Name>b</Name><Len>700</Len><OD>100</OD><ID>98</ID><CalcMass>300</CalcMass><CalcCG>350</CalcCG>"
            "<IsMotorMount>1</IsMotorMount><MotorDia>54</MotorDia>"
            f"<AttachedParts>{pods}</AttachedParts></BodyTube>"
            "</Stage3Parts><Stage2Parts/><Stage1Parts/></RocketDesign></DesignInformation></RockSimDocument>")


def _mission(tmp: Path, text: str):
    path = tmp / "pods.rkt"
    path.write_text(text)
    result = import_rocksim([path], motor="Cesaroni K660", motor_position=0.7)
    return result, parse_mission(result.toml_text, source="pods.toml", base_dir=tmp)


def test_twin_pods_become_one_set_of_two_on_their_own_axis(tmp_path) -> None:
    result, mission = _mission(tmp_path, _design(_pod("left", 0.0) + _pod("right", 3.14159265)))
    (stage,) = mission.stages
    (pod,) = stage.pods
    assert (pod.count, pod.radial_position) == (2, pytest.approx(0.06))
    # the pod's front is 0.3 + 0.1 m from the nose tip; its tube follows its 60 mm nose
    (nose,) = [q for q in pod.parts if isinstance(q, Nose)]
    (tube,) = [q for q in pod.parts if isinstance(q, Tube)]
    assert nose.position == pytest.approx(0.4) and tube.position == pytest.approx(0.46)
    # one pod's mass is 10 + 20 g; the set, both: 60 g beside the 500 g airframe
    assert sum(q.mass for q in pod.parts) == pytest.approx(0.03)
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(0.2 + 0.3 + 0.06, rel=1e-9)
    # CG: nose 0.2 kg at 0.18, tube 0.3 at 0.65, pods 2 × (0.01 at 0.44 + 0.02 at 0.56)
    cg = (0.2 * 0.18 + 0.3 * 0.65 + 2 * (0.01 * 0.44 + 0.02 * 0.56)) / 0.56
    assert airframe.cg == pytest.approx(cg, rel=1e-9)
    # and the pods' drag is flown: more than the core alone
    from rocketsim.aero.buildup import aero_tables

    config = prepare(mission).configurations["main"]
    assert config.aero_model.base.tables.cd(0.3, 5e6) > aero_tables(stage.parts).cd(0.3, 5e6) * 1.05


def test_a_lone_pod_stays_point_masses_at_its_parts_cgs(tmp_path) -> None:
    result, mission = _mission(tmp_path, _design(_pod("left", 0.0) + _pod("odd", 3.14159265, tube_len=150.0)))
    (stage,) = mission.stages
    assert stage.pods == ()  # the two pods differ (tube 200 vs 150 mm): neither has a twin
    masses = [q for q in stage.parts if isinstance(q, PointMass) and q.radial_position == pytest.approx(0.06)]
    assert sum(q.mass for q in masses) == pytest.approx(0.03 + 0.03)
    assert any("no twin" in w for w in result.warnings)
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(0.2 + 0.3 + 0.06, rel=1e-9)


def test_a_known_stage_mass_and_cg_replace_the_computed_ones(tmp_path) -> None:
    known = "<UseKnownMass>1</UseKnownMass><Stage3Mass>1500</Stage3Mass><Stage3CG>700</Stage3CG>"
    design = parse_rkt_bytes(_design("", known).encode(), "known.rkt")
    assert design.stages[0].overrides.mass == pytest.approx(1.5)
    assert design.stages[0].overrides.cg == pytest.approx(0.7)
    _, mission = _mission(tmp_path, _design("", known))
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(1.5, rel=1e-12) and airframe.cg == pytest.approx(0.7, rel=1e-12)


def test_stored_stage_values_without_use_known_mass_are_not_applied(tmp_path) -> None:
    leftovers = "<UseKnownMass>0</UseKnownMass><Stage3Mass>1500</Stage3Mass><Stage3CG>700</Stage3CG>"
    result, mission = _mission(tmp_path, _design("", leftovers))
    airframe = prepare(mission).configurations["main"].airframe
    # the parts' CalcMass: nose 200 g at 180 mm, tube 300 g at 300 + 350 mm
    assert airframe.mass == pytest.approx(0.5, rel=1e-9)
    assert airframe.cg == pytest.approx((0.2 * 0.18 + 0.3 * 0.65) / 0.5, rel=1e-9)
    assert any("UseKnownMass = 0" in w for w in result.warnings)
