"""OpenRocket whole-stage mass and CG overrides, kept as OpenRocket means them.

OpenRocket's mass model (the file format's override rules, SCHEMA §6; ``MassCalculation``):
an ``overridemass`` on a stage with the subcomponents flag (``overridesubcomponents`` in
files up to 1.8, ``overridesubcomponentsmass`` after) replaces the mass of the stage and
of everything in it, its pods included; ``overridecg`` (from the stage's own front) with
its flag moves all of it to that point; without the flag the override mass is added to
the children's at the override CG, else at the children's CG. Motors are never included.
Every mass below is an override, so each expected value is a hand sum.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rocketsim.flight.fly import prepare
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission
from rocketsim.rocket.staging import staged_configurations

MAT = '<finish>normal</finish><material type="bulk" density="1000">x</material>'
NOSE = f"""<nosecone><name>Nose</name><overridemass>0.1</overridemass><overridecg>0.2</overridecg>{MAT}
  <length>0.3</length><thickness>0.002</thickness><shape>ogive</shape><shapeparameter>1.0</shapeparameter>
  <aftradius>0.05</aftradius></nosecone>"""
POD = f"""<podset><name>Pods</name><instancecount>2</instancecount><radiusoffset method="surface">0</radiusoffset>
  <axialoffset method="bottom">0</axialoffset><subcomponents>
  <nosecone><name>Pod nose</name>{MAT}<length>0.05</length><thickness>0.001</thickness><shape>conical</shape>
   <aftradius>0.01</aftradius></nosecone>
  <bodytube><name>Pod tube</name>{MAT}<length>0.2</length><thickness>0.001</thickness><radius>0.01</radius></bodytube>
  </subcomponents></podset>"""


def _tube(name: str, length: float, extra: str = "") -> str:
    return (f"<bodytube><name>{name}</name><overridemass>0.3</overridemass><overridecg>{length / 2}</overridecg>{MAT}"
            f"<length>{length}</length><thickness>0.002</thickness><radius>0.05</radius>{extra}</bodytube>")


def _write(tmp: Path, text: str) -> Path:
    path = tmp / "design.ork"
    path.write_text(text)
    return path


def _mission(tmp: Path, text: str, **kw):
    result = import_openrocket(_write(tmp, text), **kw)
    return result, parse_mission(result.toml_text, source="design.toml", base_dir=tmp)


MOTOR = """<motor configid="{c}"><type>single</type><manufacturer>Estes</manufacturer><designation>D12</designation>
  <diameter>0.024</diameter><length>0.07</length><delay>{delay}</delay></motor>"""


def _mount(*configs: str, delay: str = "5") -> str:
    motors = "".join(MOTOR.format(c=c, delay=delay) for c in configs)
    return f"<motormount><ignitionevent>launch</ignitionevent><ignitiondelay>0</ignitiondelay><overhang>0</overhang>{motors}</motormount>"


def _single(stage_override: str, pods: bool = False) -> str:
    inner = _mount("c1") + (f"<subcomponents>{POD}</subcomponents>" if pods else "")
    return f"""<?xml version="1.0"?><openrocket version="1.6" creator="OpenRocket 15.03"><rocket><name>r</name>
 <motorconfiguration configid="c1" default="true"/><subcomponents>
 <stage><name>Sustainer</name>{stage_override}<subcomponents>{NOSE}{_tube("Body", 1.0, inner)}</subcomponents></stage>
 </subcomponents></rocket></openrocket>"""


def test_a_legacy_whole_stage_override_replaces_the_stage_and_its_pods(tmp_path) -> None:
    """OpenRocket 15.03's single flag: 2.0 kg at 0.9 m for the whole stage, pods included."""
    override = ("<overridemass>2.0</overridemass><overridecg>0.9</overridecg>"
                "<overridesubcomponents>true</overridesubcomponents>")
    result, mission = _mission(tmp_path, _single(override, pods=True))
    assert result.details["airframe_mass_kg"] == pytest.approx(2.0, rel=1e-12)
    assert result.details["airframe_cg_m"] == pytest.approx(0.9, rel=1e-12)
    (stage,) = mission.stages
    # the pods fly (drag and lift) with their own mass, which the stage's override then lacks
    (pod,) = stage.pods
    pod_mass = 2 * sum(q.mass for q in pod.parts)
    assert pod.count == 2 and pod_mass > 0.0
    assert stage.overrides.mass == pytest.approx(2.0 - pod_mass, rel=1e-8)  # 9 digits in the TOML
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(2.0, rel=1e-8) and airframe.cg == pytest.approx(0.9, rel=1e-8)


def test_a_stage_override_without_the_flag_is_added_at_the_childrens_cg(tmp_path) -> None:
    """Nose 0.1 kg at 0.2 m, tube 0.3 kg at 0.3 + 0.5 m: children 0.4 kg at 0.26/0.4 =
    0.65 m; the stage's 0.5 kg joins them there: 0.9 kg at 0.65 m."""
    override = "<overridemass>0.5</overridemass><overridesubcomponentsmass>false</overridesubcomponentsmass>"
    result, mission = _mission(tmp_path, _single(override).replace('version="1.6"', 'version="1.10"'))
    assert result.details["airframe_mass_kg"] == pytest.approx(0.9, rel=1e-12)
    assert result.details["airframe_cg_m"] == pytest.approx(0.65, rel=1e-12)
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(0.9, rel=1e-9) and airframe.cg == pytest.approx(0.65, rel=1e-9)


def _two_stage() -> str:
    mount = _mount("sep", "never", delay="0")
    return f"""<?xml version="1.0"?><openrocket version="1.10" creator="OpenRocket 24.12"><rocket><name>r</name>
 <motorconfiguration configid="sep" default="true"><stage number="0" active="true"/><stage number="1" active="true"/></motorconfiguration>
 <motorconfiguration configid="never"><stage number="0" active="true"/><stage number="1" active="true"/></motorconfiguration>
 <subcomponents>
 <stage><name>Sustainer</name><subcomponents>{NOSE}{_tube("Body", 1.0)}</subcomponents></stage>
 <stage><name>Booster</name><overridemass>1.0</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>
  <overridecg>0.25</overridecg><overridesubcomponentscg>true</overridesubcomponentscg>
  <separationevent>burnout</separationevent><separationdelay>0</separationdelay>
  <separationconfiguration configid="never"><separationevent>never</separationevent><separationdelay>0</separationdelay></separationconfiguration>
  <subcomponents>{_tube("Booster tube", 0.5, mount)}</subcomponents></stage>
 </subcomponents></rocket></openrocket>"""


def test_a_booster_override_is_measured_from_the_boosters_front(tmp_path) -> None:
    """The booster starts at 0.3 + 1.0 = 1.3 m: its 1.0 kg at 1.3 + 0.25 = 1.55 m from the
    nose tip, 0.25 m from its own front when it flies alone."""
    _, mission = _mission(tmp_path, _two_stage(), config="sep")
    booster = mission.stages[1]
    assert booster.overrides.mass == pytest.approx(1.0) and booster.overrides.cg == pytest.approx(1.55)
    alone = staged_configurations(mission)["Booster"].airframe
    assert alone.mass == pytest.approx(1.0, rel=1e-12) and alone.cg == pytest.approx(0.25, rel=1e-12)


def test_a_booster_that_never_separates_keeps_its_own_override(tmp_path) -> None:
    """Merged with the sustainer: 0.1 at 0.2, 0.3 at 0.8 and the booster's 1.0 at 1.55:
    1.4 kg at 1.81/1.4 m."""
    result, mission = _mission(tmp_path, _two_stage(), config="never")
    assert len(mission.stages) == 1
    assert result.details["airframe_mass_kg"] == pytest.approx(1.4, rel=1e-12)
    assert result.details["airframe_cg_m"] == pytest.approx(1.81 / 1.4, rel=1e-12)
    airframe = prepare(mission).configurations["main"].airframe
    assert airframe.mass == pytest.approx(1.4, rel=1e-9) and airframe.cg == pytest.approx(1.81 / 1.4, rel=1e-9)
