"""OpenRocket pods (``<podset>``) carrying motors: imported as the mission's pods, their
motors lit on their own ignition events, their drag, normal force and mass flown.

Two sources of truth:

* OpenRocket's own example "Pods--powered with recovery deployment" (a two-stage Centuri
  Laser X kit-bash by Stephen J. Heilman and H. Craig Miller: a booster with two powered
  pods and a pair of unpowered fin-spike pods), copied byte for byte from
  github.com/openrocket/openrocket @ 8fa969d8504c, ``core/src/main/resources/datafiles/
  examples/Pods--powered with recovery deployment.ork`` (git blob d008df7e1670). OpenRocket
  is GPL-3.0-or-later and ships its example designs as data files; this project is
  GPL-3.0-or-later too, so the file may ship in tests/. Its four stored simulations (all
  motors; pods unpowered; the sustainer alone with the booster attached; the booster and
  its pods alone) give OpenRocket's apogees (``maxaltitude``, branch 0) and t0 masses.
* A small hand-made design (plain XML) whose part masses are all overrides, so that the
  physics can be checked by hand: lift-off mass = Σ parts + Σ loaded motors; the impulse
  the thrust table delivers (∫F dt) = Σ impulses of the lit motors; two pods evenly
  spaced give no net thrust moment; pods lit later add thrust only from their ignition.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ork_reference import document
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.summary import flight_summary
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission

DATA = Path(__file__).parent / "data"
EXAMPLE = DATA / "pods_powered_with_recovery_deployment.ork"


def _stored(path: Path) -> list[tuple[float, float, float]]:
    """(maxaltitude m, t0 Mass kg, t0 Motor mass kg) of each stored simulation, read with
    the standard library (not the importer)."""
    out = []
    for sim in document(path).findall("simulations/simulation"):
        flight = sim.find("flightdata")
        branch = flight.find("databranch")
        values = dict(zip(branch.get("types").split(","), branch.find("datapoint").text.split(",")))
        out.append((float(flight.get("maxaltitude")), float(values["Mass"]), float(values["Motor mass"])))
    return out


def _mission(text: str, tmp: Path):
    return parse_mission(text, source="imported.toml", base_dir=tmp)


@pytest.fixture(scope="module")
def example_flights(tmp_path_factory) -> list[tuple[object, float]]:
    tmp = tmp_path_factory.mktemp("pods")
    out = []
    for index in range(1, len(_stored(EXAMPLE)) + 1):
        result = import_openrocket(EXAMPLE, simulation=index)
        apogee = float(flight_summary(fly(_mission(result.toml_text, tmp)))["apogee"]["altitude_m"])
        out.append((result, apogee))
    return out


def test_the_example_flies_within_10_percent_of_openrocket_in_every_configuration(example_flights) -> None:
    stored = _stored(EXAMPLE)
    assert len(stored) == 4
    for i, ((_, apogee), (expected, _, _)) in enumerate(zip(example_flights, stored), start=1):
        error = apogee / expected - 1.0
        assert abs(error) <= 0.10, f"simulation {i}: apogee {apogee:.1f} m vs OpenRocket {expected:.1f} m ({error:+.1%})"


def test_the_example_imports_its_pods_as_pods_and_keeps_the_airframe_mass(example_flights, tmp_path) -> None:
    for i, ((result, _), (_, mass, motor_mass)) in enumerate(zip(example_flights, _stored(EXAMPLE)), start=1):
        # OpenRocket's t0 Mass − Motor mass is its airframe (3 decimals each: ±0.001 kg)
        assert result.details["airframe_mass_kg"] == pytest.approx(mass - motor_mass, abs=0.0015), f"simulation {i}"
        mission = _mission(result.toml_text, tmp_path)
        pods = [pod for st in mission.stages for pod in st.pods]
        # the twin powered pods (one each side) become one set of 2, the fin spikes another
        assert sorted(p.count for p in pods) == [2, 2], f"simulation {i}"
        assert "no pods" not in result.toml_text and "not flown" not in result.toml_text
    # all motors (sim 1) and booster + pods only (sim 4): the pods' two motors are flown
    for i, code in ((0, "A3"), (3, "A10")):
        mission = _mission(example_flights[i][0].toml_text, tmp_path)
        pod_motors = [m for st in mission.stages for m in st.motors if m.radial_position > 0.0]
        assert [(m.motor.code[: len(code)], m.count) for m in pod_motors] == [(code, 2)]


# A hand-made design: 50 mm body, 3 fins, two 19 mm pods at the tail, each a motor mount.
# Every part's mass is an override (kg): nose 0.1, body 0.2, fins 0.03, chute 0.02, and each
# pod's nose 0.01 and tube 0.02 (the podset repeats them for its 2 instances).
_POD_MOTOR = """<motor configid="{cid}"><type>single</type><manufacturer>Estes</manufacturer><designation>C6</designation>
  <diameter>0.018</diameter><length>0.07</length><delay>5</delay></motor>
  <ignitionconfiguration configid="{cid}"><ignitionevent>launch</ignitionevent><ignitiondelay>{delay}</ignitiondelay></ignitionconfiguration>"""
_CORE_MOTOR = """<motor configid="{cid}"><type>single</type><manufacturer>Estes</manufacturer><designation>D12</designation>
  <diameter>0.024</diameter><length>0.07</length><delay>5</delay></motor>"""

#: configuration → (core motor?, pod motors' ignition delay s or None)
CONFIGS = {"core": (True, None), "all": (True, 0.0), "pods": (False, 0.0), "later": (True, 1.0)}


def _design(pods_count: int = 2) -> str:
    core = "".join(_CORE_MOTOR.format(cid=c) for c, (lit, _) in CONFIGS.items() if lit)
    pods = "".join(_POD_MOTOR.format(cid=c, delay=d) for c, (_, d) in CONFIGS.items() if d is not None)
    configs = "".join(f'<motorconfiguration configid="{c}"><name>{c}</name><stage number="0" active="true"/></motorconfiguration>'
                      for c in CONFIGS)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<openrocket version="1.10" creator="hand">
 <rocket><name>pods</name>{configs}<referencetype>maximum</referencetype>
  <subcomponents><stage><name>Sustainer</name><subcomponents>
   <nosecone><name>Nose</name><overridemass>0.1</overridemass><finish>normal</finish>
    <material type="bulk" density="1000">x</material>
    <length>0.2</length><thickness>0.002</thickness><shape>ogive</shape><shapeparameter>1.0</shapeparameter><aftradius>0.025</aftradius></nosecone>
   <bodytube><name>Body</name><overridemass>0.2</overridemass><finish>normal</finish>
    <material type="bulk" density="1000">x</material><length>0.6</length><thickness>0.001</thickness><radius>0.025</radius>
    <motormount><ignitionevent>launch</ignitionevent><ignitiondelay>0</ignitiondelay><overhang>0</overhang>{core}</motormount>
    <subcomponents>
     <trapezoidfinset><name>Fins</name><instancecount>3</instancecount><fincount>3</fincount>
      <axialoffset method="bottom">0.0</axialoffset><overridemass>0.03</overridemass><finish>normal</finish>
      <material type="bulk" density="1000">x</material><thickness>0.003</thickness><crosssection>square</crosssection>
      <rootchord>0.1</rootchord><tipchord>0.05</tipchord><sweeplength>0.05</sweeplength><height>0.06</height></trapezoidfinset>
     <parachute><name>Chute</name><axialoffset method="top">0.02</axialoffset><overridemass>0.02</overridemass>
      <packedlength>0.05</packedlength><packedradius>0.02</packedradius><cd>0.8</cd>
      <material type="surface" density="0.05">nylon</material><deployevent>apogee</deployevent><deploydelay>0</deploydelay>
      <diameter>0.6</diameter><linecount>6</linecount><linelength>0.5</linelength></parachute>
     <podset><name>Pods</name><instancecount>{pods_count}</instancecount><radiusoffset method="surface">0.0</radiusoffset>
      <angleoffset method="relative">0.0</angleoffset><axialoffset method="bottom">0.0</axialoffset>
      <subcomponents>
       <nosecone><name>Pod nose</name><overridemass>0.01</overridemass><finish>normal</finish>
        <material type="bulk" density="1000">x</material><length>0.05</length><thickness>0.001</thickness>
        <shape>ogive</shape><shapeparameter>1.0</shapeparameter><aftradius>0.0095</aftradius></nosecone>
       <bodytube><name>Pod tube</name><overridemass>0.02</overridemass><finish>normal</finish>
        <material type="bulk" density="1000">x</material><length>0.15</length><thickness>0.0005</thickness><radius>0.0095</radius>
        <motormount><ignitionevent>launch</ignitionevent><ignitiondelay>0</ignitiondelay><overhang>0</overhang>{pods}</motormount>
       </bodytube>
      </subcomponents></podset>
    </subcomponents></bodytube>
  </subcomponents></stage></subcomponents></rocket>
</openrocket>
"""


AIRFRAME_KG = 0.1 + 0.2 + 0.03 + 0.02 + 2 * (0.01 + 0.02)


@pytest.fixture(scope="module")
def hand(tmp_path_factory) -> dict[str, object]:
    tmp = tmp_path_factory.mktemp("hand")
    path = tmp / "pods.ork"
    path.write_text(_design())
    return {c: _mission(import_openrocket(path, config=c).toml_text, tmp) for c in CONFIGS}


def _table(mission):
    return prepare(mission).configurations["main"].timetable


def test_pods_are_a_set_of_two_beside_the_body(hand) -> None:
    for name, mission in hand.items():
        (stage,) = mission.stages
        (pod,) = stage.pods
        assert pod.count == 2
        # the pods rest on the 25 mm body: axes at 25 + 9.5 mm; their tails flush with the body's
        assert pod.radial_position == pytest.approx(0.0345, abs=1e-9), name
        from rocketsim.values.parts import Nose, Tube

        (nose,) = [q for q in pod.parts if isinstance(q, Nose)]
        (tube,) = [q for q in pod.parts if isinstance(q, Tube)]
        # one pod's parts (the set repeats them): 0.01 + 0.02 kg
        assert sum(q.mass for q in pod.parts) == pytest.approx(0.03, abs=1e-12)
        assert nose.position == pytest.approx(0.8 - 0.2, abs=1e-9) and tube.position == pytest.approx(0.65, abs=1e-9)


def test_lift_off_mass_is_the_sum_of_the_parts_and_the_loaded_motors(hand) -> None:
    for name, mission in hand.items():
        motors = sum(m.count * m.motor.loaded_mass_kg for m in mission.stages[0].motors)
        assert len(mission.stages[0].motors) == (CONFIGS[name][0] + (CONFIGS[name][1] is not None)), name
        assert _table(mission).mass_kg[0] == pytest.approx(AIRFRAME_KG + motors, rel=1e-9), name


def test_the_thrust_delivers_every_lit_motors_impulse_without_a_net_moment(hand) -> None:
    for name, mission in hand.items():
        table = _table(mission)
        impulse = float(np.sum(0.5 * (table.thrust_n[1:] + table.thrust_n[:-1]) * np.diff(table.time_s)))
        expected = sum(m.count * m.motor.total_impulse_ns for m in mission.stages[0].motors)
        assert impulse == pytest.approx(expected, rel=0.01), name
        # two pods at 0 and 180°: their thrust moments cancel
        assert np.abs(table.thrust_moment_x).max() <= 1e-9 * table.thrust_n.max()
        assert np.abs(table.thrust_moment_y).max() <= 1e-9 * table.thrust_n.max()


def test_pods_lit_later_add_thrust_only_from_their_ignition(hand) -> None:
    later, core = _table(hand["later"]), _table(hand["core"])
    pod_motor = next(m for m in hand["later"].stages[0].motors if m.radial_position > 0.0)
    assert pod_motor.ignition.event == "launch" and pod_motor.ignition.delay == pytest.approx(1.0)
    for t in (0.2, 0.5, 0.9):
        assert np.interp(t, later.time_s, later.thrust_n) == pytest.approx(np.interp(t, core.time_s, core.thrust_n), rel=1e-6)
    c6 = pod_motor.motor
    t = 1.0 + c6.time_s[int(np.argmax(c6.thrust_n))]
    assert np.interp(t, later.time_s, later.thrust_n) == pytest.approx(
        np.interp(t, core.time_s, core.thrust_n) + 2 * c6.peak_thrust_n, rel=0.02)


def test_powered_pods_fly_higher_and_pods_alone_fly(hand) -> None:
    apogee = {name: flight_summary(fly(m))["apogee"]["altitude_m"] for name, m in hand.items()}
    # two C6s (2 × 8.8 N·s) on top of the D12's 16.8 N·s: well above the core alone, lit at launch or later
    assert apogee["all"] > apogee["core"] * 1.1 and apogee["later"] > apogee["core"] * 1.1
    assert apogee["pods"] > 10.0 and math.isfinite(apogee["pods"])


def test_a_lone_pod_is_mass_and_its_motor_flies_on_the_axis(tmp_path) -> None:
    """One pod (instancecount 1): rocketsim's side bodies come in evenly spaced sets, so its
    parts stay mass of the stage (0.01 + 0.02 kg) and its motor is flown on the axis, as
    OpenRocket takes its thrust (no moment)."""
    path = tmp_path / "lone.ork"
    path.write_text(_design(pods_count=1))
    result = import_openrocket(path, config="all")
    mission = _mission(result.toml_text, tmp_path)
    (stage,) = mission.stages
    assert stage.pods == ()
    pod_motor = next(m for m in stage.motors if m.motor.code.startswith("C6"))
    assert (pod_motor.count, pod_motor.radial_position) == (1, 0.0)
    table = _table(mission)
    motors = sum(m.count * m.motor.loaded_mass_kg for m in stage.motors)
    assert table.mass_kg[0] == pytest.approx(0.1 + 0.2 + 0.03 + 0.02 + 0.01 + 0.02 + motors, rel=1e-9)
    assert np.abs(table.thrust_moment_x).max() == 0.0 and np.abs(table.thrust_moment_y).max() == 0.0
    assert any("single pod" in w for w in result.warnings)


def test_mutated_pod_designs_import_or_fail_cleanly() -> None:
    """The fuzzing of the real designs (test_ork_fuzz), on the powered-pods example and the
    hand-made podset design: any mutation imports to valid TOML or gives clean problems."""
    import re
    import tomllib
    import zipfile

    from hypothesis import HealthCheck, given, settings
    from test_ork_fuzz import _import, _mutations

    from rocketsim.errors import InputError

    with zipfile.ZipFile(EXAMPLE) as z:
        example = z.read("rocket.ork").decode("utf-8")
    example = re.sub(r"\s*<datapoint>[^<]*</datapoint>", "", example)
    for name, text in (("pods.ork", example), ("hand.ork", _design())):
        @settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
        @given(_mutations(text))
        def run(mutated: str) -> None:
            try:
                out = _import(mutated, name)
            except InputError as exc:
                assert exc.problems and all(p.source == name for p in exc.problems)
                return
            tomllib.loads(out)

        run()
